// `airmotor paper`: the study end to end (DESIGN.md section 6; issue 9): a PRBS record of the
// simulated air motor's low-speed region, split in halves; the NARX MLP, the Elman network and
// ANFIS trained on the first half; OSA/MPO validation with the five correlation tests on both;
// Table 2; the PI loop on the ANFIS model with a 33 % limit, with and without anti-windup; the
// report (PDF and HTML) and every figure as PNG and PDF. Needs a QApplication (main.cpp makes
// one for this command only).
#include <QApplication>
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <QString>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <sstream>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/paper_study.h"

namespace airmotor::cli {

std::string paperUsage() {
  return R"(usage: airmotor paper --out DIR [--seed K | --seeds A..B] [--scenario feasible|study]
                      [--json]

The study (Modelling, simulation and PI control of a pneumatic motor) end to end, headless and
deterministic for a seed: a record of the simulated air motor in the low-speed region (sim:low,
-850 .. -650 counts, Ts 0.055 s), split in halves; the NARX MLP (ny 2, nu 2, 15 tansig,
Levenberg-Marquardt), the Elman network (15, early stopping on the last quarter of the
estimation half) and ANFIS; OSA and MPO validation with the five correlation tests; Table 2
(ITAE, IAE, ISE, SSE, MSE); a PI loop on the ANFIS model without anti-windup and with clamping;
the report and every figure.
  --scenario  feasible (default): a 5-level PRBS (a level every 1.98 s, 220 s), the MLP and
              ANFIS stopped on a hold-out as `airmotor train` does, ANFIS ny 1, nu 2 with 2
              Gaussian MFs, Kp -1, Ki -4, setpoint 200 rev/min, a 38 % limit (-778 .. 778
              counts on the model as on the motor): feasible on the motor, and a test bed on
              any seed; study: the study as written (its PRBS, a bit every 5 samples, 110 s;
              MLP 500 epochs; ANFIS 2 gbell MFs, 100 epochs; Kp -0.5, Ki -3 and its 33 % limit
              of the trained travel, -716 .. -650 counts), which the motor cannot follow
              (docs/paper.md)
  --out DIR   where everything goes (created): data.csv, mlp.json, elman.json, anfis.json,
              MODEL_validation.json, MODEL_residuals.csv, table2.csv, pi_none.csv,
              pi_clamp.csv, figNN_*.png and .pdf, report.pdf, report.html (+ report_files/),
              paper.json
  --seed K    seeds the plant's noise, the excitation and the trainers (default 2)
  --seeds A..B  the study once per seed, each in DIR/seed-K, and a summary of whether the
              study's result holds on each (DIR/seeds.csv, DIR/seeds.json): both PI runs reach
              the setpoint, the windup overshoot without anti-windup is at least 20 % and at
              least halved with it, and every model's test free-run (MPO) fit is >= 70 %
  --json      print paper.json on stdout
)";
}

namespace {

using namespace paper;

// The offscreen platform's note on every shown widget says nothing about the run.
QtMessageHandler previousHandler = nullptr;
void quietHandler(QtMsgType type, const QMessageLogContext& context, const QString& message) {
  if (message.contains(QLatin1String("propagateSizeHints"))) return;
  if (previousHandler) previousHandler(type, context, message);
}

}  // namespace

namespace {

/// Whether the study's qualitative result holds in one run's paper.json (issue 19).
struct SeedVerdict {
  long long seed = 0;
  bool reachedNone = false, reachedWith = false;
  double overshootNone = 0.0, overshootWith = 0.0;
  double mpoFit[3] = {0.0, 0.0, 0.0};  // mlp, elman, anfis: test part
  bool holds() const {
    return reachedNone && reachedWith && overshootNone >= 20.0 &&
           overshootWith <= 0.5 * overshootNone && *std::min_element(mpoFit, mpoFit + 3) >= 70.0;
  }
};

SeedVerdict verdictOf(const QJsonObject& paper, long long seed) {
  SeedVerdict v;
  v.seed = seed;
  const QJsonObject runs = paper["control"].toObject()["runs"].toObject();
  const QJsonObject none = runs["none"].toObject(), with = runs["clamp"].toObject();
  v.reachedNone = none["setpoint_reached"].toBool();
  v.reachedWith = with["setpoint_reached"].toBool();
  v.overshootNone = none["overshoot_percent"].toDouble();
  v.overshootWith = with["overshoot_percent"].toDouble();
  const char* keys[] = {"mlp", "elman", "anfis"};
  for (int i = 0; i < 3; ++i)
    v.mpoFit[i] =
        paper["models"][keys[i]]["validation"]["sets"]["test"]["mpo"]["fit_percent"].toDouble(
            -1e300);
  return v;
}

}  // namespace

