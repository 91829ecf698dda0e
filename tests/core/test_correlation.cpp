// Tests of the Billings & Voon residual correlation tests against a direct computation written
// out here, the known autocorrelation of an AR(1) residual, the false-alarm rate on white
// residuals, and a system with a u^2 term that a linear ARX model misses.

#include <QTest>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "common/random.h"
#include "support/dense_truth.h"
#include "test_support.h"
#include "validate/correlation.h"

using airmotor::test::isSentence;
using airmotor::test::leastSquaresByQr;
using airmotor::test::vec;

using airmotor::CorrelationKind;
using airmotor::correlationKindName;
using airmotor::CorrelationOptions;
using airmotor::CorrelationSuite;
using airmotor::CorrelationTest;
using airmotor::correlationTests;
using airmotor::Random;

namespace {

using Series = std::vector<double>;

constexpr CorrelationKind kKinds[] = {CorrelationKind::Ee, CorrelationKind::Ue,
                                      CorrelationKind::U2e, CorrelationKind::U2e2,
                                      CorrelationKind::Eeu};

// Standard normal samples by Box-Muller from the platform-independent uniform source.
double gaussian(Random& rng) {
  const double r = std::sqrt(-2.0 * std::log(1.0 - rng.uniform()));
  return r * std::cos(2.0 * std::numbers::pi * rng.uniform());
}

Series toSeries(const Eigen::VectorXd& x) {
  return Series(x.data(), x.data() + x.size());
}

// --- The reference: every definition of docs/validation.md written out as plain loops. ---

Series minusMean(const Series& x) {
  double sum = 0.0;
  for (double v : x)
    sum += v;
  const double mean = sum / static_cast<double>(x.size());
  Series out;
  for (double v : x)
    out.push_back(v - mean);
  return out;
}

double sumOfSquares(const Series& x) {
  double s = 0.0;
  for (double v : x)
    s += v * v;
  return s;
}

// sum_t v(t) w(t + tau) over the t where both exist, over sqrt(sum v^2 sum w^2).
double direct(const Series& v, const Series& w, int tau) {
  const long n = static_cast<long>(v.size());
  double sum = 0.0;
  for (long t = 0; t < n; ++t) {
    const long s = t + tau;
    if (s >= 0 && s < n) sum += v[t] * w[s];
  }
  return sum / std::sqrt(sumOfSquares(v) * sumOfSquares(w));
}

struct Reference {
  Series e1, u1, u2, e2, eu;  // e', u', (u'^2)', (e'^2)', (e'u')'

  Reference(const Series& e, const Series& u) : e1(minusMean(e)), u1(minusMean(u)) {
    Series uu, ee, prod;
    for (std::size_t t = 0; t < e.size(); ++t) {
      uu.push_back(u1[t] * u1[t]);
      ee.push_back(e1[t] * e1[t]);
      prod.push_back(e1[t] * u1[t]);
    }
    u2 = minusMean(uu);
    e2 = minusMean(ee);
    eu = minusMean(prod);
  }

  double value(CorrelationKind kind, int tau) const {
    switch (kind) {
      case CorrelationKind::Ee:
        return direct(e1, e1, tau);
      case CorrelationKind::Ue:
        return direct(u1, e1, tau);
      case CorrelationKind::U2e:
        return direct(u2, e1, tau);
      case CorrelationKind::U2e2:
        return direct(u2, e2, tau);
      case CorrelationKind::Eeu: {
        // corr(e'(t), (e'u')'(t - 1 - tau)), written in its own indexing.
        const long n = static_cast<long>(e1.size());
        double sum = 0.0;
        for (long t = 0; t < n; ++t) {
          const long s = t - 1 - tau;
          if (s >= 0) sum += e1[t] * eu[s];
        }
        return sum / std::sqrt(sumOfSquares(e1) * sumOfSquares(eu));
      }
    }
    return 0.0;
  }
};

Eigen::VectorXd whiteNoise(Random& rng, Eigen::Index n, double scale = 1.0, double mean = 0.0) {
  Eigen::VectorXd x(n);
  for (Eigen::Index t = 0; t < n; ++t)
    x(t) = mean + scale * gaussian(rng);
  return x;
}

Eigen::VectorXd uniformNoise(Random& rng, Eigen::Index n, double a, double b) {
  Eigen::VectorXd x(n);
  for (Eigen::Index t = 0; t < n; ++t)
    x(t) = rng.uniform(a, b);
  return x;
}

double maxAbsValue(const CorrelationTest& t) {
  double m = 0.0;
  for (std::size_t i = 0; i < t.values.size(); ++i)
    if (!(t.kind == CorrelationKind::Ee && t.lags[i] == 0)) m = std::max(m, std::abs(t.values[i]));
  return m;
}

}  // namespace

