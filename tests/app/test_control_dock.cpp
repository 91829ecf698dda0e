// The Control dock runs PI loops off the GUI thread, keeps and overlays the runs with their
// step metrics, applies gain changes to a running loop and stops a paced run promptly with the
// plant left safe (issue 7).
#include <qcustomplot.h>
#include <QComboBox>
#include <QElapsedTimer>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QSignalSpy>
#include <QStackedWidget>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <atomic>
#include <cmath>

#include "control/closed_loop.h"
#include "control/step_metrics.h"
#include "control/tuning.h"
#include "docks/control_dock.h"
#include "docks/control_tuning_panel.h"
#include "docks/training_dock.h"
#include "io/csv.h"
#include "io/plant_spec.h"
#include "plant/actuator.h"
#include "plot/step_response_plot.h"
#include "simulator_record.h"
#include "test_plants.h"
#include "train/fit.h"
#include "workbench/main_window.h"

using namespace airmotor;

namespace {

// A run as written to disk: the columns t,r,y,u,u_unsat (read independently of the dock).
struct Recorded {
  double ts = 0.0;
  Eigen::VectorXd r, y, u, uUnsat;
};

Recorded readRun(const QString& path) {
  CsvReadOptions o;
  o.inputColumns = {"r"};
  o.outputColumns = {"y", "u", "u_unsat"};
  Result<TimeSeries> s = readCsv(path, o);
  if (!s) qFatal("%s", s.message().c_str());
  return {s->ts(), s->u(0), s->y(0), s->y(1), s->y(2)};
}

int column(const QTableWidget* table, const QString& prefix) {
  for (int c = 0; c < table->columnCount(); ++c)
    if (table->horizontalHeaderItem(c)->text().startsWith(prefix)) return c;
  return -1;
}

// Counts makeSafe() calls and steps after the first of them, across the plants it makes.
struct SafetyLog {
  std::atomic<int> safeCalls{0};
  std::atomic<int> stepsAfterSafe{0};
  std::atomic<int> steps{0};
};

class LoggingPlant : public test::FirstOrderPlant {
 public:
  explicit LoggingPlant(std::shared_ptr<SafetyLog> log) : log_(std::move(log)) {}
  double step(double u) override {
    ++log_->steps;
    if (log_->safeCalls > 0) ++log_->stepsAfterSafe;
    return FirstOrderPlant::step(u);
  }
  SafeStop makeSafe() override {
    ++log_->safeCalls;
    return {};
  }

 private:
  std::shared_ptr<SafetyLog> log_;
};

ControlDock::PlantFactory firstOrder(std::shared_ptr<SafetyLog> log, double ts,
                                     bool throwing = false) {
  return [log, ts, throwing](std::uint64_t) -> Result<std::unique_ptr<Plant>> {
    auto p = std::make_unique<LoggingPlant>(log);
    (void)p->setTs(ts);
    p->throwAtStep = throwing;
    return std::unique_ptr<Plant>(std::move(p));
  };
}

// An ARX model of `data` (the identified model the tests run as a plant); null when it fails.
std::shared_ptr<const Model> arxOf(const TimeSeries& data) {
  FitOptions o;
  o.model = ModelKind::Arx;
  o.structure.inputs = 1;
  Result<FitResult> fit = fitModel(data, nullptr, o);
  if (!fit) return nullptr;
  return std::shared_ptr<const Model>(std::move(fit->model));
}

// What the Training dock records of a record without actuator metadata: ts and units.
ModelData recordData(double ts) {
  ModelData d;
  d.ts = ts;
  d.inputUnit = "counts";
  d.outputUnit = "rev/min";
  return d;
}

bool waitForRun(QSignalSpy& finished, int count, int ms = 30000) {
  QElapsedTimer timer;
  timer.start();
  while (finished.count() < count && timer.elapsed() < ms)
    finished.wait(std::max<int>(1, ms - int(timer.elapsed())));
  return finished.count() >= count;
}

}  // namespace