// --seeds A..B: the study once per seed, then the summary.
int runPaperSeeds(const std::string& outDir, long long first, long long last,
                  const std::string& scenario, bool json, std::ostream& out, std::ostream& err) {
  const auto fail = [&err](const std::string& message) {
    err << "airmotor paper: " << message << '\n';
    return kFailure;
  };
  QDir dir(QString::fromStdString(outDir));
  if (!dir.mkpath(QStringLiteral("."))) return fail(outDir + ": the folder cannot be created");
  std::vector<SeedVerdict> verdicts;
  for (long long seed = first; seed <= last; ++seed) {
    const QString sub = dir.absoluteFilePath(QStringLiteral("seed-%1").arg(seed));
    std::ostringstream quiet;
    const int code = runPaper(
        {"--out", sub.toStdString(), "--seed", std::to_string(seed), "--scenario", scenario}, quiet,
        err);
    if (code != kSuccess) return code;
    QFile f(sub + QStringLiteral("/paper.json"));
    if (!f.open(QIODevice::ReadOnly)) return fail(sub.toStdString() + "/paper.json cannot be read");
    verdicts.push_back(verdictOf(QJsonDocument::fromJson(f.readAll()).object(), seed));
  }
  QString csv = QStringLiteral(
      "seed,reached_without,reached_with,overshoot_without_percent,overshoot_with_percent,"
      "mlp_test_mpo_fit_percent,elman_test_mpo_fit_percent,anfis_test_mpo_fit_percent,holds\n");
  QJsonArray rows;
  int holding = 0;
  for (const SeedVerdict& v : verdicts) {
    holding += v.holds();
    csv += QStringLiteral("%1,%2,%3,%4,%5,%6,%7,%8,%9\n")
               .arg(v.seed)
               .arg(v.reachedNone)
               .arg(v.reachedWith)
               .arg(v.overshootNone, 0, 'g', 6)
               .arg(v.overshootWith, 0, 'g', 6)
               .arg(v.mpoFit[0], 0, 'g', 6)
               .arg(v.mpoFit[1], 0, 'g', 6)
               .arg(v.mpoFit[2], 0, 'g', 6)
               .arg(v.holds());
    rows.append(QJsonObject{{"seed", double(v.seed)},
                            {"reached_without", v.reachedNone},
                            {"reached_with", v.reachedWith},
                            {"overshoot_without_percent", v.overshootNone},
                            {"overshoot_with_percent", v.overshootWith},
                            {"mlp_test_mpo_fit_percent", v.mpoFit[0]},
                            {"elman_test_mpo_fit_percent", v.mpoFit[1]},
                            {"anfis_test_mpo_fit_percent", v.mpoFit[2]},
                            {"holds", v.holds()}});
  }
  const QJsonObject summary{{"scenario", QString::fromStdString(scenario)},
                            {"seeds", rows},
                            {"holding", holding},
                            {"of", int(verdicts.size())},
                            {"criteria",
                             "both PI runs reach the setpoint; overshoot without anti-windup >= "
                             "20 % and at least halved with it; every model's test MPO fit >= "
                             "70 %"}};
  for (const auto& [name, bytes] :
       {std::pair{QStringLiteral("seeds.csv"), csv.toUtf8()},
        std::pair{QStringLiteral("seeds.json"),
                  QJsonDocument(summary).toJson(QJsonDocument::Indented)}}) {
    QSaveFile f(dir.absoluteFilePath(name));
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) < 0 || !f.commit())
      return fail(dir.absoluteFilePath(name).toStdString() + ": cannot be written");
  }
  if (json) {
    out << QJsonDocument(summary).toJson(QJsonDocument::Compact).toStdString() << '\n';
  } else {
    out << "seed  reached (none/clamp)  overshoot none  clamp   MPO fit mlp  elman  anfis  holds\n";
    for (const SeedVerdict& v : verdicts) {
      char line[200];
      std::snprintf(
          line, sizeof line, "%4lld  %7s / %-7s  %12.1f %% %6.1f %%  %9.1f %6.1f %6.1f  %s\n",
          v.seed, v.reachedNone ? "yes" : "no", v.reachedWith ? "yes" : "no", v.overshootNone,
          v.overshootWith, v.mpoFit[0], v.mpoFit[1], v.mpoFit[2], v.holds() ? "yes" : "no");
      out << line;
    }
    out << "the study's result holds on " << holding << " of " << verdicts.size()
        << " seeds; the table is in " << dir.absoluteFilePath("seeds.csv").toStdString() << '\n';
  }
  return kSuccess;
}