class TestCorrelation : public QObject {
  Q_OBJECT

 private slots:
  void names();
  void layout();
  void matchesDirectComputation_data();
  void matchesDirectComputation();
  void verdictListsTheLagsOutside();
  void independentOfThreadCount();
  void invariantToOffsets();
  void whiteResidualsFalseAlarmRate();
  void allowedCountIsTheBinomialQuantile();
  void ar1Autocorrelation();
  void squaredInputTermFailsLinearModel();
  void twoLevelInputMakesSquareTestsNotApplicable();
  void unbalancedTwoLevelInputRepeatsLinearTest();
  void rejects_data();
  void rejects();
};

void TestCorrelation::names() {
  QCOMPARE(correlationKindName(CorrelationKind::Ee), std::string_view("ee"));
  QCOMPARE(correlationKindName(CorrelationKind::Ue), std::string_view("ue"));
  QCOMPARE(correlationKindName(CorrelationKind::U2e), std::string_view("u2e"));
  QCOMPARE(correlationKindName(CorrelationKind::U2e2), std::string_view("u2e2"));
  QCOMPARE(correlationKindName(CorrelationKind::Eeu), std::string_view("eeu"));
}

void TestCorrelation::layout() {
  Random rng(1);
  const Eigen::Index n = 400;
  CorrelationOptions o;
  o.maxLag = 5;
  o.criticalZ = 2.5;
  auto suite = correlationTests(whiteNoise(rng, n), uniformNoise(rng, n, -1, 1), o);
  QVERIFY2(suite.ok(), suite.ok() ? "" : suite.message().c_str());
  for (std::size_t i = 0; i < 5; ++i) {
    const CorrelationTest& t = suite->tests[i];
    QCOMPARE(t.kind, kKinds[i]);
    QCOMPARE(&suite->test(kKinds[i]), &t);
    const int first = t.kind == CorrelationKind::Eeu ? 0 : -5;
    QCOMPARE(t.lags.size(), static_cast<std::size_t>(6 - first));
    for (std::size_t k = 0; k < t.lags.size(); ++k)
      QCOMPARE(t.lags[k], first + static_cast<int>(k));
    QCOMPARE(t.values.size(), t.lags.size());
    QCOMPARE(t.band, 2.5 / 20.0);  // criticalZ / sqrt(400)
    QVERIFY(t.notApplicable.empty());
  }
  const CorrelationTest& ee = suite->test(CorrelationKind::Ee);
  QVERIFY(std::abs(ee.values[5] - 1.0) < 1e-15);  // lag 0
  for (int k = 1; k <= 5; ++k)
    QCOMPARE(ee.values[static_cast<std::size_t>(5 - k)],
             ee.values[static_cast<std::size_t>(5 + k)]);
}

void TestCorrelation::matchesDirectComputation_data() {
  QTest::addColumn<qlonglong>("samples");
  QTest::addColumn<int>("maxLag");
  QTest::addColumn<int>("seed");
  QTest::newRow("short") << 57LL << 7 << 3;
  QTest::newRow("lag 0 only") << 12LL << 0 << 4;
  QTest::newRow("shortest, N = L + 2") << 9LL << 7 << 5;
  // Over several chunks and blocks of the implementation, with a partial last chunk.
  QTest::newRow("several chunks") << 150001LL << 3 << 6;
}

