#pragma once

#include <QFont>
#include <QMainWindow>
#include <QTimer>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "common/result.h"
#include "io/csv.h"
#include "io/project_store.h"
#include "jobs/job.h"
#include "signal/time_series.h"
#include "study/study_scenario.h"

class QDockWidget;
class QMenu;
class QLabel;
class QStackedWidget;

namespace airmotor {

class AcquisitionDock;
class TrainingDock;
class DataBoard;
class ProjectLock;
class ValidationDock;
class AnfisDock;
class ControlDock;
class ExerciseDock;
struct ExerciseStudent;
class ExcitationDesigner;
class StaticMapDialog;
class TimeSeriesPlot;

/// The workbench's main window: the data plot in the centre, one dock per workflow step
/// (Acquisition, Training, Validation, ANFIS, Control), File > Open data, Tools > Excitation
/// designer. Dock layout and window geometry are restored from the previous run.
///
/// The work of a session is a project (File > New / Open / Save project, a .airmotor file,
/// io/project_store.h): its data sets, models, control settings and runs, and the dock layout
/// (workbench/project_session.h says what goes in). Reading and writing run off the GUI thread.
/// Acquisitions record straight into the project file once it has one, so a crash keeps them
/// (marked interrupted, offered when the project is next opened); an unsaved project is
/// autosaved every minute and offered after a crash.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  /// Shows the import dialog for `path` (columns guessed) and, when accepted, loads the file off
  /// the GUI thread; dataLoaded or loadFailed follows.
  void openDataFile(const QString& path);
  /// Loads `path` with these options off the GUI thread, without a dialog.
  void loadData(const QString& path, const CsvReadOptions& options);

  /// Shows `data` as the current data set (plot, status bar, File > Save data).
  void showDataSet(TimeSeries data, const QString& name);
  /// Every data set of the project (the one on display among them).
  const std::vector<ProjectSeries>& dataSets() const { return dataSets_; }
  /// Replaces the data sets and shows the one named `current` (else the first).
  void setDataSets(std::vector<ProjectSeries> dataSets, const QString& current);
  const QString& currentDataName() const { return dataName_; }
  /// Shows the data set `name` of the project (the data board's *estimation* role); false when
  /// there is none of that name.
  bool showDataSetNamed(const QString& name);
  /// Renames a data set everywhere it is named: the docks, the validation results kept with the
  /// project, the test role. False (nothing changed, the reason in the status bar) for an empty
  /// name or one another data set has.
  bool renameDataSet(const QString& from, const QString& to);
  /// The data set `name` as the Training dock's test data ("" for the rest of the record).
  bool setTestDataSet(const QString& name);
  /// Adds the data set `name` to the estimation group (`on`; the data board's *Estimation,
  /// too*) or takes it out: the Training dock and its search then estimate on the data set on
  /// display and these, each from its own initial conditions (TrainingDock::setMoreData). False,
  /// with the reason in the status bar, when there is no such data set or it does not fit.
  bool setMoreDataSet(const QString& name, bool on);
  /// The estimation group as `names` (a project's, in order): those the project has and that fit
  /// are taken. False when any is left out.
  bool setMoreDataSets(const QStringList& names);
  DataBoard* dataBoard() const { return board_; }
  /// Documents of the opened project the window does not show (validation results of an earlier
  /// session, say); saved again with the project unless replaced.
  const std::vector<ProjectDocument>& keptDocuments() const { return keptDocuments_; }
  void setKeptDocuments(std::vector<ProjectDocument> documents) {
    keptDocuments_ = std::move(documents);
  }

