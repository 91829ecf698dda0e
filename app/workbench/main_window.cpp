#include "workbench/main_window.h"

#include <qcustomplot.h>

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QScreen>
#include <QScrollArea>
#include <QStackedWidget>
#include <QStatusBar>
#include <QVBoxLayout>

#include <algorithm>
#include <cstring>

#include "dialogs/csv_import_dialog.h"
#include "dialogs/static_map_dialog.h"
#include "docks/acquisition_dock.h"
#include "docks/anfis_dock.h"
#include "docks/control_dock.h"
#include "docks/control_tuning_panel.h"
#include "docks/data_board.h"
#include "docks/exercise_dock.h"
#include "docks/hardware_panel.h"
#include "docks/training_dock.h"
#include "docks/validation_dock.h"
#include "excitation/excitation_designer.h"
#include "io/mat_file.h"
#include "io/project_lock.h"
#include "plot/plot_export.h"
#include "plot/presentation.h"
#include "plot/time_series_plot.h"
#include "settings/preference.h"
#include "workbench/project_session.h"
#include "workbench/workbench_menus.h"

namespace airmotor {
namespace {

const Preference<QByteArray> kGeometry{QStringLiteral("MainWindow/geometry")};
const Preference<QByteArray> kState{QStringLiteral("MainWindow/state")};
// Bumped when the set of docks changes, so an old saved layout is not applied to new docks.
constexpr int kStateVersion = 2;  // 2: the Data sets dock
// Presentation mode: the interface's type and the plots' type and lines, times their size.
constexpr double kPresentationType = 1.4;
constexpr double kPresentationPlots = 1.6;
const Preference<bool> kPresentation{QStringLiteral("View/presentation"), false};

struct DockSpec {
  const char* objectName;
  const char* title;
  const char* purpose;
};

// The workflow docks and the data board, each with what it is for (its tooltip).
const DockSpec kDocks[] = {
    {"AcquisitionDock", QT_TRANSLATE_NOOP("airmotor::MainWindow", "Acquisition"),
     QT_TRANSLATE_NOOP(
         "airmotor::MainWindow",
         "Run an excitation on the simulated air motor or a rig and record u and y.")},
    {"TrainingDock", QT_TRANSLATE_NOOP("airmotor::MainWindow", "Training"),
     QT_TRANSLATE_NOOP("airmotor::MainWindow",
                       "Fit NARX MLP, Elman and ARX models to the data and watch training live.")},
    {"ValidationDock", QT_TRANSLATE_NOOP("airmotor::MainWindow", "Validation"),
     QT_TRANSLATE_NOOP(
         "airmotor::MainWindow",
         "One-step-ahead and free-run prediction, error metrics, correlation tests.")},
    {"AnfisDock", QT_TRANSLATE_NOOP("airmotor::MainWindow", "ANFIS"),
     QT_TRANSLATE_NOOP("airmotor::MainWindow",
                       "First-order TSK ANFIS models and a membership-function editor.")},
    {"ControlDock", QT_TRANSLATE_NOOP("airmotor::MainWindow", "Control"),
     QT_TRANSLATE_NOOP("airmotor::MainWindow",
                       "PI control with saturation and anti-windup around a plant or a model.")},
    {"DataDock", QT_TRANSLATE_NOOP("airmotor::MainWindow", "Data sets"),
     QT_TRANSLATE_NOOP("airmotor::MainWindow",
                       "The project's data sets: their length, sample time and channels, which "
                       "one estimates and which one tests; rename one by editing its name.")},
    {"ExerciseDock", QT_TRANSLATE_NOOP("airmotor::MainWindow", "Exercise"),
     QT_TRANSLATE_NOOP("airmotor::MainWindow",
                       "A lab exercise: its text, its tasks and a check for each, on your own "
                       "motor (File > Open exercise...).")},
};

}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      centre_(new QStackedWidget),
      plot_(new TimeSeriesPlot),
      dataInfo_(new QLabel) {
  setWindowTitle(tr("Air Motor Workbench"));
  setObjectName(QStringLiteral("MainWindow"));
  auto* welcome =
      new QLabel(tr("<h2>Air Motor Workbench</h2>"
                    "<p>Open a data set with <b>File &gt; Open data</b> (CSV), or "
                    "design an excitation with <b>Tools &gt; Excitation designer</b>."
                    "</p>"));
  welcome->setAlignment(Qt::AlignCenter);
  welcome->setWordWrap(true);  // translations run longer than the English line
  centre_->addWidget(welcome);
  centre_->addWidget(plot_);
  setCentralWidget(centre_);
  statusBar()->addWidget(dataInfo_, 1);
  dataInfo_->setText(tr("No data set"));

  createDocks();
  createMenus();
  connect(&autosaveTimer_, &QTimer::timeout, this, &MainWindow::autosave);
  autosaveTimer_.start(60'000);
  connect(training_, &TrainingDock::modelAdded, this, [this] { setModified(true); });
  connect(control_, &ControlDock::runFinished, this, [this] { setModified(true); });
  updateTitle();
  restoreWindowState();
}

// The jobs' destructors wait for a file being read or written.
MainWindow::~MainWindow() {
  if (presentation_) {  // the application's font back, the choice kept for the next start
    QApplication::setFont(normalFont_);
    qApp->removeEventFilter(this);
  }
}

namespace {

// A dock's content in a scroll area, so that the window fits screens smaller than the docks'
// own minimum sizes (1366 x 768 projectors; issue 23): the dock scrolls instead.
QScrollArea* scrollable(QWidget* content) {
  auto* area = new QScrollArea;
  area->setWidgetResizable(true);
  area->setFrameShape(QFrame::NoFrame);
  area->setWidget(content);
  return area;
}

}  // namespace

void MainWindow::createDocks() {
  for (const DockSpec& spec : kDocks) {
    auto* dock = new QDockWidget(tr(spec.title), this);
    dock->setObjectName(QString::fromLatin1(spec.objectName));
    if (std::strcmp(spec.objectName, "AcquisitionDock") == 0) {
      acquisition_ = new AcquisitionDock;
      acquisition_->setToolTip(tr(spec.purpose));
      dock->setWidget(scrollable(acquisition_));
    } else if (std::strcmp(spec.objectName, "TrainingDock") == 0) {
      training_ = new TrainingDock;
      training_->setToolTip(tr(spec.purpose));
      dock->setWidget(scrollable(training_));
    } else if (std::strcmp(spec.objectName, "AnfisDock") == 0) {
      anfis_ = new AnfisDock;
      anfis_->setToolTip(tr(spec.purpose));
      dock->setWidget(scrollable(anfis_));
    } else if (std::strcmp(spec.objectName, "ValidationDock") == 0) {
      validation_ = new ValidationDock;
      validation_->setToolTip(tr(spec.purpose));
      dock->setWidget(scrollable(validation_));
    } else if (std::strcmp(spec.objectName, "ControlDock") == 0) {
      control_ = new ControlDock;
      control_->setToolTip(tr(spec.purpose));
      dock->setWidget(scrollable(control_));
    } else if (std::strcmp(spec.objectName, "DataDock") == 0) {
      board_ = new DataBoard;
      board_->setToolTip(tr(spec.purpose));
      dock->setWidget(scrollable(board_));
    } else if (std::strcmp(spec.objectName, "ExerciseDock") == 0) {
      exercise_ = new ExerciseDock;
      exercise_->setToolTip(tr(spec.purpose));
      exercise_->setContentsSource([this] { return collectProject(*this); });
      dock->setWidget(exercise_);
    } else {
      auto* label = new QLabel(tr(spec.purpose));
      label->setWordWrap(true);
      label->setAlignment(Qt::AlignTop | Qt::AlignLeft);
      label->setMargin(8);
      dock->setWidget(label);
    }
    docks_ << dock;
  }
  connect(acquisition_, &AcquisitionDock::liveRecord, this,
          [this](const TimeSeries& record, double duration) {
            plot_->updateSeries(record, tr("Acquisition (running)"), duration);
            centre_->setCurrentWidget(plot_);
          });
  // An untitled project's acquisitions go to CSV files: unsavedRecords() lists each until a
  // save holds it, so that a crash before the next autosave does not hide it.
  connect(acquisition_, &AcquisitionDock::recordStarted, this, [this](const QString& path) {
    if (!projectPath_.isEmpty()) return;  // recording into the project file itself
    runningRecord_ = path;
    noteRecord(path);
  });
  connect(acquisition_, &AcquisitionDock::recordFinished, this,
          [this](const TimeSeries& record, const QString& path, const QString& message) {
            runningRecord_.clear();
            if (!record.empty())
              showDataSet(record, acquisition_->recordName());
            else
              forgetRecords({path});
            statusBar()->showMessage(message, 15000);
          });
  // The validation results need room: they take the centre, next to the data plot.
  validationResults_ = validation_->takeResults();
  centre_->addWidget(validationResults_);
  connect(validation_, &ValidationDock::validationFinished, this, [this] {
    if (!validation_->restoring()) centre_->setCurrentWidget(validationResults_);
  });
  // The membership-function editor's plots too.
  anfisEditor_ = anfis_->takeEditor();
  centre_->addWidget(anfisEditor_);
  connect(anfis_, &AnfisDock::modelSelected, this,
          [this] { centre_->setCurrentWidget(anfisEditor_); });
  // The Control dock's step response and runs too.
  controlView_ = control_->takeView();
  centre_->addWidget(controlView_);
  connect(control_, &ControlDock::runStarted, this,
          [this] { centre_->setCurrentWidget(controlView_); });
  // A preview of suggested gains is drawn with the runs: show it.
  connect(control_->tuningPanel(), &ControlTuningPanel::previewReady, this,
          [this] { centre_->setCurrentWidget(controlView_); });
  connect(training_, &TrainingDock::modelAdded, this, [this](int index) {
    const TrainingDock::TrainedModel& m = training_->models()[std::size_t(index)];
    validation_->setSplit(training_->split());
    if (m.mimo) {  // several outputs: validated; the ANFIS and Control docks take one output
      validation_->addMimoModel(m.name, m.mimo);
      return;
    }
    validation_->addModel(m.name, m.model);
    anfis_->setData(data_, training_->split());
    anfis_->addModel(m.name, m.model);
    ModelData data = m.data;  // its sample time, units, coverage and actuator
    if (!(data.ts > 0.0)) data.ts = data_.ts();
    control_->addModel(m.name, m.model, data);
  });
  connect(training_, &TrainingDock::modelRenamed, this,
          [this](const QString& name, const QString& newName) {
            validation_->renameModel(name, newName);
            anfis_->renameModel(name, newName);
            control_->renameModel(name, newName);
          });
  connect(training_, &TrainingDock::modelRemoved, this, [this](const QString& name) {
    validation_->removeModel(name);
    anfis_->removeModel(name);
    control_->removeModel(name);
  });
  // One rig for both docks (issue 23: the URI was typed twice): a URI or profile file chosen in
  // one is the other's too, unless the other is running a loop on its own.
  HardwarePanel* rigs[] = {acquisition_->hardwarePanel(), control_->hardwarePanel()};
  for (int i = 0; i < 2; ++i) {
    HardwarePanel* other = rigs[1 - i];
    connect(rigs[i], &HardwarePanel::uriEdited, other, [other](const QString& uri) {
      if (!other->isRunning() && other->uri() != uri) other->setUri(uri);
    });
    connect(rigs[i], &HardwarePanel::profileFileEdited, other, [other](const QString& path) {
      if (!other->isRunning() && other->profileFile() != path) other->setProfileFile(path);
    });
  }
  connect(board_, &DataBoard::showRequested, this, &MainWindow::showDataSetNamed);
  connect(board_, &DataBoard::testRequested, this, &MainWindow::setTestDataSet);
  connect(board_, &DataBoard::moreRequested, this, &MainWindow::setMoreDataSet);
  connect(board_, &DataBoard::renameRequested, this, &MainWindow::renameDataSet);
  connect(training_, &TrainingDock::settingsChanged, this, [this] {
    // The dock's Clear button drops a test data set too.
    if (board_) refreshBoard();
  });
  addDockWidget(Qt::LeftDockWidgetArea, docks_[0]);
  tabifyDockWidget(docks_[0], docks_[5]);  // the data board beside the acquisition
  docks_[0]->raise();
  addDockWidget(Qt::RightDockWidgetArea, docks_[1]);
  tabifyDockWidget(docks_[1], docks_[2]);
  tabifyDockWidget(docks_[2], docks_[3]);
  tabifyDockWidget(docks_[3], docks_[6]);  // the exercise beside the modelling docks
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);  // Control sits under the centre
  addDockWidget(Qt::BottomDockWidgetArea, docks_[4]);
  docks_[1]->raise();
  defaultState_ = saveState(kStateVersion);
}

void MainWindow::fitToScreen() {
  QSize size(1400, 860);
  if (const QScreen* s = screen()) size = size.boundedTo(s->availableGeometry().size());
  resize(size);
}

void MainWindow::resetLayout() {
  if (isMaximized() || isFullScreen()) showNormal();
  restoreState(defaultState_, kStateVersion);
  for (QDockWidget* dock : docks_)
    dock->show();
  docks_[1]->raise();
  fitToScreen();
}

void MainWindow::createMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  createProjectMenu(file);
  file->addSeparator();
  file->addAction(tr("Open &data (CSV, MAT)..."), QKeySequence(tr("Ctrl+Shift+O")), this,
                  &MainWindow::openDataInteractively);
  saveData_ =
      file->addAction(tr("Save data as &CSV or MAT..."), this, &MainWindow::saveDataInteractively);
  saveData_->setToolTip(tr("Write the data set on display as CSV or as a MATLAB .mat file"));
  saveData_->setEnabled(false);
  QMenu* exportMenu = file->addMenu(tr("&Export plot"));
  for (const char* suffix : {"png", "pdf", "svg"}) {
    const QString s = QString::fromLatin1(suffix);
    exportMenu->addAction(tr("As %1...").arg(s.toUpper()), this, [this, s] { exportPlot(s); });
  }
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  for (QDockWidget* dock : docks_)
    view->addAction(dock->toggleViewAction());
  view->addAction(tr("&Reset layout"), this, &MainWindow::resetLayout)
      ->setToolTip(tr("Every dock back in its first place, and the window fitted to the screen"));
  presentationAction_ = view->addAction(tr("&Presentation mode"), QKeySequence(tr("Ctrl+Shift+P")),
                                        this, [this](bool on) { setPresentationMode(on); });
  presentationAction_->setCheckable(true);
  presentationAction_->setToolTip(
      tr("Larger type and wider plot lines, for a projector and the back row"));
  view->addSeparator();
  const std::pair<Centre, QString> centres[] = {{Centre::Data, tr("&Data plot")},
                                                {Centre::Validation, tr("&Validation results")},
                                                {Centre::Anfis, tr("&ANFIS editor")},
                                                {Centre::Control, tr("C&ontrol runs")}};
  int key = Qt::Key_1;
  for (const auto& [what, label] : centres) {
    QAction* a = view->addAction(label, this, [this, what = what] { showCentre(what); });
    a->setShortcut(QKeySequence(int(Qt::CTRL) | key++));
    a->setToolTip(tr("Show it in the centre of the window"));
  }

