// Tests of LinearPlant (core/engine/plant/linear_plant.h) against independent closed forms: the
// first-order ZOH step response, a second-order recursion by hand, steady states, an identified
// ARX model's own free run, and the errors bad coefficients give.

#include <QTest>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "common/random.h"
#include "model/arx.h"
#include "plant/linear_plant.h"
#include "plant/model_plant.h"
#include "test_support.h"

using airmotor::ArxModel;
using airmotor::Channel;
using airmotor::LinearCoefficients;
using airmotor::LinearPlant;
using airmotor::LinearPlantOptions;
using airmotor::ModelPlant;
using airmotor::ModelPlantOptions;
using airmotor::NarxStructure;
using airmotor::Random;
using airmotor::Result;
using airmotor::TimeSeries;
using airmotor::test::isSentence;
using airmotor::test::vec;

Q_DECLARE_METATYPE(NarxStructure)

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

LinearPlant secondOrder() {
  LinearCoefficients c;
  c.a = vec({-1.5, 0.7});
  c.b = vec({0.5, 0.25});
  c.nk = 2;
  c.offset = 0.1;
  LinearPlantOptions o;
  o.input = {"u", "V", -2.0, 2.0};
  o.restInput = 1.0;
  return LinearPlant::create(0.1, c, o).value();
}

// A record of a stable linear system with white inputs in [0, 6) and a little equation noise,
// at ts = 0.05 s, for fitting ARX models.
TimeSeries linearRecord(Random& random, Eigen::Index n) {
  Eigen::VectorXd u(n), y = Eigen::VectorXd::Zero(n);
  for (Eigen::Index k = 0; k < n; ++k)
    u(k) = random.uniform(0.0, 6.0);
  for (Eigen::Index k = 3; k < n; ++k)
    y(k) = 1.2 * y(k - 1) - 0.45 * y(k - 2) + 0.05 * y(k - 3) + 0.7 * u(k - 1) + 0.2 * u(k - 2) +
           0.1 * u(k) + 1.5 + 0.05 * random.uniform(-1.0, 1.0);
  auto made = TimeSeries::create(0.05, {{"u", "V", u}}, {{"y", "rev/min", y}});
  Q_ASSERT(made.ok());
  return *made;
}

void expectError(const Result<LinearPlant>& plant, const char* field) {
  QVERIFY(!plant.ok());
  QVERIFY2(isSentence(plant.message()), plant.message().c_str());
  QVERIFY2(plant.message().find(field) != std::string::npos, plant.message().c_str());
}

}  // namespace

class TestLinearPlant : public QObject {
  Q_OBJECT

 private slots:
  void firstOrderStepResponse_data();
  void firstOrderStepResponse();
  void secondOrderFollowsTheRecursion();
  void steadyStatesAndRest();
  void fromArxRunsAsSimulate_data();
  void fromArxRunsAsSimulate();
  void fromArxWithNkZeroHoldsTheInput();
  void clampsAndTakesNanAsRest();
  void defaultRangesAndNames();
  void rejectsBadCoefficients();
};

void TestLinearPlant::firstOrderStepResponse_data() {
  QTest::addColumn<double>("ts");
  QTest::addColumn<double>("gain");
  QTest::addColumn<double>("tau");
  QTest::addColumn<int>("delay");
  QTest::newRow("slow") << 0.01 << 2.5 << 0.3 << 0;
  QTest::newRow("dead time") << 0.055 << -1.2 << 0.8 << 3;
  QTest::newRow("fast") << 0.1 << 4.0 << 0.05 << 1;
  QTest::newRow("tiny ts / tau") << 1e-4 << 1.0 << 10.0 << 2;
}