class TestControlDock : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName("AirMotorWorkbenchTest");
    QCoreApplication::setApplicationName("test_control_dock");
  }

  // The study's comparison (Fig. 17-18) on the simulator's low-speed preset, as fast as it
  // computes: a limited step without anti-windup, then with clamping.
  void runsWithAndWithoutAntiWindupAndOverlaysThem() {
    QTemporaryDir dir;
    ControlDock dock;
    dock.resize(1200, 900);
    dock.show();
    dock.setRunFolder(dir.path());
    QVERIFY(dock.setPlant("sim:low"));
    QVERIFY(dock.pacedBox()->isChecked());  // the simulator stands in for the rig
    dock.setPaced(false);
    dock.setGains(-1.5, -8.0);
    dock.setSetpoint(200.0);
    dock.setLimit("780");
    dock.setDuration(20.0);
    dock.setAntiWindup(AntiWindup::None);
    QSignalSpy finished(&dock, &ControlDock::runFinished);
    QVERIFY2(dock.start(), qPrintable(dock.statusText()));
    QVERIFY(dock.isRunning());
    QVERIFY(!dock.start());  // one run at a time
    QVERIFY(waitForRun(finished, 1));
    QCOMPARE(finished.at(0).at(0).toInt(), 0);
    dock.setAntiWindup(AntiWindup::Clamp);
    QVERIFY2(dock.start(), qPrintable(dock.statusText()));
    QVERIFY(waitForRun(finished, 2));
    QCOMPARE(finished.at(1).at(0).toInt(), 1);
    QVERIFY(!dock.isRunning());
    QCOMPARE(dock.runCount(), 2);

    // The limit the dock must have applied, worked out here from the plant itself.
    std::unique_ptr<Plant> plant = std::move(openPlant("sim:low")).value();
    const InputRange limits = parseLimit("780", plant->input(), plant->safeInput()).value();
    QCOMPARE(limits.min, -780.0);
    QCOMPARE(limits.max, 780.0);

    StepResponsePlot* plot = dock.plot();
    QCOMPARE(plot->runCount(), 2);
    QCOMPARE(plot->graphCount(), 12);  // y, r, u, u_unsat and two limit lines per run
    QTableWidget* table = dock.metricsTable();
    QCOMPARE(table->rowCount(), 2);
    const int overshootColumn = column(table, "Overshoot (%)");
    QVERIFY(overshootColumn >= 0);
    QVERIFY(column(table, "ITAE (rev/min·s²)") >= 0);
    QVERIFY(column(table, "max |u| (counts)") >= 0);
    StepMetrics metrics[2];
    for (int i = 0; i < 2; ++i) {
      const ControlDock::RunRecord& run = dock.runs()[std::size_t(i)];
      const Recorded rec = readRun(run.recordPath);
      const auto n = int(rec.y.size());
      QCOMPARE(n, int(std::llround(20.0 / 0.055)));
      // Every sample is plotted.
      QCOMPARE(plot->pointCount(i), n);
      for (QCPGraph* g : {plot->outputGraph(i), plot->setpointGraph(i), plot->controlGraph(i),
                          plot->unlimitedGraph(i)})
        QCOMPARE(g->dataCount(), n);
      for (int k = 0; k < n; ++k) {
        QCOMPARE(plot->outputGraph(i)->data()->at(k)->value, rec.y[k]);
        // Every plotted u lies within the limits.
        const double u = plot->controlGraph(i)->data()->at(k)->value;
        QVERIFY2(u >= limits.min && u <= limits.max, qPrintable(QString::number(u)));
      }
      QCOMPARE(plot->lowerLimitGraph(i)->data()->at(0)->value, limits.min);
      QCOMPARE(plot->upperLimitGraph(i)->data()->at(0)->value, limits.max);
      // The table's overshoot is what stepMetrics gives for the recorded data.
      metrics[i] = stepMetrics(rec.r, rec.y, rec.u, rec.uUnsat, rec.ts);
      const double shown = table->item(i, overshootColumn)->data(Qt::UserRole).toDouble();
      QVERIFY2(std::abs(shown - metrics[i].overshootPercent) < 1e-9,
               qPrintable(QStringLiteral("%1 vs %2").arg(shown).arg(metrics[i].overshootPercent)));
      QCOMPARE(table->item(i, overshootColumn)->text().toDouble(),
               QString::number(metrics[i].overshootPercent, 'g', 5).toDouble());
    }
    qInfo("overshoot without anti-windup %.1f %% (saturated %.2f s), with clamping %.1f %%",
          metrics[0].overshootPercent, metrics[0].timeSaturated, metrics[1].overshootPercent);
    // Without anti-windup the loop saturates and overshoots more than with clamping.
    QVERIFY(metrics[0].timeSaturated > 0.0);
    QVERIFY(plot->saturationBandCount(0) > 0);
    QVERIFY2(metrics[1].overshootPercent < metrics[0].overshootPercent,
             qPrintable(QStringLiteral("clamp %1 %, none %2 %")
                            .arg(metrics[1].overshootPercent)
                            .arg(metrics[0].overshootPercent)));
    const QStringList legend = plot->legendNames();
    QVERIFY2(legend.contains("Run 1: Kp -1.5, Ki -8, none"), qPrintable(legend.join(" | ")));
    QVERIFY(legend.contains("Run 2: Kp -1.5, Ki -8, clamp"));
    QCOMPARE(plot->outputPlot()->yAxis->label(), QString("Speed (rev/min)"));
    QCOMPARE(plot->controlPlot()->yAxis->label(), QString("Control signal (counts)"));
    QVERIFY(dock.tableText().startsWith("Run\tPlant\tKp\tKi\tAnti-windup"));

    dock.clearRuns();
    QCOMPARE(dock.runCount(), 0);
    QCOMPARE(table->rowCount(), 0);
    QCOMPARE(plot->runCount(), 0);
  }

  // A new Kp reaches the running loop at one sample, bumplessly, and holds from there: replaying
  // the recorded run through a controller that changes its gains at that sample gives the
  // recorded controller output at every sample, and one that keeps the old gains does not.
  void aGainChangedWhileRunningIsApplied() {
    QTemporaryDir dir;
    ControlDock dock;
    dock.setRunFolder(dir.path());
    QVERIFY(dock.setPlant("sim:low"));
    dock.setPaced(true);
    dock.setGains(-1.5, -8.0);
    dock.setSetpoint(200.0);
    dock.setLimit("780");
    dock.setDuration(60.0);
    dock.setAntiWindup(AntiWindup::None);
    QSignalSpy finished(&dock, &ControlDock::runFinished);
    QVERIFY2(dock.start(), qPrintable(dock.statusText()));
    QTRY_VERIFY_WITH_TIMEOUT(dock.plot()->pointCount(0) >= 10, 5000);
    dock.kpBox()->setValue(-4.0);  // as a user would
    QTRY_VERIFY_WITH_TIMEOUT(!dock.liveChanges().empty(), 2000);
    QTRY_VERIFY_WITH_TIMEOUT(dock.plot()->pointCount(0) >= 30, 5000);
    dock.stop();
    QVERIFY(waitForRun(finished, 1, 5000));
    const ControlDock::RunRecord& run = dock.runs().front();
    QCOMPARE(run.result.loop.end, LoopEnd::Cancelled);
    QCOMPARE(int(run.changes.size()), 1);
    const ControlDock::LiveChange change = run.changes.front();
    QCOMPARE(change.kp, -4.0);
    QCOMPARE(change.ki, -8.0);
    QVERIFY(change.k >= 10);
    QCOMPARE(run.name, QString("Run 1: Kp -1.5→-4, Ki -8, none"));
    QVERIFY(dock.metricsTable()->item(0, column(dock.metricsTable(), "Kp"))->text().contains("→"));

    const Recorded rec = readRun(run.recordPath);
    QVERIFY(rec.y.size() > change.k + 10);
    std::unique_ptr<Plant> plant = std::move(openPlant("sim:low")).value();
    const InputRange limits = parseLimit("780", plant->input(), plant->safeInput()).value();
    const PiOptions options = loopPiOptions(*plant, -1.5, -8.0, limits, AntiWindup::None);
    PiController changed(options), unchanged(options);
    double largestDeparture = 0.0;
    for (Eigen::Index k = 0; k < rec.y.size(); ++k) {
      if (k == change.k) changed.setGains(-4.0, -8.0);
      const double v = changed.output(rec.r[k], rec.y[k]);
      QVERIFY2(std::abs(v - rec.uUnsat[k]) < 1e-9 * std::max(1.0, std::abs(v)),
               qPrintable(QStringLiteral("k %1: %2 vs %3").arg(k).arg(v).arg(rec.uUnsat[k])));
      changed.applied(rec.u[k]);
      const double w = unchanged.output(rec.r[k], rec.y[k]);
      if (k < change.k) QCOMPARE(w, v);
      largestDeparture = std::max(largestDeparture, std::abs(w - v));
      unchanged.applied(rec.u[k]);
    }
    qInfo("Kp changed at sample %d; the old gain's output departs by up to %.1f counts",
          int(change.k), largestDeparture);
    QVERIFY(largestDeparture > 1.0);  // counts: the new gain made a difference
  }

  // Stop during a paced run: the loop ends within a few samples, makeSafe() is called and the
  // plant is not stepped after it.
  void stopEndsAPacedRunPromptlyAndLeavesThePlantSafe() {
    QTemporaryDir dir;
    auto log = std::make_shared<SafetyLog>();
    ControlDock dock;
    dock.setRunFolder(dir.path());
    QVERIFY(dock.addPlant("first-order rig", firstOrder(log, 0.05), true));
    QVERIFY(dock.setPlant("first-order rig"));
    QVERIFY(dock.pacedBox()->isChecked());
    dock.setGains(0.5, 2.0);
    dock.setSetpoint(1.0);
    dock.setLimit("1");
    dock.setDuration(600.0);
    QSignalSpy finished(&dock, &ControlDock::runFinished);
    QVERIFY2(dock.start(), qPrintable(dock.statusText()));
    QTRY_VERIFY_WITH_TIMEOUT(dock.plot()->pointCount(0) >= 4, 3000);
    QCOMPARE(log->safeCalls.load(), 0);
    QElapsedTimer timer;
    timer.start();
    dock.stop();  // returns at once
    QVERIFY(timer.elapsed() < 250);
    QVERIFY(waitForRun(finished, 1, 2000));
    QVERIFY2(timer.elapsed() < 1500, qPrintable(QString::number(timer.elapsed())));
    QVERIFY(!dock.isRunning());
    QVERIFY(log->safeCalls >= 1);
    QCOMPARE(log->stepsAfterSafe.load(), 0);
    const ControlDock::RunRecord& run = dock.runs().front();
    QCOMPARE(run.result.loop.end, LoopEnd::Cancelled);
    QVERIFY(run.result.y.size() < 100);
    QVERIFY2(dock.statusText().contains("stopped"), qPrintable(dock.statusText()));
    QCOMPARE(dock.plot()->pointCount(0), int(run.result.y.size()));
    QCOMPARE(readRun(run.recordPath).y.size(), run.result.y.size());
  }

  void aLoopThatFailsShowsWhy() {
    QTemporaryDir dir;
    auto log = std::make_shared<SafetyLog>();
    ControlDock dock;
    dock.setRunFolder(dir.path());
    QVERIFY(dock.addPlant("faulty rig", firstOrder(log, 0.01, true)));
    QVERIFY(dock.setPlant("faulty rig"));
    QVERIFY(!dock.pacedBox()->isChecked());
    dock.setGains(0.5, 2.0);
    dock.setSetpoint(1.0);
    dock.setLimit("1");
    dock.setDuration(1.0);
    QSignalSpy finished(&dock, &ControlDock::runFinished);
    QVERIFY2(dock.start(), qPrintable(dock.statusText()));
    QVERIFY(waitForRun(finished, 1, 5000));
    QVERIFY2(dock.statusText().contains("valve driver fault"), qPrintable(dock.statusText()));
    QVERIFY(dock.statusText().contains("failed"));
    QVERIFY(log->safeCalls >= 1);
    // A bad limit is refused before anything runs.
    dock.setLimit("0:-1");
    QVERIFY(!dock.start());
    QVERIFY2(dock.statusText().contains("--limit '0:-1'"), qPrintable(dock.statusText()));
  }

  // An identified model runs as a plant, unpaced by default, in the model's units.
  void runsAnIdentifiedModelAsThePlant() {
    QTemporaryDir dir;
    const TimeSeries data = test::simulatorRecord(800);
    const std::shared_ptr<const Model> arx = arxOf(data.slice(0, 400));
    QVERIFY(arx);
    ControlDock dock;
    dock.setRunFolder(dir.path());
    const int before = dock.plantCount();
    QVERIFY2(dock.addModel("arx #1", arx, recordData(0.055)), qPrintable(dock.statusText()));
    QCOMPARE(dock.plantCount(), before + 1);
    QVERIFY(dock.setPlant("arx #1"));
    QVERIFY(!dock.pacedBox()->isChecked());  // a model is only a computation
    QVERIFY(dock.setpointBox()->suffix().contains("rev/min"));
    dock.setGains(-1.0, -5.0);
    dock.setSetpoint(200.0);
    dock.setLimit("33%");
    dock.setDuration(10.0);
    QSignalSpy finished(&dock, &ControlDock::runFinished);
    QVERIFY2(dock.start(), qPrintable(dock.statusText()));
    QVERIFY(waitForRun(finished, 1));
    const ControlDock::RunRecord& run = dock.runs().front();
    QCOMPARE(run.result.loop.end, LoopEnd::Completed);
    QCOMPARE(dock.plot()->pointCount(0), int(std::llround(10.0 / 0.055)));
    for (Eigen::Index k = 0; k < run.result.u.size(); ++k)
      QVERIFY(run.result.u[k] >= run.limits.min && run.result.u[k] <= run.limits.max);
  }

  // Issue 19, closed-loop validation in the dock: the last run's controller runs again on a
  // simulator preset with the same limits in counts, is overlaid, and the closed-loop fit is
  // given; the dock's own plant and settings come back. A plant against itself fits 100 %.
  void comparesTheLastRunWithThePlant() {
    QTemporaryDir dir;
    const TimeSeries data = test::simulatorRecord(800);
    const std::shared_ptr<const Model> arx = arxOf(data.slice(0, 400));
    QVERIFY(arx);
    ControlDock dock;
    dock.setRunFolder(dir.path());
    QVERIFY(!dock.compareWithPlant("sim:low"));  // nothing to compare yet
    QVERIFY(dock.addModel("arx #1", arx, recordData(0.055)));
    QVERIFY(dock.setPlant("arx #1"));
    dock.setGains(-1.0, -5.0);
    dock.setSetpoint(150.0);
    dock.setLimit("33%");
    dock.setDuration(10.0);
    QSignalSpy finished(&dock, &ControlDock::runFinished);
    QSignalSpy compared(&dock, &ControlDock::compareFinished);
    QVERIFY2(dock.start(), qPrintable(dock.statusText()));
    QVERIFY(waitForRun(finished, 1));
    const InputRange limits = dock.runs().front().limits;
    QVERIFY2(dock.compareWithPlant("sim:low"), qPrintable(dock.statusText()));
    QTRY_VERIFY_WITH_TIMEOUT(!compared.isEmpty(), 30000);
    QCOMPARE(dock.runCount(), 2);
    const ControlDock::RunRecord& plant = dock.runs().back();
    QCOMPARE(plant.limits.min, limits.min);  // the model's limits, in counts
    QCOMPARE(plant.limits.max, limits.max);
    QCOMPARE(plant.kp, -1.0);
    QCOMPARE(plant.setpoint, 150.0);
    QCOMPARE(plant.result.y.size(), dock.runs().front().result.y.size());
    // The fit, recomputed: 100 (1 - ||y_model - y_plant|| / ||y_plant - mean||).
    const Eigen::VectorXd& ym = dock.runs().front().result.y;
    const Eigen::VectorXd& yp = plant.result.y;
    const double expected =
        100.0 * (1.0 - (ym - yp).norm() / (yp.array() - yp.mean()).matrix().norm());
    QVERIFY2(
        std::abs(dock.lastClosedLoopFit() - expected) < 1e-9 * std::max(1.0, std::abs(expected)),
        qPrintable(QString("%1 vs %2").arg(dock.lastClosedLoopFit()).arg(expected)));
    QVERIFY2(dock.statusText().contains("Closed-loop fit"), qPrintable(dock.statusText()));
    // The dock's settings are its own again.
    QVERIFY2(dock.plant().contains("arx #1"), qPrintable(dock.plant()));
    QCOMPARE(dock.limitEdit()->text(), QString("33%"));
    // The simulator against itself: 100 %.
    QVERIFY(dock.setPlant("sim:low"));
    dock.setPaced(false);
    dock.setLimit("-900:0");
    QVERIFY(dock.start());
    QVERIFY(waitForRun(finished, 3));
    compared.clear();
    QVERIFY(dock.compareWithPlant("sim:low"));
    QTRY_VERIFY_WITH_TIMEOUT(!compared.isEmpty(), 30000);
    QCOMPARE(dock.lastClosedLoopFit(), 100.0);
  }

  // Issue 19: a model plant whose training coverage is known reports the share of a run spent
  // where its training data was not, and warns.
  void aRunOutsideTheTrainingDataSaysSo() {
    QTemporaryDir dir;
    const TimeSeries data = test::simulatorRecord(800);
    const std::shared_ptr<const Model> arx = arxOf(data.slice(0, 400));
    QVERIFY(arx);
    ControlDock dock;
    dock.setRunFolder(dir.path());
    QVERIFY(dock.addModel("arx", arx, recordData(0.055)));
    QVERIFY(!dock.setModelCoverage("no such model", {}));
    const TrainingCoverage coverage = TrainingCoverage::of(data.slice(0, 400));
    QVERIFY(dock.setModelCoverage("arx", coverage));
    QVERIFY(dock.setPlant("arx"));
    dock.setGains(-1.0, -5.0);
    dock.setSetpoint(150.0);
    dock.setLimit("33%");
    dock.setDuration(10.0);
    QSignalSpy finished(&dock, &ControlDock::runFinished);
    QVERIFY2(dock.start(), qPrintable(dock.statusText()));
    QVERIFY(waitForRun(finished, 1));
    const ControlDock::RunRecord& run = dock.runs().front();
    const double share = coverage.outsideShare(Eigen::MatrixXd(run.result.u), run.result.y);
    QCOMPARE(run.outsideTrainingShare, share);
    QVERIFY2(share > 0.0, qPrintable(QString::number(share)));  // a PRBS record: between levels
    QVERIFY2(dock.statusText().startsWith("Warning:"), qPrintable(dock.statusText()));
  }

  // Issue 19, one actuator: a model of a simulator record has the simulator's actuator, so the
  // dock's "33%" is the same counts on both; a model whose data records no actuator keeps the
  // input range it was trained on.
  void aModelOfThePlantHasThePlantsLimits() {
    QTemporaryDir dir;
    std::unique_ptr<Plant> sim = std::move(openPlant("sim:low")).value();
    const TimeSeries record = withActuatorOf(test::simulatorRecord(800), *sim);
    const TimeSeries estimation = record.slice(0, 400);
    const std::shared_ptr<const Model> arx = arxOf(estimation);
    QVERIFY(arx);
    ControlDock dock;
    dock.setRunFolder(dir.path());
    QVERIFY2(dock.addModel("arx", arx, modelDataOf(estimation)), qPrintable(dock.statusText()));
    QVERIFY(dock.addModel("arx without actuator", arx, recordData(0.055)));
    dock.setGains(-1.0, -5.0);
    dock.setSetpoint(150.0);
    dock.setDuration(1.0);
    dock.setPaced(false);
    QSignalSpy finished(&dock, &ControlDock::runFinished);
    const auto limitsOn = [&](const QString& plant) {
      if (!dock.setPlant(plant)) qFatal("no plant %s", qPrintable(plant));
      dock.setPaced(false);
      dock.setLimit("33%");
      if (!dock.start()) qFatal("%s", qPrintable(dock.statusText()));
      if (!waitForRun(finished, finished.count() + 1)) qFatal("the run did not end");
      return dock.runs().back().limits;
    };
    const InputRange onModel = limitsOn("arx");
    const InputRange onSim = limitsOn("sim:low");
    QCOMPARE(onSim.min, -0.33 * 2048.0);
    QCOMPARE(onSim.max, 0.33 * 2047.0);
    QCOMPARE(onModel.min, onSim.min);
    QCOMPARE(onModel.max, onSim.max);
    // The model saw only -850 .. -650: at rest (0) and beyond, its input is clipped to that.
    QVERIFY(dock.setPlant("arx"));
    QVERIFY2(dock.statusText().contains("plant its data came from"), qPrintable(dock.statusText()));
    QVERIFY2(dock.statusText().contains("-850 .. -650"), qPrintable(dock.statusText()));
    // Without the recorded actuator: 33 % of the training range -850 .. -650 from rest at -650.
    const InputRange onOld = limitsOn("arx without actuator");
    QCOMPARE(onOld.min, -650.0 - 0.33 * 200.0);
    QCOMPARE(onOld.max, -650.0);
  }

  // In the workbench, a trained model joins the plants (in the record's units and sample time)
  // and a run shows its step response in the centre.
  void trainedModelsJoinTheDockInTheMainWindow() {
    QTemporaryDir dir;
    MainWindow window;
    window.show();
    // A record made from sim:low, which carries its actuator (issue 19).
    std::unique_ptr<Plant> sim = std::move(openPlant("sim:low")).value();
    window.showDataSet(withActuatorOf(test::simulatorRecord(600), *sim), "sim.csv");
    ControlDock* dock = window.controlDock();
    QVERIFY(dock);
    QCOMPARE(dock->objectName(), QString("controlDock"));
    dock->setRunFolder(dir.path());
    const int before = dock->plantCount();
    FitOptions o;
    o.model = ModelKind::Arx;
    window.trainingDock()->setOptions(o);
    QSignalSpy trained(window.trainingDock(), &TrainingDock::trainingFinished);
    QVERIFY2(window.trainingDock()->train(), qPrintable(window.trainingDock()->statusText()));
    QVERIFY(trained.wait(60000));
    QCOMPARE(dock->plantCount(), before + 1);
    const QString name = window.trainingDock()->models().back().name;
    QVERIFY(dock->setPlant(name));
    QVERIFY(dock->setpointBox()->suffix().contains("rev/min"));
    dock->setPaced(false);
    dock->setDuration(5.0);
    dock->setLimit("33%");
    QSignalSpy finished(dock, &ControlDock::runFinished);
    QVERIFY2(dock->start(), qPrintable(dock->statusText()));
    QVERIFY(waitForRun(finished, 1));
    QCOMPARE(dock->runs().front().ts, 0.055);
    // The trained model has the simulator's actuator: 33 % of -2048 .. 2047 from rest at 0.
    QCOMPARE(dock->runs().front().limits.min, -0.33 * 2048.0);
    QCOMPARE(dock->runs().front().limits.max, 0.33 * 2047.0);
    QCOMPARE(dock->plot()->outputPlot()->yAxis->label(), QString("Speed (rev/min)"));
    auto* centre = qobject_cast<QStackedWidget*>(window.centralWidget());
    QVERIFY(centre);
    QVERIFY(centre->currentWidget()->isAncestorOf(dock->plot()));
  }

  // Issue 23: a preset's suggested setpoint follows the plant until the user chooses one; then a
  // change of plant keeps it (when the new plant can reach it).
  void aChosenSetpointSurvivesAChangeOfPlant() {
    ControlDock dock;
    QVERIFY(dock.setPlant("sim:low"));
    const double low = dock.setpointBox()->value();
    QVERIFY(dock.setPlant("sim:medium"));
    const double medium = dock.setpointBox()->value();
    QVERIFY2(medium != low, qPrintable(QStringLiteral("%1 %2").arg(low).arg(medium)));
    const double chosen = low + 10.0;
    QVERIFY(chosen >= dock.setpointBox()->minimum() && chosen <= dock.setpointBox()->maximum());
    dock.setSetpoint(chosen);
    QVERIFY(dock.setPlant("sim:low"));
    QCOMPARE(dock.setpointBox()->value(), chosen);
    QVERIFY(dock.setPlant("sim:medium"));
    QCOMPARE(dock.setpointBox()->value(), chosen);
  }

  // SIMC on the simulator, off the GUI thread; Apply copies the gains. A tuning can be cancelled.
  void suggestsGainsAndAppliesThem() {
    ControlDock dock;
    QVERIFY(dock.setPlant("sim:low"));
    dock.setSetpoint(200.0);
    dock.setLimit("900");
    dock.setDuration(20.0);
    QSignalSpy done(&dock, &ControlDock::suggestionFinished);
    QVERIFY(dock.suggestGains(TuningMethod::Simc));
    QVERIFY(dock.isSuggesting() || done.count() == 1);
    QVERIFY(done.count() == 1 || done.wait(60000));
    QVERIFY2(done.first().at(0).toBool(), qPrintable(dock.statusText()));
    QVERIFY(dock.suggestion().has_value());
    const PiGains gains = dock.suggestion()->gains;
    qInfo("%s", dock.suggestion()->summary.c_str());
    QVERIFY2(gains.kp < 0.0 && gains.ki < 0.0,
             qPrintable(QStringLiteral("%1 %2").arg(gains.kp).arg(gains.ki)));
    // Issue 23, item 5: the suggestion's preview is in with it -- its step on the plant (the
    // very loop the tuning scored), drawn with the runs, with its margins.
    ControlTuningPanel* panel = dock.tuningPanel();
    QVERIFY(panel->preview().has_value());
    QVERIFY2(std::abs(panel->preview()->run.metrics.itae - dock.suggestion()->itae) <=
                 1e-9 * dock.suggestion()->itae,
             qPrintable(QString::number(panel->preview()->run.metrics.itae)));
    QVERIFY(dock.plot()->hasPreview());
    QCOMPARE(dock.plot()->runCount(), 1);
    QVERIFY(dock.plot()->runName(0).contains(QStringLiteral("Preview")));
    QVERIFY2(panel->previewText().contains(QStringLiteral("Gain margin")),
             qPrintable(panel->previewText()));
    // The slider to its robust end: SIMC with tauC = 8 theta, previewed before it is applied.
    QSignalSpy previewed(panel, &ControlTuningPanel::previewReady);
    panel->setResponsePosition(ControlTuningPanel::kRobust);
    QVERIFY(previewed.wait(30000));
    const PiGains robust = panel->previewGains().value();
    const double theta = dock.suggestion()->model.deadTime + 0.5 * dock.suggestion()->ts;
    const PiGains expected = simcPi(dock.suggestion()->model, 8.0 * theta, dock.suggestion()->ts);
    QCOMPARE(robust.kp, expected.kp);
    QCOMPARE(robust.ki, expected.ki);
    QVERIFY(std::abs(robust.kp) < std::abs(gains.kp));
    QVERIFY(panel->preview().has_value());
    QCOMPARE(panel->preview()->gains.kp, robust.kp);
    QVERIFY(panel->preview()->margins);
    QVERIFY(panel->preview()->margins->phaseMargin >
            piMargins(dock.suggestion()->model, gains, dock.suggestion()->ts)->phaseMargin);
    QCOMPARE(dock.plot()->runCount(), 1);  // the new preview replaced the old one
    // Apply applies what the preview shows.
    dock.applySuggestion();
    QVERIFY(std::abs(dock.kpBox()->value() - robust.kp) < 1e-4);
    QVERIFY(std::abs(dock.kiBox()->value() - robust.ki) < 1e-4);
    panel->setResponsePosition(0);
    QVERIFY(previewed.wait(30000));
    dock.applySuggestion();
    QVERIFY(std::abs(dock.kpBox()->value() - gains.kp) < 1e-4);
    QVERIFY(std::abs(dock.kiBox()->value() - gains.ki) < 1e-4);

    done.clear();
    QVERIFY(dock.suggestGains(TuningMethod::Itae));
    dock.cancelSuggestion();
    QVERIFY(done.count() == 1 || done.wait(20000));
    QCOMPARE(done.first().at(0).toBool(), false);
  }

  // A limit inside the motor's dead band (the study's 33 % of the actuator, |u| <= 675 counts):
  // the suggestion says that the limit lies below the breakaway, before anything runs.
  void aLimitBelowBreakawayIsNamedBeforeARun() {
    ControlDock dock;
    QVERIFY(dock.setPlant("sim:low"));
    dock.setSetpoint(200.0);
    dock.setLimit("33%");
    dock.setDuration(10.0);
    QSignalSpy done(&dock, &ControlDock::suggestionFinished);
    QVERIFY(dock.suggestGains(TuningMethod::Simc));
    QVERIFY(done.count() == 1 || done.wait(60000));
    QCOMPARE(done.first().at(0).toBool(), false);
    bool named = false;
    for (const QLabel* l : dock.tuningPanel()->findChildren<QLabel*>())
      named = named || l->text().contains(QStringLiteral("breakaway"));
    QVERIFY(named);
    QVERIFY(!dock.plot()->hasPreview());
  }
};

QTEST_MAIN(TestControlDock)
#include "test_control_dock.moc"
