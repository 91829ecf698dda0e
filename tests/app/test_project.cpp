// The workbench's project file (MainWindow + workbench/project_session.h): a project with every
// kind of object reopens identically; a file that cannot be read changes nothing; records cut
// short are offered; acquisitions go straight into the project file; unsaved work survives.
#include <qcustomplot.h>
#include <QAbstractButton>
#include <QApplication>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMessageBox>
#include <QProcess>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QTableWidget>

#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>
#include <bit>

#include "common/random.h"
#include "dialogs/static_map_dialog.h"
#include "docks/acquisition_dock.h"
#include "docks/anfis_dock.h"
#include "docks/control_dock.h"
#include "docks/data_board.h"
#include "docks/exercise_dock.h"
#include "docks/hardware_panel.h"
#include "docks/training_dock.h"
#include "docks/validation_dock.h"
#include "excitation/excitation_designer.h"
#include "io/exercise.h"
#include "io/lab_checks.h"
#include "io/model_json.h"
#include "io/project_recorder.h"
#include "io/project_store.h"
#include "io/record_writer.h"
#include "io/rig_profile.h"
#include "model/arx.h"
#include "model/mimo.h"
#include "plot/step_metrics_table.h"
#include "plot/validation_plots.h"
#include "signal/records.h"
#include "signal/split.h"
#include "simulator_record.h"
#include "support/damage.h"
#include "test_skip.h"
#include "workbench/main_window.h"
#include "workbench/project_report.h"

using namespace airmotor;
using airmotor::test::simulatorRecord;

namespace {

bool sameBits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  if (a.size() != b.size()) return false;
  for (Eigen::Index k = 0; k < a.size(); ++k)
    if (std::bit_cast<quint64>(a[k]) != std::bit_cast<quint64>(b[k])) return false;
  return true;
}

bool sameMetric(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || a == b;
}

bool waitFor(QSignalSpy& spy, int count, int ms = 60000) {
  QElapsedTimer timer;
  timer.start();
  while (spy.count() < count && timer.elapsed() < ms)
    spy.wait(std::max<int>(1, ms - int(timer.elapsed())));
  return spy.count() >= count;
}

// Save as `path` and wait for the save to finish; false when it did not start or end.
bool saveAndWait(MainWindow& window, const QString& path) {
  QSignalSpy saved(&window, &MainWindow::projectSaved);
  return window.saveProjectAs(path) && waitFor(saved, 1);
}

// Open `path` in `window` and wait for it to be shown; false when it was not.
bool openAndWait(MainWindow& window, const QString& path) {
  QSignalSpy opened(&window, &MainWindow::projectOpened);
  window.openProject(path);
  return waitFor(opened, 1);
}

// Clicks `button` of the message box that will be open in 200 ms (the one the next call asks).
void answerNextQuestion(QMessageBox::StandardButton button) {
  QTimer::singleShot(200, [button] {
    if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget()))
      box->button(button)->click();
  });
}

// One short simulated acquisition from the Acquisition dock, into `folder` when the project is
// untitled; the file it recorded into ("" when it did not finish).
QString recordOnce(MainWindow& window, const QString& folder) {
  AcquisitionDock* acquisition = window.acquisitionDock();
  acquisition->setRecordFolder(folder);
  acquisition->setPlant("sim:low");
  acquisition->setTiming(0.055, 11.0, false);
  QSignalSpy finished(acquisition, &AcquisitionDock::recordFinished);
  if (!acquisition->start() || !waitFor(finished, 1)) return {};
  return finished[0][1].toString();
}

// Trains a small MLP and an ARX in the Training dock on the data set on display.
void trainMlpAndArx(MainWindow& window) {
  TrainingDock* training = window.trainingDock();
  QSignalSpy trained(training, &TrainingDock::trainingFinished);
  FitOptions o;
  o.hidden = {4};
  o.epochs = 5;
  training->setOptions(o);
  QVERIFY(training->train());
  QVERIFY(waitFor(trained, 1));
  o.model = ModelKind::Arx;
  training->setOptions(o);
  QVERIFY(training->train());
  QVERIFY(waitFor(trained, 2));
  QCOMPARE(int(training->models().size()), 2);
}

// 70 s of `spec`'s excitation (its kind, levels and clock) recorded in the Acquisition dock on the
// plant it has selected, into `folder`, then trained on in the Training dock with `fit`: what a
// student does for an exercise's record and identify tasks.
void recordAndTrain(MainWindow& window, const QString& folder, const ExcitationSpec& excitation,
                    const FitOptions& fit) {
  AcquisitionDock* acquisition = window.acquisitionDock();
  acquisition->setRecordFolder(folder);
  ExcitationSpec spec = acquisition->excitationDesigner()->spec();
  spec.kind = excitation.kind;
  spec.min = excitation.min;
  spec.max = excitation.max;
  spec.clockPeriod = excitation.clockPeriod;
  acquisition->excitationDesigner()->setSpec(spec);
  acquisition->setTiming(0.055, 70.0, false);
  QSignalSpy recorded(acquisition, &AcquisitionDock::recordFinished);
  QVERIFY2(acquisition->start(), qPrintable(acquisition->statusText()));
  QVERIFY(waitFor(recorded, 1));
  QTRY_VERIFY_WITH_TIMEOUT(window.data().size() > 1000, 10000);
  TrainingDock* training = window.trainingDock();
  FitOptions o = training->options();
  o.model = fit.model;
  o.structure = fit.structure;
  o.hidden = fit.hidden;
  o.seed = fit.seed;
  training->setOptions(o);
  QSignalSpy trained(training, &TrainingDock::trainingFinished);
  QVERIFY(training->train());
  QVERIFY(waitFor(trained, 1));
}

// The Control dock's step of these tests: unpaced, Kp -1.5, Ki -8, 200 rev/min, |u| <= 780, 5 s.
void setStep(ControlDock& control) {
  control.setPaced(false);
  control.setGains(-1.5, -8.0);
  control.setSetpoint(200.0);
  control.setLimit("780");
  control.setDuration(5.0);
}

// Builds a window holding every kind of object: two data sets, an MLP and an ARX, two control
// runs (one with a gain change while it ran), changed control settings and a hidden dock.
void fill(MainWindow& window) {
  window.showDataSet(simulatorRecord(400), "second.csv");
  window.showDataSet(simulatorRecord(600), "sim.csv");
  trainMlpAndArx(window);
  if (QTest::currentTestFailed()) return;

  ControlDock* control = window.controlDock();
  QVERIFY(control->setPlant("sim:low"));
  setStep(*control);
  QSignalSpy ran(control, &ControlDock::runFinished);
  QVERIFY2(control->start(), qPrintable(control->statusText()));
  QVERIFY(waitFor(ran, 1));
  control->setAntiWindup(AntiWindup::BackCalculation, 0.7);
  QVERIFY2(control->start(), qPrintable(control->statusText()));
  QVERIFY(waitFor(ran, 2));
  QCOMPARE(control->runCount(), 2);
  control->setGains(-0.5, -3.0);
  control->setLimit("33%");
  window.dock("AnfisDock")->hide();
  // A rig: a URI and a profile edited in memory (no file).
  HardwarePanel* rig = window.acquisitionDock()->hardwarePanel();
  rig->setUri("firmata:///dev/ttyACM0");
  RigProfile uno = builtinRigProfile("arduino-uno").value();
  uno.name = "lab 3 uno";
  rig->setEditedProfile(uno, QString());
  window.controlDock()->hardwarePanel()->setUri("modbus-tcp://127.0.0.1:1502");
}