int runPaper(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err) {
  const auto started = std::chrono::steady_clock::now();
  const OptionSpec spec{{"out", "seed", "seeds", "scenario"}, {"json", "help"}};
  const auto usageError = [&err](const std::string& message) {
    err << "airmotor paper: " << message << '\n';
    return kUsage;
  };
  const auto failure = [&err](const std::string& message) {
    err << "airmotor paper: " << message << '\n';
    return kFailure;
  };
  const auto progress = [&err, started](const std::string& step) {
    char at[32];
    std::snprintf(at, sizeof at, "[%6.1f s] ", secondsSince(started));
    err << "airmotor paper: " << at << step << '\n' << std::flush;
  };
  Result<Args> parsed = Args::parse(arguments, spec);
  if (!parsed) return usageError(parsed.message());
  const Args& args = *parsed;
  if (args.flag("help")) {
    out << paperUsage();
    return kSuccess;
  }
  Result<std::string> outDir = args.required("out");
  if (!outDir) return usageError(outDir.message());
  const std::string scenarioName = args.value("scenario").value_or(kFeasible.name);
  const Scenario* scenario = study::findScenario(scenarioName);
  if (!scenario)
    return usageError("--scenario: expected feasible or studyRun, got '" + scenarioName + "'");
  if (std::optional<std::string> seeds = args.value("seeds")) {
    if (args.has("seed")) return usageError("give either --seed or --seeds");
    const std::size_t dots = seeds->find("..");
    char* end = nullptr;
    const long long first = std::strtoll(seeds->c_str(), &end, 10);
    const long long last =
        dots == std::string::npos ? -1 : std::strtoll(seeds->c_str() + dots + 2, &end, 10);
    if (dots == std::string::npos || *end != '\0' || first < 0 || last < first ||
        last - first >= 1000)
      return usageError("--seeds: expected a range like 1..10 (at most 1000 seeds), got '" +
                        *seeds + "'");
    return runPaperSeeds(*outDir, first, last, scenarioName, args.flag("json"), out, err);
  }
  Result<long long> seedOption = args.integer("seed", 2, 0, 9'007'199'254'740'991LL);
  if (!seedOption) return usageError(seedOption.message());
  const auto seed = static_cast<std::uint64_t>(*seedOption);
  previousHandler = qInstallMessageHandler(quietHandler);
  if (!qobject_cast<QApplication*>(QCoreApplication::instance()))
    return failure("needs a QApplication for its figures (run it as `airmotor paper`)");
  QDir dir(q(*outDir));
  if (!dir.mkpath(QStringLiteral("."))) return failure(*outDir + ": the folder cannot be created");
  dir.setPath(dir.absolutePath());
  PaperOutput output{dir, {}, progress};
  StudyRun studyRun;
  studyRun.seed = seed;
  studyRun.scenario = scenario;
  for (Status (*step)(StudyRun&, PaperOutput&) :
       {&recordStudy, &identifyStudyModels, &runStudyControl})
    if (Status st = step(studyRun, output); !st) return failure(st.message());

  progress("figures and report");
  const auto figuresStart = std::chrono::steady_clock::now();
  Result<ReportFiles> report = writeStudyReport(studyRun, dir, progress);
  if (!report) return failure(report.message());
  output.files << report->files;
  const QJsonObject paper = paperJson(studyRun, *report, output.files + QStringList{"paper.json"},
                                      secondsSince(figuresStart), secondsSince(started));
  if (Status st = output.write(QStringLiteral("paper.json"),
                               QJsonDocument(paper).toJson(QJsonDocument::Indented));
      !st)
    return failure(st.message());
  const QStringList& files = output.files;
  const std::vector<ControlRun>& runs = studyRun.runs;
  progress("done: " + dir.absolutePath().toStdString());
  if (args.flag("json"))
    out << QJsonDocument(paper).toJson(QJsonDocument::Compact).toStdString() << '\n';
  else
    out << "paper: " << files.size() << " files in " << dir.absolutePath().toStdString()
        << "; overshoot " << runs[0].run.metrics.overshootPercent << " % without anti-windup, "
        << runs[1].run.metrics.overshootPercent << " % with it (the study: 44 % and 11 %)\n";
  return kSuccess;
}

}  // namespace airmotor::cli
