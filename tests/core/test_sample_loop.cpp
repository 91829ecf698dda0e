// The sampled loop that acquisition and control run on (core/engine/plant/sample_loop.h).
#include <QtTest>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "plant/sample_loop.h"
#include "test_plants.h"

using namespace airmotor;

using airmotor::test::FirstOrderPlant;

class TestSampleLoop : public QObject {
  Q_OBJECT

 private slots:
  // At sample k the loop records y(k), then applies u(k) until k+1 (DESIGN.md section 6).
  void followsTheTimingConvention() {
    FirstOrderPlant plant;
    Eigen::VectorXd u(6);
    u << 1, 1, 0, -0.5, 2, 0;
    std::vector<LoopSample> seen;
    SampleLoopOptions options;
    options.samples = 6;
    options.sink = [&seen](const LoopSample& s) {
      seen.push_back(s);
      return Status{};
    };
    const SampleLoopSummary summary = runSampleLoop(plant, playSignal(u), options);
    QCOMPARE(summary.end, LoopEnd::Completed);
    QCOMPARE(summary.samples, Eigen::Index(6));
    QCOMPARE(int(seen.size()), 6);
    double y = 0.0;
    for (int k = 0; k < 6; ++k) {
      QCOMPARE(seen[k].k, Eigen::Index(k));
      QCOMPARE(seen[k].t, k * 0.01);
      QCOMPARE(seen[k].y, y);  // measured before u(k) acts
      QCOMPARE(seen[k].u, u[k]);
      y = 0.9 * y + 0.5 * u[k];
    }
    QCOMPARE(plant.measure(), y);
    QCOMPARE(plant.safeCalls, 1);
  }

  void clampsEveryInputToThePlantsLimits() {
    FirstOrderPlant plant;
    Eigen::VectorXd u(4);
    u << 5, -7, 1.5, 2.0001;
    std::vector<LoopSample> seen;
    SampleLoopOptions options;
    options.samples = 4;
    options.sink = [&seen](const LoopSample& s) {
      seen.push_back(s);
      return Status{};
    };
    (void)runSampleLoop(plant, playSignal(u), options);
    const double expected[] = {2, -1, 1.5, 2};
    for (int k = 0; k < 4; ++k) {
      QCOMPARE(seen[k].uUnsat, u[k]);
      QCOMPARE(seen[k].u, expected[k]);
    }
  }

  void stopsOnRequestAndLeavesThePlantSafe() {
    FirstOrderPlant plant;
    std::stop_source stop;
    SampleLoopOptions options;
    options.samples = 1000;
    options.sink = [&stop](const LoopSample& s) {
      if (s.k == 9) stop.request_stop();
      return Status{};
    };
    const SampleLoopSummary summary =
        runSampleLoop(plant, playSignal(Eigen::VectorXd::Ones(1000)), options, stop.get_token());
    QCOMPARE(summary.end, LoopEnd::Cancelled);
    QCOMPARE(summary.samples, Eigen::Index(10));
    QCOMPARE(plant.safeCalls, 1);
  }

  void failuresEndTheRunSafely_data() {
    QTest::addColumn<int>("kind");
    QTest::addColumn<QString>("message");
    QTest::newRow("plant throws") << 0 << "valve driver fault";
    QTest::newRow("input not finite") << 1 << "input is not finite at sample 3";
    QTest::newRow("sink fails") << 2 << "disk full";
    QTest::newRow("source throws") << 3 << "controller exploded";
    QTest::newRow("device lost") << 4 << "device lost at sample 5";
  }
  void failuresEndTheRunSafely() {
    QFETCH(int, kind);
    QFETCH(QString, message);
    FirstOrderPlant plant;
    plant.throwAtStep = kind == 0;
    if (kind == 4) plant.failSampleAt = 5;
    SampleLoopOptions options;
    options.samples = 10;
    if (kind == 2)
      options.sink = [](const LoopSample& s) -> Status {
        if (s.k == 4) return Error{"disk full"};
        return {};
      };
    InputSource source = [kind](Eigen::Index k, double, double) {
      if (kind == 1 && k == 3) return std::nan("");
      if (kind == 3 && k == 2) throw std::runtime_error("controller exploded");
      return 1.0;
    };
    const SampleLoopSummary summary = runSampleLoop(plant, source, options);
    QCOMPARE(summary.end, LoopEnd::Failed);
    QVERIFY2(QString::fromStdString(summary.message).contains(message), summary.message.c_str());
    QCOMPARE(plant.safeCalls, 1);
    if (kind == 4) QCOMPARE(summary.samples, Eigen::Index(5));  // samples 0 .. 4 were done
  }

  void realtimeRunsAreNotFasterThanTheSampleTime() {
    FirstOrderPlant plant;
    (void)plant.setTs(0.01);
    SampleLoopOptions options;
    options.samples = 21;
    options.realtime = true;
    const auto start = std::chrono::steady_clock::now();
    const SampleLoopSummary summary =
        runSampleLoop(plant, playSignal(Eigen::VectorXd::Ones(21)), options);
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    QCOMPARE(summary.end, LoopEnd::Completed);
    QVERIFY2(elapsed >= 0.2,
             qPrintable(QString::number(elapsed)));  // 20 periods between 21 samples
    QVERIFY(summary.maxLatency >= 0.0);
  }

  void rejectsAnEmptyRun() {
    FirstOrderPlant plant;
    const SampleLoopSummary summary = runSampleLoop(plant, playSignal({}), SampleLoopOptions{});
    QCOMPARE(summary.end, LoopEnd::Failed);
    QVERIFY(summary.message.find("samples") != std::string::npos);
  }
};

QTEST_APPLESS_MAIN(TestSampleLoop)
#include "test_sample_loop.moc"