// The exact response of K / (tau s + 1) to a unit step held from t = 0, sampled: with d samples
// of dead time, y(k) = K (1 - exp(-(k - d) ts / tau)) for k >= d, and 0 before.
void TestLinearPlant::firstOrderStepResponse() {
  QFETCH(double, ts);
  QFETCH(double, gain);
  QFETCH(double, tau);
  QFETCH(int, delay);
  Result<LinearPlant> plant = LinearPlant::firstOrder(ts, gain, tau, delay);
  QVERIFY2(plant.ok(), plant.ok() ? "" : plant.message().c_str());
  const LinearCoefficients& c = plant->coefficients();
  QCOMPARE(c.nk, 1 + delay);
  QVERIFY(std::abs(c.a(0) + std::exp(-ts / tau)) <= 1e-16);
  // 1 - exp(-ts / tau) to full precision, also for ts << tau.
  QVERIFY(std::abs(c.b(0) + gain * std::expm1(-ts / tau)) <= 1e-15 * std::abs(c.b(0)));
  QCOMPARE(plant->measure(), 0.0);
  QCOMPARE(plant->safeInput(), 0.0);
  for (int k = 1; k <= 2000; ++k) {
    const double y = plant->step(1.0);
    const double expected = k < delay ? 0.0 : gain * -std::expm1(-(k - delay) * ts / tau);
    QVERIFY2(
        std::abs(y - expected) <= 1e-12 * std::abs(gain),
        qPrintable(QString("k %1: %2 vs %3").arg(k).arg(y, 0, 'g', 17).arg(expected, 0, 'g', 17)));
  }
}

// y(k+1) = 1.5 y(k) - 0.7 y(k-1) + 0.5 u(k-1) + 0.25 u(k-2) + 0.1, by hand from rest at u = 1,
// with inputs beyond the limits -2 .. 2 clamped.
void TestLinearPlant::secondOrderFollowsTheRecursion() {
  LinearPlant plant = secondOrder();
  const double rest = (0.75 * 1.0 + 0.1) / (1.0 - 1.5 + 0.7);
  QVERIFY(std::abs(plant.measure() - rest) <= 1e-15 * rest);
  const int n = 300;
  const int o = 2;  // y[o + k] = y(k), u[o + k] = u(k); k = -2, -1 are the rest
  std::vector<double> y(n + o + 1, rest), u(n + o + 1, 1.0);
  Random random(12);
  double largest = 0.0;
  std::vector<double> got(n + o + 1, 0.0);
  for (int k = 0; k < n; ++k) {
    const double wanted = random.uniform(-3.0, 3.0);
    u[o + k] = std::clamp(wanted, -2.0, 2.0);
    y[o + k + 1] =
        1.5 * y[o + k] - 0.7 * y[o + k - 1] + 0.5 * u[o + k - 1] + 0.25 * u[o + k - 2] + 0.1;
    got[o + k + 1] = plant.step(wanted);
    largest = std::max(largest, std::abs(y[o + k + 1]));
  }
  for (int k = 1; k <= n; ++k)
    QVERIFY2(std::abs(got[o + k] - y[o + k]) <= 1e-12 * largest,
             qPrintable(QString("k %1: %2 vs %3").arg(k).arg(got[o + k]).arg(y[o + k])));
}

void TestLinearPlant::steadyStatesAndRest() {
  LinearPlant plant = secondOrder();
  // Held at u, the output goes to (sum b u + c) / (1 + sum a).
  double y = 0.0;
  for (int k = 0; k < 3000; ++k)
    y = plant.step(-0.5);
  const double expected = (0.75 * -0.5 + 0.1) / 0.2;
  QVERIFY2(std::abs(y - expected) <= 1e-9, qPrintable(QString::number(y - expected)));
  QVERIFY(std::abs(plant.coefficients().steadyState(-0.5) - expected) <= 1e-14);
  // reset() is the rest at restInput, and a fixed point there.
  plant.reset(5);
  const double rest = plant.measure();
  QVERIFY(std::abs(rest - 4.25) <= 1e-14);
  for (int k = 0; k < 100; ++k)
    QVERIFY(std::abs(plant.step(plant.safeInput()) - rest) <= 1e-12);
  // An integrator has no steady state: rest at 0, and 0 stays.
  LinearCoefficients integrator;
  integrator.a = vec({-1.0});
  integrator.b = vec({0.5});
  LinearPlant sum = LinearPlant::create(1.0, integrator).value();
  QCOMPARE(integrator.steadyState(2.0), 0.0);
  QCOMPARE(sum.measure(), 0.0);
  QCOMPARE(sum.step(0.0), 0.0);
  QCOMPARE(sum.step(2.0), 1.0);
  QCOMPARE(sum.step(2.0), 2.0);
  QCOMPARE(sum.output().min, -kInf);
  // A finite impulse response (no a): the rest is sum b u + c.
  LinearCoefficients fir;
  fir.b = vec({1.0, 2.0, 3.0});
  fir.offset = -1.0;
  LinearPlantOptions at2;
  at2.restInput = 2.0;
  LinearPlant moving = LinearPlant::create(1.0, fir, at2).value();
  QCOMPARE(moving.measure(), 11.0);
  QCOMPARE(moving.step(0.0), 11.0 - 2.0);  // y(k+1) = u(k) + 2 u(k-1) + 3 u(k-2) - 1
  QCOMPARE(moving.step(0.0), 11.0 - 2.0 - 4.0);
  QCOMPARE(moving.step(0.0), -1.0);
}

