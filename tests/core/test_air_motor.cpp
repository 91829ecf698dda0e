// Tests of the simulated rig (core/engine/plant/air_motor.h) against physics: breakaway and
// monotone steady state, hysteresis, mirror symmetry of the H-bridge, braking, the free-speed
// bound, no torque without a pressure difference, A/D quantisation, convergence of the integrator,
// seeding, parameter validation, input clamping and the calibration of the default ("low") preset
// to the study's low-speed region (issue 3).

#include <QTest>
#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "common/random.h"
#include "plant/air_motor.h"
#include "test_support.h"

using airmotor::AirMotor;
using airmotor::AirMotorParameters;
using airmotor::BridgeState;
using airmotor::Random;
using airmotor::Status;
using airmotor::test::isSentence;

namespace {

/// The default rig without measurement noise and supply fluctuation.
AirMotorParameters quiet() {
  AirMotorParameters p;
  p.sensor.noiseVolts = 0.0;
  p.supply.fluctuation = 0.0;
  return p;
}

AirMotor motorFor(const AirMotorParameters& p, double ts = 0.055) {
  auto m = AirMotor::create(p, ts);
  if (!m) qFatal("%s", m.message().c_str());
  return std::move(m).value();
}

/// Holds `counts` for `seconds`; returns the mean true speed (rev/min) over the last quarter.
double hold(AirMotor& m, double counts, double seconds) {
  const int n = static_cast<int>(std::lround(seconds / m.ts()));
  double sum = 0.0;
  int used = 0;
  for (int k = 0; k < n; ++k) {
    m.step(counts);
    if (k >= 3 * n / 4) {
      sum += m.state().speedRevPerMin;
      ++used;
    }
  }
  return sum / std::max(used, 1);
}

/// Steady speed magnitude from rest (true, rev/min), optionally after a spell at `before`.
double steadyFromRest(const AirMotorParameters& p, double counts, double before = 0.0) {
  AirMotor m = motorFor(p);
  m.reset(1);
  if (before != 0.0) hold(m, before, 10.0);
  return std::abs(hold(m, counts, 20.0));
}

/// The study's excitation: PRBS between the preset's levels, a bit held `clock` samples.
std::vector<double> prbsInput(int samples, double low, double high, int clock, std::uint64_t seed) {
  Random r(seed);
  std::vector<double> u(static_cast<size_t>(samples));
  double level = low;
  for (int k = 0; k < samples; ++k) {
    if (k % clock == 0) level = r.uniform() < 0.5 ? low : high;
    u[static_cast<size_t>(k)] = level;
  }
  return u;
}

std::vector<double> trueTrace(AirMotor& m, const std::vector<double>& u, std::uint64_t seed) {
  m.reset(seed);
  std::vector<double> y;
  y.reserve(u.size());
  for (double v : u) {
    m.step(v);
    y.push_back(m.state().speedRevPerMin);
  }
  return y;
}

std::vector<double> measuredTrace(AirMotor& m, const std::vector<double>& u, std::uint64_t seed) {
  m.reset(seed);
  std::vector<double> y;
  y.reserve(u.size());
  for (double v : u)
    y.push_back(m.step(v));
  return y;
}

double rms(const std::vector<double>& a) {
  double s = 0.0;
  for (double v : a)
    s += v * v;
  return std::sqrt(s / static_cast<double>(a.size()));
}

double rmsDifference(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (size_t k = 0; k < a.size(); ++k)
    s += (a[k] - b[k]) * (a[k] - b[k]);
  return std::sqrt(s / static_cast<double>(a.size()));
}

}  // namespace

class TestAirMotor : public QObject {
  Q_OBJECT