  // ---- The project ----
  /// The project file ("" until saved or opened) and its name (the file's base name).
  const QString& projectPath() const { return projectPath_; }
  QString projectName() const;
  bool isProjectModified() const { return modified_; }
  /// Empties the workbench (data sets, models, runs) for a new, untitled project.
  void newProject();
  /// Forgets every model in every dock (Training, Validation, ANFIS, Control).
  void forgetModels();
  /// Gives the Acquisition and Control docks the exercise student's plant (its preset written
  /// beside the project, or in the application's data folder for an untitled one).
  void offerExercisePlant(const ExerciseStudent& student);
  /// Reads the project off the GUI thread, then shows it; projectOpened or projectFailed
  /// follows. Nothing changes when the file cannot be read (newer, corrupt, missing).
  void openProject(const QString& path);
  /// Saves what the damaged project `from` still holds as the new project `to` (salvageProject:
  /// issue 17, item 2), off the GUI thread, then opens it; what could not be recovered is listed
  /// in a warning. A project that fails to open as damaged offers it (*Salvage...*). False when a
  /// project is being read or `to` exists; a failure is reported by projectFailed.
  bool salvageProjectInto(const QString& from, const QString& to);
  /// Writes the project to `path` off the GUI thread (atomically); projectSaved or
  /// projectFailed follows. Refused while an acquisition records into the project file.
  /// True when the save started (its end is reported by projectSaved or projectFailed).
  bool saveProjectAs(const QString& path);
  /// How to answer "keep the interrupted records?" without asking (tests); nullopt = ask.
  void setInterruptedRecordAnswer(std::optional<bool> keep) { interruptedAnswer_ = keep; }
  /// After a crash: offers the autosaved project, if there is one, and the records of
  /// unsavedRecords() as data sets. True when the autosave was restored.
  bool offerRecovery();
  /// The CSV files of acquisitions made in an untitled project that no save or autosave holds
  /// yet (an acquisition writes them from its first sample on). Kept in the settings, so that
  /// they outlive a crash; a save, an autosave, a clean close, New and Open forget them.
  static QStringList unsavedRecords();
  /// Where the unsaved project is autosaved.
  static QString autosavePath();
  /// Writes the autosave now (as the timer does).
  void autosave();
  /// Writes the project's report (project_report.h) as `pdfPath` and, beside it, the same
  /// stem .html with its figures, off the GUI thread; reportExported or reportFailed follows.
  void exportReport(const QString& pdfPath);
  /// On closing: unsaved changes go to the autosave (offered at the next start); with none,
  /// the autosave is removed.
  void keepUnsavedWork();
  /// Closes without asking about unsaved changes, which go to the autosave (keepUnsavedWork):
  /// for a close no one can answer, a SIGTERM or a shutdown. An interactive close (File > Quit,
  /// the window's close button) asks first: Save, Discard or Cancel (issue 23).
  void closeKeepingUnsavedWork();
  /// The data set on display (empty before the first load).
  const TimeSeries& data() const { return data_; }
  TimeSeriesPlot* dataPlot() const { return plot_; }
  QDockWidget* dock(const QString& objectName) const;
  /// The excitation designer window (created on first use).
  ExcitationDesigner* excitationDesigner();
  AcquisitionDock* acquisitionDock() const { return acquisition_; }
  TrainingDock* trainingDock() const { return training_; }
  ValidationDock* validationDock() const { return validation_; }
  AnfisDock* anfisDock() const { return anfis_; }
  ControlDock* controlDock() const { return control_; }
  ExerciseDock* exerciseDock() const { return exercise_; }
  /// File > Open exercise (issue 24): the exercise at `path` for student `studentId`, the
  /// student's plant derived from its secret and the ID (io/exercise.h): the project becomes that
  /// student's exercise project (its documents replace another exercise's), the Exercise dock
  /// shows it and the Acquisition and Control docks get the student's plant. False (the reason
  /// in a warning, and in `problem`) when the file or the ID will not do.
  bool openExercise(const QString& path, const QString& studentId, QString* problem = nullptr);
  /// The exercise the project's documents hold (a project made by `airmotor lab new` or File >
  /// Open exercise), shown as openExercise shows one; nothing when they hold none. Called when a
  /// project opens.
  void showProjectExercise();
  /// What the centre of the window shows (View > Data plot ... Control runs, Ctrl+1 .. Ctrl+4);
  /// the docks switch it themselves when they have news (a validation, a run started).
  enum class Centre { Data, Validation, Anfis, Control };
  void showCentre(Centre what);
  /// View > Reset layout: every dock back where the workbench first puts it, shown, and the
  /// window sized to the screen it is on (at most 1400 x 860).
  void resetLayout();
  /// View > Presentation mode (issue 23, for projectors): the interface's type 1.4 times and the
  /// plots' type and lines 1.6 times their size, in every window of the workbench and in plots
  /// that appear later; off restores them. Remembered for the next start.
  void setPresentationMode(bool on);
  bool presentationMode() const { return presentation_; }
  /// The widget the centre shows now (dataPlot(), the Validation dock's results, ...).
  QWidget* centreWidget() const;
  /// Shows the excitation designer window (Tools > Excitation designer).
  void showExcitationDesigner();
  /// The static map tool (Tools > Static map), created on first use.
  StaticMapDialog* staticMapDialog();
  void showStaticMap();
  /// Tools > Set up the study: the Acquisition, Training and Control docks get the settings
  /// `airmotor paper --seed SEED` uses (study/study_scenario.h: the 5-level PRBS record of
  /// sim:low, the NARX MLP's training, the PI test); false (the reason in the status bar) when
  /// the simulator preset is missing.
  bool setUpStudy(std::uint64_t seed = study::kDefaultSeed);

