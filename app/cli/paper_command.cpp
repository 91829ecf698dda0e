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
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/model_plant_file.h"
#include "cli/paper_study.h"
#include "cli/signal_options.h"
#include "common/numbers.h"
#include "control/closed_loop.h"
#include "io/csv.h"
#include "io/model_json.h"
#include "io/plant_spec.h"
#include "io/step_metrics_json.h"
#include "io/validation_json.h"
#include "plant/actuator.h"
#include "plant/sample_loop.h"
#include "signal/split.h"
#include "train/fit.h"
#include "validate/validation.h"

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

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

QString studyModelLabel(study::StudyModel m) {
  switch (m) {
    case study::StudyModel::Mlp:
      return QStringLiteral("NARX MLP");
    case study::StudyModel::Elman:
      return QStringLiteral("Elman");
    case study::StudyModel::Anfis:
      return QStringLiteral("ANFIS");
  }
  return {};
}

Identified named(std::string key, QString label, QString training) {
  Identified id;
  id.key = std::move(key);
  id.label = std::move(label);
  id.training = std::move(training);
  return id;
}

QJsonValue jsonNumber(double v) {
  return std::isfinite(v) ? QJsonValue(v) : QJsonValue();
}

// The metrics of Table 2 (and a little more) of one prediction.
QJsonObject table2Entry(const ErrorMetrics& m) {
  return {{"itae", m.itae},   {"iae", m.iae},
          {"ise", m.ise},     {"sse", m.sse},
          {"mse", m.mse},     {"rmse", m.rmse},
          {"n", double(m.n)}, {"fit_percent", jsonNumber(m.fitPercent)}};
}

