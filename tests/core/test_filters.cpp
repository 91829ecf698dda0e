// Tests of the derived-channel filters against exact differences, hand-computed means, the
// closed-form step response and transfer function of the low-pass, and least squares.

#include <QTest>
#include <cctype>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <string>

#include "common/random.h"
#include "signal/filters.h"
#include "support/dense_truth.h"
#include "test_support.h"

using airmotor::test::isSentence;
using airmotor::test::kEps;
using airmotor::test::leastSquaresByQr;
using airmotor::test::vec;

using airmotor::backDifference;
using airmotor::detrend;
using airmotor::DetrendKind;
using airmotor::lowPass;
using airmotor::movingAverage;
using airmotor::Random;

namespace {

double maxAbsDiff(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

}  // namespace

class TestFilters : public QObject {
  Q_OBJECT

 private slots:
  void backDifferenceOfQuadratic();
  void backDifferenceOfRamp();
  void backDifferenceShortRecords();
  void backDifferenceRejectsSampleTime_data();
  void backDifferenceRejectsSampleTime();

  void movingAverageHandValues_data();
  void movingAverageHandValues();
  void movingAveragePreservesConstant();
  void movingAverageCentredPreservesLine();
  void movingAverageRejectsWindow_data();
  void movingAverageRejectsWindow();

  void lowPassStepResponse_data();
  void lowPassStepResponse();
  void lowPassStartsAtFirstSample();
  void lowPassSineAtSteadyState_data();
  void lowPassSineAtSteadyState();
  void lowPassRejectsParameters_data();
  void lowPassRejectsParameters();

