// The steps of `airmotor paper` (docs/paper.md), one function each: the record, the three
// models and Table 2, the PI runs on the ANFIS model, and paper.json. paper_command.cpp parses
// the options and calls them in order; paper_report.cpp writes the report between the last two.
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>
#include <chrono>
#include <cmath>
#include <vector>

#include "cli/fit_options.h"
#include "cli/model_plant_file.h"
#include "cli/paper_study.h"
#include "cli/signal_options.h"
#include "common/numbers.h"
#include "io/csv.h"
#include "io/model_json.h"
#include "io/step_metrics_json.h"
#include "io/validation_json.h"
#include "plant/actuator.h"
#include "plant/sample_loop.h"
#include "train/fit.h"

namespace airmotor::cli::paper {
namespace {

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

// The metrics of Table 2 (and a little more) of one prediction.
QJsonObject table2Entry(const ErrorMetrics& m) {
  return {{"itae", m.itae},   {"iae", m.iae},
          {"ise", m.ise},     {"sse", m.sse},
          {"mse", m.mse},     {"rmse", m.rmse},
          {"n", double(m.n)}, {"fit_percent", finiteOrNull(m.fitPercent)}};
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

// One model: trained on the estimation half, written, validated on both halves.
Result<Identified> identifyOne(const StudyRun& run, study::StudyModel m, PaperOutput& out) {
  Identified id;
  id.key = study::modelKey(m);
  id.label = studyModelLabel(m);
  id.training = q(study::trainingText(*run.scenario, m));
  const FitOptions o = study::fitOptions(*run.scenario, m, run.seed);
  if (std::string e = o.validate(); !e.empty()) return Error{id.key + ": " + e};
  out.progress("training " + id.key + " (" + id.training.toStdString() + ")");
  const TimeSeries& estimation = run.split.estimation;
  const auto start = std::chrono::steady_clock::now();
  Result<FitResult> fit = fitModel(estimation, nullptr, o);
  id.trainSeconds = secondsSince(start);
  if (!fit) return Error{id.key + ": " + fit.message()};
  if (trainingFailed(fit->summary.reason))
    return Error{id.key + ": " + stopReasonName(fit->summary.reason) + ": " + fit->summary.message};
  id.model = std::move(fit->model);
  id.summary = fit->summary;
  const QString file = q(id.key + ".json");
  const ModelData modelData = modelDataOf(estimation);
  if (Status st = writeModelJson(out.path(file), *id.model, id.summary, &modelData); !st)
    return Error{st.message()};
  out.files << file;
  Result<ModelValidation> v = validateModel(*id.model, estimation, run.split.test);
  if (!v) return Error{id.key + ": " + v.message()};
  id.validation = std::move(v).value();
  const QString residuals = q(id.key + "_residuals.csv");
  if (Status st = writeResidualsCsv(out.path(residuals), estimation, run.split.test, id.validation);
      !st)
    return Error{st.message()};
  out.files << residuals;
  if (Status st = out.write(q(id.key + "_validation.json"),
                            QJsonDocument(validationToJson(id.validation)).toJson());
      !st)
    return Error{st.message()};
  return id;
}

// Table 2 as CSV: one row per model, prediction and half.
QByteArray table2Csv(const std::vector<Identified>& models) {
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
  return csv.toUtf8();
}

// One PI run on a fresh ANFIS model plant, written as its CSV.
Status runOne(StudyRun& run, ControlRun& c, PaperOutput& out) {
  const Scenario& scenario = *run.scenario;
  Result<std::unique_ptr<Plant>> plant =
      openModelPlant(out.path(QStringLiteral("anfis.json")).toStdString(), 0.0);
  if (!plant) return plant.error();
  run.plantInput = (*plant)->input();
  run.plantOutput = (*plant)->output();
  Result<InputRange> limit = parseLimit(scenario.limit, run.plantInput, (*plant)->safeInput());
  if (!limit) return limit.error();
  run.limits = *limit;
  (*plant)->reset(run.seed);
  PiOptions pi = loopPiOptions(**plant, scenario.kp, scenario.ki, run.limits, c.mode);
  if (std::string e = pi.validate(); !e.empty()) return Error{e};
  PiController controller(pi);
  ClosedLoopOptions loop;
  loop.duration = kRunSeconds;
  loop.setpoint = [setpoint = scenario.setpoint](double) { return setpoint; };
  c.run = runClosedLoop(**plant, controller, loop);
  if (c.run.loop.end != LoopEnd::Completed) return Error{"PI loop: " + c.run.loop.message};
  const std::string& yUnit = run.plantOutput.unit;
  const std::string& uUnit = run.plantInput.unit;
  Result<TimeSeries> columns = TimeSeries::create(
      (*plant)->ts(), {{"r", yUnit, c.run.r}},
      {{"y", yUnit, c.run.y}, {"u", uUnit, c.run.u}, {"u_unsat", uUnit, c.run.uUnsat}});
  if (!columns) return columns.error();
  const TimeSeries written =
      columns->withMetadata("source", "airmotor paper --seed " + std::to_string(run.seed))
          .withMetadata("plant", (*plant)->name())
          .withMetadata("kp", messageNumber(scenario.kp))
          .withMetadata("ki", messageNumber(scenario.ki))
          .withMetadata("anti_windup", antiWindupName(c.mode))
          .withMetadata("limit",
                        std::to_string(run.limits.min) + ":" + std::to_string(run.limits.max));
  if (Status st = writeCsv(out.path(c.file), written); !st) return st;
  out.files << c.file;
  return {};
}

}  // namespace

Status PaperOutput::write(const QString& name, const QByteArray& bytes) {
  QSaveFile f(path(name));
  if (!f.open(QIODevice::WriteOnly) || f.write(bytes) < 0 || !f.commit())
    return Error{path(name).toStdString() + ": cannot be written"};
  files << name;
  return {};
}

Status recordStudy(StudyRun& run, PaperOutput& out) {
  const Scenario& scenario = *run.scenario;
  run.plantSpec = study::kPlant;
  Result<PlantPreset> preset = describePlant(run.plantSpec);
  if (!preset) return preset.error();
  Result<std::unique_ptr<Plant>> sim = openPlant(run.plantSpec, run.seed);
  if (!sim) return sim.error();
  if (Status st = (*sim)->setTs(kTs); !st) return st;
  const ExcitationSpec excitation =
      study::excitation(scenario, preset->uMin, preset->uMax, run.seed);
  out.progress("simulating " + run.plantSpec + ": PRBS " + std::to_string(int(preset->uMin)) +
               " / " + std::to_string(int(preset->uMax)) + " counts, " +
               std::to_string(excitation.samples) + " samples");
  Result<TimeSeries> signal = generateSignal(excitation, "u", "");
  if (!signal) return signal.error();
  std::vector<double> us, ys;
  SampleLoopOptions loopOptions;
  loopOptions.samples = excitation.samples;
  loopOptions.sink = [&us, &ys](const LoopSample& s) {
    us.push_back(s.u);
    ys.push_back(s.y);
    return Status{};
  };
  const SampleLoopSummary recorded = runSampleLoop(**sim, playSignal(signal->u()), loopOptions);
  if (recorded.end != LoopEnd::Completed) return Error{"simulation: " + recorded.message};
  Result<TimeSeries> layout =
      loopRecord(kTs, (*sim)->input(), (*sim)->output(),
                 Eigen::Map<Eigen::VectorXd>(us.data(), Eigen::Index(us.size())),
                 Eigen::Map<Eigen::VectorXd>(ys.data(), Eigen::Index(ys.size())));
  if (!layout) return layout.error();
  run.preset = *preset;
  const std::string seed = std::to_string(run.seed);
  run.record = withActuatorOf(*layout, **sim)
                   .withMetadata("plant", run.plantSpec)
                   .withMetadata("signal", std::string(signalKindName(scenario.signal)))
                   .withMetadata("seed", seed)
                   .withMetadata("source", "airmotor paper --seed " + seed);
  if (Status st = writeCsv(out.path(QStringLiteral("data.csv")), run.record); !st) return st;
  out.files << QStringLiteral("data.csv");
  Result<DataSplit> split = splitByFraction(run.record, study::kSplit);
  if (!split) return split.error();
  run.split = std::move(split).value();
  return {};
}

Status identifyStudyModels(StudyRun& run, PaperOutput& out) {
  for (const study::StudyModel m : study::kStudyModels) {
    Result<Identified> id = identifyOne(run, m, out);
    if (!id) return id.error();
    run.models.push_back(std::move(id).value());
  }
  return out.write(QStringLiteral("table2.csv"), table2Csv(run.models));
}

Status runStudyControl(StudyRun& run, PaperOutput& out) {
  const Scenario& scenario = *run.scenario;
  out.progress("PI control on the ANFIS model: Kp " + messageNumber(scenario.kp) + ", Ki " +
               messageNumber(scenario.ki) + ", setpoint " + messageNumber(scenario.setpoint) +
               " rev/min, limit " + scenario.limit);
  run.runs.push_back(
      {AntiWindup::None, QStringLiteral("without anti-windup"), QStringLiteral("pi_none.csv"), {}});
  run.runs.push_back({AntiWindup::Clamp,
                      QStringLiteral("with anti-windup (clamp)"),
                      QStringLiteral("pi_clamp.csv"),
                      {}});
  for (ControlRun& c : run.runs)
    if (Status st = runOne(run, c, out); !st) return st;
  return {};
}

QJsonObject paperJson(const StudyRun& run, const ReportFiles& report, const QStringList& files,
                      double figureSeconds, double totalSeconds) {
  const Scenario& scenario = *run.scenario;
  QJsonObject modelsJson, table2;
  for (const Identified& id : run.models) {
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
  for (const ControlRun& c : run.runs) {
    QJsonObject o = stepJson(c.run, run.limits, c.mode, scenario.setpoint);
    o.insert("file", c.file);
    o.insert("study_overshoot_percent",
             c.mode == AntiWindup::None ? kStudyOvershootNone : kStudyOvershootWith);
    runsJson.insert(c.mode == AntiWindup::None ? QStringLiteral("none") : QStringLiteral("clamp"),
                    o);
  }
  return QJsonObject{
      {"format", "airmotor-paper"},
      {"version", 1},
      {"seed", double(run.seed)},
      {"scenario", scenario.name},
      {"data", QJsonObject{{"plant", q(run.plantSpec)},
                           {"signal", QString::fromUtf8(signalKindName(scenario.signal).data())},
                           {"levels", scenario.signal == SignalKind::Prbs ? 2 : scenario.levels},
                           {"u_min", run.preset.uMin},
                           {"u_max", run.preset.uMax},
                           {"clock", scenario.clock},
                           {"ts", kTs},
                           {"samples", double(run.record.size())},
                           {"estimation_samples", double(run.split.estimation.size())},
                           {"test_samples", double(run.split.test.size())},
                           {"split_time", run.split.test.t0()},
                           {"file", "data.csv"}}},
      {"models", modelsJson},
      {"table2", table2},
      {"control",
       QJsonObject{{"plant", "anfis.json"},
                   {"kp", scenario.kp},
                   {"ki", scenario.ki},
                   {"setpoint", scenario.setpoint},
                   {"limit", scenario.limit},
                   {"u_min", run.limits.min},
                   {"u_max", run.limits.max},
                   {"duration", kRunSeconds},
                   {"runs", runsJson},
                   {"study_overshoot_percent",
                    QJsonObject{{"none", kStudyOvershootNone}, {"with", kStudyOvershootWith}}}}},
      {"figures", report.figures},
      {"files", QJsonArray::fromStringList(files)},
      {"report",
       QJsonObject{{"pdf", "report.pdf"}, {"html", "report.html"}, {"pages", report.pages}}},
      {"figures_seconds", figureSeconds},
      {"total_seconds", totalSeconds}};
}

}  // namespace airmotor::cli::paper
