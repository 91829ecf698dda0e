#include "workbench/project_session.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <set>

#include "docks/acquisition_dock.h"
#include "docks/control_dock.h"
#include "docks/hardware_panel.h"
#include "docks/training_dock.h"
#include "docks/validation_dock.h"
#include "io/model_json.h"
#include "io/rig_profile.h"
#include "io/step_metrics_json.h"
#include "workbench/main_window.h"

namespace airmotor {
namespace {

// Numbers kept as metadata text are written with 17 significant digits: they read back exact.
std::string exact(double v) {
  return QString::number(v, 'g', 17).toStdString();
}

double number(const std::map<std::string, std::string>& m, const char* key) {
  const auto it = m.find(key);
  return it == m.end() ? 0.0 : QString::fromStdString(it->second).toDouble();
}

std::string text(const std::map<std::string, std::string>& m, const char* key) {
  const auto it = m.find(key);
  return it == m.end() ? std::string() : it->second;
}

// ---- Models: the model JSON carries the summary's headline; the rest goes in "history". ----

QByteArray trainingToJson(const TrainingDock::TrainedModel& m) {
  QJsonArray epochs;
  for (const EpochRecord& e : m.summary.history) {
    epochs.append(
        QJsonArray{e.epoch, e.trainMse, e.validationMse, e.gradientNorm, e.mu, e.elapsed});
  }
  const QJsonObject o{
      {"reason", QString::fromLatin1(stopReasonName(m.summary.reason))},
      {"message", QString::fromStdString(m.summary.message)},
      {"epochs", m.summary.epochs},
      {"best_epoch", m.summary.bestEpoch},
      {"seconds", m.summary.seconds},
      {"test_mse", m.testMse},
      {"columns",
       QJsonArray{"epoch", "train_mse", "validation_mse", "gradient_norm", "mu", "elapsed"}},
      {"history", epochs},
  };
  return QJsonDocument(o).toJson(QJsonDocument::Compact);
}

void trainingFromJson(const QByteArray& json, TrainingDock::TrainedModel& m) {
  const QJsonObject o = QJsonDocument::fromJson(json).object();
  const QString reason = o.value("reason").toString();
  for (int r = 0; r <= int(StopReason::InvalidOptions); ++r) {
    if (reason == QLatin1String(stopReasonName(StopReason(r)))) m.summary.reason = StopReason(r);
  }
  m.summary.message = o.value("message").toString().toStdString();
  m.summary.epochs = o.value("epochs").toInt();
  m.summary.bestEpoch = o.value("best_epoch").toInt();
  m.summary.seconds = o.value("seconds").toDouble();
  m.testMse = o.value("test_mse").toDouble(-1.0);
  for (const QJsonValue& v : o.value("history").toArray()) {
    const QJsonArray a = v.toArray();
    if (a.size() != 6) continue;
    m.summary.history.push_back({a[0].toInt(), a[1].toDouble(), a[2].toDouble(), a[3].toDouble(),
                                 a[4].toDouble(), a[5].toDouble()});
  }
}

// ---- Control runs: samples as a series (inputs r, u, u_unsat; output y), the rest as text. ---

Result<ProjectSeries> runToSeries(const ControlDock::RunRecord& run, int index) {
  const ClosedLoopRun& r = run.result;
  const std::string in = run.input.unit, out = run.output.unit;
  Result<TimeSeries> s =
      TimeSeries::create(run.ts, {{"r", out, r.r}, {"u", in, r.u}, {"u_unsat", in, r.uUnsat}},
                         {{"y", out, r.y}}, r.t.size() > 0 ? r.t[0] : 0.0);
  if (!s) return Error{s.message()};
  QJsonArray changes;
  for (const ControlDock::LiveChange& c : run.changes) {
    changes.append(QJsonObject{{"k", double(c.k)},
                               {"t", c.t},
                               {"kp", c.kp},
                               {"ki", c.ki},
                               {"setpoint", c.setpoint},
                               {"anti_windup", QString::fromLatin1(antiWindupName(c.antiWindup))},
                               {"tt", c.tt}});
  }
  const std::pair<const char*, std::string> fields[] = {
      {"name", run.name.toStdString()},
      {"plant", run.plant.toStdString()},
      {"kp", exact(run.kp)},
      {"ki", exact(run.ki)},
      {"setpoint", exact(run.setpoint)},
      {"tt", exact(run.tt)},
      {"anti_windup", antiWindupName(run.antiWindup)},
      {"limit_min", exact(run.limits.min)},
      {"limit_max", exact(run.limits.max)},
      {"input_name", run.input.name},
      {"input_min", exact(run.input.min)},
      {"input_max", exact(run.input.max)},
      {"output_name", run.output.name},
      {"output_min", exact(run.output.min)},
      {"output_max", exact(run.output.max)},
      {"end", r.loop.end == LoopEnd::Completed   ? "completed"
              : r.loop.end == LoopEnd::Cancelled ? "cancelled"
                                                 : "failed"},
      {"message", r.loop.message},
      {"metrics",
       QJsonDocument(stepMetricsToJson(r.metrics)).toJson(QJsonDocument::Compact).toStdString()},
      {"changes", QJsonDocument(changes).toJson(QJsonDocument::Compact).toStdString()},
      {"record", run.recordPath.toStdString()},
  };
  TimeSeries data = *s;
  for (const auto& [key, value] : fields)
    data = data.withMetadata(key, value);
  return ProjectSeries{"run " + std::to_string(index + 1), std::move(data), true};
}

ControlDock::RunRecord runFromSeries(const ProjectSeries& s) {
  const auto& m = s.data.metadata();
  ControlDock::RunRecord run;
  run.name = QString::fromStdString(text(m, "name"));
  run.plant = QString::fromStdString(text(m, "plant"));
  run.kp = number(m, "kp");
  run.ki = number(m, "ki");
  run.setpoint = number(m, "setpoint");
  run.tt = number(m, "tt");
  run.antiWindup = parseAntiWindup(text(m, "anti_windup")).value_or(AntiWindup::None);
  run.limits = {number(m, "limit_min"), number(m, "limit_max")};
  const TimeSeries& d = s.data;
  const auto channel = [&d](const char* name) {
    const Channel* c = d.find(name);
    return c ? c->values : Eigen::VectorXd(Eigen::VectorXd::Zero(d.size()));
  };
  const Channel* y = d.find("y");
  run.input = {text(m, "input_name"), d.find("u") ? d.find("u")->unit : "", number(m, "input_min"),
               number(m, "input_max")};
  run.output = {text(m, "output_name"), y ? y->unit : "", number(m, "output_min"),
                number(m, "output_max")};
  run.ts = d.ts();
  run.result.t = d.timeVector();
  run.result.r = channel("r");
  run.result.y = channel("y");
  run.result.u = channel("u");
  run.result.uUnsat = channel("u_unsat");
  run.result.metrics = stepMetricsFromJson(
      QJsonDocument::fromJson(QByteArray::fromStdString(text(m, "metrics"))).object());
  const std::string end = text(m, "end");
  run.result.loop.end = end == "cancelled" ? LoopEnd::Cancelled
                        : end == "failed"  ? LoopEnd::Failed
                                           : LoopEnd::Completed;
  run.result.loop.message = text(m, "message");
  run.result.loop.samples = d.size();
  for (const QJsonValue& v :
       QJsonDocument::fromJson(QByteArray::fromStdString(text(m, "changes"))).array()) {
    const QJsonObject c = v.toObject();
    run.changes.push_back({Eigen::Index(c.value("k").toDouble()), c.value("t").toDouble(),
                           c.value("kp").toDouble(), c.value("ki").toDouble(),
                           c.value("setpoint").toDouble(),
                           parseAntiWindup(c.value("anti_windup").toString().toStdString())
                               .value_or(AntiWindup::None),
                           c.value("tt").toDouble()});
  }
  run.recordPath = QString::fromStdString(text(m, "record"));
  return run;
}

constexpr int kLayoutVersion = 1;

// A Hardware panel's settings: the URI, the profile file and the rig profile itself (as it was
// used, so the project keeps it even if the file changes or goes away).
QByteArray hardwareToJson(const HardwarePanel& panel) {
  QJsonObject o{{"uri", panel.uri()}, {"profile_file", panel.profileFile()}};
  if (Result<RigProfile> profile = panel.profile(); profile)
    o.insert("profile", QJsonDocument::fromJson(rigProfileToJson(*profile)).object());
  return QJsonDocument(o).toJson(QJsonDocument::Compact);
}

QString hardwareFromJson(HardwarePanel& panel, const QByteArray& json, const std::string& name) {
  const QJsonObject o = QJsonDocument::fromJson(json).object();
  panel.setUri(o.value("uri").toString());
  panel.setProfileFile(o.value("profile_file").toString());
  if (!o.value("profile").isObject()) return {};
  Result<RigProfile> profile =
      rigProfileFromJson(QJsonDocument(o.value("profile").toObject()).toJson(),
                         "the project's rig profile (" + name + ")");
  if (!profile) return QString::fromStdString(profile.message());
  panel.setEditedProfile(*profile, o.value("profile_file").toString());
  return {};
}

}  // namespace

ProjectContents collectProject(const MainWindow& window) {
  ProjectContents c;
  c.name = window.projectName().toStdString();
  c.dataSets = window.dataSets();
  for (const TrainingDock::TrainedModel& m : window.trainingDock()->models())
    c.models.push_back(
        {m.name.toStdString(), modelToJson(*m.model, &m.summary, &m.data), trainingToJson(m)});
  const std::vector<ControlDock::RunRecord>& runs = window.controlDock()->runs();
  for (std::size_t i = 0; i < runs.size(); ++i) {
    Result<ProjectSeries> s = runToSeries(runs[i], int(i));
    if (s) c.controlRuns.push_back(std::move(*s));
  }
  c.documents.push_back(
      {"controller", "settings",
       QJsonDocument(window.controlDock()->settingsJson()).toJson(QJsonDocument::Compact)});
  c.documents.push_back(
      {"hardware", "acquisition", hardwareToJson(*window.acquisitionDock()->hardwarePanel())});
  c.documents.push_back(
      {"hardware", "control", hardwareToJson(*window.controlDock()->hardwarePanel())});
  // This session's validation results replace those of the same model kept from the file.
  const ValidationDock* validation = window.validationDock();
  std::set<std::string> validated;
  for (int i = 0; i < validation->outcomeCount(); ++i) {
    if (!validation->outcomeOk(i)) continue;
    const std::string name = validation->outcomeName(i).toStdString();
    if (!validated.insert(name).second) continue;
    QJsonObject o = validation->validationJson(i);
    o.insert("data", window.currentDataName());
    o.insert("split", validation->validatedSplit());
    o.insert("max_lag", validation->validatedLags());
    c.documents.push_back({"validation", name, QJsonDocument(o).toJson(QJsonDocument::Compact)});
  }
  for (const ProjectDocument& d : window.keptDocuments()) {
    if (d.kind == "controller" || d.kind == "hardware" ||
        (d.kind == "validation" && validated.count(d.name)))
      continue;
    c.documents.push_back(d);
  }
  c.state["window/layout"] = window.saveState(kLayoutVersion);
  c.state["data/current"] = window.currentDataName().toUtf8();
  return c;
}

QStringList applyProject(MainWindow& window, const ProjectContents& c) {
  QStringList problems;
  const auto current = c.state.find("data/current");
  window.setDataSets(c.dataSets,
                     current == c.state.end() ? QString() : QString::fromUtf8(current->second));

  TrainingDock* training = window.trainingDock();
  window.forgetModels();
  for (const ProjectModel& pm : c.models) {
    Result<std::unique_ptr<Model>> model = modelFromJson(pm.json, "model '" + pm.name + "'");
    if (!model) {
      problems << QString::fromStdString(model.message());
      continue;
    }
    TrainingDock::TrainedModel m;
    m.name = QString::fromStdString(pm.name);
    m.model = std::shared_ptr<const Model>(std::move(*model));
    if (Result<ModelData> data = modelDataFromJson(pm.json, pm.name); data) m.data = *data;
    trainingFromJson(pm.history, m);
    training->addModel(std::move(m));
  }

  ControlDock* control = window.controlDock();
  if (control->runCount() > 0) control->clearRuns();  // else its status says "runs cleared"
  std::vector<ProjectDocument> kept;
  for (const ProjectDocument& d : c.documents) {
    if (d.kind == "controller" && d.name == "settings") {
      control->applySettingsJson(QJsonDocument::fromJson(d.json).object());
    } else if (d.kind == "hardware" && (d.name == "acquisition" || d.name == "control")) {
      HardwarePanel* panel = d.name == "acquisition" ? window.acquisitionDock()->hardwarePanel()
                                                     : control->hardwarePanel();
      if (QString problem = hardwareFromJson(*panel, d.json, d.name); !problem.isEmpty())
        problems << problem;
    } else {
      kept.push_back(d);
    }
  }
  // The kept validation results on the current data set are shown again: validated anew with
  // the settings they were made with, which gives the same numbers.
  QStringList validated;
  double split = 0.0;
  int lags = 0;
  for (const ProjectDocument& d : kept) {
    if (d.kind != "validation") continue;
    const QJsonObject o = QJsonDocument::fromJson(d.json).object();
    if (o.value("data").toString() != window.currentDataName() || !o.contains("split") ||
        !o.contains("max_lag"))
      continue;
    if (validated.isEmpty()) {
      split = o.value("split").toDouble();
      lags = o.value("max_lag").toInt();
    } else if (o.value("split").toDouble() != split || o.value("max_lag").toInt() != lags) {
      continue;  // another validation's settings: kept in the file, not shown
    }
    validated << QString::fromStdString(d.name);
  }
  window.setKeptDocuments(std::move(kept));
  if (!validated.isEmpty()) window.validationDock()->restore(validated, split, lags);
  for (const ProjectSeries& s : c.controlRuns)
    control->addRun(runFromSeries(s));

  const auto layout = c.state.find("window/layout");
  if (layout != c.state.end()) window.restoreState(layout->second, kLayoutVersion);
  return problems;
}

}  // namespace airmotor