  void detrendRemovesLineExactly();
  void detrendResidualIsOrthogonal();
  void detrendMatchesLeastSquares();
  void detrendConstantRemovesMean();
  void detrendShortRecords();
};

void TestFilters::backDifferenceOfQuadratic() {
  // v(k) = c (k ts)^2: v(k) - v(k-1) = c ts^2 (2k - 1), so d(k) = c ts (2k - 1), d(0) = d(1).
  const double ts = 0.055;
  const double c = 3.0;
  const Eigen::Index n = 200;
  Eigen::VectorXd v(n);
  for (Eigen::Index k = 0; k < n; ++k)
    v(k) = c * std::pow(static_cast<double>(k) * ts, 2);
  auto d = backDifference(v, ts);
  QVERIFY(d.ok());
  QCOMPARE(d->size(), n);
  const double tolerance = 16 * kEps * v.cwiseAbs().maxCoeff() / ts;
  for (Eigen::Index k = 1; k < n; ++k) {
    const double exact = c * ts * (2.0 * static_cast<double>(k) - 1.0);
    QVERIFY2(std::abs((*d)(k)-exact) <= tolerance, qPrintable(QString("k=%1").arg(k)));
  }
  QCOMPARE((*d)(0), (*d)(1));
}

void TestFilters::backDifferenceOfRamp() {
  const double ts = 0.01;
  const Eigen::Index n = 101;
  Eigen::VectorXd v(n);
  for (Eigen::Index k = 0; k < n; ++k)
    v(k) = 2.0 - 7.5 * static_cast<double>(k) * ts;
  auto d = backDifference(v, ts);
  QVERIFY(d.ok());
  QVERIFY(maxAbsDiff(*d, Eigen::VectorXd::Constant(n, -7.5)) <= 1e-12);
  // Units: counts per sample become counts per second.
  auto steps = backDifference(vec({0, 1, 2, 3}), 0.5);
  QVERIFY(steps.ok());
  QCOMPARE(*steps, vec({2, 2, 2, 2}));
}

void TestFilters::backDifferenceShortRecords() {
  auto empty = backDifference(Eigen::VectorXd(), 0.1);
  QVERIFY(empty.ok());
  QCOMPARE(empty->size(), Eigen::Index{0});
  auto one = backDifference(vec({4.0}), 0.1);
  QVERIFY(one.ok());
  QCOMPARE(*one, vec({0.0}));
  auto two = backDifference(vec({1.0, 2.0}), 0.25);
  QVERIFY(two.ok());
  QCOMPARE(*two, vec({4.0, 4.0}));
}

void TestFilters::backDifferenceRejectsSampleTime_data() {
  QTest::addColumn<double>("ts");
  QTest::newRow("zero") << 0.0;
  QTest::newRow("negative") << -0.055;
  QTest::newRow("NaN") << std::numeric_limits<double>::quiet_NaN();
  QTest::newRow("infinite") << std::numeric_limits<double>::infinity();
}

void TestFilters::backDifferenceRejectsSampleTime() {
  QFETCH(double, ts);
  auto d = backDifference(vec({1, 2, 3}), ts);
  QVERIFY(!d.ok());
  QVERIFY2(QString::fromStdString(d.message()).contains("sample time ts"), d.message().c_str());
  QVERIFY(isSentence(d.message()));
}

void TestFilters::movingAverageHandValues_data() {
  QTest::addColumn<Eigen::VectorXd>("x");
  QTest::addColumn<qlonglong>("window");
  QTest::addColumn<bool>("centred");
  QTest::addColumn<Eigen::VectorXd>("expected");
  const Eigen::VectorXd x = vec({1, 4, 2, 8, 5});
  QTest::newRow("trailing 1") << x << 1LL << false << x;
  QTest::newRow("trailing 2") << x << 2LL << false << vec({1, 2.5, 3, 5, 6.5});
  QTest::newRow("trailing 3") << x << 3LL << false << vec({1, 2.5, 7.0 / 3, 14.0 / 3, 5});
  QTest::newRow("trailing longer than record")
      << x << 10LL << false << vec({1, 2.5, 7.0 / 3, 15.0 / 4, 4});
  QTest::newRow("centred 1") << x << 1LL << true << x;
  QTest::newRow("centred 3") << x << 3LL << true << vec({1, 7.0 / 3, 14.0 / 3, 5, 5});
  // Shrunk symmetrically at the ends: h = 0, 1, 2, 1, 0.
  QTest::newRow("centred 5") << x << 5LL << true << vec({1, 7.0 / 3, 4, 5, 5});
  QTest::newRow("centred longer than record") << x << 11LL << true << vec({1, 7.0 / 3, 4, 5, 5});
  QTest::newRow("empty") << Eigen::VectorXd() << 3LL << true << Eigen::VectorXd();
}

void TestFilters::movingAverageHandValues() {
  QFETCH(Eigen::VectorXd, x);
  QFETCH(qlonglong, window);
  QFETCH(bool, centred);
  QFETCH(Eigen::VectorXd, expected);
  auto y = movingAverage(x, window, centred);
  QVERIFY2(y.ok(), y.ok() ? "" : y.message().c_str());
  QCOMPARE(y->size(), expected.size());
  for (Eigen::Index k = 0; k < expected.size(); ++k)
    QVERIFY2(std::abs((*y)(k)-expected(k)) <= 4 * kEps * 8,
             qPrintable(QString("k=%1: %2 vs %3").arg(k).arg((*y)(k)).arg(expected(k))));
}

void TestFilters::movingAveragePreservesConstant() {
  const Eigen::VectorXd x = Eigen::VectorXd::Constant(100, -0.7);
  for (Eigen::Index window : {1, 2, 3, 7, 31, 200}) {
    for (bool centred : {false, true}) {
      if (centred && window % 2 == 0) continue;
      auto y = movingAverage(x, window, centred);
      QVERIFY(y.ok());
      QVERIFY2(maxAbsDiff(*y, x) <= 64 * kEps,
               qPrintable(QString("window %1 centred %2").arg(window).arg(centred)));
    }
  }
}

void TestFilters::movingAverageCentredPreservesLine() {
  // A symmetric window leaves a straight line unchanged, ends included.
  Eigen::VectorXd x(50);
  for (Eigen::Index k = 0; k < x.size(); ++k)
    x(k) = 3.0 + 0.25 * static_cast<double>(k);
  auto y = movingAverage(x, 9, true);
  QVERIFY(y.ok());
  QVERIFY(maxAbsDiff(*y, x) <= 1e-13);
  // The trailing one lags by (window - 1) / 2 samples once the window is full.
  auto lag = movingAverage(x, 9, false);
  QVERIFY(lag.ok());
  for (Eigen::Index k = 8; k < x.size(); ++k)
    QVERIFY(std::abs((*lag)(k) - (x(k) - 1.0)) <= 1e-13);
}

void TestFilters::movingAverageRejectsWindow_data() {
  QTest::addColumn<qlonglong>("window");
  QTest::addColumn<bool>("centred");
  QTest::addColumn<QString>("expected");
  QTest::newRow("zero") << 0LL << false << "at least 1";
  QTest::newRow("negative") << -3LL << false << "at least 1";
  QTest::newRow("zero centred") << 0LL << true << "at least 1";
  QTest::newRow("even centred") << 4LL << true << "odd";
  QTest::newRow("two centred") << 2LL << true << "odd";
}

void TestFilters::movingAverageRejectsWindow() {
  QFETCH(qlonglong, window);
  QFETCH(bool, centred);
  QFETCH(QString, expected);
  auto y = movingAverage(vec({1, 2, 3, 4, 5}), window, centred);
  QVERIFY(!y.ok());
  const QString message = QString::fromStdString(y.message());
  QVERIFY2(message.contains(expected) && message.contains("window"), qPrintable(message));
  QVERIFY(message.contains(QString::number(window)));
  QVERIFY(isSentence(y.message()));
}

void TestFilters::lowPassStepResponse_data() {
  QTest::addColumn<double>("ts");
  QTest::addColumn<double>("tau");
  QTest::newRow("study ts, tau 0.5 s") << 0.055 << 0.5;
  QTest::newRow("tau equals ts") << 0.01 << 0.01;
  QTest::newRow("tau much longer") << 0.001 << 10.0;
  QTest::newRow("tau much shorter") << 0.1 << 0.005;
}

void TestFilters::lowPassStepResponse() {
  QFETCH(double, ts);
  QFETCH(double, tau);
  // x(0) = 0 and x(k) = 1 from k = 1: y(0) = 0 and y(k) = 1 - (1 - a)^k = 1 - exp(-k ts / tau),
  // the continuous first-order step response started at t = 0 and sampled k ts later.
  const Eigen::Index n = 2000;
  Eigen::VectorXd x = Eigen::VectorXd::Ones(n);
  x(0) = 0.0;
  auto y = lowPass(x, ts, tau);
  QVERIFY(y.ok());
  QCOMPARE(y->size(), n);
  QCOMPARE((*y)(0), 0.0);
  QVERIFY(std::abs((*y)(1) - (1.0 - std::exp(-ts / tau))) <= 1e-15);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double exact = 1.0 - std::exp(-static_cast<double>(k) * ts / tau);
    QVERIFY2(std::abs((*y)(k)-exact) <= 1e-12,
             qPrintable(QString("k=%1: %2 vs %3").arg(k).arg((*y)(k), 0, 'g', 17).arg(exact)));
  }
}