 private slots:
  void signalsAndPresets();
  void internalStepDividesTs();
  void calibrationOfLowRegion();
  void steadySpeedRisesAboveBreakaway();
  void sweepShowsHysteresis();
  void forwardAndReverseAreMirrorImages_data();
  void forwardAndReverseAreMirrorImages();
  void brakeStopsTheMotor();
  void speedNeverExceedsFreeSpeed();
  void noTorqueWithoutPressureDifference();
  void measurementIsQuantised_data();
  void measurementIsQuantised();
  void measurementFollowsSpeedMagnitude();
  void stepHalvingConverges();
  void deterministicForASeed();
  void seedsDifferOnlyByNoise();
  void validationNamesTheField_data();
  void validationNamesTheField();
  void stepClampsItsInput();
};

void TestAirMotor::signalsAndPresets() {
  auto m = AirMotor::fromPreset("low");
  QVERIFY(m.ok());
  QCOMPARE(m->ts(), 0.055);
  QCOMPARE(m->input().name, std::string("u"));
  QCOMPARE(m->input().unit, std::string("counts"));
  QCOMPARE(m->input().min, -2048.0);
  QCOMPARE(m->input().max, 2047.0);
  QCOMPARE(m->output().unit, std::string("rev/min"));
  QCOMPARE(m->output().min, 0.0);
  QCOMPARE(m->output().max, m->parameters().fullScaleSpeed());
  QCOMPARE(m->safeInput(), 0.0);
  QVERIFY(m->name().find("low") != std::string::npos);
  const auto low = airmotor::simPreset("low");
  QVERIFY(low.has_value());
  QCOMPARE(low->uMin, -850.0);
  QCOMPARE(low->uMax, -650.0);
  QCOMPARE(low->ts, 0.055);
  for (const auto& name : airmotor::simPresetNames()) {
    const auto p = airmotor::simPreset(name);
    QVERIFY(p.has_value());
    QVERIFY(p->motor.validate().ok());
    QVERIFY(p->uMin < p->uMax);
    QVERIFY(!p->description.empty());
  }
  QVERIFY(!airmotor::simPreset("turbo").has_value());
  auto bad = AirMotor::fromPreset("turbo");
  QVERIFY(!bad.ok());
  QVERIFY(bad.message().find("turbo") != std::string::npos);
  QVERIFY(isSentence(bad.message()));
}

void TestAirMotor::internalStepDividesTs() {
  AirMotor m = motorFor(quiet());
  QCOMPARE(m.internalStep(), 0.055 / 55);
  QVERIFY(m.setTs(0.0125).ok());
  QCOMPARE(m.internalStep(), 0.0125 / 13);
  QVERIFY(m.setTs(0.55).ok());
  QCOMPARE(m.internalStep(), 0.55 / 550);
  for (double bad : {0.0, -1.0, std::nan("")}) {
    Status st = m.setTs(bad);
    QVERIFY(!st.ok());
    QVERIFY(st.message().find("ts") != std::string::npos);
    QVERIFY(isSentence(st.message()));
  }
}

void TestAirMotor::calibrationOfLowRegion() {
  // The study's low-speed region: 650 counts barely turns, 850 counts runs near 380 rev/min.
  const AirMotorParameters p = quiet();
  QVERIFY(steadyFromRest(p, -650) <= 30.0);
  QVERIFY(steadyFromRest(p, -650, -850) <= 40.0);
  const double at850 = steadyFromRest(p, -850);
  QVERIFY2(at850 >= 330.0 && at850 <= 430.0, qPrintable(QString::number(at850)));
  // The same with noise and supply fluctuation, seen through the sensor chain.
  auto m = AirMotor::fromPreset("low");
  QVERIFY(m.ok());
  m->reset(3);
  double sum = 0.0;
  for (int k = 0; k < 400; ++k) {
    const double y = m->step(-850);
    if (k >= 200) sum += y;
  }
  const double measured = sum / 200.0;
  QVERIFY2(std::abs(measured - at850) < 5.0, qPrintable(QString::number(measured)));
}

void TestAirMotor::steadySpeedRisesAboveBreakaway() {
  const AirMotorParameters p = quiet();
  for (double c : {0.0, 300.0, 600.0, 640.0, 660.0})
    QCOMPARE(steadyFromRest(p, c), 0.0);
  double previous = 0.0;
  for (double c : {700.0, 750.0, 850.0, 1000.0, 1300.0, 1700.0, 2047.0}) {
    const double v = steadyFromRest(p, c);
    QVERIFY2(v > previous, qPrintable(QString("%1 counts: %2 rev/min").arg(c).arg(v)));
    previous = v;
  }
}