  QMenu* tools = menuBar()->addMenu(tr("&Tools"));
  tools->addAction(tr("&Excitation designer..."), this, &MainWindow::showExcitationDesigner);
  tools->addAction(tr("&Static map of the air motor..."), this, &MainWindow::showStaticMap);
  tools->addSeparator();
  QAction* studySetup = tools->addAction(tr("Set up the s&tudy"), this, [this] { setUpStudy(); });
  studySetup->setObjectName(QStringLiteral("setUpStudyAction"));
  studySetup->setToolTip(
      tr("The settings airmotor paper uses, in every dock: the record, the three models' "
         "training and the PI test on the ANFIS model"));
  addSettingsAction(tools, *this);
  addRunMenu(*this);
  addHelpMenu(*this);
}

void MainWindow::showCentre(Centre what) {
  switch (what) {
    case Centre::Data:
      centre_->setCurrentWidget(plot_);
      break;
    case Centre::Validation:
      centre_->setCurrentWidget(validationResults_);
      break;
    case Centre::Anfis:
      centre_->setCurrentWidget(anfisEditor_);
      break;
    case Centre::Control:
      centre_->setCurrentWidget(controlView_);
      break;
  }
}

QWidget* MainWindow::centreWidget() const {
  return centre_->currentWidget();
}