void TestFilters::lowPassStartsAtFirstSample() {
  auto y = lowPass(Eigen::VectorXd::Constant(10, 42.0), 0.055, 1.0);
  QVERIFY(y.ok());
  QVERIFY(((*y).array() == 42.0).all());
  auto empty = lowPass(Eigen::VectorXd(), 0.055, 1.0);
  QVERIFY(empty.ok());
  QCOMPARE(empty->size(), Eigen::Index{0});
}

void TestFilters::lowPassSineAtSteadyState_data() {
  QTest::addColumn<double>("frequency");  // Hz
  QTest::newRow("0.5 Hz") << 0.5;
  QTest::newRow("3.18 Hz (corner)") << 1.0 / (2 * std::numbers::pi * 0.05);
  QTest::newRow("10 Hz") << 10.0;
  QTest::newRow("40 Hz") << 40.0;
}

void TestFilters::lowPassSineAtSteadyState() {
  QFETCH(double, frequency);
  const double ts = 0.01;
  const double tau = 0.05;
  const double w = 2 * std::numbers::pi * frequency;
  const double a = 1.0 - std::exp(-ts / tau);
  // H(z) = a / (1 - (1 - a) z^-1) at z = exp(j w ts).
  const std::complex<double> h =
      a / (1.0 - (1.0 - a) * std::exp(std::complex<double>(0.0, -w * ts)));
  const Eigen::Index n = 2000;
  Eigen::VectorXd x(n);
  for (Eigen::Index k = 0; k < n; ++k)
    x(k) = std::sin(w * static_cast<double>(k) * ts);
  auto y = lowPass(x, ts, tau);
  QVERIFY(y.ok());
  // The transient decays as (1 - a)^k = exp(-k ts / tau): below 1e-40 after 1000 samples.
  for (Eigen::Index k = 1000; k < n; ++k) {
    const double steady = std::abs(h) * std::sin(w * static_cast<double>(k) * ts + std::arg(h));
    QVERIFY2(std::abs((*y)(k)-steady) <= 1e-12, qPrintable(QString("k=%1").arg(k)));
  }
  // A low-pass: gain below 1 and a phase lag.
  QVERIFY(std::abs(h) < 1.0);
  QVERIFY(std::arg(h) < 0.0);
}