void TestAirMotor::sweepShowsHysteresis() {
  // A slow staircase 600 -> 900 -> 600 counts (4 s per 10-count step).
  AirMotor m = motorFor(quiet());
  m.reset(1);
  std::vector<double> levels;
  for (int c = 600; c <= 900; c += 10)
    levels.push_back(c);
  std::vector<double> up, down;
  for (double c : levels)
    up.push_back(hold(m, c, 4.0));
  for (auto it = levels.rbegin(); it != levels.rend(); ++it)
    down.push_back(hold(m, *it, 4.0));
  std::reverse(down.begin(), down.end());
  int startIndex = -1, stopIndex = -1;
  for (size_t i = 0; i < levels.size(); ++i) {
    if (startIndex < 0 && up[i] > 5.0) startIndex = static_cast<int>(i);
    if (down[i] > 5.0 && stopIndex < 0) stopIndex = static_cast<int>(i);
  }
  QVERIFY(startIndex > 0 && stopIndex >= 0);
  // It starts at a higher command than it stops at ...
  QVERIFY2(stopIndex < startIndex,
           qPrintable(
               QString("start %1, stop %2 counts").arg(levels[startIndex]).arg(levels[stopIndex])));
  // ... and near breakaway runs faster on the way down than on the way up.
  for (int i = stopIndex; i <= startIndex + 2; ++i)
    QVERIFY(down[i] > up[i]);
}

void TestAirMotor::forwardAndReverseAreMirrorImages_data() {
  QTest::addColumn<double>("counts");
  QTest::newRow("700") << 700.0;
  QTest::newRow("850") << 850.0;
  QTest::newRow("1200") << 1200.0;
  QTest::newRow("2047") << 2047.0;
}

void TestAirMotor::forwardAndReverseAreMirrorImages() {
  QFETCH(double, counts);
  AirMotor f = motorFor(quiet());
  AirMotor r = motorFor(quiet());
  f.reset(5);
  r.reset(5);
  for (int k = 0; k < 200; ++k) {
    const double yf = f.step(counts);
    const double yr = r.step(-counts);
    QCOMPARE(yf, yr);  // the encoder sees the magnitude only
    QCOMPARE(f.state().speed, -r.state().speed);
    QCOMPARE(f.state().pressureA, r.state().pressureB);
  }
  QVERIFY(f.state().speed > 0.0);
  QCOMPARE(f.state().bridge, BridgeState::Forward);
  QCOMPARE(r.state().bridge, BridgeState::Reverse);
}

void TestAirMotor::brakeStopsTheMotor() {
  AirMotor m = motorFor(quiet());
  m.reset(1);
  QVERIFY(hold(m, 1500, 10.0) > 500.0);
  m.setBridgeOverride(BridgeState::Brake);
  hold(m, 1500, 5.0);
  QCOMPARE(m.state().bridge, BridgeState::Brake);
  QCOMPARE(m.state().speed, 0.0);
  QVERIFY(m.state().stuck);
  m.setBridgeOverride(std::nullopt);
  QVERIFY(hold(m, 1500, 10.0) > 500.0);
}

void TestAirMotor::speedNeverExceedsFreeSpeed() {
  // The free speed: full command at nominal supply, unloaded.
  const AirMotorParameters p = quiet();
  const double free = steadyFromRest(p, 2047);
  AirMotor m = motorFor(p);
  m.reset(1);
  Random r(11);
  double u = 0.0, peak = 0.0;
  for (int k = 0; k < 20000; ++k) {
    if (k % 40 == 0) u = r.uniform(-2048.0, 2048.0);
    m.step(u);
    peak = std::max(peak, std::abs(m.state().speedRevPerMin));
  }
  QVERIFY2(peak <= free * (1.0 + 1e-9), qPrintable(QString("%1 > %2").arg(peak).arg(free)));
  QVERIFY(peak > 0.9 * free);
}