QDockWidget* MainWindow::dock(const QString& objectName) const {
  for (QDockWidget* d : docks_)
    if (d->objectName() == objectName) return d;
  return nullptr;
}

void MainWindow::setPresentationMode(bool on) {
  if (on == presentation_) return;
  presentation_ = on;
  kPresentation.set(on);
  if (presentationAction_) {
    const QSignalBlocker quiet(presentationAction_);
    presentationAction_->setChecked(on);
  }
  if (on) {
    normalFont_ = QApplication::font();
    QFont large = normalFont_;
    if (large.pointSizeF() > 0.0)
      large.setPointSizeF(large.pointSizeF() * kPresentationType);
    else
      large.setPixelSize(int(std::lround(large.pixelSize() * kPresentationType)));
    QApplication::setFont(large);
    qApp->installEventFilter(this);  // plots that appear later are scaled when first shown
  } else {
    QApplication::setFont(normalFont_);
    qApp->removeEventFilter(this);
  }
  setPresentation(this, on ? kPresentationPlots : 1.0);
  for (QWidget* top : QApplication::topLevelWidgets())
    if (top != this) setPresentation(top, on ? kPresentationPlots : 1.0);
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::Show && presentation_)
    if (auto* plot = qobject_cast<QCustomPlot*>(watched);
        plot && plotPresentation(plot) != kPresentationPlots)
      setPlotPresentation(plot, kPresentationPlots);
  return QMainWindow::eventFilter(watched, event);
}

