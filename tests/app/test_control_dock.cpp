// The Control dock runs PI loops off the GUI thread, keeps and overlays the runs with their
// step metrics, applies gain changes to a running loop and stops a paced run promptly with the
// plant left safe (issue 7).
#include <qcustomplot.h>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QStackedWidget>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <atomic>
#include <chrono>
#include <climits>
#include <cmath>
#include <thread>

#include "control/closed_loop.h"
#include "control/gain_schedule.h"
#include "control/relay.h"
#include "control/setpoint_profile.h"
#include "control/step_metrics.h"
#include "control/tuning.h"
#include "docks/control_dock.h"
#include "docks/control_relay_panel.h"
#include "docks/control_run_series.h"
#include "docks/control_schedule_panel.h"
#include "docks/control_tuning_panel.h"
#include "docks/training_dock.h"
#include "io/atomic_file.h"
#include "io/csv.h"
#include "io/plant_spec.h"
#include "io/project_store.h"
#include "io/schedule_json.h"
#include "plant/actuator.h"
#include "plant/air_motor.h"
#include "plot/step_response_plot.h"
#include "plot/value_text.h"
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

// A record's column by name (the region column of a scheduled run, say).
Eigen::VectorXd recordedColumn(const QString& path, const std::string& name) {
  CsvReadOptions o;
  o.inputColumns = {"r"};
  o.outputColumns = {name};
  Result<TimeSeries> s = readCsv(path, o);
  if (!s) qFatal("%s", s.message().c_str());
  return s->y(0);
}

QString fileText(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) qFatal("cannot read %s", qPrintable(path));
  return QString::fromUtf8(f.readAll());
}

// The schedule that Tune schedule must give for the simulator's three regions: airmotor
// tune-schedule's logic, worked out here from the engine (each region's step from the one below).
GainSchedule tunedByTheEngine(TuningMethod method, const InputRange& limits, AntiWindup mode) {
  GainSchedule schedule;
  for (const char* name : {"low", "medium", "high"}) {
    const SimPreset preset = simPreset(name).value();
    ScheduledPoint p;
    p.name = name;
    p.at = 0.5 * (preset.speedFrom + preset.speedTo);
    p.upTo = preset.speedTo;
    schedule.points.push_back(p);
  }
  const auto makePlant = [] { return openPlant("sim:low", 1); };
  for (std::size_t i = 0; i < schedule.points.size(); ++i) {
    TuningRequest r;
    if (i > 0) r.from = schedule.points[i - 1].at;
    r.method = method;
    r.setpoint = schedule.points[i].at;
    r.duration = ControlSchedulePanel::kTuningDuration;
    r.limits = limits;
    r.antiWindup = mode;
    r.seed = 1;
    const TuningResult tuned = suggestPiGains(makePlant, r).value();
    schedule.points[i].kp = tuned.gains.kp;
    schedule.points[i].ki = tuned.gains.ki;
  }
  return schedule;
}

// The simulator, blocking in step() until the test opens the gate once it has been reset twice
// (a relay test's static map, then its run: on one plant or on two) and taken `blockAfter` steps
// since: a relay test that is surely still running, its oscillation under way, when it is
// cancelled. Only the plants made from the `gateFrom`-th on (counted by the factory from 0) are
// held.
struct Gate {
  std::atomic<int> made{0};
  std::atomic<int> gateFrom{INT_MAX};
  std::atomic<int> resets{0};
  std::atomic<bool> open{false};
  std::atomic<bool> blocked{false};
  std::atomic<int> safeCalls{0};
  int blockAfter = 150;
};

