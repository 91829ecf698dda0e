// `airmotor search`: fits every candidate structure of a model family, scores each on its free
// run over the estimation part (or the held-out part alone), and writes the selected model.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonValue>
#include <QString>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <sstream>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/data_options.h"
#include "cli/fit_options.h"
#include "io/model_json.h"
#include "io/stop_signals.h"
#include "signal/split.h"
#include "train/structure_search.h"

namespace airmotor::cli {

std::string searchUsage() {
  return R"(usage: airmotor search --data FILE.csv... [--validation FILE.csv... | --split 0.5]
                       --model mlp|elman|arx|anfis [--linear] [--ny 1..4] [--nu 1..4]
                       [--nk 1] [--hidden 5,10,15] [--holdout 0.2] [--restarts R]
                       [--score estimation|holdout] [--combine K]
                       [--u COL[,COL]] [--y COL] [--t COL] [--ts S] [--resample linear|zoh]
                       [--json] [--out BEST.json]

Fits every candidate structure -- each combination of --ny, --nu, --nk and (MLP, Elman)
--hidden -- to the estimation part with train's options (each stopping early on the held-out
last --holdout share of the estimation part, default 0.2, for arx too), scores each on its
free-run (MPO) MSE, reports Akaike's AIC and FPE of its one-step fit on the training part
beside, and selects the least score among the candidates whose free run over the whole
estimation part stays within its output range widened by one span and whose linear part (ARX;
an MLP's bypass) has its poles inside the unit circle (others are marked), and writes that
model to --out. The test part (--validation, or the rest after
--split) is never seen by the fits or the choice; the selected model's test errors are
reported. Fits run side by side on every core; a line per candidate goes to stderr as it is
done; Ctrl-C stops the search after the fits running and keeps the best so far.
  --ny, --nu, --nk  a value (2), a range (1..4) or a list (1,2,4); defaults 1..4, 1..4, 1
  --hidden      hidden sizes to try, a list (5,10,15) or range; default train's 15
  --score S     what the candidates are ranked on: estimation (default; the free run over the
                whole estimation part, training and held-out) or holdout (the held-out part's
                free run alone, too short on records of a few hundred samples to rank on:
                docs/validation.md)
  --combine K   mlp: write the mean of the K best-scored candidates (default 5; those within
                10x the least score, fewer while the mean diverges on the estimation part or
                its linear part is unstable) as one NARX MLP of their widest lags; 1 writes the
                selected candidate alone. Near-equal scores on the estimation part do not rank
                the candidates' test free runs: tests/bench/README.md. Other models: 1 only
  (every other option as `airmotor train`: --algorithm, --epochs, --restarts, --seed, --mfs,
  --init, --ridge, --force, --linear, ...; an MLP candidate is, as train's, 16 starts combined,
  each checked on the whole estimation part's free run; --restarts 1 for one network)
  --json        print {"candidates": [{"ny", "nu", "nk", "hidden", "parameters",
                "estimation_mpo_mse", "holdout_mpo_mse", "holdout_osa_mse", "aic", "fpe",
                "seconds", "stable_on_estimation", "linear_part_stable", "error"}], "score" (estimation|holdout),
                "selected" (the index of the best-scored candidate), "combined" (null, or
                {"members" (their indices, best first), "ny", "nu", "nk", "parameters",
                "estimation_mpo_mse", "holdout_mpo_mse", "holdout_osa_mse", "aic", "fpe"}: the
                mean written), "osa_mse_test", "mpo_mse_test" (the written model's, output
                units^2), "search_seconds",
                "cancelled", "out"}; with several records also "records": {"estimation": [R],
                "test": [R]} as train's (the selected model's errors per record)
)" + recordOptionsUsage() +
         dataOptionsUsage();
}

namespace {

/// "2", "1..4" or "1,2,4" as the list of values, each in [min, max].
Result<std::vector<int>> parseValues(const std::string& name, const std::string& text, int min,
                                     int max) {
  const auto bad = [&] {
    return Error{"--" + name + ": expected a value, a range like 1..4 or a list like 1,2,4, got '" +
                 text + "'"};
  };
  const auto number = [&](const std::string& part, int& v) {
    char* end = nullptr;
    const long n = std::strtol(part.c_str(), &end, 10);
    if (part.empty() || *end != '\0' || n < min || n > max) return false;
    v = static_cast<int>(n);
    return true;
  };
  std::vector<int> values;
  if (const std::size_t dots = text.find(".."); dots != std::string::npos) {
    int lo = 0, hi = 0;
    if (!number(text.substr(0, dots), lo) || !number(text.substr(dots + 2), hi) || lo > hi)
      return bad();
    for (int v = lo; v <= hi; ++v)
      values.push_back(v);
    return values;
  }
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    int v = 0;
    if (!number(text.substr(start, comma - start), v)) return bad();
    values.push_back(v);
    start = comma + 1;
  }
  return values;
}