void compareWindows(const MainWindow& a, const MainWindow& b) {
  QCOMPARE(b.dataSets().size(), a.dataSets().size());
  for (std::size_t i = 0; i < a.dataSets().size(); ++i) {
    QCOMPARE(b.dataSets()[i].name, a.dataSets()[i].name);
    QVERIFY(sameBits(b.dataSets()[i].data.u(), a.dataSets()[i].data.u()));
    QVERIFY(sameBits(b.dataSets()[i].data.y(), a.dataSets()[i].data.y()));
    QCOMPARE(b.dataSets()[i].data.ts(), a.dataSets()[i].data.ts());
    QCOMPARE(b.dataSets()[i].data.metadata(), a.dataSets()[i].data.metadata());
  }
  QCOMPARE(b.currentDataName(), a.currentDataName());
  QVERIFY(sameBits(b.data().y(), a.data().y()));

  const auto& ma = a.trainingDock()->models();
  const auto& mb = b.trainingDock()->models();
  QCOMPARE(mb.size(), ma.size());
  for (std::size_t i = 0; i < ma.size(); ++i) {
    QCOMPARE(mb[i].name, ma[i].name);
    QCOMPARE(modelToJson(*mb[i].model, &mb[i].summary, &mb[i].data),
             modelToJson(*ma[i].model, &ma[i].summary, &ma[i].data));
    QCOMPARE(mb[i].testMse, ma[i].testMse);
    QCOMPARE(mb[i].summary.history.size(), ma[i].summary.history.size());
    for (std::size_t e = 0; e < ma[i].summary.history.size(); ++e) {
      QCOMPARE(mb[i].summary.history[e].trainMse, ma[i].summary.history[e].trainMse);
      QCOMPARE(mb[i].summary.history[e].mu, ma[i].summary.history[e].mu);
    }
    // The restored model predicts as the trained one did, bit for bit.
    const TimeSeries& d = a.data();
    QVERIFY(sameBits(mb[i].model->simulate(d), ma[i].model->simulate(d)));
  }

  const auto& ra = a.controlDock()->runs();
  const auto& rb = b.controlDock()->runs();
  QCOMPARE(rb.size(), ra.size());
  for (std::size_t i = 0; i < ra.size(); ++i) {
    QCOMPARE(rb[i].name, ra[i].name);
    QCOMPARE(rb[i].plant, ra[i].plant);
    QCOMPARE(rb[i].kp, ra[i].kp);
    QCOMPARE(rb[i].tt, ra[i].tt);
    QCOMPARE(rb[i].antiWindup, ra[i].antiWindup);
    QCOMPARE(rb[i].limits.min, ra[i].limits.min);
    QCOMPARE(rb[i].limits.max, ra[i].limits.max);
    QCOMPARE(rb[i].input.unit, ra[i].input.unit);
    QCOMPARE(rb[i].ts, ra[i].ts);
    QVERIFY(sameBits(rb[i].result.t, ra[i].result.t));
    QVERIFY(sameBits(rb[i].result.y, ra[i].result.y));
    QVERIFY(sameBits(rb[i].result.u, ra[i].result.u));
    QVERIFY(sameBits(rb[i].result.uUnsat, ra[i].result.uUnsat));
    QVERIFY(sameBits(rb[i].result.r, ra[i].result.r));
    const StepMetrics &x = ra[i].result.metrics, &y = rb[i].result.metrics;
    QVERIFY(sameMetric(y.overshootPercent, x.overshootPercent));
    QVERIFY(sameMetric(y.settlingTime, x.settlingTime));
    QVERIFY(sameMetric(y.itae, x.itae));
    QVERIFY(sameMetric(y.timeSaturated, x.timeSaturated));
    QCOMPARE(rb[i].changes.size(), ra[i].changes.size());
  }
  QCOMPARE(b.controlDock()->settingsJson(), a.controlDock()->settingsJson());
  QCOMPARE(b.controlDock()->tableText(), a.controlDock()->tableText());
  QCOMPARE(b.controlDock()->plot()->runCount(), a.controlDock()->plot()->runCount());
  QCOMPARE(b.dock("AnfisDock")->isHidden(), a.dock("AnfisDock")->isHidden());
  const HardwarePanel* pa = a.acquisitionDock()->hardwarePanel();
  const HardwarePanel* pb = b.acquisitionDock()->hardwarePanel();
  QCOMPARE(pb->uri(), pa->uri());
  QVERIFY(pa->profile().ok() && pb->profile().ok());
  QCOMPARE(rigProfileToJson(*pb->profile()), rigProfileToJson(*pa->profile()));
  QCOMPARE(pb->profile()->name, std::string("lab 3 uno"));
  QCOMPARE(b.controlDock()->hardwarePanel()->uri(), a.controlDock()->hardwarePanel()->uri());
}

}  // namespace