 signals:
  void dataLoaded(const QString& path);
  void loadFailed(const QString& message);
  void projectOpened(const QString& path);
  void projectSaved(const QString& path);
  void projectFailed(const QString& message);
  void reportExported(const QString& pdfPath);
  void reportFailed(const QString& message);

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void createMenus();
  void createDocks();
  void openDataInteractively();
  void exportPlot(const QString& suffix);
  using RecordRead = std::vector<std::pair<QString, Result<TimeSeries>>>;
  void finishLoad(Result<TimeSeries> result);
  void saveDataInteractively();
  void saveWindowState() const;
  void restoreWindowState();
  /// The first size on a screen: 1400 x 860, or the screen's available area when smaller.
  void fitToScreen();
  void createProjectMenu(QMenu* file);
  void openProjectInteractively();
  bool saveProjectInteractively(bool askForName);
  /// Unsaved changes before `action` (closing, a new project): asks Save, Discard or Cancel.
  /// Save starts a save and runs `then` once it has succeeded (never when it fails or the file
  /// dialog is cancelled); Discard runs `then` now; Cancel does nothing.
  void settleUnsavedChanges(const QString& action, std::function<void()> then);
  void finishProjectRead(Result<ProjectContents> read);
  void finishProjectSave(const Status& st);
  void finishReport(const Status& st);
  void setProjectPath(const QString& path);
  void setModified(bool modified);
  void updateRecentMenu();
  void updateTitle();
  void showCurrent(const ProjectSeries& series);
  void refreshBoard();
  bool eventFilter(QObject* watched, QEvent* event) override;
  void noteRecord(const QString& path);
  QStringList recordsHeldBy(const ProjectContents& contents) const;
  void forgetRecords(const QStringList& paths);
  void forgetFinishedRecords();
  void offerRecords(QStringList paths);
  void finishRecordRead(RecordRead read);

  QStackedWidget* centre_;
  QByteArray defaultState_;  ///< the docks as createDocks() arranged them (resetLayout())
  TimeSeriesPlot* plot_;
  QLabel* dataInfo_;
  QDialog* designerDialog_ = nullptr;
  ExcitationDesigner* designer_ = nullptr;
  QList<QDockWidget*> docks_;
  AcquisitionDock* acquisition_ = nullptr;
  TrainingDock* training_ = nullptr;
  DataBoard* board_ = nullptr;
  // The advisory lock of the open project (issue 17): no `airmotor acquire` records into it, no
  // other workbench saves over it, while this one has it open. pendingLock_ is the one of a
  // project being opened or saved as, until that has succeeded.
  std::unique_ptr<ProjectLock> lock_, pendingLock_;
  bool takeLock(const QString& path, const QString& doing);
  bool presentation_ = false;
  QFont normalFont_;  // the application's font before presentation mode
  QAction* presentationAction_ = nullptr;
  ValidationDock* validation_ = nullptr;
  AnfisDock* anfis_ = nullptr;
  ExerciseDock* exercise_ = nullptr;
  ControlDock* control_ = nullptr;
  QWidget* anfisEditor_ = nullptr;        ///< the ANFIS dock's MF plots, in the centre
  QWidget* validationResults_ = nullptr;  ///< the Validation dock's result tabs, in the centre
  QWidget* controlView_ = nullptr;        ///< the Control dock's step response and runs
  StaticMapDialog* staticMap_ = nullptr;
  QAction* saveData_ = nullptr;
  TimeSeries data_;
  QString dataName_;
  QString loadingPath_;
  Job loader_;
  // The project.
  std::vector<ProjectSeries> dataSets_;
  std::vector<ProjectDocument> keptDocuments_;
  QString projectPath_;
  bool modified_ = false;
  std::function<void()> afterSave_;  ///< settleUnsavedChanges()'s action, after the save
  bool closeSettled_ = false;        ///< the next close neither asks nor keeps the changes
  bool keepOnClose_ = false;         ///< closeKeepingUnsavedWork()
  QString readingPath_, savingPath_;
  bool savingAutosave_ = false;
  Job projectReader_;
  Job projectWriter_;
  Job reportWriter_;
  QString reportPath_;
  QMenu* recentMenu_ = nullptr;
  QTimer autosaveTimer_;
  std::optional<bool> interruptedAnswer_;
  // unsavedRecords(): the one being recorded now, those the save being written holds, those
  // offered at recovery once the autosave is open, and the reading of the accepted ones.
  QString runningRecord_;
  QStringList savingRecords_;
  QStringList recoveredRecords_;
  Job recordReader_;
};

}  // namespace airmotor