void TestLinearPlant::fromArxRunsAsSimulate_data() {
  QTest::addColumn<NarxStructure>("structure");
  QTest::newRow("ny 2 nu 2 nk 1") << NarxStructure{2, 2, 1, 1};
  QTest::newRow("ny 1 nu 3 nk 2") << NarxStructure{1, 3, 2, 1};
  QTest::newRow("ny 3 nu 2 nk 1") << NarxStructure{3, 2, 1, 1};
  QTest::newRow("ny 2 nu 1 nk 3") << NarxStructure{2, 1, 3, 1};
  QTest::newRow("ny 0 nu 2 nk 1") << NarxStructure{0, 2, 1, 1};
}

// The truth is ArxModel::simulate (normalised units, simulateNarx) on a record that starts at the
// plant's rest: its first maxLag samples are the rest input and output.
void TestLinearPlant::fromArxRunsAsSimulate() {
  QFETCH(NarxStructure, structure);
  Random random(31);
  const Result<ArxModel> model = ArxModel::fit(structure, linearRecord(random, 600));
  QVERIFY2(model.ok(), model.ok() ? "" : model.message().c_str());
  LinearPlantOptions options;
  options.restInput = 3.0;
  Result<LinearPlant> plant = LinearPlant::fromArx(*model, 0.05, options);
  QVERIFY2(plant.ok(), plant.ok() ? "" : plant.message().c_str());
  // The rest: the ARX's steady state in engineering units, sum a y + sum b u + c = y.
  const Eigen::VectorXd theta = model->engineeringCoefficients();
  const int ny = structure.ny, nu = structure.nu;
  const double steady =
      (theta.segment(ny, nu).sum() * 3.0 + theta(ny + nu)) / (1.0 - theta.head(ny).sum());
  QVERIFY2(std::abs(plant->measure() - steady) <= 1e-12 * std::abs(steady),
           qPrintable(QString::number(plant->measure() - steady)));

  const Eigen::Index n = 400;
  const int lag = structure.maxLag();
  Eigen::VectorXd u(n), y = Eigen::VectorXd::Zero(n);
  const double lo = model->normalisation().inputs[0].xMin;
  const double hi = model->normalisation().inputs[0].xMax;
  for (Eigen::Index k = 0; k < n; ++k)
    u(k) = k < lag ? 3.0 : random.uniform(lo, hi);
  y.head(lag).setConstant(plant->measure());
  auto record = TimeSeries::create(0.05, {{"u", "V", u}}, {{"y", "rev/min", y}});
  QVERIFY(record.ok());
  const Eigen::VectorXd expected = model->simulate(*record);
  const double scale = expected.cwiseAbs().maxCoeff();
  for (Eigen::Index k = std::max(lag - 1, 0); k + 1 < n; ++k) {
    const double got = plant->step(u(k));
    if (k + 1 < lag) continue;
    QVERIFY2(std::abs(got - expected(k + 1)) <= 1e-12 * scale,
             qPrintable(QString("k %1: %2 vs %3").arg(k + 1).arg(got).arg(expected(k + 1))));
  }
}