QJsonObject stepJson(const ClosedLoopRun& run, const InputRange& limits, AntiWindup mode,
                     double setpoint) {
  QJsonObject o = stepMetricsToJson(run.metrics);
  o.insert("anti_windup", antiWindupName(mode));
  o.insert("setpoint_reached", setpointReached(run, setpoint));
  o.insert("u_min", limits.min);
  o.insert("u_max", limits.max);
  o.insert("samples", double(run.loop.samples));
  return o;
}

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
    std::snprintf(at, sizeof at, "[%6.1f s] ", seconds(started));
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
  const auto path = [&dir](const QString& name) { return dir.filePath(name); };
  QStringList files;

  // ---- 1. The record: a PRBS through the simulator in the low-speed region -----------------
  StudyRun studyRun;
  studyRun.seed = seed;
  studyRun.scenario = scenario;
  studyRun.plantSpec = study::kPlant;
  const std::string& plantSpec = studyRun.plantSpec;
  Result<PlantPreset> preset = describePlant(plantSpec);
  if (!preset) return failure(preset.message());
  Result<std::unique_ptr<Plant>> sim = openPlant(plantSpec, seed);
  if (!sim) return failure(sim.message());
  if (Status st = (*sim)->setTs(kTs); !st) return failure(st.message());
  const ExcitationSpec excitation = study::excitation(*scenario, preset->uMin, preset->uMax, seed);
  progress("simulating " + plantSpec + ": PRBS " + std::to_string(int(preset->uMin)) + " / " +
           std::to_string(int(preset->uMax)) + " counts, " + std::to_string(excitation.samples) +
           " samples");
  Result<TimeSeries> signal = generateSignal(excitation, "u", "");
  if (!signal) return failure(signal.message());
  std::vector<double> us, ys;
  SampleLoopOptions loopOptions;
  loopOptions.samples = excitation.samples;
  loopOptions.sink = [&us, &ys](const LoopSample& s) {
    us.push_back(s.u);
    ys.push_back(s.y);
    return Status{};
  };
  const SampleLoopSummary recorded = runSampleLoop(**sim, playSignal(signal->u()), loopOptions);
  if (recorded.end != LoopEnd::Completed) return failure("simulation: " + recorded.message);
  Result<TimeSeries> layout =
      loopRecord(kTs, (*sim)->input(), (*sim)->output(),
                 Eigen::Map<Eigen::VectorXd>(us.data(), Eigen::Index(us.size())),
                 Eigen::Map<Eigen::VectorXd>(ys.data(), Eigen::Index(ys.size())));
  if (!layout) return failure(layout.message());
  studyRun.preset = *preset;
  studyRun.record = withActuatorOf(*layout, **sim)
                        .withMetadata("plant", plantSpec)
                        .withMetadata("signal", std::string(signalKindName(scenario->signal)))
                        .withMetadata("seed", std::to_string(seed))
                        .withMetadata("source", "airmotor paper --seed " + std::to_string(seed));
  const TimeSeries& record = studyRun.record;
  if (Status st = writeCsv(path("data.csv"), record); !st) return failure(st.message());
  files << QStringLiteral("data.csv");
  Result<DataSplit> split = splitByFraction(record, study::kSplit);
  if (!split) return failure(split.message());
  studyRun.split = std::move(split).value();
  const TimeSeries& estimation = studyRun.split.estimation;
  const TimeSeries& test = studyRun.split.test;
  const ModelData modelData = modelDataOf(estimation);

  // ---- 2. The three models ------------------------------------------------------------------
  std::vector<Identified>& models = studyRun.models;
  const auto identify = [&](Identified id, const FitOptions& o, const TimeSeries& data) -> Status {
    if (std::string e = o.validate(); !e.empty()) return Error{id.key + ": " + e};
    progress("training " + id.key + " (" + id.training.toStdString() + ")");
    const auto start = std::chrono::steady_clock::now();
    Result<FitResult> fit = fitModel(data, nullptr, o);
    id.trainSeconds = seconds(start);
    if (!fit) return Error{id.key + ": " + fit.message()};
    if (trainingFailed(fit->summary.reason))
      return Error{id.key + ": " + stopReasonName(fit->summary.reason) + ": " +
                   fit->summary.message};
    id.model = std::move(fit->model);
    id.summary = fit->summary;
    const QString file = q(id.key + ".json");
    if (Status st = writeModelJson(path(file), *id.model, id.summary, &modelData); !st) return st;
    files << file;
    Result<ModelValidation> v = validateModel(*id.model, estimation, test);
    if (!v) return Error{id.key + ": " + v.message()};
    id.validation = std::move(v).value();
    const QString residuals = q(id.key + "_residuals.csv");
    if (Status st = writeResidualsCsv(path(residuals), estimation, test, id.validation); !st)
      return st;
    const QString validationFile = q(id.key + "_validation.json");
    QSaveFile vf(path(validationFile));
    if (!vf.open(QIODevice::WriteOnly) ||
        vf.write(QJsonDocument(validationToJson(id.validation)).toJson()) < 0 || !vf.commit())
      return Error{path(validationFile).toStdString() + ": cannot be written"};
    files << residuals << validationFile;
    models.push_back(std::move(id));
    return {};
  };
  for (const study::StudyModel m : study::kStudyModels) {
    Identified id =
        named(study::modelKey(m), studyModelLabel(m), q(study::trainingText(*scenario, m)));
    if (Status st = identify(std::move(id), study::fitOptions(*scenario, m, seed), estimation); !st)
      return failure(st.message());
  }

  // Table 2 as CSV: the test half, one row per model and prediction.
  {
    QString csv = QStringLiteral("model,prediction,set,itae,iae,ise,sse,mse,fit_percent\n");
    for (const Identified& id : models)
      for (const auto& [set, sv] : {std::pair{"estimation", &id.validation.estimation},
                                    std::pair{"test", &id.validation.test}})
        for (const auto& [kind, p] : {std::pair{"osa", &sv->osa}, std::pair{"mpo", &sv->mpo}}) {
          const ErrorMetrics& m = p->metrics;
          csv += QStringLiteral("%1,%2,%3,%4,%5,%6,%7,%8,%9\n")
                     .arg(q(id.key), QLatin1String(kind), QLatin1String(set))
                     .arg(m.itae, 0, 'g', 17)
                     .arg(m.iae, 0, 'g', 17)
                     .arg(m.ise, 0, 'g', 17)
                     .arg(m.sse, 0, 'g', 17)
                     .arg(m.mse, 0, 'g', 17)
                     .arg(m.fitPercent, 0, 'g', 17);
        }
    QSaveFile f(path(QStringLiteral("table2.csv")));
    if (!f.open(QIODevice::WriteOnly) || f.write(csv.toUtf8()) < 0 || !f.commit())
      return failure(path(QStringLiteral("table2.csv")).toStdString() + ": cannot be written");
    files << QStringLiteral("table2.csv");
  }

  // ---- 3. PI control on the ANFIS model as the plant ---------------------------------------
  progress("PI control on the ANFIS model: Kp " + messageNumber(scenario->kp) + ", Ki " +
           messageNumber(scenario->ki) + ", setpoint " + messageNumber(scenario->setpoint) +
           " rev/min, limit " + scenario->limit);
  studyRun.runs.push_back(
      {AntiWindup::None, QStringLiteral("without anti-windup"), QStringLiteral("pi_none.csv"), {}});
  studyRun.runs.push_back({AntiWindup::Clamp,
                           QStringLiteral("with anti-windup (clamp)"),
                           QStringLiteral("pi_clamp.csv"),
                           {}});
  std::vector<ControlRun>& runs = studyRun.runs;
  InputRange& limits = studyRun.limits;
  SignalInfo &plantInput = studyRun.plantInput, &plantOutput = studyRun.plantOutput;
  for (ControlRun& c : runs) {
    Result<std::unique_ptr<Plant>> plant =
        openModelPlant(path(QStringLiteral("anfis.json")).toStdString(), 0.0);
    if (!plant) return failure(plant.message());
    plantInput = (*plant)->input();
    plantOutput = (*plant)->output();
    Result<InputRange> limit = parseLimit(scenario->limit, plantInput, (*plant)->safeInput());
    if (!limit) return failure(limit.message());
    limits = *limit;
    (*plant)->reset(seed);
    PiOptions pi = loopPiOptions(**plant, scenario->kp, scenario->ki, limits, c.mode);
    if (std::string e = pi.validate(); !e.empty()) return failure(e);
    PiController controller(pi);
    ClosedLoopOptions loop;
    loop.duration = kRunSeconds;
    loop.setpoint = [setpoint = scenario->setpoint](double) { return setpoint; };
    c.run = runClosedLoop(**plant, controller, loop);
    if (c.run.loop.end != LoopEnd::Completed) return failure("PI loop: " + c.run.loop.message);
    Result<TimeSeries> columns =
        TimeSeries::create((*plant)->ts(), {{"r", plantOutput.unit, c.run.r}},
                           {{"y", plantOutput.unit, c.run.y},
                            {"u", plantInput.unit, c.run.u},
                            {"u_unsat", plantInput.unit, c.run.uUnsat}});
    if (!columns) return failure(columns.message());
    const TimeSeries written =
        columns->withMetadata("source", "airmotor paper --seed " + std::to_string(seed))
            .withMetadata("plant", (*plant)->name())
            .withMetadata("kp", messageNumber(scenario->kp))
            .withMetadata("ki", messageNumber(scenario->ki))
            .withMetadata("anti_windup", antiWindupName(c.mode))
            .withMetadata("limit", std::to_string(limits.min) + ":" + std::to_string(limits.max));
    if (Status st = writeCsv(path(c.file), written); !st) return failure(st.message());
    files << c.file;
  }

  // ---- 4. The report and the figures -------------------------------------------------------
  progress("figures and report");
  const auto figuresStart = std::chrono::steady_clock::now();
  Result<ReportFiles> report = writeStudyReport(studyRun, dir, progress);
  if (!report) return failure(report.message());
  files << report->files;
  const double figureSeconds = seconds(figuresStart);

  // ---- 5. paper.json: every number the report prints ---------------------------------------
  QJsonObject modelsJson, table2;
  for (const Identified& id : models) {
    modelsJson.insert(q(id.key), QJsonObject{{"type", q(id.model->type())},
                                             {"training", id.training},
                                             {"parameters", double(id.model->parameterCount())},
                                             {"epochs", id.summary.epochs},
                                             {"best_epoch", id.summary.bestEpoch},
                                             {"stop_reason", stopReasonName(id.summary.reason)},
                                             {"train_seconds", id.trainSeconds},
                                             {"file", q(id.key + ".json")},
                                             {"validation", validationToJson(id.validation)}});
    QJsonObject sets;
    for (const auto& [set, sv] : {std::pair{"estimation", &id.validation.estimation},
                                  std::pair{"test", &id.validation.test}})
      sets.insert(QLatin1String(set), QJsonObject{{"osa", table2Entry(sv->osa.metrics)},
                                                  {"mpo", table2Entry(sv->mpo.metrics)}});
    table2.insert(q(id.key), sets);
  }
  QJsonObject runsJson;
  for (const ControlRun& c : runs) {
    QJsonObject o = stepJson(c.run, limits, c.mode, scenario->setpoint);
    o.insert("file", c.file);
    o.insert("study_overshoot_percent",
             c.mode == AntiWindup::None ? kStudyOvershootNone : kStudyOvershootWith);
    runsJson.insert(c.mode == AntiWindup::None ? QStringLiteral("none") : QStringLiteral("clamp"),
                    o);
  }
  files << QStringLiteral("paper.json");
  QJsonObject paper{
      {"format", "airmotor-paper"},
      {"version", 1},
      {"seed", double(seed)},
      {"scenario", scenario->name},
      {"data", QJsonObject{{"plant", q(plantSpec)},
                           {"signal", QString::fromUtf8(signalKindName(scenario->signal).data())},
                           {"levels", scenario->signal == SignalKind::Prbs ? 2 : scenario->levels},
                           {"u_min", preset->uMin},
                           {"u_max", preset->uMax},
                           {"clock", scenario->clock},
                           {"ts", kTs},
                           {"samples", double(record.size())},
                           {"estimation_samples", double(estimation.size())},
                           {"test_samples", double(test.size())},
                           {"split_time", test.t0()},
                           {"file", "data.csv"}}},
      {"models", modelsJson},
      {"table2", table2},
      {"control",
       QJsonObject{{"plant", "anfis.json"},
                   {"kp", scenario->kp},
                   {"ki", scenario->ki},
                   {"setpoint", scenario->setpoint},
                   {"limit", scenario->limit},
                   {"u_min", limits.min},
                   {"u_max", limits.max},
                   {"duration", kRunSeconds},
                   {"runs", runsJson},
                   {"study_overshoot_percent",
                    QJsonObject{{"none", kStudyOvershootNone}, {"with", kStudyOvershootWith}}}}},
      {"figures", report->figures},
      {"files", QJsonArray::fromStringList(files)},
      {"report",
       QJsonObject{{"pdf", "report.pdf"}, {"html", "report.html"}, {"pages", report->pages}}},
      {"figures_seconds", figureSeconds},
      {"total_seconds", seconds(started)}};
  const QByteArray json = QJsonDocument(paper).toJson(QJsonDocument::Indented);
  {
    QSaveFile f(path(QStringLiteral("paper.json")));
    if (!f.open(QIODevice::WriteOnly) || f.write(json) < 0 || !f.commit())
      return failure(path(QStringLiteral("paper.json")).toStdString() + ": cannot be written");
  }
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
