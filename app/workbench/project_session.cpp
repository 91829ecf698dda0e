#include "workbench/project_session.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <set>

#include "docks/acquisition_dock.h"
#include "docks/control_dock.h"
#include "docks/control_run_series.h"
#include "docks/exercise_dock.h"
#include "docks/hardware_panel.h"
#include "docks/training_dock.h"
#include "docks/validation_dock.h"
#include "io/lab_checks.h"
#include "io/mimo_json.h"
#include "io/model_json.h"
#include "io/rig_profile.h"
#include "workbench/main_window.h"

namespace airmotor {
namespace {

// ---- Models: the model JSON carries the summary's headline; the rest goes in "history". ----

QByteArray trainingToJson(const TrainingDock::TrainedModel& m) {
  QJsonArray memberMse;  // several outputs: each output's OSA test MSE
  for (double mse : m.memberTestMse)
    memberMse.append(mse);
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
      {"member_test_mse", memberMse},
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
  m.memberTestMse.clear();
  for (const QJsonValue& v : o.value("member_test_mse").toArray())
    m.memberTestMse.push_back(v.toDouble(-1.0));
  for (const QJsonValue& v : o.value("history").toArray()) {
    const QJsonArray a = v.toArray();
    if (a.size() != 6) continue;
    m.summary.history.push_back({a[0].toInt(), a[1].toDouble(), a[2].toDouble(), a[3].toDouble(),
                                 a[4].toDouble(), a[5].toDouble()});
  }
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

std::vector<ProjectDocument> validationDocuments(const ValidationDock& validation) {
  std::vector<ProjectDocument> documents;
  std::set<std::string> named;
  for (int i = 0; i < validation.outcomeCount(); ++i) {
    if (!validation.outcomeOk(i)) continue;
    const std::string name = validation.outcomeName(i).toStdString();
    if (!named.insert(name).second) continue;
    QJsonObject o = validation.validationJson(i);
    o.insert("data", validation.validatedDataName());  // made on it, wherever the window is now
    o.insert("split", validation.validatedSplit());
    o.insert("max_lag", validation.validatedLags());
    documents.push_back({"validation", name, QJsonDocument(o).toJson(QJsonDocument::Compact)});
  }
  return documents;
}

bool restoreValidations(MainWindow& window) {
  // Validated anew with the settings they were made with, which gives the same numbers; those
  // of another estimation share or lag count stay in the file, not shown.
  QStringList validated;
  double split = 0.0;
  int lags = 0;
  for (const ProjectDocument& d : window.keptDocuments()) {
    if (d.kind != "validation") continue;
    const QJsonObject o = QJsonDocument::fromJson(d.json).object();
    if (o.value("data").toString() != window.currentDataName() || !o.contains("split") ||
        !o.contains("max_lag"))
      continue;
    if (validated.isEmpty()) {
      split = o.value("split").toDouble();
      lags = o.value("max_lag").toInt();
    } else if (o.value("split").toDouble() != split || o.value("max_lag").toInt() != lags) {
      continue;
    }
    validated << QString::fromStdString(d.name);
  }
  return !validated.isEmpty() && window.validationDock()->restore(validated, split, lags);
}

ProjectContents collectProject(const MainWindow& window) {
  ProjectContents c;
  c.name = window.projectName().toStdString();
  c.dataSets = window.dataSets();
  for (const TrainingDock::TrainedModel& m : window.trainingDock()->models())
    c.models.push_back({m.name.toStdString(),
                        m.mimo ? mimoModelToJson(*m.mimo, m.memberTraining, &m.data)
                               : modelToJson(*m.model, &m.summary, &m.data),
                        trainingToJson(m)});
  const std::vector<ControlDock::RunRecord>& runs = window.controlDock()->runs();
  for (std::size_t i = 0; i < runs.size(); ++i) {
    Result<ProjectSeries> s = runToSeries(runs[i], int(i));
    if (s) c.controlRuns.push_back(std::move(*s));
  }
  c.documents.push_back(
      {"controller", "settings",
       QJsonDocument(window.controlDock()->settingsJson()).toJson(QJsonDocument::Compact)});
  // Every dock's settings (issue 23), the controller's as before.
  c.documents.push_back(
      {"acquisition", "settings",
       QJsonDocument(window.acquisitionDock()->settingsJson()).toJson(QJsonDocument::Compact)});
  c.documents.push_back(
      {"training", "settings",
       QJsonDocument(window.trainingDock()->settingsJson()).toJson(QJsonDocument::Compact)});
  c.documents.push_back(
      {"hardware", "acquisition", hardwareToJson(*window.acquisitionDock()->hardwarePanel())});
  c.documents.push_back(
      {"hardware", "control", hardwareToJson(*window.controlDock()->hardwarePanel())});
  // This session's validation results replace those of the same model kept from the file.
  std::set<std::string> validated;
  for (ProjectDocument& d : validationDocuments(*window.validationDock())) {
    validated.insert(d.name);
    c.documents.push_back(std::move(d));
  }
  // The exercise's attempts as the Exercise dock has them now (issue 24).
  const bool exercise = window.exerciseDock() && window.exerciseDock()->hasExercise();
  if (exercise) {
    c.documents.push_back({"exercise-attempts", "attempts", window.exerciseDock()->attemptsJson()});
    c.documents.push_back({kAnswersDocument, "answers", window.exerciseDock()->answersJson()});
  }
  for (const ProjectDocument& d : window.keptDocuments()) {
    if (d.kind == "controller" || d.kind == "hardware" || d.kind == "acquisition" ||
        d.kind == "training" || (d.kind == "validation" && validated.count(d.name)) ||
        (exercise && (d.kind == "exercise-attempts" || d.kind == kAnswersDocument)))
      continue;
    c.documents.push_back(d);
  }
  c.state["window/layout"] = window.saveState(kLayoutVersion);
  c.state["data/current"] = window.currentDataName().toUtf8();
  if (const QString& test = window.trainingDock()->testDataName(); !test.isEmpty())
    c.state["data/test"] = test.toUtf8();
  if (const QStringList more = window.trainingDock()->moreDataNames(); !more.isEmpty())
    c.state["data/more"] =
        QJsonDocument(QJsonArray::fromStringList(more)).toJson(QJsonDocument::Compact);
  return c;
}

QStringList applyProject(MainWindow& window, const ProjectContents& c) {
  QStringList problems;
  for (const std::string& p : c.problems)  // records the reader left out
    problems << QString::fromStdString(p);
  const auto current = c.state.find("data/current");
  window.setDataSets(c.dataSets,
                     current == c.state.end() ? QString() : QString::fromUtf8(current->second));
  if (const auto more = c.state.find("data/more"); more != c.state.end()) {
    QStringList names;
    for (const QJsonValue& v : QJsonDocument::fromJson(more->second).array())
      names << v.toString();
    if (!window.setMoreDataSets(names))
      problems << QObject::tr("Not every data set of the estimation group could be used again: %1")
                      .arg(names.join(QStringLiteral(", ")));
  }
  if (const auto test = c.state.find("data/test"); test != c.state.end())
    if (!window.setTestDataSet(QString::fromUtf8(test->second)))
      problems << QObject::tr("The test data set %1 could not be used again.")
                      .arg(QString::fromUtf8(test->second));

  TrainingDock* training = window.trainingDock();
  window.forgetModels();
  for (const ProjectModel& pm : c.models) {
    TrainingDock::TrainedModel m;
    m.name = QString::fromStdString(pm.name);
    if (isMimoModelJson(pm.json)) {
      Result<MimoModel> mimo = mimoModelFromJson(pm.json, "model '" + pm.name + "'");
      if (!mimo) {
        problems << QString::fromStdString(mimo.message());
        continue;
      }
      m.mimo = std::make_shared<const MimoModel>(std::move(mimo).value());
      m.memberTraining = mimoTrainingFromJson(pm.json);
    } else {
      Result<std::unique_ptr<Model>> model = modelFromJson(pm.json, "model '" + pm.name + "'");
      if (!model) {
        problems << QString::fromStdString(model.message());
        continue;
      }
      m.model = std::shared_ptr<const Model>(std::move(*model));
    }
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
    } else if (d.kind == "acquisition" && d.name == "settings") {
      window.acquisitionDock()->applySettingsJson(QJsonDocument::fromJson(d.json).object());
    } else if (d.kind == "training" && d.name == "settings") {
      window.trainingDock()->applySettingsJson(QJsonDocument::fromJson(d.json).object());
    } else if (d.kind == "hardware" && (d.name == "acquisition" || d.name == "control")) {
      HardwarePanel* panel = d.name == "acquisition" ? window.acquisitionDock()->hardwarePanel()
                                                     : control->hardwarePanel();
      if (QString problem = hardwareFromJson(*panel, d.json, d.name); !problem.isEmpty())
        problems << problem;
    } else {
      kept.push_back(d);
    }
  }
  window.setKeptDocuments(std::move(kept));
  window.showProjectExercise();
  restoreValidations(window);
  for (const ProjectSeries& s : c.controlRuns) {
    // A run streamed in that recorded nothing (it failed at once) is not a run.
    if (s.data.size() > 0) control->addRun(runFromSeries(s));
  }

  const auto layout = c.state.find("window/layout");
  if (layout != c.state.end()) window.restoreState(layout->second, kLayoutVersion);
  return problems;
}

}  // namespace airmotor