// An ARX with nk = 0 needs u(k+1); held, it is u(k): b_0 + b_1 on u(k) at nk = 1. The same hold
// as the model stepper's, run by ModelPlant on the model itself.
void TestLinearPlant::fromArxWithNkZeroHoldsTheInput() {
  const NarxStructure s{2, 3, 0, 1};
  Random random(41);
  const Result<ArxModel> model = ArxModel::fit(s, linearRecord(random, 600));
  QVERIFY(model.ok());
  LinearPlantOptions options;
  options.restInput = 2.0;
  LinearPlant plant = LinearPlant::fromArx(*model, 0.05, options).value();
  const Eigen::VectorXd theta = model->engineeringCoefficients();
  QCOMPARE(plant.coefficients().nk, 1);
  QCOMPARE(plant.coefficients().b.size(), Eigen::Index(2));
  QCOMPARE(plant.coefficients().b(0), theta(2) + theta(3));
  QCOMPARE(plant.coefficients().b(1), theta(4));
  ModelPlantOptions mo;
  mo.ts = 0.05;
  mo.restInput = 2.0;
  ModelPlant twin = ModelPlant::create(model->clone(), mo).value();
  QVERIFY(std::abs(twin.measure() - plant.measure()) <= 1e-9 * std::abs(plant.measure()));
  // From the same rest (the twin's found by settling), the same free run.
  double scale = 1.0, worst = 0.0;
  std::vector<double> a, b;
  for (int k = 0; k < 300; ++k) {
    const double u = random.uniform(0.5, 5.5);
    a.push_back(plant.step(u));
    b.push_back(twin.step(u));
    scale = std::max(scale, std::abs(a.back()));
    worst = std::max(worst, std::abs(a.back() - b.back()));
  }
  QVERIFY2(worst <= 1e-9 * scale, qPrintable(QString::number(worst / scale)));
}

void TestLinearPlant::clampsAndTakesNanAsRest() {
  LinearPlant a = secondOrder();
  LinearPlant b = secondOrder();
  for (double u : {5.0, -7.0, 0.5, std::nan(""), 1e300, -kInf})
    QCOMPARE(a.step(u), b.step(std::isnan(u) ? 1.0 : std::clamp(u, -2.0, 2.0)));
}

void TestLinearPlant::defaultRangesAndNames() {
  LinearPlant plant = secondOrder();
  // Steady states at the limits -2 .. 2: -7 .. 8, widened by 7.5 on either side.
  QCOMPARE(plant.output().min, -14.5);
  QCOMPARE(plant.output().max, 15.5);
  QCOMPARE(plant.input().name, std::string("u"));
  QCOMPARE(plant.output().name, std::string("y"));
  QCOMPARE(plant.name(), std::string("linear"));
  QCOMPARE(plant.ts(), 0.1);
  QVERIFY(plant.setTs(0.1).ok());
  const airmotor::Status st = plant.setTs(0.2);
  QVERIFY(!st.ok());
  QVERIFY2(isSentence(st.message()), st.message().c_str());
  QVERIFY2(st.message().find("0.1") != std::string::npos &&
               st.message().find("0.2") != std::string::npos,
           st.message().c_str());
  // No limits: unbounded input and output, rest at zero.
  LinearPlant free = LinearPlant::firstOrder(0.1, 2.0, 1.0, 0).value();
  QCOMPARE(free.input().min, -kInf);
  QCOMPARE(free.input().max, kInf);
  QCOMPARE(free.output().max, kInf);
  QCOMPARE(free.safeInput(), 0.0);
  QVERIFY2(free.name().find("first order") != std::string::npos, free.name().c_str());
  // Limits 1 .. 3 without zero: rest at 1.
  LinearPlantOptions o;
  o.input = {"valve", "%", 1.0, 3.0};
  LinearPlant limited = LinearPlant::firstOrder(0.1, 2.0, 1.0, 0, o).value();
  QCOMPARE(limited.safeInput(), 1.0);
  QVERIFY(std::abs(limited.measure() - 2.0) <= 1e-14);
  QCOMPARE(limited.input().name, std::string("valve"));
  // fromArx: the training ranges.
  Random random(51);
  const TimeSeries data = linearRecord(random, 400);
  const ArxModel arx = ArxModel::fit(NarxStructure{2, 2, 1, 1}, data).value();
  LinearPlant identified = LinearPlant::fromArx(arx, 0.05).value();
  QCOMPARE(identified.input().min, data.u().minCoeff());
  QCOMPARE(identified.input().max, data.u().maxCoeff());
  const double ylo = data.y().minCoeff(), yhi = data.y().maxCoeff();
  QCOMPARE(identified.output().min, ylo - 0.5 * (yhi - ylo));
  QCOMPARE(identified.safeInput(), data.u().minCoeff());  // the limit nearest to zero
}