class GatedPlant : public Plant {
 public:
  GatedPlant(std::unique_ptr<Plant> inner, std::shared_ptr<Gate> gate, bool gated)
      : inner_(std::move(inner)), gate_(std::move(gate)), gated_(gated) {}
  std::string name() const override { return inner_->name(); }
  double ts() const override { return inner_->ts(); }
  Status setTs(double ts) override { return inner_->setTs(ts); }
  SignalInfo input() const override { return inner_->input(); }
  SignalInfo output() const override { return inner_->output(); }
  double safeInput() const override { return inner_->safeInput(); }
  void reset(std::uint64_t seed) override {
    if (gated_) ++gate_->resets;
    steps_ = 0;
    inner_->reset(seed);
  }
  double measure() const override { return inner_->measure(); }
  double step(double u) override {
    if (gated_ && gate_->resets >= 2 && ++steps_ > gate_->blockAfter) {
      gate_->blocked = true;
      while (!gate_->open)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return inner_->step(u);
  }
  SafeStop makeSafe() override {
    if (gated_) ++gate_->safeCalls;
    return inner_->makeSafe();
  }

 private:
  std::unique_ptr<Plant> inner_;
  std::shared_ptr<Gate> gate_;
  bool gated_;
  int steps_ = 0;
};

ControlDock::PlantFactory gatedSimulator(std::shared_ptr<Gate> gate) {
  return [gate](std::uint64_t seed) -> Result<std::unique_ptr<Plant>> {
    Result<std::unique_ptr<Plant>> sim = openPlant("sim:low", seed);
    if (!sim) return sim.error();
    const bool gated = gate->made++ >= gate->gateFrom;
    return std::unique_ptr<Plant>(
        std::make_unique<GatedPlant>(std::move(sim).value(), gate, gated));
  };
}

// A gain schedule file with every kind of cell: exact gains, ranges given and not, a boundary
// given and not, tuning texts, on the measurement, interpolated, with hysteresis.
ScheduleFile everyKindOfSchedule() {
  ScheduleFile f;
  f.plant = "sim";
  f.inputUnit = "counts";
  f.outputUnit = "rev/min";
  f.ts = 0.055;
  f.schedule.variable = ScheduleVariable::Measurement;
  f.schedule.blend = ScheduleBlend::Interpolated;
  f.schedule.hysteresis = 5.0;
  const double nan = std::nan("");
  f.schedule.points = {
      {"low", 190.0, -0.38371514420600839, -2.3171263432624611, nan, nan, 380.0},
      {"medium", 450.0, -2.053797628869165, -5.9548329780823215, -1500.0, -600.0, nan},
      {"high", 610.0, -9.338878505429546, -49.459385563879884, -2047.0, nan, 700.0}};
  f.tuning = {"SIMC PI: Kp = -0.3837", "", "SIMC PI: Kp = -9.339"};
  return f;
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

  // Issue 25, item 1: a profile drives r sample by sample (and is recorded); a staircase
  // lengthens a shorter run to its own length; a bad profile is refused, naming its text.
  void aProfileDrivesTheSetpoint() {
    QTemporaryDir dir;
    ControlDock dock;
    dock.setRunFolder(dir.path());
    QVERIFY(dock.setPlant("sim:low"));
    dock.setPaced(false);
    dock.setGains(-1.5, -8.0);
    dock.setLimit("780");
    dock.setAntiWindup(AntiWindup::Clamp);
    QSignalSpy finished(&dock, &ControlDock::runFinished);

    dock.setProfile("steps:0=100,x=300");
    QVERIFY(!dock.start());
    QVERIFY2(dock.statusText().contains("'steps:0=100,x=300'"), qPrintable(dock.statusText()));
    QVERIFY(!dock.isRunning());
    QCOMPARE(dock.runCount(), 0);

    dock.setDuration(2.0);
    dock.setProfile("staircase:100,200/3");
    QCOMPARE(dock.durationBox()->value(), 6.0);  // two levels of 3 s
    dock.setDuration(8.0);
    dock.setProfile("staircase:100,200/3");
    QCOMPARE(dock.durationBox()->value(), 8.0);  // longer already: kept

    const QString text = "steps:0=100,3=250";
    dock.setProfile(text);
    dock.setDuration(6.0);
    QVERIFY2(dock.start(), qPrintable(dock.statusText()));
    QVERIFY(waitForRun(finished, 1));
    const ControlDock::RunRecord& run = dock.runs().front();
    QCOMPARE(run.result.loop.end, LoopEnd::Completed);
    const SetpointProfile profile = parseSetpointProfile(text.toStdString()).value();
    const ClosedLoopRun& r = run.result;
    QCOMPARE(r.r.size(), Eigen::Index(std::llround(6.0 / 0.055)));
    for (Eigen::Index k = 0; k < r.r.size(); ++k)
      QCOMPARE(r.r[k], profile.at(r.t[k]));
    QCOMPARE(r.r[0], 100.0);
    QCOMPARE(r.r[r.r.size() - 1], 250.0);
    QCOMPARE(run.profile, text);
    QCOMPARE(run.setpoint, 250.0);  // the final setpoint: what the whole run's metrics are of
    QCOMPARE(r.region.size(), Eigen::Index(0));  // no schedule
    // The record has r as it ran, and says which profile.
    const Recorded rec = readRun(run.recordPath);
    QCOMPARE(rec.r, r.r);
    QVERIFY(fileText(run.recordPath).contains("# profile=steps:0=100,3=250\n"));
    QVERIFY2(dock.statusText().contains("Steps of steps:0=100,3=250"),
             qPrintable(dock.statusText()));
    // The plot's setpoint is the profile.
    QCOMPARE(dock.plot()->setpointGraph(0)->data()->at(0)->value, 100.0);
    QCOMPARE(dock.plot()->setpointGraph(0)->data()->at(int(r.r.size()) - 1)->value, 250.0);
    // The project keeps the profile with the settings.
    ControlDock other;
    other.applySettingsJson(dock.settingsJson());
    QCOMPARE(other.profileEdit()->text(), text);
  }

  // Issue 25, item 2: a schedule file read into the table and saved again is the same file,
  // byte for byte; an edited cell counts; a bad file or a bad cell is reported, naming the file
  // and field or the row and column, and changes nothing.
  void aScheduleTableRoundTripsAFile() {
    QTemporaryDir dir;
    const ScheduleFile original = everyKindOfSchedule();
    const QString path = dir.filePath("schedule.json");
    QVERIFY(writeFileAtomically(path, scheduleToJson(original)));
    ControlDock dock;
    dock.setRunFolder(dir.path());
    QVERIFY(dock.setPlant("sim:low"));
    ControlSchedulePanel* panel = dock.schedulePanel();
    QVERIFY(!panel->isOn());  // off by default: the fixed gains
    QVERIFY2(panel->loadFile(path), qPrintable(panel->statusText()));
    QTableWidget* table = panel->table();
    QCOMPARE(table->rowCount(), 3);
    QCOMPARE(table->item(0, ControlSchedulePanel::Name)->text(), QString("low"));
    QCOMPARE(table->item(1, ControlSchedulePanel::At)->text(), QString("450"));
    QCOMPARE(table->item(0, ControlSchedulePanel::Kp)->text(), QString("-0.383715"));
    QCOMPARE(table->item(0, ControlSchedulePanel::UMin)->text(), QString());  // not set
    QCOMPARE(table->item(1, ControlSchedulePanel::UMax)->text(), QString("-600"));
    QCOMPARE(table->item(1, ControlSchedulePanel::UpTo)->text(), QString());
    QCOMPARE(table->item(2, ControlSchedulePanel::UpTo)->text(), QString("700"));
    QVERIFY(table->horizontalHeaderItem(ControlSchedulePanel::At)->text().contains("rev/min"));
    QVERIFY(table->horizontalHeaderItem(ControlSchedulePanel::UMin)->text().contains("counts"));
    QCOMPARE(panel->variableBox()->currentData().toInt(), int(ScheduleVariable::Measurement));
    QCOMPARE(panel->blendBox()->currentData().toInt(), int(ScheduleBlend::Interpolated));
    QCOMPARE(panel->hysteresisBox()->value(), 5.0);
    const QString saved = dir.filePath("saved.json");
    QVERIFY2(panel->saveFile(saved), qPrintable(panel->statusText()));
    QFile a(path), b(saved);
    QVERIFY(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
    QCOMPARE(b.readAll(), a.readAll());
    // The project keeps the schedule with the settings, and whether it is on.
    panel->setOn(true);
    ControlDock other;
    other.applySettingsJson(dock.settingsJson());
    QVERIFY(other.schedulePanel()->isOn());
    QCOMPARE(scheduleToJson(other.schedulePanel()->file().value()),
             scheduleToJson(panel->file().value()));

    // A cell typed by the user takes its value.
    table->item(1, ControlSchedulePanel::Kp)->setText("-2.5");
    QCOMPARE(panel->schedule().value().points[1].kp, -2.5);
    QCOMPARE(panel->schedule().value().points[0].kp, original.schedule.points[0].kp);

    // A bad file: named with its field, the table as it was.
    const QString bad = dir.filePath("bad.json");
    QByteArray json = scheduleToJson(original);
    json.replace("\"kp\": -2.053797628869165", "\"kp\": \"fast\"");
    QVERIFY(json.contains("\"fast\""));
    QVERIFY(writeFileAtomically(bad, json));
    QVERIFY(!panel->loadFile(bad));
    QVERIFY2(
        panel->statusText().contains("bad.json") && panel->statusText().contains("points[1].kp"),
        qPrintable(panel->statusText()));
    QCOMPARE(table->rowCount(), 3);
    QCOMPARE(panel->schedule().value().points[1].kp, -2.5);
    const QString broken = dir.filePath("broken.json");
    QVERIFY(writeFileAtomically(broken, "{\n  \"format\": \"airmotor-gain-schedule\",\n  ]"));
    QVERIFY(!panel->loadFile(broken));
    QVERIFY2(panel->statusText().contains("broken.json:3"), qPrintable(panel->statusText()));
    QVERIFY(!panel->loadFile(dir.filePath("missing.json")));
    QVERIFY2(panel->statusText().contains("missing.json"), qPrintable(panel->statusText()));

    // A bad cell: a run is refused naming the row and the column; so is a table out of order.
    table->item(0, ControlSchedulePanel::Ki)->setText("abc");
    QVERIFY(!dock.start());
    QVERIFY2(dock.statusText().contains("row 1, Ki: 'abc'"), qPrintable(dock.statusText()));
    table->item(0, ControlSchedulePanel::Ki)->setText("-2");
    table->item(2, ControlSchedulePanel::At)->setText("400");
    QVERIFY(!dock.start());
    QVERIFY2(dock.statusText().contains("points[2].at"), qPrintable(dock.statusText()));
    QCOMPARE(dock.runCount(), 0);
  }

  // Issue 25, items 2 and 4: Tune schedule gives what airmotor tune-schedule's logic gives; a
  // run with the three regions over a staircase through their operating points records regions
  // 0, 1, 2 where r crosses their boundaries (in the run, its file and the plot's marks) and is
  // exactly the engine's scheduled loop.
  void aThreeRegionScheduleMarksItsRegions() {
    QTemporaryDir dir;
    ControlDock dock;
    dock.setRunFolder(dir.path());
    QVERIFY(dock.setPlant("sim:low"));
    dock.setPaced(false);
    dock.setLimit("-2047:0");
    dock.setAntiWindup(AntiWindup::Clamp);
    ControlSchedulePanel* panel = dock.schedulePanel();
    QSignalSpy tuned(panel, &ControlSchedulePanel::tuningFinished);
    QVERIFY2(panel->tuneSchedule(TuningMethod::Simc), qPrintable(panel->statusText()));
    QVERIFY(panel->isTuning());
    QVERIFY(!panel->tuneSchedule(TuningMethod::Simc));  // one at a time
    QVERIFY(tuned.wait(30000));
    QVERIFY2(tuned.first().at(0).toBool(), qPrintable(panel->statusText()));
    const InputRange limits{-2047.0, 0.0};
    const GainSchedule expected = tunedByTheEngine(TuningMethod::Simc, limits, AntiWindup::Clamp);
    const GainSchedule schedule = panel->schedule().value();
    QCOMPARE(int(schedule.points.size()), 3);
    for (std::size_t i = 0; i < 3; ++i) {
      const ScheduledPoint &p = schedule.points[i], &e = expected.points[i];
      QCOMPARE(p.name, e.name);
      QCOMPARE(p.at, e.at);
      QCOMPARE(p.upTo, e.upTo);
      QCOMPARE(p.kp, e.kp);
      QCOMPARE(p.ki, e.ki);
      QVERIFY(p.kp < 0.0 && p.ki < 0.0);
    }
    QCOMPARE(schedule.points[0].at, 190.0);
    QCOMPARE(schedule.points[0].upTo, 380.0);
    QCOMPARE(schedule.points[1].upTo, 520.0);
    QVERIFY(!panel->table()->item(0, ControlSchedulePanel::Name)->toolTip().isEmpty());
    // A tuning cancelled leaves the table as it was.
    tuned.clear();
    QVERIFY(panel->tuneSchedule(TuningMethod::Itae));
    panel->cancelTuning();
    QVERIFY(tuned.wait(30000));
    QCOMPARE(tuned.first().at(0).toBool(), false);
    QVERIFY2(panel->statusText().contains("cancelled"), qPrintable(panel->statusText()));
    QCOMPARE(panel->schedule().value().points[2].ki, expected.points[2].ki);

    panel->setOn(true);
    dock.setDuration(5.0);
    const QString staircase = "staircase:190,450,610/8";
    dock.setProfile(staircase);
    QCOMPARE(dock.durationBox()->value(), 24.0);
    QSignalSpy finished(&dock, &ControlDock::runFinished);
    QVERIFY2(dock.start(), qPrintable(dock.statusText()));
    QVERIFY(!dock.kpBox()->isEnabled());  // the schedule's gains while it runs
    QVERIFY(waitForRun(finished, 1));
    const ControlDock::RunRecord& run = dock.runs().front();
    QCOMPARE(run.result.loop.end, LoopEnd::Completed);
    QCOMPARE(run.name, QString("Run 1: schedule low/medium/high, clamp"));
    QCOMPARE(run.regions, QStringList({"low", "medium", "high"}));
    const ClosedLoopRun& r = run.result;
    const Eigen::Index n = r.y.size();
    QCOMPARE(n, Eigen::Index(std::llround(24.0 / 0.055)));
    QCOMPARE(r.region.size(), n);
    for (Eigen::Index k = 0; k < n; ++k) {
      const int want = r.r[k] < 380.0 ? 0 : r.r[k] < 520.0 ? 1 : 2;
      QVERIFY2(r.region[k] == want, qPrintable(QString("k %1: %2").arg(k).arg(r.region[k])));
    }
    QCOMPARE(r.region[0], 0);
    QCOMPARE(r.region[n - 1], 2);
    // The record's region column and header, as airmotor control --schedule writes them.
    const Eigen::VectorXd recorded = recordedColumn(run.recordPath, "region");
    QCOMPARE(recorded, Eigen::VectorXd(r.region.cast<double>()));
    const QString header = fileText(run.recordPath);
    QVERIFY(header.contains("# regions=low,medium,high\n"));
    QVERIFY(header.contains("# profile=staircase:190,450,610/8\n"));
    // Exactly the engine's loop with that scheduler, from the same plant.
    std::unique_ptr<Plant> plant = std::move(openPlant("sim:low", 1)).value();
    GainScheduler scheduler(schedule, limits);
    const ScheduledGains first = GainScheduler(schedule, limits).at(190.0);
    PiController pid(loopPiOptions(*plant, first.kp, first.ki, limits, AntiWindup::Clamp));
    ClosedLoopOptions o;
    o.duration = 24.0;
    const SetpointProfile profile = parseSetpointProfile(staircase.toStdString()).value();
    o.setpoint = [&profile](double t) { return profile.at(t); };
    o.scheduler = &scheduler;
    const ClosedLoopRun truth = runClosedLoop(*plant, pid, o);
    QCOMPARE(r.y, truth.y);
    QCOMPARE(r.u, truth.u);
    QCOMPARE(r.region, truth.region);

    // The plot marks which region was in force: a band each, named, in the legend; the axes
    // keep their units.
    StepResponsePlot* plot = dock.plot();
    QCOMPARE(plot->regionNames(0), QStringList({"low", "medium", "high"}));
    QVERIFY(plot->showsRegions(0));
    const std::vector<StepResponsePlot::RegionBand> bands = plot->regionBands(0);
    QCOMPARE(int(bands.size()), 3);
    for (int i = 0; i < 3; ++i)
      QCOMPARE(bands[std::size_t(i)].region, i);
    QCOMPARE(bands[0].from, 0.0);
    const auto firstSampleOf = [&](int region) {
      Eigen::Index k = 0;
      while (r.region[k] != region)
        ++k;
      return r.t[k];
    };
    QCOMPARE(bands[1].from, firstSampleOf(1));
    QCOMPARE(bands[2].from, firstSampleOf(2));
    QCOMPARE(bands[0].to, bands[1].from);
    QVERIFY(std::abs(bands[2].to - (r.t[n - 1] + 0.055)) < 1e-9);
    const QStringList legend = plot->legendNames();
    for (const char* name : {"low", "medium", "high"})
      QVERIFY2(legend.contains(QString("Region %1 (shaded)").arg(name)),
               qPrintable(legend.join(" | ")));
    QCOMPARE(plot->outputPlot()->yAxis->label(), QString("Speed (rev/min)"));
    QCOMPARE(plot->controlPlot()->xAxis->label(), QString("Time (s)"));
    // A project keeps the run's regions, profile and schedule.
    const ControlDock::RunRecord back = runFromSeries(runToSeries(run, 0).value());
    QCOMPARE(back.regions, run.regions);
    QCOMPARE(back.result.region, r.region);
    QCOMPARE(back.profile, staircase);
    QVERIFY(back.schedule.has_value());
    QCOMPARE(back.schedule->points[2].ki, schedule.points[2].ki);
    // A run without a schedule after it: its regions stay with the old run, still shown.
    panel->setOn(false);
    dock.setProfile("");
    dock.setDuration(1.0);
    dock.setSetpoint(200.0);
    QVERIFY2(dock.start(), qPrintable(dock.statusText()));
    QVERIFY(waitForRun(finished, 2));
    QCOMPARE(dock.runs().back().result.region.size(), Eigen::Index(0));
    QVERIFY(dock.plot()->showsRegions(0));
    QVERIFY(!dock.plot()->showsRegions(1));
  }

  // Issue 25, item 4: a schedule of one region is the plain PI loop, sample for sample.
  void aSingleRegionScheduleIsThePlainLoop() {
    QTemporaryDir dir;
    ControlDock dock;
    dock.setRunFolder(dir.path());
    QVERIFY(dock.setPlant("sim:low"));
    dock.setPaced(false);
    dock.setGains(-1.5, -8.0);
    dock.setSetpoint(200.0);
    dock.setLimit("780");
    dock.setAntiWindup(AntiWindup::Clamp);
    dock.setDuration(8.0);
    QSignalSpy finished(&dock, &ControlDock::runFinished);
    QVERIFY2(dock.start(), qPrintable(dock.statusText()));
    QVERIFY(waitForRun(finished, 1));
    ScheduleFile one;
    one.schedule.points = {{"only", 200.0, -1.5, -8.0}};
    dock.schedulePanel()->setFile(one);
    dock.schedulePanel()->setOn(true);
    dock.setGains(-4.0, -1.0);  // not used: the schedule's gains
    QVERIFY2(dock.start(), qPrintable(dock.statusText()));
    QVERIFY(waitForRun(finished, 2));
    const ClosedLoopRun &plain = dock.runs()[0].result, &scheduled = dock.runs()[1].result;
    QCOMPARE(scheduled.y.size(), plain.y.size());
    QCOMPARE(scheduled.y, plain.y);
    QCOMPARE(scheduled.u, plain.u);
    QCOMPARE(scheduled.uUnsat, plain.uUnsat);
    QCOMPARE(scheduled.region, Eigen::VectorXi(Eigen::VectorXi::Zero(plain.y.size())));
    QCOMPARE(dock.runs()[1].kp, -1.5);
    QCOMPARE(dock.plot()->regionBands(1).size(), std::size_t(1));
  }

  // Issue 25: a scheduled run streamed into the project file has its region channel there, as
  // it ran.
  void aScheduledRunStreamsItsRegionsIntoTheProject() {
    QTemporaryDir dir;
    const QString path = dir.filePath("lab.airmotor");
    MainWindow window;
    QSignalSpy saved(&window, &MainWindow::projectSaved);
    window.saveProjectAs(path);
    QVERIFY(waitForRun(saved, 1));
    ControlDock* dock = window.controlDock();
    QVERIFY(dock->setPlant("sim:low"));
    dock->setPaced(false);
    dock->setLimit("-2047:0");
    ScheduleFile two;
    two.schedule.points = {{"low", 190.0, -1.0, -3.0}, {"medium", 450.0, -1.7, -3.7}};
    dock->schedulePanel()->setFile(two);
    dock->schedulePanel()->setOn(true);
    dock->setProfile("staircase:190,450/2");
    QSignalSpy ran(dock, &ControlDock::runFinished);
    QVERIFY2(dock->start(), qPrintable(dock->statusText()));
    QVERIFY(waitForRun(ran, 1));
    const ControlDock::RunRecord& run = dock->runs()[0];
    Result<ProjectContents> file = readProject(path);
    QVERIFY2(file.ok(), file.ok() ? "" : file.message().c_str());
    QCOMPARE(file->controlRuns.size(), std::size_t(1));
    const TimeSeries& streamed = file->controlRuns[0].data;
    QVERIFY(streamed.find("region"));
    QCOMPARE(streamed.find("region")->values, Eigen::VectorXd(run.result.region.cast<double>()));
    QCOMPARE(streamed.find("y")->values, run.result.y);
    QCOMPARE(streamed.metadata().at("regions"), std::string("low,medium"));
    QCOMPARE(run.result.region[0], 0);
    QCOMPARE(run.result.region[run.result.region.size() - 1], 1);
  }

  // Issue 25, item 3: the relay test on the simulator, off the GUI thread, its oscillation drawn
  // as it comes; Ku, Pu and the rule's gains as the engine gives them, negative for the air
  // motor; Apply copies them. It is no run (not in the table); the next run replaces it.
  void aRelayTestFindsGainsAndAppliesThem() {
    QTemporaryDir dir;
    ControlDock dock;
    dock.setRunFolder(dir.path());
    QVERIFY(dock.setPlant("sim:low"));
    dock.setSetpoint(300.0);
    dock.setLimit("-2047:0");
    ControlRelayPanel* relay = dock.relayPanel();
    QVERIFY(relay->testButton()->isEnabled());
    QSignalSpy done(relay, &ControlRelayPanel::testFinished);
    QSignalSpy batches(relay, &ControlRelayPanel::samplesArrived);
    QVERIFY2(relay->startTest(), qPrintable(relay->resultText()));
    QVERIFY(relay->isTesting());
    QVERIFY(dock.plot()->hasLiveRun());
    QVERIFY(!dock.start());  // the plot is the test's
    QVERIFY2(dock.statusText().contains("relay test"), qPrintable(dock.statusText()));
    QVERIFY(!relay->startTest());
    QVERIFY(done.wait(30000));
    QVERIFY2(done.first().at(0).toBool(), qPrintable(relay->resultText()));
    QVERIFY(!batches.isEmpty());
    const RelayResult& result = relay->result().value();
    QVERIFY(result.ultimateGain > 0.0);
    QVERIFY(result.ultimatePeriod > 0.0);
    QVERIFY(result.processGain < 0.0);
    // The engine's test with the same options, from the same plant.
    RelayOptions o;
    o.setpoint = 300.0;
    o.limits = {-2047.0, 0.0};
    o.seed = 1;
    o.settle = 5.0;
    const RelayResult truth = runRelayTest([] { return openPlant("sim:low", 1); }, o).value();
    QCOMPARE(result.ultimateGain, truth.ultimateGain);
    QCOMPARE(result.ultimatePeriod, truth.ultimatePeriod);
    qInfo("relay at 300 rev/min: Ku %.3f, Pu %.3f s", result.ultimateGain, result.ultimatePeriod);
    // Every sample of the test was drawn, live, and stays until the next run.
    StepResponsePlot* plot = dock.plot();
    QVERIFY(!plot->hasLiveRun());
    QVERIFY(plot->hasPreview());
    QCOMPARE(plot->runCount(), 1);
    QCOMPARE(plot->pointCount(0), int(result.y.size()));
    for (int k = 0; k < int(result.y.size()); ++k)
      QCOMPARE(plot->outputGraph(0)->data()->at(k)->value, result.y[k]);
    QVERIFY2(plot->runName(0).startsWith("Relay test: Ku"), qPrintable(plot->runName(0)));
    QCOMPARE(dock.runCount(), 0);
    QVERIFY2(relay->resultText().contains("Ku = ") && relay->resultText().contains("Pu = "),
             qPrintable(relay->resultText()));
    // The gains by each rule, negative for the air motor; Apply copies the chosen rule's.
    for (RelayRule rule : {RelayRule::ZieglerNichols, RelayRule::TyreusLuyben, RelayRule::Simc}) {
      relay->setRule(rule);
      const PiGains g = relay->gains().value();
      const PiGains expected = relayPiGains(truth, rule, 0.055);
      QCOMPARE(g.kp, expected.kp);
      QCOMPARE(g.ki, expected.ki);
      QVERIFY2(g.kp < 0.0 && g.ki < 0.0, qPrintable(QString("%1 %2").arg(g.kp).arg(g.ki)));
      QVERIFY(relay->resultText().contains(shortNumber(g.kp)));
    }
    relay->setRule(RelayRule::TyreusLuyben);
    relay->applyGains();
    const PiGains tl = relayPiGains(truth, RelayRule::TyreusLuyben, 0.055);
    QVERIFY(std::abs(dock.kpBox()->value() - tl.kp) < 1e-4);
    QVERIFY(std::abs(dock.kiBox()->value() - tl.ki) < 1e-4);
    // A run of the applied gains replaces the oscillation in the plot.
    dock.setPaced(false);
    dock.setDuration(2.0);
    QSignalSpy finished(&dock, &ControlDock::runFinished);
    QVERIFY2(dock.start(), qPrintable(dock.statusText()));
    QVERIFY(waitForRun(finished, 1));
    QCOMPARE(plot->runCount(), 1);
    QVERIFY(!plot->hasPreview());
    // Never on the rig: the button says why.
    QVERIFY(dock.setPlant(ControlDock::hardwareKey()));
    QVERIFY(!relay->testButton()->isEnabled());
    QVERIFY2(relay->testButton()->toolTip().contains("rig"),
             qPrintable(relay->testButton()->toolTip()));
    QVERIFY(!relay->startTest());
    QVERIFY(dock.setPlant("sim:low"));
    QVERIFY(relay->testButton()->isEnabled());
  }

  // Issue 25, item 3: Cancel stops a relay test that is surely still running (its plant holds
  // it at a sample until the test has asked to stop); the plant is left safe, nothing is applied.
  void aRelayTestCanBeCancelled() {
    auto gate = std::make_shared<Gate>();
    ControlDock dock;
    // However the test ends, the plant is let go before the dock waits for its thread.
    const std::unique_ptr<Gate, void (*)(Gate*)> release(gate.get(),
                                                         [](Gate* g) { g->open = true; });
    QVERIFY(dock.addPlant("gated simulator", gatedSimulator(gate), true));
    QVERIFY(dock.setPlant("gated simulator"));
    dock.setSetpoint(300.0);
    dock.setLimit("-2047:0");
    dock.setGains(-0.5, -3.0);
    gate->gateFrom = gate->made.load();  // the plants of the test, not the one offer() opened
    ControlRelayPanel* relay = dock.relayPanel();
    QSignalSpy done(relay, &ControlRelayPanel::testFinished);
    QVERIFY2(relay->startTest(), qPrintable(relay->resultText()));
    QTRY_VERIFY_WITH_TIMEOUT(gate->blocked || !done.isEmpty(), 20000);
    QVERIFY2(gate->blocked, qPrintable(relay->resultText()));
    // What it did before the hold was drawn while it ran.
    QTRY_VERIFY_WITH_TIMEOUT(dock.plot()->pointCount(0) >= gate->blockAfter, 5000);
    QVERIFY(dock.plot()->hasLiveRun());
    QVERIFY(relay->isTesting());
    QCOMPARE(relay->testButton()->text(), QString("Cancel"));
    relay->testButton()->click();  // as a user would
    gate->open = true;
    QVERIFY(done.count() == 1 || done.wait(10000));
    QCOMPARE(done.first().at(0).toBool(), false);
    QVERIFY2(relay->resultText().contains("cancelled"), qPrintable(relay->resultText()));
    QVERIFY(!relay->result().has_value());
    QVERIFY(!relay->gains().has_value());
    QVERIFY(gate->safeCalls >= 1);
    relay->applyGains();  // nothing to apply
    QCOMPARE(dock.kpBox()->value(), -0.5);
    QVERIFY(!relay->isTesting());
    QCOMPARE(relay->testButton()->text(), QString("Run relay test"));
    QVERIFY(!dock.plot()->hasLiveRun());
    QVERIFY(dock.plot()->runName(0).contains("cancelled"));
  }
};

QTEST_MAIN(TestControlDock)
#include "test_control_dock.moc"
