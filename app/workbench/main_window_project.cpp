// MainWindow's project file: File > New / Open / Save / Save As / Recent, autosave and recovery
// (main_window.h). What goes into the file is in project_session.cpp.
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QStackedWidget>
#include <QStandardPaths>
#include <QStatusBar>
#include <algorithm>
#include <utility>

#include "docks/acquisition_dock.h"
#include "docks/anfis_dock.h"
#include "docks/control_dock.h"
#include "docks/exercise_dock.h"
#include "docks/training_dock.h"
#include "docks/validation_dock.h"
#include "io/project_lock.h"
#include "plot/time_series_plot.h"
#include "settings/preference.h"
#include "workbench/main_window.h"

#include "workbench/project_report.h"
#include "workbench/project_session.h"

namespace airmotor {
namespace {

const Preference<QStringList> kRecent{QStringLiteral("Project/recent")};
const Preference<QString> kProjectDir{QStringLiteral("Project/directory")};
const Preference<QStringList> kUnsavedRecords{QStringLiteral("Project/unsavedRecords")};
constexpr int kRecentCount = 8;
// Which project an autosave belongs to ("" for an untitled one).
constexpr const char* kAutosaveOf = "autosave/project";

QString fileFilter() {
  return MainWindow::tr("Air Motor Workbench projects (*.airmotor)");
}

}  // namespace

QString MainWindow::autosavePath() {
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
         QStringLiteral("/autosave.airmotor");
}

QString MainWindow::projectName() const {
  return projectPath_.isEmpty() ? tr("untitled") : QFileInfo(projectPath_).completeBaseName();
}

void MainWindow::createProjectMenu(QMenu* file) {
  file->addAction(tr("&New project"), QKeySequence::New, this, [this] {
    if (!modified_) {
      newProject();
      return;
    }
    settleUnsavedChanges(tr("New project"), [this] { newProject(); });
  });
  file->addAction(tr("&Open project..."), QKeySequence::Open, this,
                  &MainWindow::openProjectInteractively);
  recentMenu_ = file->addMenu(tr("Open &recent"));
  file->addAction(tr("&Save project"), QKeySequence::Save, this,
                  [this] { saveProjectInteractively(false); });
  file->addAction(tr("Save project &as..."), QKeySequence::SaveAs, this,
                  [this] { saveProjectInteractively(true); });
  file->addAction(tr("Open e&xercise..."), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open exercise"), QString(),
                                                      tr("Exercises (*.json)"));
    if (path.isEmpty()) return;
    bool ok = false;
    const QString id = QInputDialog::getText(this, tr("Open exercise"), tr("Your student ID:"),
                                             QLineEdit::Normal, QString(), &ok);
    if (ok) openExercise(path, id.trimmed());
  });
  file->addAction(
      tr("Export &report (PDF, HTML)..."), QKeySequence(tr("Ctrl+Shift+E")), this, [this] {
        const QString path = QFileDialog::getSaveFileName(
            this, tr("Export report"),
            QDir(kProjectDir.get()).filePath(projectName() + QStringLiteral(".pdf")),
            tr("PDF (*.pdf)"));
        if (path.isEmpty()) return;
        exportReport(path.endsWith(QStringLiteral(".pdf")) ? path : path + QStringLiteral(".pdf"));
      });
  updateRecentMenu();
}

void MainWindow::updateRecentMenu() {
  recentMenu_->clear();
  const QStringList recent = kRecent.get();
  for (const QString& path : recent) {
    recentMenu_->addAction(QDir::toNativeSeparators(path), this,
                           [this, path] { openProject(path); });
  }
  recentMenu_->setEnabled(!recent.isEmpty());
}

void MainWindow::setProjectPath(const QString& path) {
  projectPath_ = path;
  // Acquisitions and control runs record into the project file from now on (nothing is lost
  // in a crash).
  acquisition_->setProjectFile(path);
  control_->setProjectFile(path);
  if (!path.isEmpty()) {
    QStringList recent = kRecent.get();
    recent.removeAll(path);
    recent.prepend(path);
    while (recent.size() > kRecentCount)
      recent.removeLast();
    kRecent.set(recent);
    updateRecentMenu();
  }
  updateTitle();
}

void MainWindow::setModified(bool modified) {
  modified_ = modified;
  updateTitle();
}

void MainWindow::updateTitle() {
  QString title = projectName() + (modified_ ? QStringLiteral("*") : QString());
  if (!dataName_.isEmpty()) title += QStringLiteral(" (%1)").arg(dataName_);
  setWindowTitle(tr("%1 - Air Motor Workbench").arg(title));
}