void TestAirMotor::noTorqueWithoutPressureDifference() {
  // At rest with both ports at the same pressure nothing moves: coast (both to exhaust), brake
  // (both closed), and a command inside the PCV's dead band (PCV output at atmosphere).
  for (auto [bridge, counts] : {std::pair{std::optional<BridgeState>{}, 0.0},
                                std::pair{std::optional<BridgeState>{BridgeState::Brake}, 2047.0},
                                std::pair{std::optional<BridgeState>{}, 300.0},
                                std::pair{std::optional<BridgeState>{}, -300.0}}) {
    AirMotor m = motorFor(quiet());
    m.setBridgeOverride(bridge);
    m.reset(1);
    for (int k = 0; k < 500; ++k) {
      QCOMPARE(m.step(counts), 0.0);
      QCOMPARE(m.state().speed, 0.0);
      QCOMPARE(m.state().pressureA, m.state().pressureB);
      QCOMPARE(m.state().motorTorque, 0.0);
    }
  }
}

void TestAirMotor::measurementIsQuantised_data() {
  QTest::addColumn<int>("bits");
  QTest::newRow("8 bit") << 8;
  QTest::newRow("10 bit") << 10;
  QTest::newRow("12 bit") << 12;
  QTest::newRow("14 bit") << 14;
}

void TestAirMotor::measurementIsQuantised() {
  QFETCH(int, bits);
  AirMotorParameters p;  // with noise: the A/D must still return whole codes
  p.sensor.adcBits = bits;
  AirMotor m = motorFor(p);
  const double lsb = m.speedLsb();
  QCOMPARE(lsb, p.fullScaleSpeed() / std::ldexp(1.0, bits));
  const auto u = prbsInput(2000, -1500, -650, 10, 2);
  for (double y : measuredTrace(m, u, 4)) {
    const double code = y / lsb;
    QVERIFY2(std::abs(code - std::round(code)) < 1e-9, qPrintable(QString::number(y)));
    QVERIFY(y >= 0.0 && y < m.output().max);
  }
}

void TestAirMotor::measurementFollowsSpeedMagnitude() {
  AirMotor m = motorFor(quiet());
  m.reset(1);
  for (double c : {-1200.0, 1200.0, -850.0}) {
    hold(m, c, 10.0);
    const double truth = std::abs(m.state().speedRevPerMin);
    QVERIFY(std::abs(m.measure() - truth) <= m.speedLsb());
  }
  // Above the F2V's range the reading clips at the last code.
  AirMotorParameters p = quiet();
  p.sensor.fullScaleFrequency = 500.0;  // 300 rev/min full scale
  AirMotor clipped = motorFor(p);
  clipped.reset(1);
  hold(clipped, 2047, 10.0);
  QCOMPARE(clipped.measure(), clipped.output().max - clipped.speedLsb());
}

void TestAirMotor::stepHalvingConverges() {
  // Relative RMS difference of the noise-free true speed over a PRBS run in the low region.
  const auto u = prbsInput(2000, -850, -650, 10, 9);
  AirMotorParameters coarse = quiet();
  AirMotorParameters fine = quiet();
  fine.integration.maxStep = coarse.integration.maxStep / 2;
  AirMotor a = motorFor(coarse);
  AirMotor b = motorFor(fine);
  QCOMPARE(b.internalStep(), a.internalStep() / 2);
  const auto ya = trueTrace(a, u, 1);
  const auto yb = trueTrace(b, u, 1);
  const double rel = rmsDifference(ya, yb) / rms(yb);
  QVERIFY2(rel < 0.005, qPrintable(QString::number(rel)));
  QVERIFY(rms(yb) > 100.0);  // the run actually moved the motor
}