ExcitationDesigner* MainWindow::excitationDesigner() {
  if (!designer_) {
    designerDialog_ = new QDialog(this);
    designerDialog_->setWindowTitle(tr("Excitation designer"));
    designer_ = new ExcitationDesigner;
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
    connect(buttons, &QDialogButtonBox::rejected, designerDialog_, &QDialog::hide);
    auto* layout = new QVBoxLayout(designerDialog_);
    layout->addWidget(designer_);
    layout->addWidget(buttons);
    designerDialog_->resize(1000, 560);
  }
  return designer_;
}

void MainWindow::showExcitationDesigner() {
  excitationDesigner();
  designerDialog_->show();
  designerDialog_->raise();
}

StaticMapDialog* MainWindow::staticMapDialog() {
  if (!staticMap_) staticMap_ = new StaticMapDialog(this);
  return staticMap_;
}

void MainWindow::showStaticMap() {
  staticMapDialog()->show();
  staticMap_->raise();
}

void MainWindow::exportPlot(const QString& suffix) {
  if (data_.empty()) {
    QMessageBox::information(this, tr("Export plot"), tr("Open a data set first."));
    return;
  }
  exportPlotInteractively(plot_->customPlot(), suffix, this);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (modified_ && !keepOnClose_ && !closeSettled_) {
    // Asked first (issue 23); the close follows a successful save or a discard.
    event->ignore();
    settleUnsavedChanges(tr("Close"), [this] {
      closeSettled_ = true;
      QTimer::singleShot(0, this, [this] { close(); });
    });
    return;
  }
  saveWindowState();
  if (closeSettled_ && modified_) setModified(false);  // discarded: no autosave is kept
  keepUnsavedWork();
  closeSettled_ = keepOnClose_ = false;
  QMainWindow::closeEvent(event);
}

void MainWindow::saveWindowState() const {
  kGeometry.set(saveGeometry());
  kState.set(saveState(kStateVersion));
}

void MainWindow::restoreWindowState() {
  const QByteArray geometry = kGeometry.get();
  if (geometry.isEmpty() || !restoreGeometry(geometry)) fitToScreen();
  restoreState(kState.get(), kStateVersion);
  if (kPresentation.get()) setPresentationMode(true);
}

}  // namespace airmotor