void TestLinearPlant::rejectsBadCoefficients() {
  const double nan = std::nan("");
  const auto with = [](Eigen::VectorXd a, Eigen::VectorXd b, int nk, double offset) {
    LinearCoefficients c;
    c.a = std::move(a);
    c.b = std::move(b);
    c.nk = nk;
    c.offset = offset;
    return LinearPlant::create(0.1, c);
  };
  expectError(with(vec({nan}), vec({1.0}), 1, 0.0), "a_1");
  expectError(with(vec({0.5, kInf}), vec({1.0}), 1, 0.0), "a_2");
  expectError(with(vec({0.5}), Eigen::VectorXd(), 1, 0.0), "b_0");
  expectError(with(vec({0.5}), vec({1.0, nan}), 1, 0.0), "b_1");
  expectError(with(vec({0.5}), vec({1.0}), 0, 0.0), "nk");
  expectError(with(vec({0.5}), vec({1.0}), -3, 0.0), "nk");
  expectError(with(vec({0.5}), vec({1.0}), 1, nan), "offset");
  expectError(with(vec({0.5}), Eigen::VectorXd::Ones(10001), 1, 0.0), "b");
  expectError(with(Eigen::VectorXd::Zero(10001), vec({1.0}), 1, 0.0), "a");
  LinearCoefficients ok;
  ok.b = vec({1.0});
  expectError(LinearPlant::create(0.0, ok), "ts");
  expectError(LinearPlant::create(nan, ok), "ts");
  LinearPlantOptions o;
  o.input = {"u", "", 2.0, 1.0};
  expectError(LinearPlant::create(0.1, ok, o), "input limits");
  o = {};
  o.output = {"y", "", 0.0, nan};
  expectError(LinearPlant::create(0.1, ok, o), "output range");
  o = {};
  o.input = {"u", "", -1.0, 1.0};
  o.restInput = 4.0;
  expectError(LinearPlant::create(0.1, ok, o), "rest input");
  expectError(LinearPlant::firstOrder(0.1, 1.0, 0.0, 0), "tau");
  expectError(LinearPlant::firstOrder(0.1, nan, 1.0, 0), "gain");
  expectError(LinearPlant::firstOrder(0.1, 1.0, 1.0, -1), "dead time");
  expectError(LinearPlant::firstOrder(-0.1, 1.0, 1.0, 0), "ts");
  Random random(61);
  Eigen::VectorXd u1(200), u2(200), y(200);
  for (Eigen::Index k = 0; k < 200; ++k) {
    u1(k) = random.uniform(0.0, 1.0);
    u2(k) = random.uniform(0.0, 1.0);
    y(k) = random.uniform(0.0, 1.0);
  }
  const TimeSeries two =
      TimeSeries::create(0.05, {{"u1", "V", u1}, {"u2", "V", u2}}, {{"y", "", y}}).value();
  const ArxModel arx = ArxModel::fit(NarxStructure{1, 1, 1, 2}, two).value();
  expectError(LinearPlant::fromArx(arx, 0.05), "2 input");
}

QTEST_APPLESS_MAIN(TestLinearPlant)
#include "test_linear_plant.moc"
