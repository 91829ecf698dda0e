#pragma once

#include <QByteArray>
#include <QJsonObject>
#include <QString>
#include <QWidget>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "io/exercise.h"
#include "io/lab_checks.h"
#include "jobs/job.h"

class QLabel;
class QPushButton;
class QTableWidget;
class QTextBrowser;

namespace airmotor {

/// The Exercise dock (issue 24): a lab exercise as the student works it. The exercise's title and
/// text (Markdown), whose plant it is, and the tasks, each with its points, a *Check* button that
/// runs its check on the project as it is now (off the GUI thread: io/lab_checks.h, the same
/// checks `airmotor lab grade` runs) and the result: pass or fail, the measured figure against the
/// target. The points so far below. Every check is kept as an attempt with its time stamp (the
/// project saves them).
class ExerciseDock : public QWidget {
  Q_OBJECT

 public:
  /// What a check needs of the project: its data sets, models and control runs now.
  using ContentsSource = std::function<ProjectContents()>;

  explicit ExerciseDock(QWidget* parent = nullptr);
  ~ExerciseDock() override;

  void setContentsSource(ContentsSource source) { contents_ = std::move(source); }
  /// Shows `exercise` (the student's view: no secret needed) for `student`, with the attempts a
  /// project kept (attemptsJson's text; empty for none).
  void setExercise(const Exercise& exercise, const ExerciseStudent& student,
                   const QByteArray& attempts = {}, const QByteArray& answers = {});
  /// No exercise (a new or another project).
  void clear();
  bool hasExercise() const { return exercise_.has_value(); }
  const Exercise* exercise() const { return exercise_ ? &*exercise_ : nullptr; }
  const ExerciseStudent* student() const { return student_ ? &*student_ : nullptr; }

  /// Runs task `index`'s check; false (reason in statusText()) when there is no such task, no
  /// exercise, or a check is running.
  bool check(int index);
  bool isChecking() const { return job_.isRunning(); }
  /// The last check of each task (nullopt: not checked yet), and the points they earn.
  const std::optional<TaskCheck>& lastCheck(int index) const;
  double points() const;
  QString statusText() const;

  /// The student's answer to answer task `index` (its *Answer...* button asks for it, then
  /// checks); false for another kind of task.
  bool setAnswer(int index, double value);
  /// The answers, as the project keeps them (document "exercise-answers"): {"TASK_ID": number}.
  QByteArray answersJson() const;
  /// Every attempt so far, as the project keeps them: [{"task", "time" (ISO 8601, UTC),
  /// "passed", "points", "measured", "target", "detail"}].
  QByteArray attemptsJson() const;
  QTableWidget* table() const { return table_; }

 signals:
  void checked(int index, bool passed);

 private:
  void showTask(int index);
  void showPoints();
  void finish();

  ContentsSource contents_;
  std::optional<Exercise> exercise_;
  std::optional<ExerciseStudent> student_;
  std::vector<std::optional<TaskCheck>> last_;
  std::vector<QJsonObject> attempts_;
  QJsonObject answers_;
  std::shared_ptr<const TimeSeries> hidden_;  // the hidden test record, made on the first check
  int checking_ = -1;
  std::shared_ptr<Result<TaskCheck>> result_;

  QLabel* title_;
  QLabel* who_;
  QTextBrowser* text_;
  QTableWidget* table_;
  QLabel* points_;
  QLabel* status_;
  Job job_;  // last: destroyed (waited for) before what its delivery uses
};

}  // namespace airmotor