void TestCorrelation::matchesDirectComputation() {
  QFETCH(qlonglong, samples);
  QFETCH(int, maxLag);
  QFETCH(int, seed);
  Random rng(static_cast<std::uint64_t>(seed));
  // Offsets on both series: the definitions remove the means before forming u'^2 and e'u'.
  const Eigen::VectorXd e = whiteNoise(rng, samples, 0.7, -0.3);
  Eigen::VectorXd u = uniformNoise(rng, samples, 2.0, 8.0);
  for (Eigen::Index t = 1; t < samples; ++t)
    u(t) += 0.5 * e(t - 1) * e(t - 1);  // some real correlation, so the values are not all ~0
  CorrelationOptions o;
  o.maxLag = maxLag;
  auto suite = correlationTests(e, u, o);
  QVERIFY2(suite.ok(), suite.ok() ? "" : suite.message().c_str());
  const Reference ref(toSeries(e), toSeries(u));
  double largest = 0.0;
  for (CorrelationKind kind : kKinds) {
    const CorrelationTest& t = suite->test(kind);
    for (std::size_t i = 0; i < t.lags.size(); ++i) {
      const double expected = ref.value(kind, t.lags[i]);
      largest = std::max(largest, std::abs(expected));
      QVERIFY2(std::abs(t.values[i] - expected) < 1e-12,
               qPrintable(QString("%1 lag %2: %3, direct %4")
                              .arg(QString::fromUtf8(correlationKindName(kind).data()))
                              .arg(t.lags[i])
                              .arg(t.values[i], 0, 'g', 17)
                              .arg(expected, 0, 'g', 17)));
    }
  }
  QVERIFY(largest > 0.05);
}

void TestCorrelation::verdictListsTheLagsOutside() {
  // e(t) = w(t) + w(t - 3): phi_ee(+-3) = 0.5, far outside the band at N = 5000.
  Random rng(8);
  const Eigen::Index n = 5000;
  const Eigen::VectorXd w = whiteNoise(rng, n + 3);
  const Eigen::VectorXd e = w.tail(n) + w.head(n);
  auto suite = correlationTests(e, uniformNoise(rng, n, -1, 1));
  QVERIFY(suite.ok());
  for (const CorrelationTest& t : suite->tests) {
    std::vector<int> outside;
    for (std::size_t i = 0; i < t.lags.size(); ++i)
      if (std::abs(t.values[i]) > t.band && !(t.kind == CorrelationKind::Ee && t.lags[i] == 0))
        outside.push_back(t.lags[i]);
    QCOMPARE(t.outside, outside);
    // The verdict, recomputed: distinct lags outside (ee: +-tau once) within the allowance,
    // and none beyond the limit.
    int count = 0;
    bool beyond = false;
    for (std::size_t i = 0; i < t.lags.size(); ++i) {
      if (t.kind == CorrelationKind::Ee && t.lags[i] <= 0) continue;
      count += std::abs(t.values[i]) > t.band;
      beyond = beyond || std::abs(t.values[i]) > t.limit;
    }
    QCOMPARE(t.pass, count <= t.allowed && !beyond);
    QVERIFY(t.limit > t.band);
  }
  const CorrelationTest& ee = suite->test(CorrelationKind::Ee);
  QVERIFY(!ee.pass);
  QVERIFY(!suite->allPass());
  QVERIFY(std::find(ee.outside.begin(), ee.outside.end(), 0) == ee.outside.end());
  QVERIFY(std::find(ee.outside.begin(), ee.outside.end(), 3) != ee.outside.end());
  QVERIFY(std::find(ee.outside.begin(), ee.outside.end(), -3) != ee.outside.end());
  QVERIFY(std::abs(ee.values[20 + 3] - 0.5) < 4.0 / std::sqrt(double(n)));
}

void TestCorrelation::independentOfThreadCount() {
  Random rng(9);
  const Eigen::Index n = 300000;
  const Eigen::VectorXd e = whiteNoise(rng, n);
  const Eigen::VectorXd u = uniformNoise(rng, n, -1, 1);
  CorrelationOptions one;
  one.threads = 1;
  auto a = correlationTests(e, u, one);
  QVERIFY(a.ok());
  for (int threads : {2, 3, 0}) {
    CorrelationOptions o;
    o.threads = threads;
    auto b = correlationTests(e, u, o);
    QVERIFY(b.ok());
    for (std::size_t i = 0; i < 5; ++i)
      QVERIFY(a->tests[i].values == b->tests[i].values);  // bit for bit
  }
}

void TestCorrelation::invariantToOffsets() {
  // An offset on the input (DAC counts around -750) or a biased residual changes nothing: the
  // means go before u^2 and e u are formed.
  Random rng(10);
  const Eigen::Index n = 3000;
  const Eigen::VectorXd e = whiteNoise(rng, n);
  Eigen::VectorXd u = uniformNoise(rng, n, -1, 1);
  u.tail(n - 1) += 0.5 * e.head(n - 1).array().square().matrix();
  auto a = correlationTests(e, u);
  auto b = correlationTests(e.array() + 40.0, u.array() - 750.0);
  QVERIFY(a.ok() && b.ok());
  for (std::size_t i = 0; i < 5; ++i)
    for (std::size_t k = 0; k < a->tests[i].values.size(); ++k)
      QVERIFY(std::abs(a->tests[i].values[k] - b->tests[i].values[k]) < 1e-9);
}

