#include "docks/exercise_dock.h"

#include <QDateTime>
#include <QHeaderView>
#include <QInputDialog>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QTextBrowser>
#include <QVBoxLayout>
#include <cmath>

namespace airmotor {

ExerciseDock::ExerciseDock(QWidget* parent) : QWidget(parent) {
  title_ = new QLabel(tr("No exercise: File > Open exercise..."));
  QFont bold = title_->font();
  bold.setBold(true);
  title_->setFont(bold);
  title_->setWordWrap(true);
  who_ = new QLabel;
  who_->setWordWrap(true);
  text_ = new QTextBrowser;
  text_->setOpenExternalLinks(false);
  table_ = new QTableWidget(0, 4);
  table_->setHorizontalHeaderLabels({tr("Task"), tr("Points"), tr("Result"), QString()});
  table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  table_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setSectionResizeMode(2, QHeaderView::Stretch);
  table_->horizontalHeader()->setSectionResizeMode(3, QHeaderView::ResizeToContents);
  table_->verticalHeader()->setVisible(false);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setWordWrap(true);
  points_ = new QLabel;
  status_ = new QLabel;
  status_->setWordWrap(true);
  auto* box = new QVBoxLayout(this);
  box->addWidget(title_);
  box->addWidget(who_);
  box->addWidget(text_, 1);
  box->addWidget(table_, 1);
  box->addWidget(points_);
  box->addWidget(status_);
  job_.setPriority(Job::Priority::Background);
  connect(&job_, &Job::finished, this, &ExerciseDock::finish);
  connect(&job_, &Job::failed, this, &ExerciseDock::finish);
}

ExerciseDock::~ExerciseDock() = default;  // job_ waits for a check

void ExerciseDock::setExercise(const Exercise& exercise, const ExerciseStudent& student,
                               const QByteArray& attempts, const QByteArray& answers) {
  answers_ = QJsonDocument::fromJson(answers).object();
  exercise_ = exercise;
  student_ = student;
  hidden_.reset();
  last_.assign(exercise.tasks.size(), std::nullopt);
  attempts_.clear();
  for (const QJsonValue& v : QJsonDocument::fromJson(attempts).array())
    if (v.isObject()) attempts_.push_back(v.toObject());
  title_->setText(QString::fromStdString(exercise.title));
  who_->setText(tr("Student %1; your plant: %2")
                    .arg(QString::fromStdString(student.id),
                         QString::fromStdString("sim:" + student.plant.name)));
  text_->setMarkdown(QString::fromStdString(exercise.text));
  table_->setRowCount(int(exercise.tasks.size()));
  for (int i = 0; i < int(exercise.tasks.size()); ++i) {
    const ExerciseTask& t = exercise.tasks[std::size_t(i)];
    table_->setItem(i, 0, new QTableWidgetItem(QString::fromStdString(t.title)));
    table_->setItem(i, 1, new QTableWidgetItem(QString::number(t.points)));
    const bool answer = t.kind == ExerciseTask::Kind::Answer;
    auto* button = new QPushButton(answer ? tr("Answer...") : tr("Check"));
    connect(button, &QPushButton::clicked, this, [this, i, answer] {
      if (!answer) {
        check(i);
        return;
      }
      const ExerciseTask& task = exercise_->tasks[std::size_t(i)];
      bool ok = false;
      const double value = QInputDialog::getDouble(
          this, QString::fromStdString(task.title), QString::fromStdString(task.title),
          answers_.value(QString::fromStdString(task.id)).toDouble(), -1e9, 1e9, 3, &ok);
      if (ok && setAnswer(i, value)) check(i);
    });
    table_->setCellWidget(i, 3, button);
    // The last attempt the project kept for this task (its figures; its points are earned again
    // only by a check in this session, which recomputes them).
    QString kept;
    for (const QJsonObject& a : attempts_)
      if (a.value("task").toString().toStdString() == t.id)
        kept = tr("last checked %1: %2")
                   .arg(a.value("time").toString(),
                        a.value("passed").toBool() ? tr("passed") : tr("not passed"));
    table_->setItem(i, 2, new QTableWidgetItem(kept.isEmpty() ? tr("not checked yet") : kept));
  }
  table_->resizeRowsToContents();
  showPoints();
  status_->setText(tr("Press Check beside a task to see how you are doing."));
}

bool ExerciseDock::setAnswer(int index, double value) {
  if (!exercise_ || index < 0 || index >= int(exercise_->tasks.size()) ||
      exercise_->tasks[std::size_t(index)].kind != ExerciseTask::Kind::Answer ||
      !std::isfinite(value))
    return false;
  answers_.insert(QString::fromStdString(exercise_->tasks[std::size_t(index)].id), value);
  return true;
}

QByteArray ExerciseDock::answersJson() const {
  return QJsonDocument(answers_).toJson(QJsonDocument::Compact);
}

void ExerciseDock::clear() {
  answers_ = QJsonObject();
  exercise_.reset();
  student_.reset();
  hidden_.reset();
  last_.clear();
  attempts_.clear();
  title_->setText(tr("No exercise: File > Open exercise..."));
  who_->clear();
  text_->clear();
  table_->setRowCount(0);
  points_->clear();
  status_->clear();
}

const std::optional<TaskCheck>& ExerciseDock::lastCheck(int index) const {
  static const std::optional<TaskCheck> none;
  return index >= 0 && index < int(last_.size()) ? last_[std::size_t(index)] : none;
}

double ExerciseDock::points() const {
  double total = 0.0;
  for (const std::optional<TaskCheck>& c : last_)
    if (c) total += c->points;
  return total;
}

QString ExerciseDock::statusText() const {
  return status_->text();
}

bool ExerciseDock::check(int index) {
  if (!exercise_ || !student_) {
    status_->setText(tr("Open an exercise first (File > Open exercise...)."));
    return false;
  }
  if (index < 0 || index >= int(exercise_->tasks.size())) return false;
  if (job_.isRunning()) {
    status_->setText(tr("A check is running."));
    return false;
  }
  checking_ = index;
  result_.reset();
  auto contents = std::make_shared<ProjectContents>(contents_ ? contents_() : ProjectContents{});
  status_->setText(tr("Checking \"%1\"...")
                       .arg(QString::fromStdString(exercise_->tasks[std::size_t(index)].title)));
  for (int i = 0; i < table_->rowCount(); ++i)
    if (QWidget* w = table_->cellWidget(i, 3)) w->setEnabled(false);
  job_.start([this, exercise = *exercise_, student = *student_, index, contents,
              hidden = hidden_](std::stop_token) {
    std::shared_ptr<const TimeSeries> record = hidden;
    if (!record) {
      Result<TimeSeries> made = hiddenTestRecord(exercise, student.plant, student.testSeed);
      if (!made) {
        auto failed = std::make_shared<Result<TaskCheck>>(made.error());
        job_.post([this, failed] { result_ = failed; });
        return Status{};
      }
      record = std::make_shared<const TimeSeries>(std::move(made).value());
    }
    auto done = std::make_shared<Result<TaskCheck>>(
        checkTask(exercise, exercise.tasks[std::size_t(index)], student.plant, *contents, *record));
    job_.post([this, done, record] {
      result_ = done;
      hidden_ = record;
    });
    return Status{};
  });
  return true;
}

void ExerciseDock::finish() {
  for (int i = 0; i < table_->rowCount(); ++i)
    if (QWidget* w = table_->cellWidget(i, 3)) w->setEnabled(true);
  const int index = checking_;
  checking_ = -1;
  if (!exercise_ || index < 0 || index >= int(last_.size())) return;
  if (!result_ || !*result_) {
    status_->setText(tr("The check could not run: %1")
                         .arg(result_ ? QString::fromStdString(result_->message()) : QString()));
    return;
  }
  const TaskCheck& c = **result_;
  last_[std::size_t(index)] = c;
  attempts_.push_back(
      QJsonObject{{"task", QString::fromStdString(c.id)},
                  {"time", QDateTime::currentDateTimeUtc().toString(Qt::ISODate)},
                  {"passed", c.passed},
                  {"points", c.points},
                  {"measured", std::isfinite(c.measured) ? QJsonValue(c.measured) : QJsonValue()},
                  {"target", std::isfinite(c.target) ? QJsonValue(c.target) : QJsonValue()},
                  {"detail", QString::fromStdString(c.detail)}});
  showTask(index);
  showPoints();
  status_->setText(c.passed ? tr("Passed: %1").arg(QString::fromStdString(c.detail))
                            : tr("Not yet: %1").arg(QString::fromStdString(c.detail)));
  emit checked(index, c.passed);
}

void ExerciseDock::showTask(int index) {
  const std::optional<TaskCheck>& c = last_[std::size_t(index)];
  if (!c) return;
  // The figure against its target in the cell; what it was measured on in the tooltip.
  const QString figure =
      std::isfinite(c->measured)
          ? tr("%1 (target %2)").arg(c->measured, 0, 'g', 4).arg(c->target, 0, 'g', 4)
          : tr("nothing to measure yet");
  auto* item = new QTableWidgetItem(c->passed ? tr("PASS, %1 points: %2").arg(c->points).arg(figure)
                                              : tr("FAIL: %1").arg(figure));
  item->setToolTip(QString::fromStdString(c->detail));
  item->setForeground(c->passed ? QColor(20, 120, 40) : QColor(176, 24, 24));
  table_->setItem(index, 2, item);
  table_->resizeRowToContents(index);
}

void ExerciseDock::showPoints() {
  if (!exercise_) return;
  points_->setText(tr("Points so far: %1 of %2").arg(points()).arg(exercise_->totalPoints()));
}

QByteArray ExerciseDock::attemptsJson() const {
  QJsonArray list;
  for (const QJsonObject& a : attempts_)
    list.append(a);
  return QJsonDocument(list).toJson(QJsonDocument::Compact);
}

}  // namespace airmotor