class TestProject : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName("AirMotorWorkbenchTest");
    QCoreApplication::setApplicationName("test_project");
    cleanup();
  }
  void cleanup() {
    QFile::remove(MainWindow::autosavePath());
    QSettings().remove(QStringLiteral("Project/unsavedRecords"));
  }

  void everyKindOfObjectReopensIdentically() {
    QTemporaryDir dir;
    const QString path = dir.filePath("lab.airmotor");
    MainWindow window;
    window.show();
    fill(window);
    QVERIFY(window.isProjectModified());
    QSignalSpy saved(&window, &MainWindow::projectSaved);
    window.saveProjectAs(path);
    QVERIFY(waitFor(saved, 1));
    QCOMPARE(window.projectPath(), path);
    QVERIFY(!window.isProjectModified());
    QVERIFY(window.windowTitle().startsWith("lab (sim.csv)"));

    MainWindow reopened;
    reopened.show();
    QVERIFY(openAndWait(reopened, path));
    QCOMPARE(reopened.projectPath(), path);
    QVERIFY(!reopened.isProjectModified());
    compareWindows(window, reopened);

    // Saved again from the reopened window, the file holds the same project.
    QSignalSpy savedAgain(&reopened, &MainWindow::projectSaved);
    reopened.saveProjectAs(dir.filePath("again.airmotor"));
    QVERIFY(waitFor(savedAgain, 1));
    MainWindow third;
    QSignalSpy openedThird(&third, &MainWindow::projectOpened);
    third.openProject(dir.filePath("again.airmotor"));
    QVERIFY(waitFor(openedThird, 1));
    compareWindows(window, third);

    // Opened into a window that has models already: the old ones go, in every dock.
    QSignalSpy openedAgain(&window, &MainWindow::projectOpened);
    window.openProject(path);
    QVERIFY(waitFor(openedAgain, 1));
    QCOMPARE(window.validationDock()->modelCount(), 2);
    QCOMPARE(window.controlDock()->plantCount(), third.controlDock()->plantCount());
    compareWindows(third, window);

    // New project: everything goes.
    third.newProject();
    QVERIFY(third.dataSets().empty());
    QVERIFY(third.trainingDock()->models().empty());
    QCOMPARE(third.validationDock()->modelCount(), 0);
    QVERIFY(third.anfisDock()->model() == nullptr);
    QCOMPARE(third.controlDock()->runCount(), 0);
    QVERIFY(third.projectPath().isEmpty());
  }

  // Issue 23, item 2: the data board lists every data set with its length and role; a data set
  // is shown, chosen as the test data, renamed (everywhere it is named), and its role comes back
  // with the project.
  void theDataBoardListsChoosesAndRenamesDataSets() {
    QTemporaryDir dir;
    MainWindow window;
    window.showDataSet(simulatorRecord(400), QStringLiteral("run1.csv"));
    window.showDataSet(simulatorRecord(300), QStringLiteral("run2.csv"));
    DataBoard* board = window.dataBoard();
    QCOMPARE(board->rowCount(), 2);
    QCOMPARE(board->nameAt(0), QStringLiteral("run1.csv"));
    QCOMPARE(board->roleAt(1), QStringLiteral("estimation"));  // the last one shown
    QCOMPARE(board->table()->item(0, 2)->text(), QStringLiteral("400"));
    QCOMPARE(board->table()->item(1, 4)->text(), QStringLiteral("16.5"));  // 300 x 0.055 s
    // run1 estimates, run2 tests: the Training dock trains on all of run1, tests on run2.
    board->chooseRole(0, QStringLiteral("estimation"));
    QCOMPARE(window.currentDataName(), QStringLiteral("run1.csv"));
    QCOMPARE(window.trainingDock()->dataName(), QStringLiteral("run1.csv"));
    board->chooseRole(1, QStringLiteral("test"));
    QCOMPARE(window.trainingDock()->testDataName(), QStringLiteral("run2.csv"));
    Result<RecordSplit> parts = window.trainingDock()->dataParts();
    QVERIFY(parts);
    QCOMPARE(parts->estimation.samples(), Eigen::Index(400));
    QCOMPARE(parts->test.samples(), Eigen::Index(300));
    QCOMPARE(board->roleAt(0), QStringLiteral("estimation"));
    QCOMPARE(board->roleAt(1), QStringLiteral("test"));
    // A rename reaches the docks and the role; a clash is refused and the old name comes back.
    board->editName(1, QStringLiteral("second run"));
    QCOMPARE(window.dataSets()[1].name, std::string("second run"));
    QCOMPARE(window.trainingDock()->testDataName(), QStringLiteral("second run"));
    QCOMPARE(board->nameAt(1), QStringLiteral("second run"));
    board->editName(0, QStringLiteral("second run"));
    QCOMPARE(window.dataSets()[0].name, std::string("run1.csv"));
    QCOMPARE(board->table()->item(0, 0)->text(), QStringLiteral("run1.csv"));
    board->editName(0, QStringLiteral("first run"));
    QCOMPARE(window.currentDataName(), QStringLiteral("first run"));
    QCOMPARE(window.trainingDock()->dataName(), QStringLiteral("first run"));
    // Saved and reopened: the names and the roles.
    const QString path = dir.filePath("board.airmotor");
    QVERIFY(saveAndWait(window, path));
    MainWindow reopened;
    QVERIFY(openAndWait(reopened, path));
    QCOMPARE(reopened.dataBoard()->rowCount(), 2);
    QCOMPARE(reopened.currentDataName(), QStringLiteral("first run"));
    QCOMPARE(reopened.trainingDock()->testDataName(), QStringLiteral("second run"));
    QCOMPARE(reopened.dataBoard()->roleAt(1), QStringLiteral("test"));
    // Choosing the test data set to estimate takes its test role away (one role each).
    reopened.dataBoard()->chooseRole(1, QStringLiteral("estimation"));
    QCOMPARE(reopened.currentDataName(), QStringLiteral("second run"));
    QVERIFY(reopened.trainingDock()->testDataName().isEmpty());
    QVERIFY(!reopened.trainingDock()->hasSeparateTest());
  }

  // Issue 22, item 2: more data sets estimate with the one on display, each from its own initial
  // conditions, as `airmotor train --data A --data B` does: the dock's parts are the engine's
  // split of the records laid end to end, its ARX is the least-squares fit on them, a data set
  // of another sample time is refused with the reason, and the group comes back with the project.
  void anEstimationGroupTrainsOnSeveralDataSets() {
    QTemporaryDir dir;
    MainWindow window;
    const TimeSeries run1 = simulatorRecord(400), run2 = simulatorRecord(300);
    window.showDataSet(run2, QStringLiteral("run2.csv"));
    window.showDataSet(run1, QStringLiteral("run1.csv"));  // on display
    const TimeSeries other = TimeSeries::create(0.1, run1.inputs(), run1.outputs()).value();
    window.showDataSet(other, QStringLiteral("slow.csv"));
    QVERIFY(window.showDataSetNamed(QStringLiteral("run1.csv")));
    DataBoard* board = window.dataBoard();
    TrainingDock* training = window.trainingDock();
    board->chooseRole(0, QStringLiteral("more"));  // run2
    QCOMPARE(training->moreDataNames(), QStringList{QStringLiteral("run2.csv")});
    QCOMPARE(board->roleAt(0), QStringLiteral("more"));
    QCOMPARE(board->roleAt(1), QStringLiteral("estimation"));
    // Another sample time is refused, the reason named, the role box back to none.
    board->chooseRole(2, QStringLiteral("more"));
    QCOMPARE(training->moreDataNames(), QStringList{QStringLiteral("run2.csv")});
    QCOMPARE(board->roleAt(2), QString());
    QVERIFY2(training->statusText().contains(QLatin1String("sample time")),
             qPrintable(training->statusText()));

    training->setSplit(0.8);
    const RecordSet both =
        RecordSet::create({Record{run1, "run1.csv"}, Record{run2, "run2.csv"}}).value();
    const RecordSplit expected = splitByFraction(both, 0.8).value();
    Result<RecordSplit> parts = training->dataParts();
    QVERIFY(parts);
    QCOMPARE(parts->estimation.size(), std::size_t(2));  // run1 whole, the first 160 of run2
    QCOMPARE(parts->estimation.samples(), Eigen::Index(560));
    QCOMPARE(parts->test.samples(), Eigen::Index(140));
    QCOMPARE(parts->estimation[1].data.size(), expected.estimation[1].data.size());

    FitOptions o = training->options();
    o.model = ModelKind::Arx;
    o.structure = {2, 2, 1, 1};
    training->setOptions(o);
    QSignalSpy trained(training, &TrainingDock::trainingFinished);
    QVERIFY2(training->train(), qPrintable(training->statusText()));
    QVERIFY(waitFor(trained, 1));
    QVERIFY(trained.last()[0].toBool());
    const ArxModel truth = ArxModel::fit(o.structure, expected.estimation).value();
    const Model& model = *training->models().back().model;
    QCOMPARE(model.type(), std::string("arx"));
    QVERIFY(sameBits(model.parameters(), truth.parameters()));
    // Not the joined record's fit: the rows straddling the join are left out.
    const TimeSeries joined = splitByFraction(both.joined(), 0.8).value().estimation;
    QVERIFY(!sameBits(model.parameters(),
                      ArxModel::fit(o.structure, RecordSet(joined)).value().parameters()));
    QCOMPARE(training->models().back().data.records.size(), std::size_t(2));
    QCOMPARE(training->models().back().testMse,
             predictionMse(expected.test, predictRecordsOsa(truth, expected.test), 2));

    // Saved and reopened, the group comes back; a data set chosen to test leaves it.
    const QString path = dir.filePath("group.airmotor");
    QVERIFY(saveAndWait(window, path));
    MainWindow reopened;
    QVERIFY(openAndWait(reopened, path));
    QCOMPARE(reopened.trainingDock()->moreDataNames(), QStringList{QStringLiteral("run2.csv")});
    QCOMPARE(reopened.dataBoard()->roleAt(0), QStringLiteral("more"));
    reopened.dataBoard()->chooseRole(0, QStringLiteral("test"));
    QVERIFY(reopened.trainingDock()->moreDataNames().isEmpty());
    QCOMPARE(reopened.trainingDock()->testDataName(), QStringLiteral("run2.csv"));
    // Shown, a member of the group leaves it too: it is the data set on display now.
    reopened.dataBoard()->chooseRole(0, QStringLiteral("more"));
    QCOMPARE(reopened.trainingDock()->moreDataNames(), QStringList{QStringLiteral("run2.csv")});
    QVERIFY(reopened.trainingDock()->testDataName().isEmpty());
    QVERIFY(reopened.showDataSetNamed(QStringLiteral("run2.csv")));
    QVERIFY(reopened.trainingDock()->moreDataNames().isEmpty());
  }

  // Issue 22, item 3, in the workbench: a data set of two outputs (two decoupled first-order
  // plants, no noise) trains a model of several outputs; the Validation dock validates it as one
  // outcome per output, each free run fitting its own known plant; it saves into the project and
  // comes back, members, training and validation; the report has a row per output.
  void aDataSetOfTwoOutputsTrainsValidatesAndReports() {
    QTemporaryDir dir;
    MainWindow window;
    window.show();
    const int n = 600;
    Random random(7);
    Eigen::VectorXd u(n), y1 = Eigen::VectorXd::Zero(n), y2 = Eigen::VectorXd::Zero(n);
    for (int k = 0; k < n; ++k)
      u[k] = k % 15 == 0 || k == 0 ? random.uniform(-1.0, 1.0) : u[k - 1];
    for (int k = 1; k < n; ++k) {
      y1[k] = 0.8 * y1[k - 1] + 0.3 * u[k - 1];
      y2[k] = 0.5 * y2[k - 1] - 0.7 * u[k - 1];
    }
    const TimeSeries data =
        TimeSeries::create(0.05, {{"u", "V", u}}, {{"speed", "rpm", y1}, {"pressure", "bar", y2}})
            .value();
    window.showDataSet(data, QStringLiteral("two.csv"));
    TrainingDock* training = window.trainingDock();
    FitOptions o = training->options();
    o.model = ModelKind::Arx;
    o.structure = {1, 1, 1, 1};
    training->setOptions(o);
    training->setSplit(0.5);
    QSignalSpy trained(training, &TrainingDock::trainingFinished);
    QVERIFY2(training->train(), qPrintable(training->statusText()));
    QVERIFY(waitFor(trained, 1));
    QVERIFY2(trained.last()[0].toBool(), qPrintable(training->statusText()));
    const TrainingDock::TrainedModel& m = training->models().back();
    QVERIFY(m.mimo && !m.model);
    QCOMPARE(m.mimo->outputCount(), 2);
    QCOMPARE(m.mimo->member(1).type(), std::string("arx"));
    QCOMPARE(m.memberTraining.size(), std::size_t(2));
    QCOMPARE(m.memberTestMse.size(), std::size_t(2));
    for (double mse : m.memberTestMse)
      QVERIFY2(mse >= 0 && mse < 1e-20, qPrintable(QString::number(mse)));
    // Not offered to the Control dock, which takes one output.
    QVERIFY(!window.controlDock()->setModelCoverage(m.name, TrainingCoverage{}));

    ValidationDock* validation = window.validationDock();
    QCOMPARE(validation->modelNames(), QStringList{m.name});
    QSignalSpy validated(validation, &ValidationDock::validationFinished);
    QVERIFY(validation->validate());
    QVERIFY(waitFor(validated, 1));
    QVERIFY2(validated.last()[0].toBool(), qPrintable(validation->statusText()));
    QCOMPARE(validation->validatedModels(),
             (QStringList{m.name + ": speed", m.name + ": pressure"}));
    QCOMPARE(validation->table()->rowCount(), 8);
    for (int i = 0; i < 2; ++i) {
      const QJsonObject json = validation->validationJson(i);
      const double fit = json["sets"]["test"]["mpo"]["fit_percent"].toDouble();
      QVERIFY2(fit > 99.999, qPrintable(QString::number(fit)));
    }
    // Both measured outputs drawn, each once, with the two models' predictions.
    QCOMPARE(validation->mpoPlot()->customPlot()->graphCount(), 4);

    const QString path = dir.filePath("two.airmotor");
    QVERIFY(saveAndWait(window, path));
    MainWindow reopened;
    QVERIFY(openAndWait(reopened, path));
    const TrainingDock::TrainedModel& back = reopened.trainingDock()->models().back();
    QVERIFY(back.mimo);
    QCOMPARE(back.name, m.name);
    for (int i = 0; i < 2; ++i) {
      QVERIFY(sameBits(back.mimo->member(i).parameters(), m.mimo->member(i).parameters()));
      QCOMPARE(back.memberTraining[std::size_t(i)].reason, m.memberTraining[std::size_t(i)].reason);
      QCOMPARE(back.memberTestMse[std::size_t(i)], m.memberTestMse[std::size_t(i)]);
    }
    QTRY_COMPARE_WITH_TIMEOUT(reopened.validationDock()->validatedModels(),
                              validation->validatedModels(), 30000);

    // The report: a row per output in the models' table and in the validation's.
    QSignalSpy exported(&window, &MainWindow::reportExported);
    window.exportReport(dir.filePath("two.pdf"));
    QVERIFY(waitFor(exported, 1));
    QFile html(dir.filePath("two.html"));
    QVERIFY(html.open(QIODevice::ReadOnly));
    const QString page = QString::fromUtf8(html.readAll());
    for (const char* output : {"speed", "pressure"})
      QVERIFY2(page.count(m.name + ": " + output) >= 2, output);
  }

  // Issue 24: the study exercise done in the workbench from start to full points. File > Open
  // exercise for student "anna" (her plant derived from the secret); a PRBS recorded on her motor
  // in the Acquisition dock, an MLP trained in the Training dock, a PI run on her motor in the
  // Control dock; each task's Check in the Exercise dock passes; saved as anna.airmotor and
  // reopened, the exercise and its attempts come back; `airmotor lab grade` gives the same 12
  // points without a flag.
  void theStudyExerciseIsDoneInTheWorkbench() {
    QTemporaryDir dir;
    const QString exercisePath =
        QStringLiteral(AIRMOTOR_SOURCE_DIR "/resources/exercises/study.json");
    MainWindow window;
    window.show();
    ExerciseDock* exercise = window.exerciseDock();
    QVERIFY(!exercise->hasExercise());
    QString problem;
    QVERIFY2(window.openExercise(exercisePath, "anna", &problem), qPrintable(problem));
    QVERIFY(exercise->hasExercise());
    QCOMPARE(exercise->table()->rowCount(), 4);
    const Exercise e = readExercise(exercisePath).value();
    const ExerciseStudent anna = deriveStudent(e, "anna").value();
    QCOMPARE(exercise->student()->testSeed, anna.testSeed);
    // Nothing done yet: the record task fails, with the reason.
    QSignalSpy checked(exercise, &ExerciseDock::checked);
    QVERIFY(exercise->check(0));
    QVERIFY(waitFor(checked, 1));
    QCOMPARE(checked.last()[1].toBool(), false);
    QVERIFY2(exercise->statusText().contains("no data set"), qPrintable(exercise->statusText()));

    // Record and identify: the Acquisition dock has her motor selected; an MLP on the record.
    QVERIFY(window.acquisitionDock()->plant().contains("anna"));
    ExcitationSpec prbs;
    prbs.kind = SignalKind::Prbs;
    prbs.min = -850.0;
    prbs.max = -650.0;
    prbs.clockPeriod = 5;
    FitOptions mlp;
    mlp.model = ModelKind::Mlp;
    mlp.structure = {2, 2, 1, 1};
    mlp.hidden = {10};
    mlp.seed = 3;
    recordAndTrain(window, dir.path(), prbs, mlp);
    if (QTest::currentTestFailed()) return;

    // Control: her motor in the Control dock, the exercise's (the study's) limit, clamping.
    ControlDock* control = window.controlDock();
    QVERIFY(control->plant().contains("anna"));
    control->setPaced(false);
    control->setGains(-1.0, -1.0);
    control->setSetpoint(150.0);
    control->setLimit("-716:-650");  // the study's 33 % of the travel from rest at -650
    control->setAntiWindup(AntiWindup::Clamp);
    control->setDuration(10.0);
    QSignalSpy ran(control, &ControlDock::runFinished);
    QVERIFY2(control->start(), qPrintable(control->statusText()));
    QVERIFY(waitFor(ran, 1));

    for (int task = 0; task < 4; ++task) {
      QVERIFY(exercise->check(task));
      QVERIFY(waitFor(checked, task + 2));
      QVERIFY2(checked.last()[1].toBool(), qPrintable(exercise->statusText()));
    }
    QCOMPARE(exercise->points(), 12.0);

    const QString path = dir.filePath("anna.airmotor");
    QVERIFY(saveAndWait(window, path));
    // The docs' screenshot of the done exercise opens this project (docs/user-guide.md).
    if (const QString keep = qEnvironmentVariable("AIRMOTOR_KEEP_EXERCISE_PROJECT");
        !keep.isEmpty())
      QVERIFY(QFile::copy(path, keep));
    MainWindow reopened;
    QVERIFY(openAndWait(reopened, path));
    QVERIFY(reopened.exerciseDock()->hasExercise());
    QCOMPARE(reopened.exerciseDock()->student()->id, std::string("anna"));
    QCOMPARE(QJsonDocument::fromJson(reopened.exerciseDock()->attemptsJson()).array().size(), 5);
    QVERIFY(reopened.controlDock()->plant().contains("anna") ||
            reopened.controlDock()->setPlant(QStringLiteral("Your motor (anna)")));

    const QString grades = dir.filePath("grades.csv");
    QProcess grade;
    grade.start(QStringLiteral(AIRMOTOR_CLI), {"lab", "grade", exercisePath, "--projects",
                                               dir.path(), "--out", grades, "--json"});
    QVERIFY(grade.waitForFinished(120000));
    QCOMPARE(grade.exitCode(), 0);
    const QJsonObject row =
        QJsonDocument::fromJson(grade.readAllStandardOutput()).object()["projects"][0].toObject();
    QVERIFY2(row["total"].toDouble() == 12.0 && row["flags"].toArray().isEmpty(),
             QJsonDocument(row).toJson().constData());
  }

  // Issue 24, the second example: the introduction done in the workbench to full points. The
  // dead band and the steady speed read off Tools > Static map on the student's own motor as the
  // text says (the answers typed in), random steps recorded, a first-order ARX trained. The
  // answers' truths lie where the plant puts them: the breakaway above the PCV's dead band.
  void theIntroductionExerciseIsDoneInTheWorkbench() {
    QTemporaryDir dir;
    const QString exercisePath =
        QStringLiteral(AIRMOTOR_SOURCE_DIR "/resources/exercises/introduction.json");
    MainWindow window;
    window.show();
    QString problem;
    QVERIFY2(window.openExercise(exercisePath, "ben", &problem), qPrintable(problem));
    ExerciseDock* exercise = window.exerciseDock();
    QCOMPARE(exercise->table()->rowCount(), 4);

    StaticMapDialog* map = window.staticMapDialog();
    StaticMapOptions sweep;
    sweep.from = 0.0;
    sweep.to = -1200.0;
    sweep.levels = 121;
    sweep.settle = 2.0;
    sweep.average = 0.5;
    map->setSweep(sweep);
    QSignalSpy swept(map, &StaticMapDialog::sweepFinished);
    QVERIFY2(map->run(), qPrintable(map->statusText()));
    QVERIFY(waitFor(swept, 1));
    double breakaway = -1.0, at800 = std::nan("");
    for (const StaticMapPoint& p : map->points()) {
      if (!p.rising) continue;
      if (breakaway < 0 && std::abs(p.y) > 5.0) breakaway = std::abs(p.u);
      if (std::abs(p.u + 800.0) < 1e-9) at800 = p.y;
    }
    const Exercise e = readExercise(exercisePath).value();
    const SimPreset ben = deriveStudent(e, "ben")->plant;
    // The PCV passes nothing below its dead band: the motor cannot turn there.
    const double deadband = ben.motor.pcv.deadbandVolts / ben.motor.dac.fullScaleVolts *
                            std::ldexp(1.0, ben.motor.dac.bits - 1);
    QVERIFY2(breakaway > deadband && breakaway < 1200.0,
             qPrintable(QString("%1 counts, dead band %2").arg(breakaway).arg(deadband)));
    QVERIFY(std::isfinite(at800));
    QVERIFY(exercise->setAnswer(0, breakaway));
    QVERIFY(exercise->setAnswer(1, at800));
    QVERIFY(!exercise->setAnswer(2, 1.0));  // a record task takes no answer

    ExcitationSpec steps;
    steps.kind = SignalKind::Aprbs;
    steps.min = -900.0;
    steps.max = -650.0;
    FitOptions arx;
    arx.model = ModelKind::Arx;
    arx.structure = {1, 1, 1, 1};
    recordAndTrain(window, dir.path(), steps, arx);
    if (QTest::currentTestFailed()) return;

    QSignalSpy checked(exercise, &ExerciseDock::checked);
    for (int task = 0; task < 4; ++task) {
      QVERIFY(exercise->check(task));
      QVERIFY(waitFor(checked, task + 1));
      QVERIFY2(checked.last()[1].toBool(), qPrintable(exercise->statusText()));
    }
    QCOMPARE(exercise->points(), 10.0);
    // A wrong answer fails: 30 % off the breakaway.
    QVERIFY(exercise->setAnswer(0, breakaway * 1.3));
    QVERIFY(exercise->check(0));
    QVERIFY(waitFor(checked, 5));
    QCOMPARE(checked.last()[1].toBool(), false);
    // The answers go into the project and come back.
    QVERIFY(exercise->setAnswer(0, breakaway));
    const QString path = dir.filePath("ben.airmotor");
    QVERIFY(saveAndWait(window, path));
    // The docs' screenshot of the done introduction opens this project (docs/user-guide.md).
    if (const QString keep = qEnvironmentVariable("AIRMOTOR_KEEP_INTRODUCTION_PROJECT");
        !keep.isEmpty())
      QVERIFY(QFile::copy(path, keep));
    MainWindow reopened;
    QVERIFY(openAndWait(reopened, path));
    QCOMPARE(QJsonDocument::fromJson(reopened.exerciseDock()->answersJson())
                 .object()["deadband"]
                 .toDouble(),
             breakaway);
  }

  // Issue 17, item 2: a damaged project fails to open with the offer to salvage it; salvaged, what
  // it held opens from the new file (the reader's truth test: TestProjectStore).
  void aDamagedProjectIsSalvagedIntoANewOne() {
    QTemporaryDir dir;
    const QString path = dir.filePath("lab.airmotor");
    const QString to = dir.filePath("lab (salvaged).airmotor");
    ProjectContents c;
    c.name = "lab";
    c.dataSets = {{"run1.csv", simulatorRecord(400), true},
                  {"run2.csv", simulatorRecord(300), true}};
    c.documents.push_back({"note", "n", "{}"});
    QVERIFY(saveProject(path, c).ok());
    QVERIFY(airmotor::test::destroyTablePages(path, QStringLiteral("documents")));
    MainWindow window;
    QSignalSpy failed(&window, &MainWindow::projectFailed);
    window.openProject(path);
    QVERIFY(failed.wait(20000));
    QVERIFY2(failed.last()[0].toString().contains(QLatin1String(": damaged:")),
             qPrintable(failed.last()[0].toString()));
    auto* box = window.findChild<QMessageBox*>();
    QVERIFY(box);
    const QList<QAbstractButton*> buttons = box->buttons();
    QVERIFY(std::any_of(buttons.begin(), buttons.end(), [](QAbstractButton* b) {
      return b->text() == QLatin1String("Salvage...");
    }));
    box->close();
    QSignalSpy opened(&window, &MainWindow::projectOpened);
    QVERIFY(window.salvageProjectInto(path, to));
    QVERIFY(opened.wait(20000));
    QCOMPARE(opened.last()[0].toString(), to);
    QCOMPARE(window.projectPath(), to);
    QCOMPARE(window.dataSets().size(), std::size_t(2));
    QCOMPARE(window.dataSets()[1].data.size(), Eigen::Index(300));
    QVERIFY(!window.salvageProjectInto(path, to));  // never over an existing file
  }

  // Issue 23, item 2: a validation result keeps the data set it was made on -- in the file and
  // the report, whichever data set is on display -- and comes back when that data set is chosen
  // on the board, with its numbers.
  void validationResultsKeepTheirDataSet() {
    QTemporaryDir dir;
    MainWindow window;
    window.showDataSet(simulatorRecord(600), QStringLiteral("a.csv"));
    trainMlpAndArx(window);
    ValidationDock* validation = window.validationDock();
    QSignalSpy validated(validation, &ValidationDock::validationFinished);
    QVERIFY(validation->validate());
    QVERIFY(waitFor(validated, 1));
    const QString table = validation->tableText(QLatin1Char('\t'));
    window.showDataSet(simulatorRecord(300), QStringLiteral("b.csv"));  // now on display
    QCOMPARE(validation->validatedDataName(), QStringLiteral("a.csv"));
    const QString path = dir.filePath("two.airmotor");
    QVERIFY(saveAndWait(window, path));
    MainWindow reopened;
    QVERIFY(openAndWait(reopened, path));
    QCOMPARE(reopened.currentDataName(), QStringLiteral("b.csv"));
    QCOMPARE(reopened.validationDock()->outcomeCount(), 0);  // none was made on b.csv
    QSignalSpy again(reopened.validationDock(), &ValidationDock::validationFinished);
    reopened.dataBoard()->chooseRole(0, QStringLiteral("estimation"));  // a.csv
    QVERIFY(waitFor(again, 1));
    QCOMPARE(reopened.validationDock()->validatedDataName(), QStringLiteral("a.csv"));
    QCOMPARE(reopened.validationDock()->tableText(QLatin1Char('\t')), table);
  }

  // Issue 17, item 2: while `airmotor acquire` records into a project, the workbench neither
  // opens it nor saves over it, and says who holds it; once that has finished, it does both.
  void aProjectInUseByTheCliIsNotOpenedOrSavedOver() {
    QTemporaryDir dir;
    const QString project = dir.filePath("shared.airmotor");
    QProcess cli;
    cli.start(QStringLiteral(AIRMOTOR_CLI),
              {"acquire", "--plant", "sim:low", "--signal", "prbs", "--ts", "0.055", "--duration",
               "60", "--realtime", "--out", project});
    QVERIFY(cli.waitForStarted());
    QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(project + ".lock") && QFile::exists(project), 10000);
    MainWindow window;
    QSignalSpy failed(&window, &MainWindow::projectFailed);
    window.openProject(project);
    QCOMPARE(failed.count(), 1);
    const QString message = failed.first().at(0).toString();
    QVERIFY2(message.contains(QString("process %1").arg(cli.processId())), qPrintable(message));
    QVERIFY(window.projectPath().isEmpty());
    window.showDataSet(simulatorRecord(100), QStringLiteral("mine.csv"));
    QVERIFY(!window.saveProjectAs(project));
    QCOMPARE(failed.count(), 2);
    cli.terminate();  // SIGTERM: the CLI stops after this sample, safe, and lets the lock go
    QVERIFY(cli.waitForFinished(20000));
    QVERIFY(!QFile::exists(project + ".lock"));
    window.setInterruptedRecordAnswer(true);  // the record SIGTERM cut short: kept
    QSignalSpy opened(&window, &MainWindow::projectOpened);
    window.openProject(project);
    QVERIFY(waitFor(opened, 1));
    QVERIFY(QFile::exists(project + ".lock"));  // this window's now
  }

  void validationResultsComeBack() {
    QTemporaryDir dir;
    const QString path = dir.filePath("validated.airmotor");
    MainWindow window;
    window.showDataSet(simulatorRecord(600), "sim.csv");
    trainMlpAndArx(window);
    if (QTest::currentTestFailed()) return;
    ValidationDock* validation = window.validationDock();
    validation->findChild<QSpinBox*>()->setValue(12);  // not the default number of lags
    QSignalSpy validated(validation, &ValidationDock::validationFinished);
    QVERIFY(validation->validate());
    QVERIFY(waitFor(validated, 1));
    QCOMPARE(validation->outcomeCount(), 2);
    QSignalSpy saved(&window, &MainWindow::projectSaved);
    window.saveProjectAs(path);
    QVERIFY(waitFor(saved, 1));

    MainWindow reopened;
    ValidationDock* again = reopened.validationDock();
    QSignalSpy revalidated(again, &ValidationDock::validationFinished);
    QVERIFY(openAndWait(reopened, path));
    QVERIFY(waitFor(revalidated, 1));
    QVERIFY(again->restoring());
    QCOMPARE(again->validatedLags(), 12);
    QCOMPARE(again->outcomeCount(), 2);
    for (int i = 0; i < 2; ++i) {
      QCOMPARE(again->outcomeName(i), validation->outcomeName(i));
      QCOMPARE(again->validationJson(i), validation->validationJson(i));  // every number
    }
    QCOMPARE(again->table()->rowCount(), validation->table()->rowCount());
    QVERIFY(!reopened.isProjectModified());
    QVERIFY(!reopened.centreWidget()->isAncestorOf(again->table()));  // not switched to them
    reopened.showCentre(MainWindow::Centre::Validation);              // View > Validation results
    QVERIFY(reopened.centreWidget()->isAncestorOf(again->table()));
  }

  // Issue 19: the report gives the share of a run on a model spent outside the model's training
  // data, as the Control dock measured it; a run on the simulator has none.
  void theReportSaysWhereARunLeftTheModelsData() {
    MainWindow window;
    window.showDataSet(simulatorRecord(600), "sim.csv");
    trainMlpAndArx(window);
    if (QTest::currentTestFailed()) return;
    ControlDock* control = window.controlDock();
    QVERIFY(control->setPlant(window.trainingDock()->models()[1].name));
    setStep(*control);
    QSignalSpy ran(control, &ControlDock::runFinished);
    QVERIFY2(control->start(), qPrintable(control->statusText()));
    QVERIFY(waitFor(ran, 1));
    const double share = control->runs().front().outsideTrainingShare;
    QVERIFY2(std::isfinite(share), "a model plant's run has a share");
    QTemporaryDir dir;
    const QString html = projectReport(window).html(dir.filePath("files"));
    QVERIFY2(html.contains(QStringLiteral("outside the model's training data")), qPrintable(html));
    QVERIFY(html.contains(QString::number(100.0 * share, 'f', 1) + QStringLiteral(" %")));

    QVERIFY(control->setPlant("sim:low"));
    QVERIFY2(control->start(), qPrintable(control->statusText()));
    QVERIFY(waitFor(ran, 2));
    QVERIFY(!std::isfinite(control->runs().back().outsideTrainingShare));
  }

  // File > Export report: a PDF whose pages render, with vector figures and the numbers of the
  // tables, and an HTML version whose figures exist, numbered in order, an ANFIS model's
  // membership functions among them (issue 23).
  void exportsAReport() {
    QTemporaryDir dir;
    MainWindow window;
    window.show();
    fill(window);
    TrainingDock* training = window.trainingDock();
    QSignalSpy trained(training, &TrainingDock::trainingFinished);
    FitOptions anfis;
    anfis.model = ModelKind::Anfis;
    anfis.epochs = 3;
    training->setOptions(anfis);
    QVERIFY(training->train());
    QVERIFY(waitFor(trained, 1));
    const QString anfisName = training->models().back().name;
    ValidationDock* validation = window.validationDock();
    QSignalSpy validated(validation, &ValidationDock::validationFinished);
    QVERIFY(validation->validate());
    QVERIFY(waitFor(validated, 1));
    QVERIFY(validated.first().first().toBool());
    const QString pdf = dir.filePath("lab.pdf");
    QSignalSpy exported(&window, &MainWindow::reportExported);
    window.exportReport(pdf);
    QVERIFY(waitFor(exported, 1));
    QCOMPARE(exported.first().first().toString(), pdf);

    const QString pdftotext = QStandardPaths::findExecutable("pdftotext");
    const QString pdftoppm = QStandardPaths::findExecutable("pdftoppm");
    const QString pdfimages = QStandardPaths::findExecutable("pdfimages");
    if (pdftotext.isEmpty() || pdftoppm.isEmpty() || pdfimages.isEmpty())
      AIRMOTOR_SKIP("poppler-utils is not installed");
    QProcess text;
    text.start(pdftotext, {"-layout", pdf, "-"});
    QVERIFY(text.waitForFinished(30000));
    // pdftotext gives the font's ligatures as they are ("anﬁs").
    const QString body = QString::fromUtf8(text.readAllStandardOutput())
                             .replace(QChar(0xFB01), QLatin1String("fi"))
                             .replace(QChar(0xFB02), QLatin1String("fl"));
    for (const TrainingDock::TrainedModel& m : window.trainingDock()->models())
      QVERIFY2(body.contains(m.name),
               qPrintable(m.name + "\n" + body.mid(body.indexOf("Table 2"), 1500)));
    for (const char* heading : {"Data sets", "Models", "Validation", "PI control"})
      QVERIFY2(body.contains(QLatin1String(heading)), heading);
    // A number of the validation table and one of the step metrics table, as shown.
    QVERIFY2(body.contains(validation->table()->item(0, 3)->text()),
             qPrintable(validation->table()->item(0, 3)->text() + "\n" +
                        body.mid(body.indexOf("Table 3"), 3000)));
    QVERIFY(body.contains(window.controlDock()->metricsTable()->item(0, 2)->text()));
    QVERIFY(body.contains("PASS") || body.contains("FAIL"));

    QProcess render;
    render.start(pdftoppm, {"-r", "30", "-png", pdf, dir.filePath("page")});
    QVERIFY(render.waitForFinished(60000));
    QCOMPARE(render.exitCode(), 0);
    const QStringList pages = QDir(dir.path()).entryList({"page*.png"});
    QVERIFY2(pages.size() >= 5, qPrintable(QString::number(pages.size())));
    QProcess images;
    images.start(pdfimages, {"-list", pdf});
    QVERIFY(images.waitForFinished(30000));
    // The header and its rule only: no raster images, the figures are vector drawings.
    QCOMPARE(QString::fromUtf8(images.readAllStandardOutput()).trimmed().split('\n').size(), 2);

    QFile html(dir.filePath("lab.html"));
    QVERIFY(html.open(QIODevice::ReadOnly));
    const QString page = QString::fromUtf8(html.readAll());
    QVERIFY(page.contains("<table"));
    const QRegularExpression src(QStringLiteral("src=\"([^\"]+)\""));
    int figures = 0;
    for (auto it = src.globalMatch(page); it.hasNext(); ++figures)
      QVERIFY(QFile::exists(dir.filePath(it.next().captured(1))));
    QVERIFY(figures >= 7);
    // Every figure's caption carries its number, 1, 2, 3, ... in the page's order.
    const QRegularExpression caption(QStringLiteral("<figcaption>Figure (\\d+): "));
    int expected = 1;
    for (auto it = caption.globalMatch(page); it.hasNext(); ++expected)
      QCOMPARE(it.next().captured(1).toInt(), expected);
    QCOMPARE(expected - 1, figures);
    QVERIFY2(page.contains(QStringLiteral("Membership functions of %1").arg(anfisName)),
             qPrintable(anfisName));
    QVERIFY(body.contains(QStringLiteral("Membership functions of")));
  }

  void aFileThatCannotBeReadChangesNothing_data() {
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<QString>("expected");
    QTest::newRow("not a project") << QByteArray("t,u,y\n0,1,2\n") << "lab.airmotor: ";
    QTest::newRow("newer") << QByteArray("newer")
                           << "newer than this workbench's (2); open it with a newer";
  }
  void aFileThatCannotBeReadChangesNothing() {
    QFETCH(QByteArray, content);
    QFETCH(QString, expected);
    QTemporaryDir dir;
    const QString path = dir.filePath("lab.airmotor");
    if (content == "newer") {
      ProjectContents c;
      QVERIFY(saveProject(path, c).ok());
      QSqlDatabase db = QSqlDatabase::addDatabase("QSQLITE", "tamper");
      db.setDatabaseName(path);
      QVERIFY(db.open());
      QSqlQuery(db).exec("UPDATE meta SET value = '7' WHERE key = 'schema_version'");
      db.close();
      db = QSqlDatabase();
      QSqlDatabase::removeDatabase("tamper");
    } else {
      QFile f(path);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write(content);
    }
    MainWindow window;
    window.showDataSet(simulatorRecord(200), "kept.csv");
    QSignalSpy failed(&window, &MainWindow::projectFailed);
    window.openProject(path);
    QVERIFY(waitFor(failed, 1));
    const QString message = failed.first().first().toString();
    QVERIFY2(message.contains(expected), qPrintable(message));
    QVERIFY2(message.startsWith(path), qPrintable(message));
    QCOMPARE(window.currentDataName(), QStringLiteral("kept.csv"));
    QCOMPARE(window.dataSets().size(), std::size_t(1));
    QVERIFY(window.projectPath().isEmpty());
    // The warning box is on screen; close it.
    for (QWidget* w : QApplication::topLevelWidgets())
      if (auto* box = qobject_cast<QMessageBox*>(w)) box->close();
  }

  // A record cut short (here: a recorder never closed, as after kill -9) is offered on open:
  // kept, it becomes an ordinary data set; discarded, it is gone.
  void interruptedRecordsAreOffered_data() {
    QTest::addColumn<bool>("keep");
    QTest::newRow("keep") << true;
    QTest::newRow("discard") << false;
  }
  void interruptedRecordsAreOffered() {
    QFETCH(bool, keep);
    QTemporaryDir dir;
    const QString path = dir.filePath("lab.airmotor");
    ProjectContents c;
    c.dataSets.push_back({"finished", simulatorRecord(100), true});
    QVERIFY(saveProject(path, c).ok());
    {
      auto recorder = ProjectRecorder::open(path, simulatorRecord(100).slice(0, 0), "cut", 0.0);
      QVERIFY(recorder.ok());
      for (int k = 0; k < 30; ++k) {
        const double row[] = {-800.0, double(k)};
        QVERIFY((*recorder)->append(k * 0.055, row).ok());
      }
    }
    MainWindow window;
    window.setInterruptedRecordAnswer(keep);
    QSignalSpy opened(&window, &MainWindow::projectOpened);
    window.openProject(path);
    QVERIFY(waitFor(opened, 1));
    QCOMPARE(window.dataSets().size(), std::size_t(keep ? 2 : 1));
    if (keep) {
      QCOMPARE(window.dataSets()[1].name, std::string("cut"));
      QCOMPARE(window.dataSets()[1].data.size(), Eigen::Index(30));
      QVERIFY(window.dataSets()[1].complete);
    }
    QVERIFY(window.isProjectModified());  // the answer is saved with the project
  }

  // With a project file, an acquisition records into it as it runs: the data set is in the
  // file before the project is saved again.
  void acquisitionsRecordIntoTheProjectFile() {
    QTemporaryDir dir;
    const QString path = dir.filePath("lab.airmotor");
    MainWindow window;
    QSignalSpy saved(&window, &MainWindow::projectSaved);
    window.saveProjectAs(path);
    QVERIFY(waitFor(saved, 1));
    AcquisitionDock* acquisition = window.acquisitionDock();
    acquisition->setPlant("sim:low");
    acquisition->setTiming(0.055, 11.0, false);
    QSignalSpy finished(acquisition, &AcquisitionDock::recordFinished);
    QVERIFY2(acquisition->start(), qPrintable(acquisition->statusText()));
    QVERIFY(waitFor(finished, 1));
    Result<ProjectContents> file = readProject(path);
    QVERIFY2(file.ok(), file.ok() ? "" : file.message().c_str());
    QCOMPARE(file->dataSets.size(), std::size_t(1));
    QVERIFY(file->dataSets[0].complete);
    QCOMPARE(QString::fromStdString(file->dataSets[0].name), acquisition->recordName());
    QCOMPARE(file->dataSets[0].data.size(), Eigen::Index(200));
    QCOMPARE(window.currentDataName(), acquisition->recordName());
    QVERIFY(sameBits(window.data().y(), file->dataSets[0].data.y()));
  }

  // With a project file, a control run streams into it as it runs (a control run of the
  // project, its samples bit for bit the run's), a save waits until it has ended, and a run
  // the workbench never saw end reads back as failed with the samples it had.
  void controlRunsRecordIntoTheProjectFile() {
    QTemporaryDir dir;
    const QString path = dir.filePath("lab.airmotor");
    MainWindow window;
    QSignalSpy saved(&window, &MainWindow::projectSaved);
    window.saveProjectAs(path);
    QVERIFY(waitFor(saved, 1));
    ControlDock* control = window.controlDock();
    QVERIFY(control->setPlant("sim:low"));
    setStep(*control);
    QSignalSpy ran(control, &ControlDock::runFinished);
    QVERIFY2(control->start(), qPrintable(control->statusText()));
    QVERIFY(waitFor(ran, 1));
    QCOMPARE(control->runCount(), 1);
    const ControlDock::RunRecord& run = control->runs()[0];
    QVERIFY(run.recordPath.startsWith(path));

    Result<ProjectContents> file = readProject(path);
    QVERIFY2(file.ok(), file.ok() ? "" : file.message().c_str());
    QCOMPARE(file->controlRuns.size(), std::size_t(1));
    const ProjectSeries& streamed = file->controlRuns[0];
    QVERIFY(streamed.complete);
    QCOMPARE(streamed.name, std::string("run 1"));
    QCOMPARE(streamed.data.size(), run.result.y.size());
    QVERIFY(sameBits(streamed.data.find("r")->values, run.result.r));
    QVERIFY(sameBits(streamed.data.find("y")->values, run.result.y));
    QVERIFY(sameBits(streamed.data.find("u")->values, run.result.u));
    QVERIFY(sameBits(streamed.data.find("u_unsat")->values, run.result.uUnsat));
    QCOMPARE(streamed.data.metadata().at("kp"), std::string("-1.5"));

    // Never saved with its end: a second window reads the run from its samples.
    {
      MainWindow reader;
      QSignalSpy opened(&reader, &MainWindow::projectOpened);
      reader.openProject(path);
      QVERIFY(waitFor(opened, 1));
      QCOMPARE(reader.controlDock()->runCount(), 1);
      const ControlDock::RunRecord& back = reader.controlDock()->runs()[0];
      QCOMPARE(back.kp, -1.5);
      QCOMPARE(back.ki, -8.0);
      QVERIFY(back.result.loop.end == LoopEnd::Completed);
      QCOMPARE(back.result.metrics.overshootPercent, run.result.metrics.overshootPercent);
      QCOMPARE(back.result.metrics.iae, run.result.metrics.iae);
    }

    // A save while a run records into the file is refused (it would rename a new file over it).
    control->setPaced(true);
    control->setDuration(30.0);
    QSignalSpy failed(&window, &MainWindow::projectFailed);
    QVERIFY2(control->start(), qPrintable(control->statusText()));
    window.saveProjectAs(path);
    QCOMPARE(failed.count(), 1);
    QVERIFY2(failed[0][0].toString().contains("control run is recording"),
             qPrintable(failed[0][0].toString()));
    control->stop();
    QVERIFY(waitFor(ran, 2));

    // A run cut short by a crash: rows committed, never closed.
    {
      Result<TimeSeries> layout = TimeSeries::create(
          0.055, {{"r", "rpm", {}}, {"u", "counts", {}}, {"u_unsat", "counts", {}}},
          {{"y", "rpm", {}}});
      QVERIFY(layout.ok());
      auto recorder = openRecordWriter(path, layout->withMetadata("kp", "-2"), "run 3", 0.1,
                                       RecordKind::ControlRun);
      QVERIFY2(recorder.ok(), recorder.ok() ? "" : recorder.message().c_str());
      for (int k = 0; k < 20; ++k) {
        const double row[] = {200.0, -700.0, -700.0, 10.0 * k};
        QVERIFY((*recorder)->append(0.055 * k, row).ok());
      }
      QVERIFY((*recorder)->closeInterrupted().ok());
    }
    MainWindow reader;
    QSignalSpy opened(&reader, &MainWindow::projectOpened);
    reader.openProject(path);
    QVERIFY(waitFor(opened, 1));
    // The stopped run is kept when it recorded a sample (it may not have, stopped at once).
    QCOMPARE(reader.controlDock()->runCount(), control->runCount() + 1);
    const ControlDock::RunRecord& cut = reader.controlDock()->runs().back();
    QCOMPARE(cut.kp, -2.0);
    QCOMPARE(cut.result.y.size(), Eigen::Index(20));
    QVERIFY(cut.result.loop.end == LoopEnd::Failed);
    QVERIFY2(QString::fromStdString(cut.result.loop.message).contains("interrupted"),
             cut.result.loop.message.c_str());
  }

  // An untitled project's acquisition goes to a CSV file from its first sample on. Until a save
  // or an autosave holds it, it is listed, and after a crash the next start offers it.
  void unsavedRecordsAreOfferedAfterACrash() {
    QTemporaryDir dir;
    QString path;
    Eigen::VectorXd y;
    {
      MainWindow window;
      path = recordOnce(window, dir.path());
      QVERIFY(!path.isEmpty());
      QCOMPARE(MainWindow::unsavedRecords(), QStringList{path});
      y = window.data().y();
    }  // gone without closing, as in a crash: nothing was autosaved
    QVERIFY(!QFile::exists(MainWindow::autosavePath()));
    MainWindow window;
    window.show();
    QSignalSpy loaded(&window, &MainWindow::dataLoaded);
    answerNextQuestion(QMessageBox::Yes);
    QVERIFY(!window.offerRecovery());  // no autosave to restore, but the record
    QVERIFY(waitFor(loaded, 1));
    QCOMPARE(loaded[0][0].toString(), path);
    QCOMPARE(window.currentDataName(), QFileInfo(path).fileName());
    QVERIFY(sameBits(window.data().y(), y));
    QVERIFY(window.isProjectModified());
    // Still listed until the autosave holds it.
    QCOMPARE(MainWindow::unsavedRecords(), QStringList{path});
    window.autosave();
    QTRY_VERIFY_WITH_TIMEOUT(MainWindow::unsavedRecords().isEmpty(), 30000);
    QVERIFY(QFile::exists(MainWindow::autosavePath()));
  }

  // A save holds the record; a declined offer, New and a clean close forget it.
  void savedOrDiscardedRecordsAreNotOffered() {
    QTemporaryDir dir;
    MainWindow window;
    window.show();
    QVERIFY(!recordOnce(window, dir.path()).isEmpty());
    QSignalSpy saved(&window, &MainWindow::projectSaved);
    window.saveProjectAs(dir.filePath("lab.airmotor"));
    QVERIFY(waitFor(saved, 1));
    QVERIFY(MainWindow::unsavedRecords().isEmpty());
    QCOMPARE(recordOnce(window, dir.path()), dir.filePath("lab.airmotor"));  // not to CSV
    QVERIFY(MainWindow::unsavedRecords().isEmpty());

    window.newProject();
    QVERIFY(!recordOnce(window, dir.path()).isEmpty());
    QCOMPARE(MainWindow::unsavedRecords().size(), qsizetype(1));
    window.newProject();  // discards the untitled project, and with it the record's offer
    QVERIFY(MainWindow::unsavedRecords().isEmpty());

    QVERIFY(!recordOnce(window, dir.path()).isEmpty());
    answerNextQuestion(QMessageBox::No);
    QVERIFY(!window.offerRecovery());
    QVERIFY(MainWindow::unsavedRecords().isEmpty());

    QVERIFY(!recordOnce(window, dir.path()).isEmpty());
    window.closeKeepingUnsavedWork();  // as on a SIGTERM: the autosave keeps the record
    QVERIFY(QFile::exists(MainWindow::autosavePath()));
    QVERIFY(MainWindow::unsavedRecords().isEmpty());
  }

  // Closing with unsaved changes where no one can answer (a signal, a shutdown) keeps them in
  // the autosave, offered at the next start.
  void unsavedWorkIsOfferedAtTheNextStart() {
    QTemporaryDir dir;
    {
      MainWindow window;
      window.show();
      window.showDataSet(simulatorRecord(300), "unsaved.csv");
      window.closeKeepingUnsavedWork();
    }
    QVERIFY(QFile::exists(MainWindow::autosavePath()));
    MainWindow window;
    window.show();
    QSignalSpy opened(&window, &MainWindow::projectOpened);
    answerNextQuestion(QMessageBox::Yes);
    QVERIFY(window.offerRecovery());
    QVERIFY(waitFor(opened, 1));
    QCOMPARE(window.currentDataName(), QStringLiteral("unsaved.csv"));
    QCOMPARE(window.data().size(), Eigen::Index(300));
    QVERIFY(window.isProjectModified());
    QVERIFY(window.projectPath().isEmpty());  // it was untitled
    // Nothing unsaved at a clean close: no autosave is left.
    window.newProject();
    window.close();
    QVERIFY(!QFile::exists(MainWindow::autosavePath()));
  }

  // Issue 23: the Acquisition and Training docks' settings are kept in the project, as the
  // Control dock's were, and come back as they were saved.
  void everyDocksSettingsComeBack() {
    QTemporaryDir dir;
    const QString path = dir.filePath("settings.airmotor");
    QJsonObject acquisition, training;
    {
      MainWindow window;
      window.showDataSet(simulatorRecord(300), "a.csv");
      AcquisitionDock* a = window.acquisitionDock();
      a->setPlant("sim:medium");
      a->setTiming(0.02, 33.0, true);
      a->setSeed(7);
      ExcitationSpec e = a->excitationDesigner()->spec();
      e.kind = SignalKind::Aprbs;
      e.min = -800.0;
      e.max = -700.0;
      e.holdMin = 0.5;
      e.holdMax = 2.5;
      e.seed = 11;
      a->excitationDesigner()->setSpec(e);
      TrainingDock* t = window.trainingDock();
      FitOptions o = t->options();
      o.model = ModelKind::Elman;
      o.structure.ny = 3;
      o.structure.nu = 1;
      o.hidden = {9};
      o.epochs = 77;
      o.seed = 5;
      o.holdout = 0.3;
      t->setOptions(o);
      t->setSplit(0.6);
      acquisition = a->settingsJson();
      training = t->settingsJson();
      QCOMPARE(acquisition["plant"].toString(), QStringLiteral("sim:medium"));
      QCOMPARE(training["model"].toString(), QStringLiteral("elman"));
      QSignalSpy saved(&window, &MainWindow::projectSaved);
      QVERIFY(window.saveProjectAs(path));
      QVERIFY(waitFor(saved, 1));
    }
    MainWindow reopened;
    QCOMPARE(reopened.trainingDock()->settingsJson()["model"].toString(), QStringLiteral("mlp"));
    QVERIFY(openAndWait(reopened, path));
    QCOMPARE(reopened.acquisitionDock()->settingsJson(), acquisition);
    QCOMPARE(reopened.trainingDock()->settingsJson(), training);
  }

  // Issue 23: closing, or a new project, with unsaved changes asks Save, Discard or Cancel.
  void unsavedChangesAreAskedAbout() {
    QTemporaryDir dir;
    const QString path = dir.filePath("lab.airmotor");
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.showDataSet(simulatorRecord(300), "first.csv");
    QVERIFY(window.isProjectModified());

    answerNextQuestion(QMessageBox::Cancel);
    QVERIFY(!window.close());
    QVERIFY(window.isVisible());
    QVERIFY(window.isProjectModified());

    QSignalSpy saved(&window, &MainWindow::projectSaved);  // this save and the one on close
    QVERIFY(window.saveProjectAs(path));
    QVERIFY(waitFor(saved, 1));
    window.showDataSet(simulatorRecord(200), "second.csv");
    QVERIFY(window.isProjectModified());
    answerNextQuestion(QMessageBox::Save);  // saves into lab.airmotor, then closes
    QVERIFY(!window.close());
    QVERIFY(waitFor(saved, 2));
    QTRY_VERIFY(!window.isVisible());
    QVERIFY(!window.isProjectModified());
    QVERIFY(!QFile::exists(MainWindow::autosavePath()));
    {
      MainWindow reopened;
      QSignalSpy opened(&reopened, &MainWindow::projectOpened);
      reopened.openProject(path);
      QVERIFY(waitFor(opened, 1));
      QCOMPARE(reopened.currentDataName(), QStringLiteral("second.csv"));

      reopened.show();
      reopened.showDataSet(simulatorRecord(100), "third.csv");
      reopened.autosave();
      QTRY_VERIFY(QFile::exists(MainWindow::autosavePath()));
      answerNextQuestion(QMessageBox::Discard);
      QVERIFY(!reopened.close());
      QTRY_VERIFY(!reopened.isVisible());
      QVERIFY(!QFile::exists(MainWindow::autosavePath()));  // discarded, not kept
    }
  }
};

QTEST_MAIN(TestProject)
#include "test_project.moc"