void TestCorrelation::whiteResidualsFalseAlarmRate() {
  // e white and independent of u: each lag's value is approximately N(0, 1/N), so a fraction of
  // about 5 % of the lag values lies outside +-1.96 / sqrt(N). Were a test to fail when ANY lag
  // is outside, a perfect model would pass a test of k independent lags with probability 0.95^k
  // only: ue, u2e, u2e2 (k = 41) ~12 %, eeu (k = 21) ~34 %, ee (20 distinct lags) ~36 %. The
  // default verdict allows the binomial count of chance excursions, so every test errs on these
  // valid residuals at most about 5 % of the time (the binomial quantile is discrete, so a
  // little less), and the strict verdict (any lag) errs as 1 - 0.95^k says.
  constexpr int kSeeds = 400;
  const Eigen::Index n = 2000;
  int outside[5] = {}, counted[5] = {}, passed[5] = {}, strictPassed[5] = {};
  CorrelationOptions strict;
  strict.strict = true;
  for (int seed = 0; seed < kSeeds; ++seed) {
    Random rng(1000 + static_cast<std::uint64_t>(seed));
    const Eigen::VectorXd e = whiteNoise(rng, n);
    const Eigen::VectorXd u = uniformNoise(rng, n, -1, 1);
    auto suite = correlationTests(e, u);
    auto strictSuite = correlationTests(e, u, strict);
    QVERIFY(suite.ok() && strictSuite.ok());
    for (std::size_t i = 0; i < 5; ++i)
      strictPassed[i] += strictSuite->tests[i].pass ? 1 : 0;
    for (std::size_t i = 0; i < 5; ++i) {
      const CorrelationTest& t = suite->tests[i];
      for (std::size_t k = 0; k < t.lags.size(); ++k) {
        if (t.kind == CorrelationKind::Ee && t.lags[k] == 0) continue;
        ++counted[i];
        if (std::abs(t.values[k]) > t.band) ++outside[i];
      }
      passed[i] += t.pass ? 1 : 0;
    }
  }
  for (std::size_t i = 0; i < 5; ++i) {
    const double rate = double(outside[i]) / counted[i];
    const double passRate = double(passed[i]) / kSeeds;
    qInfo(
        "%-4s per-lag false-alarm rate %.2f %% (%d of %d lag values); whole-test pass rate "
        "%.1f %%",
        correlationKindName(kKinds[i]).data(), 100 * rate, outside[i], counted[i], 100 * passRate);
    QVERIFY2(rate > 0.035 && rate < 0.065, qPrintable(QString::number(rate)));
    // The whole test's false-alarm rate: at most ~5 % (400 seeds: sampling sd ~1.1 %).
    QVERIFY2(passRate > 0.92 && passRate < 0.995, qPrintable(QString::number(passRate)));
    // Strict: 1 - 0.95^k, k = 20 distinct lags (ee), 41 (ue, u2e, u2e2), 21 (eeu).
    const int k = kKinds[i] == CorrelationKind::Ee    ? 20
                  : kKinds[i] == CorrelationKind::Eeu ? 21
                                                      : 41;
    const double strictRate = double(strictPassed[i]) / kSeeds;
    QVERIFY2(std::abs(strictRate - std::pow(0.95, k)) < 0.07,
             qPrintable(QString("%1 vs %2").arg(strictRate).arg(std::pow(0.95, k))));
  }
}