void MainWindow::forgetModels() {
  training_->clearModels();
  validation_->clearModels();
  anfis_->clearModels();
  control_->removeModels();
}

void MainWindow::newProject() {
  lock_.reset();
  forgetFinishedRecords();  // discarded with the project (the files stay)
  setDataSets({}, {});
  forgetModels();
  if (controlDock()->runCount() > 0) controlDock()->clearRuns();
  keptDocuments_.clear();
  exercise_->clear();
  setProjectPath({});
  setModified(false);
}

void MainWindow::openProjectInteractively() {
  const QString path =
      QFileDialog::getOpenFileName(this, tr("Open project"), kProjectDir.get(), fileFilter());
  if (path.isEmpty()) return;
  kProjectDir.set(QFileInfo(path).absolutePath());
  openProject(path);
}

bool MainWindow::takeLock(const QString& path, const QString& doing) {
  pendingLock_.reset();
  if (lock_ && lock_->projectPath() == path) return true;  // it is this window's already
  Result<std::unique_ptr<ProjectLock>> taken = ProjectLock::take(path, doing);
  if (!taken) {
    const QString message = QString::fromStdString(taken.message());
    statusBar()->showMessage(message, 15000);
    emit projectFailed(message);
    auto* box =
        new QMessageBox(QMessageBox::Warning, tr("Project in use"), message, QMessageBox::Ok, this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
    return false;
  }
  pendingLock_ = std::move(taken).value();
  return true;
}

void MainWindow::openProject(const QString& path) {
  if (projectReader_.isRunning()) return;
  if (path != autosavePath() && !takeLock(path, tr("open it"))) return;
  readingPath_ = path;
  statusBar()->showMessage(tr("Reading %1...").arg(QDir::toNativeSeparators(path)));
  startTask(
      projectReader_, [path] { return readProject(path); },
      [this](Result<ProjectContents> read) { finishProjectRead(std::move(read)); });
}

bool MainWindow::salvageProjectInto(const QString& from, const QString& to) {
  if (projectReader_.isRunning() || QFileInfo::exists(to)) return false;
  statusBar()->showMessage(tr("Salvaging %1...").arg(QDir::toNativeSeparators(from)));
  startTask(
      projectReader_,
      [from, to]() -> Result<std::vector<std::string>> {
        Result<ProjectContents> contents = salvageProject(from);
        if (!contents) return contents.error();
        if (Status st = saveProject(to, *contents); !st) return Error{st.message()};
        return contents->problems;
      },
      [this, from, to](Result<std::vector<std::string>>&& done) {
        if (!done) {
          const QString message = QString::fromStdString(done.message());
          statusBar()->showMessage(tr("Could not salvage %1").arg(QDir::toNativeSeparators(from)),
                                   15000);
          emit projectFailed(message);
          auto* box = new QMessageBox(QMessageBox::Warning, tr("Cannot salvage project"), message,
                                      QMessageBox::Ok, this);
          box->setAttribute(Qt::WA_DeleteOnClose);
          box->open();
          return;
        }
        QStringList lost;
        for (const std::string& p : *done)
          lost << QString::fromStdString(p);
        if (!lost.isEmpty()) {
          auto* box =
              new QMessageBox(QMessageBox::Warning, tr("Salvaged project"),
                              tr("%1 holds what could be read of %2. Not recovered:\n\n%3")
                                  .arg(QDir::toNativeSeparators(to), QDir::toNativeSeparators(from),
                                       lost.join(QLatin1Char('\n'))),
                              QMessageBox::Ok, this);
          box->setAttribute(Qt::WA_DeleteOnClose);
          box->open();
        }
        openProject(to);
      });
  return true;
}

void MainWindow::finishProjectRead(Result<ProjectContents> read) {
  const QString path = readingPath_;
  const bool recovering = path == autosavePath();
  if (!read) {
    pendingLock_.reset();
    const QString message = QString::fromStdString(read.message());
    statusBar()->showMessage(tr("Could not open %1").arg(QDir::toNativeSeparators(path)), 15000);
    emit projectFailed(message);
    auto* box = new QMessageBox(QMessageBox::Warning, tr("Cannot open project"), message,
                                QMessageBox::Ok, this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    if (message.contains(QLatin1String(": damaged:")) && !recovering) {
      // What the file still holds, into a new project: nothing it holds is lost.
      QPushButton* salvage = box->addButton(tr("Salvage..."), QMessageBox::ActionRole);
      salvage->setToolTip(tr("Save what this project still holds as a new project and open it"));
      connect(salvage, &QPushButton::clicked, this, [this, path] {
        const QFileInfo info(path);
        const QString to = QFileDialog::getSaveFileName(
            this, tr("Save the salvaged project as"),
            info.dir().filePath(info.completeBaseName() + tr(" (salvaged).airmotor")),
            tr("Air Motor projects (*.airmotor)"));
        if (!to.isEmpty()) salvageProjectInto(path, to);
      });
    }
    box->open();
    if (recovering) offerRecords(std::exchange(recoveredRecords_, {}));
    return;
  }
  ProjectContents contents = std::move(read).value();

  // Records whose acquisition never finished (a crash, a lost device): keep or discard them.
  QStringList interrupted;
  for (const ProjectSeries& s : contents.dataSets)
    if (!s.complete)
      interrupted << tr("%1 (%2 samples)").arg(QString::fromStdString(s.name)).arg(s.data.size());
  bool changed = false;
  if (!interrupted.isEmpty()) {
    const bool keep =
        interruptedAnswer_.has_value()
            ? *interruptedAnswer_
            : QMessageBox::question(
                  this, tr("Interrupted records"),
                  tr("These records were cut short (the workbench or the command that recorded "
                     "them stopped before they finished):\n\n%1\n\nKeep the samples they have?")
                      .arg(interrupted.join(QLatin1Char('\n'))),
                  QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes) == QMessageBox::Yes;
    std::vector<ProjectSeries> kept;
    for (ProjectSeries& s : contents.dataSets) {
      if (s.complete || keep) {
        s.complete = true;
        kept.push_back(std::move(s));
      }
    }
    contents.dataSets = std::move(kept);
    changed = true;
  }

  if (!recovering) forgetFinishedRecords();  // the untitled project's were discarded
  QString original = path;
  if (recovering) {
    const auto of = contents.state.find(kAutosaveOf);
    original = of == contents.state.end() ? QString() : QString::fromUtf8(of->second);
  }
  const QStringList problems = applyProject(*this, contents);
  if (!recovering) {
    if (pendingLock_) lock_ = std::move(pendingLock_);  // (none: this window held it already)
  } else {
    lock_.reset();  // the recovered project's own file, if it can be had
    if (!original.isEmpty())
      if (Result<std::unique_ptr<ProjectLock>> taken = ProjectLock::take(original, tr("open it"));
          taken)
        lock_ = std::move(taken).value();
  }
  setProjectPath(original);
  setModified(recovering || changed);
  statusBar()->showMessage(problems.isEmpty() ? tr("Opened %1").arg(QDir::toNativeSeparators(path))
                                              : tr("Opened %1; not restored: %2")
                                                    .arg(QDir::toNativeSeparators(path),
                                                         problems.join(QStringLiteral("; "))),
                           15000);
  if (!problems.isEmpty()) {
    // What was left out is said where it cannot be missed: a save writes the project without it.
    auto* box = new QMessageBox(
        QMessageBox::Warning, tr("Parts of the project left out"),
        tr("These parts of %1 could not be read and are left out; the rest of the project is "
           "open. Saving the project writes it without them.\n\n%2")
            .arg(QDir::toNativeSeparators(path), problems.join(QStringLiteral("\n\n"))),
        QMessageBox::Ok, this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
  }
  emit projectOpened(path);
  if (recovering) offerRecords(std::exchange(recoveredRecords_, {}));
}

bool MainWindow::saveProjectInteractively(bool askForName) {
  QString path = projectPath_;
  if (askForName || path.isEmpty()) {
    path = QFileDialog::getSaveFileName(
        this, tr("Save project"),
        QDir(kProjectDir.get()).filePath(projectName() + QStringLiteral(".airmotor")),
        fileFilter());
    if (path.isEmpty()) return false;
    if (!path.endsWith(QStringLiteral(".airmotor"))) path += QStringLiteral(".airmotor");
    kProjectDir.set(QFileInfo(path).absolutePath());
  }
  return saveProjectAs(path);
}

void MainWindow::settleUnsavedChanges(const QString& action, std::function<void()> then) {
  QMessageBox box(QMessageBox::Question, action, tr("Save the changes to %1?").arg(projectName()),
                  QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
  box.setInformativeText(tr("Discarded changes cannot be recovered."));
  box.setDefaultButton(QMessageBox::Save);
  switch (box.exec()) {
    case QMessageBox::Save:
      afterSave_ = std::move(then);
      if (!saveProjectInteractively(false)) afterSave_ = {};
      return;
    case QMessageBox::Discard:
      then();
      return;
    default:
      return;
  }
}

bool MainWindow::saveProjectAs(const QString& path) {
  if (projectWriter_.isRunning()) {
    emit projectFailed(tr("%1: a save is already in progress").arg(path));
    return false;
  }
  // A save renames a new file over the project: a run recording into it would lose its samples.
  if ((acquisition_->isRunning() || control_->isRunning()) && !projectPath_.isEmpty()) {
    const QString message =
        acquisition_->isRunning()
            ? tr("%1: an acquisition is recording into %2; save when it has finished")
                  .arg(path, projectPath_)
            : tr("%1: a control run is recording into %2; save when it has finished")
                  .arg(path, projectPath_);
    statusBar()->showMessage(message, 15000);
    emit projectFailed(message);
    return false;
  }
  if (!takeLock(path, tr("save over it"))) return false;
  savingPath_ = path;
  savingAutosave_ = false;
  ProjectContents contents = collectProject(*this);
  savingRecords_ = recordsHeldBy(contents);
  contents.name = QFileInfo(path).completeBaseName().toStdString();
  statusBar()->showMessage(tr("Saving %1...").arg(QDir::toNativeSeparators(path)));
  startTask(
      projectWriter_,
      [path, contents = std::move(contents)] { return saveProject(path, contents); },
      [this](const Status& st) { finishProjectSave(st); });
  return true;
}

void MainWindow::autosave() {
  if (!modified_ || projectWriter_.isRunning()) return;
  QDir().mkpath(QFileInfo(autosavePath()).absolutePath());
  savingPath_ = autosavePath();
  savingAutosave_ = true;
  ProjectContents contents = collectProject(*this);
  contents.state[kAutosaveOf] = projectPath_.toUtf8();
  savingRecords_ = recordsHeldBy(contents);
  startTask(
      projectWriter_,
      [path = savingPath_, contents = std::move(contents)] { return saveProject(path, contents); },
      [this](const Status& st) { finishProjectSave(st); });
}

void MainWindow::keepUnsavedWork() {
  projectWriter_.stopAndWait();  // its end reported: a project it saved is no longer modified
  if (!modified_) {
    QFile::remove(autosavePath());
    forgetFinishedRecords();  // nothing unsaved: a saved project holds them
    return;
  }
  QDir().mkpath(QFileInfo(autosavePath()).absolutePath());
  ProjectContents contents = collectProject(*this);
  contents.state[kAutosaveOf] = projectPath_.toUtf8();
  if (Status st = saveProject(autosavePath(), contents); !st)
    qWarning("autosave: %s", st.message().c_str());
  else
    forgetRecords(recordsHeldBy(contents));
}

void MainWindow::finishProjectSave(const Status& st) {
  if (st) forgetRecords(std::exchange(savingRecords_, {}));
  if (savingAutosave_) return;  // quietly; the next tick tries again
  std::function<void()> then = std::exchange(afterSave_, {});
  if (!st) pendingLock_.reset();
  if (st && pendingLock_) lock_ = std::move(pendingLock_);  // the project is this file now
  if (!st) {
    const QString message = QString::fromStdString(st.message());
    statusBar()->showMessage(message, 15000);
    emit projectFailed(message);
    auto* box =
        new QMessageBox(QMessageBox::Warning, tr("Save failed"), message, QMessageBox::Ok, this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
    return;
  }
  setProjectPath(savingPath_);
  setModified(false);
  QFile::remove(autosavePath());
  statusBar()->showMessage(tr("Saved %1").arg(QDir::toNativeSeparators(savingPath_)), 10000);
  emit projectSaved(savingPath_);
  if (then) then();
}

void MainWindow::closeKeepingUnsavedWork() {
  keepOnClose_ = true;
  close();
}

void MainWindow::exportReport(const QString& pdfPath) {
  if (reportWriter_.isRunning()) {
    emit reportFailed(tr("%1: a report is already being written").arg(pdfPath));
    return;
  }
  reportPath_ = pdfPath;
  const QFileInfo info(pdfPath);
  const QString htmlPath = info.dir().filePath(info.completeBaseName() + QStringLiteral(".html"));
  statusBar()->showMessage(tr("Writing the report %1...").arg(QDir::toNativeSeparators(pdfPath)));
  ReportDocument report = projectReport(*this);
  startTask(
      reportWriter_,
      [report = std::move(report), pdfPath, htmlPath] {
        if (Status st = report.writePdf(pdfPath); !st) return st;
        return report.writeHtml(htmlPath);
      },
      [this](const Status& st) { finishReport(st); });
}

void MainWindow::finishReport(const Status& st) {
  if (!st) {
    const QString message = QString::fromStdString(st.message());
    statusBar()->showMessage(message, 15000);
    emit reportFailed(message);
    auto* box = new QMessageBox(QMessageBox::Warning, tr("Report not written"), message,
                                QMessageBox::Ok, this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
    return;
  }
  statusBar()->showMessage(
      tr("Wrote the report %1 (and its HTML version)").arg(QDir::toNativeSeparators(reportPath_)),
      15000);
  emit reportExported(reportPath_);
}

bool MainWindow::offerRecovery() {
  QStringList records, gone;
  for (const QString& record : unsavedRecords()) {
    if (record == runningRecord_) continue;
    (QFileInfo::exists(record) ? records : gone) << record;
  }
  forgetRecords(gone);
  const QString path = autosavePath();
  if (!QFileInfo::exists(path)) {
    offerRecords(records);
    return false;
  }
  const QDateTime when = QFileInfo(path).lastModified();
  if (QMessageBox::question(this, tr("Recover work"),
                            tr("There is unsaved work from %1 (the workbench was closed "
                               "without saving, or stopped unexpectedly). Restore it?")
                                .arg(QLocale().toString(when, QLocale::ShortFormat)),
                            QMessageBox::Yes | QMessageBox::No,
                            QMessageBox::Yes) != QMessageBox::Yes) {
    QFile::remove(path);
    offerRecords(records);
    return false;
  }
  recoveredRecords_ = records;  // offered once the autosave is open
  openProject(path);
  return true;
}

QStringList MainWindow::unsavedRecords() {
  return kUnsavedRecords.get();
}

void MainWindow::noteRecord(const QString& path) {
  QStringList records = kUnsavedRecords.get();
  if (!records.contains(path)) kUnsavedRecords.set(records << path);
}

// The unsaved records whose data set `contents` holds (an untitled project names a record's
// data set after its file).
QStringList MainWindow::recordsHeldBy(const ProjectContents& contents) const {
  QStringList held;
  for (const QString& record : kUnsavedRecords.get()) {
    const std::string name = QFileInfo(record).fileName().toStdString();
    if (std::any_of(contents.dataSets.begin(), contents.dataSets.end(),
                    [&name](const ProjectSeries& s) { return s.name == name; }))
      held << record;
  }
  return held;
}

void MainWindow::forgetRecords(const QStringList& paths) {
  if (paths.isEmpty()) return;
  QStringList records = kUnsavedRecords.get();
  for (const QString& path : paths)
    records.removeAll(path);
  kUnsavedRecords.set(records);
}

// All but the one still being recorded.
void MainWindow::forgetFinishedRecords() {
  const bool running = !runningRecord_.isEmpty() && kUnsavedRecords.get().contains(runningRecord_);
  kUnsavedRecords.set(running ? QStringList{runningRecord_} : QStringList{});
}

void MainWindow::offerRecords(QStringList paths) {
  if (paths.isEmpty() || recordReader_.isRunning()) return;
  QStringList shown;
  for (const QString& path : paths)
    shown << QDir::toNativeSeparators(path);
  if (QMessageBox::question(
          this, tr("Recover records"),
          tr("These records were acquired in an untitled project after its last save, and the "
             "workbench stopped before it could keep them. Their files are still on disk:\n\n"
             "%1\n\nOpen them as data sets?")
              .arg(shown.join(QLatin1Char('\n'))),
          QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes) != QMessageBox::Yes) {
    forgetRecords(paths);
    return;
  }
  statusBar()->showMessage(tr("Reading %n record(s)...", nullptr, int(paths.size())));
  startTask(
      recordReader_,
      [paths] {
        RecordRead read;
        for (const QString& path : paths) {
          Result<CsvHeader> head = readCsvHeader(path);
          read.emplace_back(path, head ? readCsv(path, guessColumns(*head))
                                       : Result<TimeSeries>(Error{head.message()}));
        }
        return read;
      },
      [this](RecordRead read) { finishRecordRead(std::move(read)); });
}

void MainWindow::finishRecordRead(RecordRead read) {
  QStringList problems, failed;
  for (auto& [path, series] : read) {
    if (!series) {
      problems << QString::fromStdString(series.message());
      failed << path;  // named in the message; the file stays where it is
      continue;
    }
    // Still unsaved: the next autosave or save forgets it.
    showDataSet(std::move(series).value(), QFileInfo(path).fileName());
    emit dataLoaded(path);
  }
  forgetRecords(failed);
  if (problems.isEmpty()) return;
  auto* box = new QMessageBox(QMessageBox::Warning, tr("Cannot open records"),
                              problems.join(QLatin1Char('\n')), QMessageBox::Ok, this);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

}  // namespace airmotor