std::string number(double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "-" : (v > 0 ? "inf" : "-inf");
  std::ostringstream s;
  s << std::setprecision(4) << v;
  return s.str();
}

// The keys a candidate and the combination share: structure, size, scores and criteria.
QJsonObject scoresToJson(const SearchCandidate& c) {
  return QJsonObject{{"ny", c.structure.ny},
                     {"nu", c.structure.nu},
                     {"nk", c.structure.nk},
                     {"parameters", double(c.parameters)},
                     {"estimation_mpo_mse", finiteOrNull(c.estimationMpoMse)},
                     {"holdout_mpo_mse", finiteOrNull(c.holdoutMpoMse)},
                     {"holdout_osa_mse", finiteOrNull(c.holdoutOsaMse)},
                     {"aic", finiteOrNull(c.aic)},
                     {"fpe", finiteOrNull(c.fpe)}};
}

}  // namespace

int runSearch(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err) {
  OptionSpec spec{{"data", "validation", "split", "out", "score", "combine"},
                  {"json", "help"},
                  {"data", "validation"}};
  spec.values.insert(fitOptionNames().begin(), fitOptionNames().end());
  spec.flags.insert(fitFlagNames().begin(), fitFlagNames().end());
  spec.values.insert(dataOptionNames().begin(), dataOptionNames().end());
  const auto usageError = [&err](const std::string& message) {
    err << "airmotor search: " << message << '\n';
    return kUsage;
  };
  const auto failure = [&err](const std::string& message) {
    err << "airmotor search: " << message << '\n';
    return kFailure;
  };
  Result<Args> parsed = Args::parse(arguments, spec);
  if (!parsed) return usageError(parsed.message());
  const Args& args = *parsed;
  if (args.flag("help")) {
    out << searchUsage();
    return kSuccess;
  }
  SearchOptions search;
  if (Status st = readFitOptions(args, search.fit, false); !st) return usageError(st.message());
  // The search scores on a hold-out whatever the model (train's default for arx is 0).
  if (!args.has("holdout")) search.fit.holdout = kDefaultHoldout;
  if (!(search.fit.holdout > 0.0))
    return usageError(
        "--holdout: the search scores the candidates on a hold-out; give a share "
        "in (0, 1)");
  struct Range {
    const char* name;
    std::vector<int>& target;
    const char* fallback;
    int min, max;
  };
  for (const Range& r :
       {Range{"ny", search.ny, "1..4", 0, 100}, Range{"nu", search.nu, "1..4", 1, 100},
        Range{"nk", search.nk, "1", 0, 100}, Range{"hidden", search.hidden, "", 0, 10000}}) {
    const std::string text = args.value(r.name).value_or(r.fallback);
    if (text.empty()) continue;
    Result<std::vector<int>> values = parseValues(r.name, text, r.min, r.max);
    if (!values) return usageError(values.message());
    r.target = *values;
  }
  search.combine = search.fit.model == ModelKind::Mlp ? kDefaultSearchCombine : 1;
  if (const std::optional<std::string> combine = args.value("combine")) {
    Result<std::vector<int>> k = parseValues("combine", *combine, 1, 100);
    if (!k || k->size() != 1)
      return usageError("--combine: expected a number of candidates in 1..100, got '" + *combine +
                        "'");
    search.combine = k->front();
  }
  if (std::string e = search.validate(); !e.empty()) return usageError(e);

  bool usage = false;
  Result<RecordSplit> parts = readRecordParts(args, err, usage);
  if (!parts) return usage ? usageError(parts.message()) : failure(parts.message());
  if (parts->estimation.front().outputs().size() > 1)
    return usageError(
        "--y: the search fits models of one output; search each output alone "
        "(--y " +
        parts->estimation.front().outputs().front().name +
        ") and train the model of several outputs with the lags it selects");
  const bool several = severalRecords(args);
  search.fit.structure.inputs = static_cast<int>(parts->estimation.front().inputs().size());
  {
    FitOptions check = search.fit;
    check.structure.ny = search.ny.front();
    check.structure.nu = search.nu.front();
    check.structure.nk = search.nk.front();
    if (std::string e = check.validate(); !e.empty()) return usageError(e);
  }
  if (const std::optional<std::string> score = args.value("score")) {
    const std::optional<SearchScore> parsedScore = parseSearchScore(*score);
    if (!parsedScore)
      return usageError("--score: expected estimation or holdout, got '" + *score + "'");
    search.score = *parsedScore;
  }
  const std::optional<std::string> outPath = args.value("out");

  StopSignals stopSignals;
  Result<SearchResult> result = searchStructure(
      parts->estimation, search,
      [&err](const SearchCandidate& c, int finished, int total) {
        err << "airmotor search: " << finished << "/" << total << " ny " << c.structure.ny << " nu "
            << c.structure.nu << " nk " << c.structure.nk;
        if (c.hidden > 0) err << " hidden " << c.hidden;
        if (!c.error.empty())
          err << ": " << c.error;
        else
          err << ": MPO MSE " << number(c.estimationMpoMse) << " (held-out "
              << number(c.holdoutMpoMse) << "), " << c.parameters << " parameters, "
              << number(c.seconds) << " s";
        err << std::endl;
      },
      stopSignals.token());
  if (!result) return failure(result.message());
  const Model& m = *result->model;
  const Eigen::Index lag = m.structure().maxLag();
  const double osaTest = predictionMse(parts->test, predictRecordsOsa(m, parts->test), lag);
  const double mpoTest = predictionMse(parts->test, simulateRecords(m, parts->test), lag);
  if (outPath) {
    ModelData data = modelDataOf(parts->estimation, several);
    data.split = splitShareOf(args);
    data.holdout = search.fit.holdout;
    if (Status st = writeModelJson(QString::fromStdString(*outPath), m, result->summary, &data);
        !st)
      return failure(st.message());
  }

  if (args.flag("json")) {
    QJsonArray candidates;
    for (const SearchCandidate& c : result->candidates) {
      QJsonObject o = scoresToJson(c);
      o.insert("hidden", c.hidden);
      o.insert("seconds", c.seconds);
      o.insert("stable_on_estimation", c.stableOnEstimation);
      o.insert("linear_part_stable", c.linearPartStable);
      if (!c.error.empty()) o.insert("error", QString::fromStdString(c.error));
      candidates.append(o);
    }
    QJsonValue combined;  // null: the selected candidate alone
    if (!result->combined.empty()) {
      const SearchCandidate& c = result->combination;
      QJsonArray members;  // best first
      for (int i : result->combined)
        members.append(i);
      QJsonObject o = scoresToJson(c);
      o.insert("members", members);
      combined = o;
    }
    QJsonObject o{{"candidates", candidates},
                  {"score", searchScoreName(search.score)},
                  {"selected", result->selected},
                  {"combined", combined},
                  {"model", QString::fromStdString(m.type())},
                  {"osa_mse_test", finiteOrNull(osaTest)},
                  {"mpo_mse_test", finiteOrNull(mpoTest)},
                  {"search_seconds", result->seconds},
                  {"cancelled", result->cancelled}};
    if (outPath) o.insert("out", QString::fromStdString(*outPath));
    if (several) o.insert("records", recordsToJson(m, *parts));
    out << QJsonDocument(o).toJson(QJsonDocument::Compact).toStdString() << '\n';
  } else {
    out << "  ny  nu  nk  hidden  params  estimation MPO MSE  held-out MPO MSE         AIC         "
           "FPE"
        << "   (ranked on: " << searchScoreName(search.score) << ")\n";
    for (std::size_t i = 0; i < result->candidates.size(); ++i) {
      const SearchCandidate& c = result->candidates[i];
      char line[200];
      const bool member = std::find(result->combined.begin(), result->combined.end(), int(i)) !=
                          result->combined.end();
      std::snprintf(line, sizeof line, "%c%3d %3d %3d %7d %7lld %19s %17s %11s %11s",
                    int(i) == result->selected ? '*' : (member ? '+' : ' '), c.structure.ny,
                    c.structure.nu, c.structure.nk, c.hidden, static_cast<long long>(c.parameters),
                    number(c.estimationMpoMse).c_str(), number(c.holdoutMpoMse).c_str(),
                    number(c.aic).c_str(), number(c.fpe).c_str());
      out << line;
      if (!c.error.empty())
        out << "  " << c.error;
      else if (!c.stableOnEstimation)
        out << "  diverges on the estimation record";
      else if (!c.linearPartStable)
        out << "  its linear part is unstable";
      out << '\n';
    }
    if (result->combined.empty())
      out << "selected (*): ";
    else
      out << "the mean of the " << result->combined.size() << " best (* and +, MPO MSE "
          << number(result->combination.estimationMpoMse) << "): ";
    out << m.type() << " ny " << m.structure().ny << " nu " << m.structure().nu << " nk "
        << m.structure().nk << ", test OSA MSE " << number(osaTest) << ", test MPO MSE "
        << number(mpoTest) << " in " << number(result->seconds) << " s"
        << (result->cancelled ? " (cancelled: not every candidate was fitted)" : "")
        << (outPath ? "; written to " + *outPath : std::string()) << '\n';
    if (several) out << "records: " << recordsLine(*parts) << '\n';
  }
  return kSuccess;
}

}  // namespace airmotor::cli