void TestCorrelation::allowedCountIsTheBinomialQuantile() {
  // P(Binomial(m, 0.05) > k) <= 0.05 first at (scipy.stats.binom.sf, computed independently):
  // m = 20 -> k = 3 (P(X > 2) = 0.0755, P(X > 3) = 0.0159), m = 21 -> 3 (0.0849, 0.0189),
  // m = 41 -> 5 (P(X > 4) = 0.0525, P(X > 5) = 0.0156).
  Random rng(3);
  auto suite = correlationTests(whiteNoise(rng, 500), uniformNoise(rng, 500, -1, 1));
  QVERIFY(suite.ok());
  QCOMPARE(suite->test(CorrelationKind::Ee).allowed, 3);
  QCOMPARE(suite->test(CorrelationKind::Eeu).allowed, 3);
  QCOMPARE(suite->test(CorrelationKind::Ue).allowed, 5);
  QCOMPARE(suite->test(CorrelationKind::U2e2).allowed, 5);
  CorrelationOptions strict;
  strict.strict = true;
  auto s2 = correlationTests(whiteNoise(rng, 500), uniformNoise(rng, 500, -1, 1), strict);
  QCOMPARE(s2->test(CorrelationKind::Ue).allowed, 0);
  QCOMPARE(s2->test(CorrelationKind::Ue).limit, s2->test(CorrelationKind::Ue).band);
  // The Bonferroni limits: two-sided normal quantiles at 0.025 / m (scipy.stats.norm.isf(
  // 0.0125 / m)): m = 41 -> 3.4272, m = 20 -> 3.2272, over sqrt(N = 500).
  QVERIFY(std::abs(suite->test(CorrelationKind::Ue).limit * std::sqrt(500.0) - 3.4272) < 1e-3);
  QVERIFY(std::abs(suite->test(CorrelationKind::Ee).limit * std::sqrt(500.0) - 3.2272) < 1e-3);
}

void TestCorrelation::ar1Autocorrelation() {
  // e(t) = rho e(t-1) + w(t): phi_ee(tau) = rho^|tau|. Bartlett's formula bounds the standard
  // deviation of the estimate by sqrt((1 + rho^2) / (1 - rho^2) / N) = 1.29 / sqrt(N) at
  // rho = 0.5, so 5 / sqrt(N) is about 4 standard deviations.
  const double rho = 0.5;
  const Eigen::Index n = 100000;
  Random rng(11);
  Eigen::VectorXd e(n);
  e(0) = gaussian(rng) / std::sqrt(1 - rho * rho);  // start in the stationary distribution
  for (Eigen::Index t = 1; t < n; ++t)
    e(t) = rho * e(t - 1) + gaussian(rng);
  auto suite = correlationTests(e, uniformNoise(rng, n, -1, 1));
  QVERIFY(suite.ok());
  const CorrelationTest& ee = suite->test(CorrelationKind::Ee);
  const double tolerance = 5.0 / std::sqrt(double(n));
  for (std::size_t i = 0; i < ee.lags.size(); ++i) {
    const double expected = std::pow(rho, std::abs(ee.lags[i]));
    QVERIFY2(
        std::abs(ee.values[i] - expected) < tolerance,
        qPrintable(
            QString("lag %1: %2, expected %3").arg(ee.lags[i]).arg(ee.values[i]).arg(expected)));
  }
  QVERIFY(!ee.pass);
  QCOMPARE(ee.outside.front(), -ee.outside.back());
  QVERIFY(std::find(ee.outside.begin(), ee.outside.end(), 1) != ee.outside.end());
}

