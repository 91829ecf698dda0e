// `airmotor validate`: OSA and free-run validation of a saved model on a record, with the error
// metrics and the five correlation tests (DESIGN.md sections 4 and 6).
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <utility>
#include <vector>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/data_options.h"
#include "io/mimo_json.h"
#include "io/model_json.h"
#include "io/validation_json.h"
#include "signal/split.h"
#include "validate/prediction.h"
#include "validate/validation.h"

namespace airmotor::cli {

std::string validateUsage() {
  return R"(usage: airmotor validate --model MODEL.json|MODEL.fis --data FILE.csv...
                         [--validation FILE.csv... | --split 0.5] [--lags 20] [--skip N]
                         [--u COL[,COL]] [--y COL] [--t COL] [--ts S] [--resample linear|zoh]
                         [--residuals FILE.csv] [--horizons 1,5,10,mpo] [--json]

Runs the model one step ahead (OSA) and in free run (MPO) over the estimation part (the first
--split of --data, or all of it with --validation) and the test part, and reports ITAE, IAE, ISE,
SSE, MSE, RMSE, NDEI, fit %, R^2 and the largest error on the original output scale, and the five
residual correlation tests of Billings & Voon (ee, ue, u2e, u2e2, eeu) at lags -L..L with the
95 % band +-1.96/sqrt(N).
A free run that is not finite or leaves the estimation part's output range widened by its span
on either side has DIVERGED: it is no prediction, and its correlation tests fail. An ARX model
also reports its poles (the roots of A(q)) and whether it is stable (every |pole| < 1).
  --lags L          correlation lags (default 20)
  --skip N          leave out N samples after the model's initial conditions
  --residuals FILE  write t,set,u,y,osa,mpo,e_osa,e_mpo,scored,in_<input>...,out_<output>...
                    for every sample of both parts (u the first input; scored 1 for the samples
                    counted in n, from the model's initial conditions and --skip on)
  --horizons LIST   also k-step-ahead predictions: each y(t) predicted from the measured outputs
                    up to y(t-k), the model running on its own for k samples (1 = OSA, mpo = the
                    free run); the same report per horizon, in the JSON under each set's
                    "horizons" by name ("1", "10", "mpo")
  --json            print {"sets": {"estimation": {"osa": M, "mpo": M}, "test": {...}}}, M with
                    "diverged" (and "verdict"), "tests" against the first input and
                    "tests_by_input": [{"input", "tests"}] against each; ARX adds "poles":
                    [{"re", "im"}] and "stable"
A model file that records where its training data lay (data.coverage) also gets, per set, the
share of the free run's samples whose input or output lay outside it ("outside_training_share"
in each set's "mpo"; a line in the text): there the model is extrapolating.
With several records each set's figures are pooled over the scored samples of all its records
(each record run from its own initial conditions; the correlation lags never cross a record's
end), each set adds "records": [{"name", "first", "samples", "osa": R, "mpo": R}] (R that
record's metrics and "diverged"), a line per record in the text, and --residuals a last
column "record".
)" + recordOptionsUsage() +
         dataOptionsUsage();
}

namespace {

void printPrediction(std::ostream& out, const char* set, const char* kind,
                     const PredictionValidation& p) {
  if (!p.ok()) {
    out << set << ' ' << kind << ": " << (p.diverged ? "DIVERGED: " : "") << p.error << '\n';
    return;
  }
  const ErrorMetrics& m = p.metrics;
  char line[320];
  std::snprintf(line, sizeof line,
                "%-10s %-3s n=%ld MSE %.4g RMSE %.4g fit %.2f %% R2 %.4f ITAE %.4g IAE %.4g ISE "
                "%.4g SSE %.4g max|e| %.4g\n",
                set, kind, static_cast<long>(m.n), m.mse, m.rmse, m.fitPercent, m.r2, m.itae, m.iae,
                m.ise, m.sse, m.maxAbsError);
  out << line << "           tests:";
  for (const CorrelationTest& t : p.tests.tests) {
    out << ' ' << correlationKindName(t.kind) << ' '
        << (!t.notApplicable.empty() ? "n/a"
            : t.pass                 ? "pass"
                                     : "FAIL");
    if (!t.outside.empty()) out << " (" << t.outside.size() << " lags out)";
  }
  out << '\n';
  if (p.diverged) out << "           DIVERGED: " << p.verdict << " Every correlation test fails.\n";
}

// "test record B.csv [250, 500): OSA MSE .. fit .. %; MPO MSE .. fit .. %" (DIVERGED marked).
void printRecord(std::ostream& out, const char* set, const RecordValidation& r) {
  out << set << " record " << r.name << " [" << r.first << ", " << r.first + r.samples << "):";
  for (const auto& [kind, p] : {std::pair{"OSA", &r.osa}, std::pair{"MPO", &r.mpo}}) {
    out << (p == &r.mpo ? ";" : "") << ' ' << kind;
    if (!p->ok()) {
      out << ": " << p->error;
      continue;
    }
    char line[96];
    std::snprintf(line, sizeof line, " MSE %.4g fit %.2f %%", p->metrics.mse,
                  p->metrics.fitPercent);
    out << line << (p->diverged ? " DIVERGED" : "");
  }
  out << '\n';
}

// "poles of A(q): 1.2 0.5+0.3i 0.5-0.3i: UNSTABLE: <sentence>" or "...: stable (every |pole| < 1)".
void printPoles(std::ostream& out, const PoleVerdict& v) {
  out << "poles of A(q):";
  if (v.poles.empty()) out << " none (ny = 0)";
  char number[96];
  for (const std::complex<double>& z : v.poles) {
    if (z.imag() == 0.0)
      std::snprintf(number, sizeof number, " %.6g", z.real());
    else
      std::snprintf(number, sizeof number, " %.6g%+.6gi", z.real(), z.imag());
    out << number;
  }
  if (v.stable)
    out << ": stable (every |pole| < 1)\n";
  else
    out << ": UNSTABLE: " << v.verdict << '\n';
}

}  // namespace

namespace {

// validate on a model of several outputs (issue 22, item 3): the figures of each output, in
// the JSON under "outputs": [{"name", "sets"}] with "sets" as a one-output model's.
int validateSeveralOutputs(const Args& args, const ValidationOptions& options,
                           const std::string& modelPath, std::ostream& out, std::ostream& err) {
  const auto failure = [&err](const std::string& message) {
    err << "airmotor validate: " << message << '\n';
    return kFailure;
  };
  const auto usageError = [&err](const std::string& message) {
    err << "airmotor validate: " << message << '\n';
    return kUsage;
  };
  Result<MimoModel> model = readMimoModelJson(QString::fromStdString(modelPath));
  if (!model) return failure(model.message());
  Result<ModelData> data = readModelData(QString::fromStdString(modelPath));
  if (!data) return failure(data.message());
  bool usage = false;
  Result<RecordSplit> parts = readRecordParts(args, err, usage, ModelDefaults{&*data, modelPath});
  if (!parts) return usage ? usageError(parts.message()) : failure(parts.message());
  for (const Record& r : parts->estimation)
    for (const std::string& mismatch : dataMismatches(*data, r.data, r.name))
      err << "airmotor validate: warning: " << mismatch << " (" << modelPath << ")\n";
  Result<std::vector<ModelValidation>> v =
      validateMimo(*model, parts->estimation, parts->test, options);
  if (!v) return failure(modelPath + " on " + *args.value("data") + ": " + v.message());
  if (std::optional<std::string> residuals = args.value("residuals"))
    if (Status st = writeResidualsCsv(QString::fromStdString(*residuals), parts->estimation,
                                      parts->test, *v);
        !st)
      return failure(st.message());
  const std::vector<Channel>& outputs = parts->estimation.front().outputs();
  if (args.flag("json")) {
    QJsonArray list;
    for (std::size_t i = 0; i < v->size(); ++i)
      list.append(QJsonObject{{"name", QString::fromStdString(outputs[i].name)},
                              {"sets", validationToJson((*v)[i])["sets"]}});
    out << QJsonDocument(QJsonObject{{"model", "mimo"}, {"outputs", list}})
               .toJson(QJsonDocument::Compact)
               .toStdString()
        << '\n';
    return kSuccess;
  }
  out << "mimo model " << modelPath << ", " << model->outputCount() << " outputs\n";
  for (std::size_t i = 0; i < v->size(); ++i) {
    const ModelValidation& m = (*v)[i];
    out << "output " << outputs[i].name << " (" << model->member(int(i)).type() << ", "
        << model->member(int(i)).parameterCount() << " parameters)\n";
    printPrediction(out, "estimation", "OSA", m.estimation.osa);
    printPrediction(out, "estimation", "MPO", m.estimation.mpo);
    printPrediction(out, "test", "OSA", m.test.osa);
    printPrediction(out, "test", "MPO", m.test.mpo);
    for (const auto& [name, set] :
         {std::pair{"estimation", &m.estimation}, std::pair{"test", &m.test}}) {
      for (const HorizonValidation& h : set->horizons) {
        const std::string label =
            h.horizon == kFreeRunHorizon ? std::string("mpo") : horizonName(h.horizon) + "-step";
        printPrediction(out, name, label.c_str(), h.prediction);
      }
    }
  }
  return kSuccess;
}

}  // namespace

int runValidate(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err) {
  OptionSpec spec{{"model", "data", "validation", "split", "lags", "skip", "residuals", "horizons"},
                  {"json", "help"},
                  {"data", "validation"}};
  spec.values.insert(dataOptionNames().begin(), dataOptionNames().end());
  const auto usageError = [&err](const std::string& message) {
    err << "airmotor validate: " << message << '\n';
    return kUsage;
  };
  const auto failure = [&err](const std::string& message) {
    err << "airmotor validate: " << message << '\n';
    return kFailure;
  };
  Result<Args> parsed = Args::parse(arguments, spec);
  if (!parsed) return usageError(parsed.message());
  const Args& args = *parsed;
  if (args.flag("help")) {
    out << validateUsage();
    return kSuccess;
  }
  Result<std::string> modelPath = args.required("model");
  if (!modelPath) return usageError(modelPath.message());
  if (!args.has("data")) return usageError("--data FILE.csv is required");
  ValidationOptions options;
  Result<long long> lags = args.integer("lags", 20, 0, 100000);
  if (!lags) return usageError(lags.message());
  options.correlation.maxLag = static_cast<int>(*lags);
  Result<long long> skip = args.integer("skip", 0, 0, 1'000'000'000LL);
  if (!skip) return usageError(skip.message());
  options.skip = static_cast<Eigen::Index>(*skip);
  if (std::optional<std::string> horizons = args.value("horizons")) {
    Result<std::vector<int>> parsedHorizons = parseHorizons(*horizons);
    if (!parsedHorizons) return usageError("--horizons: " + parsedHorizons.message());
    options.horizons = std::move(parsedHorizons).value();
  }

  if (isMimoModelFile(QString::fromStdString(*modelPath)))
    return validateSeveralOutputs(args, options, *modelPath, out, err);
  Result<std::unique_ptr<Model>> model = readModelFile(QString::fromStdString(*modelPath));
  if (!model) return failure(model.message());
  bool usage = false;
  // The model's data block: its columns, sample time and split are the data options' defaults
  // (issue 22), and where the data differ from it the user is told.
  Result<ModelData> data = readModelData(QString::fromStdString(*modelPath));
  if (!data) return failure(data.message());
  Result<RecordSplit> parts = readRecordParts(args, err, usage, ModelDefaults{&*data, *modelPath});
  if (!parts) return usage ? usageError(parts.message()) : failure(parts.message());
  const bool several = severalRecords(args);
  // Each file once (a split may cut one into both parts), by the name it was given.
  std::vector<std::string> warned;
  for (const RecordSet* set : {&parts->estimation, &parts->test}) {
    for (const Record& r : *set) {
      if (std::find(warned.begin(), warned.end(), r.name) != warned.end()) continue;
      warned.push_back(r.name);
      for (const std::string& mismatch : dataMismatches(*data, r.data, r.name))
        err << "airmotor validate: warning: " << mismatch << " (" << *modelPath << ")\n";
    }
  }

  Result<ModelValidation> v = validateModel(**model, parts->estimation, parts->test, options);
  if (!v) return failure(*modelPath + " on " + *args.value("data") + ": " + v.message());
  if (std::optional<std::string> residuals = args.value("residuals")) {
    if (Status st = writeResidualsCsv(QString::fromStdString(*residuals), parts->estimation,
                                      parts->test, *v);
        !st)
      return failure(st.message());
  }
  // Where the free run drove the model outside its training data (issue 19): input as recorded,
  // output the model's own.
  const auto outside = [&data](const RecordSet& set, const PredictionValidation& mpo) {
    return data->coverage.empty() || mpo.prediction.size() != set.samples()
               ? std::numeric_limits<double>::quiet_NaN()
               : data->coverage.outsideShare(set.joined().inputMatrix(), mpo.prediction);
  };
  const double outsideEstimation = outside(parts->estimation, v->estimation.mpo);
  const double outsideTest = outside(parts->test, v->test.mpo);
  if (args.flag("json")) {
    QJsonObject json = validationToJson(*v);
    if (std::isfinite(outsideEstimation) || std::isfinite(outsideTest)) {
      QJsonObject sets = json["sets"].toObject();
      for (const auto& [name, share] :
           {std::pair{"estimation", outsideEstimation}, std::pair{"test", outsideTest}}) {
        QJsonObject set = sets[name].toObject();
        QJsonObject mpo = set["mpo"].toObject();
        mpo.insert("outside_training_share", share);
        set.insert("mpo", mpo);
        sets.insert(name, set);
      }
      json.insert("sets", sets);
    }
    out << QJsonDocument(json).toJson(QJsonDocument::Compact).toStdString() << '\n';
  } else {
    out << (*model)->type() << " model " << *modelPath << ", " << (*model)->parameterCount()
        << " parameters\n";
    printPrediction(out, "estimation", "OSA", v->estimation.osa);
    printPrediction(out, "estimation", "MPO", v->estimation.mpo);
    printPrediction(out, "test", "OSA", v->test.osa);
    printPrediction(out, "test", "MPO", v->test.mpo);
    for (const auto& [name, set] :
         {std::pair{"estimation", &v->estimation}, std::pair{"test", &v->test}}) {
      for (const HorizonValidation& h : set->horizons) {
        const std::string label =
            h.horizon == kFreeRunHorizon ? std::string("mpo") : horizonName(h.horizon) + "-step";
        printPrediction(out, name, label.c_str(), h.prediction);
      }
    }
    if (several) {
      for (const auto& [name, set] :
           {std::pair{"estimation", &v->estimation}, std::pair{"test", &v->test}})
        for (const RecordValidation& r : set->records)
          printRecord(out, name, r);
    }
    if (v->poles) printPoles(out, *v->poles);
    if (std::isfinite(outsideTest))
      out << "free run outside the training data: " << 100.0 * outsideEstimation
          << " % of the estimation part, " << 100.0 * outsideTest << " % of the test part\n";
  }
  return kSuccess;
}

}  // namespace airmotor::cli
