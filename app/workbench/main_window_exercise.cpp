// The main window's lab exercise (issue 24): File > Open exercise, an exercise project's
// documents shown in the Exercise dock, and the student's plant offered to the docks.
#include <QDir>
#include <QFileInfo>
#include <QMessageBox>
#include <QStandardPaths>

#include "dialogs/static_map_dialog.h"
#include "docks/acquisition_dock.h"
#include "docks/control_dock.h"
#include "docks/exercise_dock.h"
#include "io/exercise.h"
#include "io/lab_checks.h"
#include "io/plant_spec.h"
#include "io/sim_preset_json.h"
#include "workbench/main_window.h"

namespace airmotor {

bool MainWindow::openExercise(const QString& path, const QString& studentId, QString* problem) {
  const auto fail = [this, problem](const QString& why) {
    if (problem) *problem = why;
    QMessageBox::warning(this, tr("Open exercise"), why);
    return false;
  };
  if (studentId.isEmpty()) return fail(tr("An exercise needs your student ID."));
  Result<Exercise> exercise = readExercise(path);
  if (!exercise) return fail(QString::fromStdString(exercise.message()));
  Result<ExerciseStudent> student = deriveStudent(*exercise, studentId.toStdString());
  if (!student) return fail(QString::fromStdString(student.message()));
  // The project becomes this student's exercise project: another exercise's documents go.
  std::vector<ProjectDocument> kept;
  for (const ProjectDocument& d : keptDocuments_)
    if (d.kind != kExerciseDocument && d.kind != kStudentDocument && d.kind != "plant" &&
        d.kind != "exercise-attempts" && d.kind != kAnswersDocument)
      kept.push_back(d);
  for (ProjectDocument& d : exerciseDocuments(*exercise, *student))
    kept.push_back(std::move(d));
  keptDocuments_ = std::move(kept);
  exercise_->setExercise(*exercise, *student);
  offerExercisePlant(*student);
  dock(QStringLiteral("ExerciseDock"))->show();
  dock(QStringLiteral("ExerciseDock"))->raise();
  setModified(true);
  return true;
}

void MainWindow::showProjectExercise() {
  const ProjectDocument* text = nullptr;
  const ProjectDocument* attempts = nullptr;
  const ProjectDocument* answers = nullptr;
  for (const ProjectDocument& d : keptDocuments_) {
    if (d.kind == kExerciseDocument) text = &d;
    if (d.kind == "exercise-attempts") attempts = &d;
    if (d.kind == kAnswersDocument) answers = &d;
  }
  ProjectContents documents;
  documents.documents = keptDocuments_;
  Result<ExerciseStudent> student = projectStudent(documents);
  if (!text || !student) {
    exercise_->clear();
    return;
  }
  Result<Exercise> exercise = exerciseFromJson(text->json, "the project's exercise", false);
  if (!exercise) {
    exercise_->clear();
    return;
  }
  exercise_->setExercise(*exercise, *student, attempts ? attempts->json : QByteArray(),
                         answers ? answers->json : QByteArray());
  offerExercisePlant(*student);
}

void MainWindow::offerExercisePlant(const ExerciseStudent& student) {
  // The docks take a simulator by its preset file (sim:FILE.json): written where the project
  // is, as `airmotor lab new` writes it, or in the data folder for an untitled project.
  const QString folder =
      projectPath_.isEmpty()
          ? QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/exercises"
          : QFileInfo(projectPath_).path();
  const QString base = projectPath_.isEmpty() ? QString::fromStdString(student.id)
                                              : QFileInfo(projectPath_).completeBaseName();
  QDir().mkpath(folder);
  const QString file = QDir(folder).filePath(base + ".plant.json");
  if (Status s = writeSimPreset(file, student.plant); !s) {
    QMessageBox::warning(this, tr("Exercise"), QString::fromStdString(s.message()));
    return;
  }
  const QString spec = QStringLiteral("sim:") + file;
  acquisition_->addPlant(spec);
  acquisition_->setTiming(student.plant.ts, 60.0, false);
  const QString name = tr("Your motor (%1)").arg(QString::fromStdString(student.id));
  control_->addPlant(
      name, [spec](std::uint64_t seed) { return openPlant(spec.toStdString(), seed); }, true);
  control_->setPlant(name);
  staticMapDialog()->addPlant(spec, name);  // Tools > Static map sweeps her motor too
}

}  // namespace airmotor