void TestCorrelation::squaredInputTermFailsLinearModel() {
  // y(t) = 0.5 y(t-1) + u(t-1) + 0.8 u(t-1)^2 + 0.05 w(t), u uniform on [-1, 1]. A linear ARX
  // y(t) ~ a y(t-1) + b u(t-1) + c fitted by least squares leaves 0.8 (u(t-1)^2 - 1/3) in its
  // residual, which the u2e test sees at lag 1; the true model's residual is the noise.
  const Eigen::Index n = 2000;
  Random rng(12);
  const Eigen::VectorXd u = uniformNoise(rng, n + 1, -1, 1);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(n + 1);
  for (Eigen::Index t = 1; t <= n; ++t)
    y(t) = 0.5 * y(t - 1) + u(t - 1) + 0.8 * u(t - 1) * u(t - 1) + 0.05 * gaussian(rng);

  // Samples t = 1..n: regressors [y(t-1), u(t-1), 1], target y(t).
  Eigen::MatrixXd phi(n, 3);
  phi.col(0) = y.head(n);
  phi.col(1) = u.head(n);
  phi.col(2).setOnes();
  const Eigen::VectorXd theta = leastSquaresByQr(phi, y.tail(n));
  const Eigen::VectorXd linear = y.tail(n) - phi * theta;
  const Eigen::VectorXd truth =
      y.tail(n) - (0.5 * y.head(n) + u.head(n) + 0.8 * u.head(n).array().square().matrix());
  const Eigen::VectorXd input = u.tail(n);  // u(t), aligned with the residual e(t)

  auto bad = correlationTests(linear, input);
  auto good = correlationTests(truth, input);
  QVERIFY(bad.ok() && good.ok());
  const CorrelationTest& badU2e = bad->test(CorrelationKind::U2e);
  const CorrelationTest& goodU2e = good->test(CorrelationKind::U2e);
  const double sigma = 1.0 / std::sqrt(double(n));
  qInfo("u2e: linear ARX max |phi| %.3f (lag 1: %.3f), true model max |phi| %.3f, band %.3f",
        maxAbsValue(badU2e), badU2e.values[20 + 1], maxAbsValue(goodU2e), badU2e.band);
  QVERIFY(!badU2e.pass);
  QVERIFY(std::find(badU2e.outside.begin(), badU2e.outside.end(), 1) != badU2e.outside.end());
  QVERIFY(badU2e.values[20 + 1] > 20 * sigma);
  // The test: the default verdict passes the true model and fails the ARX.
  QVERIFY(goodU2e.pass);
  // The true model: no lag beyond 4 sigma (over 41 lags a white residual exceeds that with
  // probability ~0.3 %; at 1.96 sigma it would fail the verdict ~88 % of the time, see
  // whiteResidualsFalseAlarmRate), and the verdict at criticalZ = 4 is a pass.
  QVERIFY2(maxAbsValue(goodU2e) < 4 * sigma, qPrintable(QString::number(maxAbsValue(goodU2e))));
  CorrelationOptions strict;
  strict.criticalZ = 4.0;
  auto goodStrict = correlationTests(truth, input, strict);
  auto badStrict = correlationTests(linear, input, strict);
  QVERIFY(goodStrict.ok() && badStrict.ok());
  QVERIFY(goodStrict->test(CorrelationKind::U2e).pass);
  QVERIFY(!badStrict->test(CorrelationKind::U2e).pass);
}

void TestCorrelation::twoLevelInputMakesSquareTestsNotApplicable() {
  // A two-level input between -850 and -650 counts, exactly half the samples at each level: the
  // mean is -750 and u'^2 = 100^2 at every sample, so the u^2 tests have nothing to correlate.
  // They are flagged, not failed and not an error.
  Random rng(13);
  const Eigen::Index n = 1000;
  Eigen::VectorXd u(n);
  for (Eigen::Index t = 0; t < n; ++t)
    u(t) = t < n / 2 ? -850.0 : -650.0;
  for (Eigen::Index t = n - 1; t > 0; --t)  // Fisher-Yates shuffle
    std::swap(u(t), u(static_cast<Eigen::Index>(rng.bits() % static_cast<std::uint64_t>(t + 1))));
  auto suite = correlationTests(whiteNoise(rng, n), u);
  QVERIFY2(suite.ok(), suite.ok() ? "" : suite.message().c_str());
  for (CorrelationKind kind : {CorrelationKind::U2e, CorrelationKind::U2e2}) {
    const CorrelationTest& t = suite->test(kind);
    QVERIFY(!t.notApplicable.empty());
    QVERIFY2(isSentence(t.notApplicable), t.notApplicable.c_str());
    QVERIFY(t.pass);
    QVERIFY(t.outside.empty());
    QCOMPARE(t.values.size(), t.lags.size());
    for (double v : t.values)
      QCOMPARE(v, 0.0);
  }
  for (CorrelationKind kind : {CorrelationKind::Ee, CorrelationKind::Ue, CorrelationKind::Eeu})
    QVERIFY(suite->test(kind).notApplicable.empty());
}