void TestFilters::lowPassRejectsParameters_data() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  QTest::addColumn<double>("ts");
  QTest::addColumn<double>("tau");
  QTest::addColumn<QString>("expected");
  QTest::newRow("ts zero") << 0.0 << 1.0 << "sample time ts";
  QTest::newRow("ts negative") << -1.0 << 1.0 << "sample time ts";
  QTest::newRow("ts NaN") << nan << 1.0 << "sample time ts";
  QTest::newRow("tau zero") << 0.055 << 0.0 << "time constant tau";
  QTest::newRow("tau negative") << 0.055 << -0.5 << "time constant tau";
  QTest::newRow("tau infinite") << 0.055 << inf << "time constant tau";
  QTest::newRow("tau NaN") << 0.055 << nan << "time constant tau";
}

void TestFilters::lowPassRejectsParameters() {
  QFETCH(double, ts);
  QFETCH(double, tau);
  QFETCH(QString, expected);
  auto y = lowPass(vec({1, 2, 3}), ts, tau);
  QVERIFY(!y.ok());
  QVERIFY2(QString::fromStdString(y.message()).contains(expected), y.message().c_str());
  QVERIFY(isSentence(y.message()));
}

void TestFilters::detrendRemovesLineExactly() {
  for (Eigen::Index n : {2, 3, 10, 1001}) {
    Eigen::VectorXd x(n);
    for (Eigen::Index k = 0; k < n; ++k)
      x(k) = -850.0 + 0.37 * static_cast<double>(k);
    const Eigen::VectorXd r = detrend(x);
    QCOMPARE(r.size(), n);
    QVERIFY2(r.cwiseAbs().maxCoeff() <= 1e-12 * x.cwiseAbs().maxCoeff(),
             qPrintable(QString("n=%1: %2").arg(n).arg(r.cwiseAbs().maxCoeff())));
  }
}

void TestFilters::detrendResidualIsOrthogonal() {
  Random random(31);
  const Eigen::Index n = 500;
  Eigen::VectorXd x(n);
  for (Eigen::Index k = 0; k < n; ++k)
    x(k) = 12.0 - 0.05 * static_cast<double>(k) + random.uniform(-1.0, 1.0);
  const Eigen::VectorXd r = detrend(x, DetrendKind::Linear);
  const Eigen::VectorXd k = Eigen::VectorXd::LinSpaced(n, 0.0, static_cast<double>(n - 1));
  QVERIFY(std::abs(r.sum()) <= 1e-10);
  QVERIFY(std::abs(r.dot(k)) <= 1e-10 * k.norm() * r.norm());
  // And adding any line to the data does not change the residual.
  const Eigen::VectorXd shifted = x + (3.0 + 0.2 * k.array()).matrix();
  QVERIFY(maxAbsDiff(detrend(shifted), r) <= 1e-11);
}

void TestFilters::detrendMatchesLeastSquares() {
  Random random(32);
  const Eigen::Index n = 64;
  Eigen::VectorXd x(n);
  for (Eigen::Index k = 0; k < n; ++k)
    x(k) = random.uniform(-3.0, 5.0);
  Eigen::MatrixXd a(n, 2);
  a.col(0).setOnes();
  a.col(1) = Eigen::VectorXd::LinSpaced(n, 0.0, static_cast<double>(n - 1));
  const Eigen::VectorXd coefficients = leastSquaresByQr(a, x);
  QVERIFY(maxAbsDiff(detrend(x), x - a * coefficients) <= 1e-12);
}

void TestFilters::detrendConstantRemovesMean() {
  const Eigen::VectorXd x = vec({1, 4, 2, 8, 5});
  const Eigen::VectorXd r = detrend(x, DetrendKind::Constant);
  QVERIFY(maxAbsDiff(r, vec({-3, 0, -2, 4, 1})) <= 4 * kEps * 8);
  // A line keeps its slope.
  const Eigen::VectorXd ramp = vec({0, 1, 2, 3});
  QVERIFY(maxAbsDiff(detrend(ramp, DetrendKind::Constant), vec({-1.5, -0.5, 0.5, 1.5})) <= 1e-15);
}

void TestFilters::detrendShortRecords() {
  QCOMPARE(detrend(Eigen::VectorXd()).size(), Eigen::Index{0});
  QCOMPARE(detrend(Eigen::VectorXd(), DetrendKind::Constant).size(), Eigen::Index{0});
  // MATLAB's detrend of a scalar is 0, whichever the kind.
  QCOMPARE(detrend(vec({7.5})), vec({0.0}));
  QCOMPARE(detrend(vec({7.5}), DetrendKind::Constant), vec({0.0}));
  QVERIFY(detrend(vec({2.0, -3.0})).cwiseAbs().maxCoeff() <= 4 * kEps);
}

QTEST_APPLESS_MAIN(TestFilters)
#include "test_filters.moc"