void TestAirMotor::deterministicForASeed() {
  const auto u = prbsInput(1000, -850, -650, 10, 3);
  AirMotor a = motorFor(AirMotorParameters{});
  AirMotor b = motorFor(AirMotorParameters{});
  QCOMPARE(measuredTrace(a, u, 42), measuredTrace(b, u, 42));
  // reset() starts over: the same object repeats its run.
  QCOMPARE(measuredTrace(a, u, 42), measuredTrace(a, u, 42));
}

void TestAirMotor::seedsDifferOnlyByNoise() {
  const auto u = prbsInput(1000, -850, -650, 10, 3);
  // Without random effects the seed changes nothing ...
  AirMotor q = motorFor(quiet());
  QCOMPARE(measuredTrace(q, u, 1), measuredTrace(q, u, 2));
  // ... with them, two seeds differ, but only by about the noise level.
  AirMotor m = motorFor(AirMotorParameters{});
  const auto y1 = measuredTrace(m, u, 1);
  const auto y2 = measuredTrace(m, u, 2);
  QVERIFY(y1 != y2);
  const double diff = rmsDifference(y1, y2);
  const double noiseRpm = m.parameters().sensor.noiseVolts / m.parameters().sensor.fullScaleVolts *
                          m.parameters().fullScaleSpeed();
  QVERIFY2(diff < 4.0 * noiseRpm + 2.0 * m.speedLsb(), qPrintable(QString::number(diff)));
  QVERIFY(diff < 0.01 * rms(y1));
}

void TestAirMotor::validationNamesTheField_data() {
  QTest::addColumn<int>("row");
  QTest::addColumn<QString>("field");
  const char* fields[] = {
      "motor.displacement",           "motor.inertia",   "friction.staticTorque",
      "friction.stribeckVelocity",    "supply.pressure", "pcv.deadbandVolts",
      "bridge.exhaust.criticalRatio", "sensor.adcBits",  "integration.maxStep",
      "motor.polytropicIndex"};
  for (int i = 0; i < 10; ++i)
    QTest::newRow(fields[i]) << i << QString(fields[i]);
}

void TestAirMotor::validationNamesTheField() {
  QFETCH(int, row);
  QFETCH(QString, field);
  const std::function<void(AirMotorParameters&)> breakers[] = {
      [](auto& p) { p.motor.displacement = -1e-4; },
      [](auto& p) { p.motor.inertia = 0.0; },
      [](auto& p) { p.friction.staticTorque = p.friction.coulombTorque - 1.0; },
      [](auto& p) { p.friction.stribeckVelocity = std::nan(""); },
      [](auto& p) { p.supply.pressure = 0.5e5; },
      [](auto& p) { p.pcv.deadbandVolts = 12.0; },
      [](auto& p) { p.bridge.exhaust.criticalRatio = 1.2; },
      [](auto& p) { p.sensor.adcBits = 0; },
      [](auto& p) { p.integration.maxStep = 0.0; },
      [](auto& p) { p.motor.polytropicIndex = 2.0; },
  };
  AirMotorParameters p;
  QVERIFY(p.validate().ok());
  breakers[row](p);
  const Status st = p.validate();
  QVERIFY(!st.ok());
  QVERIFY2(QString::fromStdString(st.message()).contains(field), st.message().c_str());
  QVERIFY(isSentence(st.message()));
  auto m = AirMotor::create(p, 0.055);
  QVERIFY(!m.ok());
  QCOMPARE(m.message(), st.message());
}

void TestAirMotor::stepClampsItsInput() {
  AirMotor a = motorFor(AirMotorParameters{});
  AirMotor b = motorFor(AirMotorParameters{});
  a.reset(8);
  b.reset(8);
  for (int k = 0; k < 100; ++k)
    QCOMPARE(a.step(1e6), b.step(2047));
  for (int k = 0; k < 100; ++k)
    QCOMPARE(a.step(-1e6), b.step(-2048));
  for (int k = 0; k < 100; ++k)
    QCOMPARE(a.step(std::nan("")), b.step(0));
  QCOMPARE(a.state().speed, b.state().speed);
}

QTEST_APPLESS_MAIN(TestAirMotor)
#include "test_air_motor.moc"