void TestCorrelation::unbalancedTwoLevelInputRepeatsLinearTest() {
  // A two-level input with unequal counts (as a maximum-length PRBS: one level once more per
  // period): u' takes two values a, b, so u'^2 = (a + b) u' - a b and (u'^2)' = (a + b) u'
  // exactly. The u2e test is then the ue test times sign(a + b) -- no new information.
  Random rng(14);
  const Eigen::Index n = 1023;
  Eigen::VectorXd u(n);
  Eigen::Index high = 0;
  for (Eigen::Index t = 0; t < n; ++t) {
    u(t) = rng.uniform() < 0.6 ? -650.0 : -850.0;
    high += u(t) == -650.0 ? 1 : 0;
  }
  // mean = -750 + 100 (2 high - n) / n; a + b = -2 (mean + 750), negative when high > n / 2.
  QVERIFY(2 * high > n);
  Eigen::VectorXd e = whiteNoise(rng, n);
  e.tail(n - 2) += 0.01 * u.head(n - 2);  // so that the ue values are not all small
  auto suite = correlationTests(e, u);
  QVERIFY(suite.ok());
  QVERIFY(suite->test(CorrelationKind::U2e).notApplicable.empty());
  const CorrelationTest& ue = suite->test(CorrelationKind::Ue);
  const CorrelationTest& u2e = suite->test(CorrelationKind::U2e);
  for (std::size_t i = 0; i < ue.values.size(); ++i)
    QVERIFY2(
        std::abs(u2e.values[i] + ue.values[i]) < 1e-9,
        qPrintable(
            QString("lag %1: u2e %2, ue %3").arg(ue.lags[i]).arg(u2e.values[i]).arg(ue.values[i])));
  QVERIFY(!ue.pass);
}

void TestCorrelation::rejects_data() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  QTest::addColumn<Eigen::VectorXd>("e");
  QTest::addColumn<Eigen::VectorXd>("u");
  QTest::addColumn<int>("maxLag");
  QTest::addColumn<double>("criticalZ");
  QTest::addColumn<int>("threads");
  QTest::addColumn<QString>("expected");
  const Eigen::VectorXd e = vec({0.3, -1.2, 0.5, 2.0, -0.7, 0.1});
  const Eigen::VectorXd u = vec({1.0, 0.2, -0.4, 0.9, -1.5, 0.6});
  QTest::newRow("lengths") << e << vec({1, 2, 3}) << 2 << 1.96 << 0
                           << "e and the input u differ in length: 6 and 3";
  QTest::newRow("too short") << e << u << 5 << 1.96 << 0
                             << "maxLag = 5 need more than 6 samples of e and u";
  QTest::newRow("empty") << Eigen::VectorXd() << Eigen::VectorXd() << 0 << 1.96 << 0
                         << "more than 1 samples";
  QTest::newRow("negative lag") << e << u << -1 << 1.96 << 0
                                << "maxLag must be at least 0 samples; got -1";
  QTest::newRow("z zero") << e << u << 2 << 0.0 << 0 << "criticalZ";
  QTest::newRow("z NaN") << e << u << 2 << nan << 0 << "criticalZ";
  QTest::newRow("threads") << e << u << 2 << 1.96 << -1 << "threads";
  QTest::newRow("e NaN") << vec({0.3, -1.2, nan, 2.0, -0.7, 0.1}) << u << 2 << 1.96 << 0
                         << "residual e has a non-finite value (nan) at sample 2";
  QTest::newRow("u inf") << e << vec({1.0, 0.2, -0.4, 0.9, -1.5, inf}) << 2 << 1.96 << 0
                         << "input u has a non-finite value (inf) at sample 5";
  QTest::newRow("e constant") << vec({0.1, 0.1, 0.1, 0.1, 0.1, 0.1}) << u << 2 << 1.96 << 0
                              << "residual e is constant";
  QTest::newRow("e zero") << Eigen::VectorXd::Zero(6).eval() << u << 2 << 1.96 << 0
                          << "residual e is constant";
  QTest::newRow("u constant") << e << vec({-750, -750, -750, -750, -750, -750}) << 2 << 1.96 << 0
                              << "input u is constant";
  QTest::newRow("overflow") << e << vec({1e200, -1e200, 1e200, 0, 1, 2}) << 2 << 1.96 << 0
                            << "too large";
}

void TestCorrelation::rejects() {
  QFETCH(Eigen::VectorXd, e);
  QFETCH(Eigen::VectorXd, u);
  QFETCH(int, maxLag);
  QFETCH(double, criticalZ);
  QFETCH(int, threads);
  QFETCH(QString, expected);
  CorrelationOptions o;
  o.maxLag = maxLag;
  o.criticalZ = criticalZ;
  o.threads = threads;
  auto suite = correlationTests(e, u, o);
  QVERIFY(!suite.ok());
  const QString message = QString::fromStdString(suite.message());
  QVERIFY2(message.contains(expected), qPrintable(message));
  QVERIFY2(isSentence(suite.message()), qPrintable(message));
}

QTEST_APPLESS_MAIN(TestCorrelation)
#include "test_correlation.moc"
