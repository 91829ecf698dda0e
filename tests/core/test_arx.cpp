// Tests of the ARX baseline: exact recovery of known linear systems, honest standard errors on
// noisy data, exact OSA / MPO on noise-free data, the failures user data can cause, and the poles
// of A(q) against their closed forms (issue 18, item 2).

#include <QTest>
#include <cmath>
#include <complex>
#include <tuple>
#include <vector>

#include "common/random.h"
#include "model/arx.h"
#include "model/narx.h"
#include "support/dense_truth.h"
#include "test_support.h"

using airmotor::test::inverseOf;
using airmotor::test::isSentence;
using airmotor::test::solveSymmetric;
using airmotor::test::vec;

using airmotor::ArxModel;
using airmotor::Channel;
using airmotor::NarxStructure;
using airmotor::Random;
using airmotor::TimeSeries;

Q_DECLARE_METATYPE(NarxStructure)

namespace {

constexpr double kPi = 3.14159265358979323846;

double gaussian(Random& random) {
  // Box-Muller; 1 - uniform() is in (0, 1], so the logarithm is finite.
  return std::sqrt(-2.0 * std::log(1.0 - random.uniform())) *
         std::cos(2.0 * kPi * random.uniform());
}

// A record of the ARX system theta (engineering layout [a, b_1, .., b_m, c]) driven by white
// inputs (u_j uniform in [-3 + j, 5 + 2j)) with equation noise of standard deviation sigma.
TimeSeries arxRecord(const NarxStructure& s, const Eigen::VectorXd& theta, Eigen::Index n,
                     double sigma, Random& random) {
  Eigen::MatrixXd u(n, s.inputs);
  for (int j = 0; j < s.inputs; ++j)
    for (Eigen::Index k = 0; k < n; ++k)
      u(k, j) = random.uniform(-3.0 + j, 5.0 + 2.0 * j);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(n);
  const Eigen::Index r = s.regressorSize();
  Eigen::VectorXd x(r);
  for (Eigen::Index k = 0; k < n; ++k) {
    if (k < s.maxLag()) {
      y(k) = random.uniform(-1.0, 1.0);
      continue;
    }
    airmotor::fillNarxRegressor(s, u, y, k, x.data());
    y(k) = x.dot(theta.head(r)) + theta(r) + sigma * gaussian(random);
  }
  std::vector<Channel> inputs;
  for (int j = 0; j < s.inputs; ++j)
    inputs.push_back({std::string("u").append(std::to_string(j + 1)), "V", u.col(j)});
  auto made = TimeSeries::create(0.1, std::move(inputs), {{"y", "rev/min", y}});
  Q_ASSERT(made.ok());
  return *made;
}

double maxAbs(const Eigen::VectorXd& v) {
  return v.size() ? v.cwiseAbs().maxCoeff() : 0.0;
}

}  // namespace

class TestArx : public QObject {
  Q_OBJECT

 private slots:
  void recoversNoiseFreeSystem_data();
  void recoversNoiseFreeSystem();
  void noisyWithinStandardErrors();
  void covarianceIsSigmaSquaredXtXInverse();
  void standardErrorsMatchMonteCarloSpread();
  void fromPartsAndSetParameters();
  void rejectsUnusableData();
  void polesAreTheRootsOfA_data();
  void polesAreTheRootsOfA();
  void fittedPolesAreTheSystemsPoles();
};

void TestArx::recoversNoiseFreeSystem_data() {
  QTest::addColumn<NarxStructure>("s");
  QTest::addColumn<Eigen::VectorXd>("theta");
  QTest::newRow("2-2-1, 2 inputs")
      << NarxStructure{2, 2, 1, 2} << vec({1.5, -0.7, 0.5, 0.3, -0.2, 0.1, 2.0});
  QTest::newRow("1-1-0, 2 inputs") << NarxStructure{1, 1, 0, 2} << vec({0.8, 1.0, -0.5, 0.3});
  QTest::newRow("FIR 0-3-2, 2 inputs")
      << NarxStructure{0, 3, 2, 2} << vec({0.4, 0.2, 0.1, -1.0, 0.5, 0.25, -3.0});
  QTest::newRow("3-1-2, 1 input") << NarxStructure{3, 1, 2, 1} << vec({0.5, 0.2, 0.1, 2.0, 1.0});
}

void TestArx::recoversNoiseFreeSystem() {
  QFETCH(NarxStructure, s);
  QFETCH(Eigen::VectorXd, theta);
  Random random(7);
  const TimeSeries estimation = arxRecord(s, theta, 400, 0.0, random);
  auto fitted = ArxModel::fit(s, estimation);
  QVERIFY2(fitted.ok(), fitted.ok() ? "" : fitted.message().c_str());
  const ArxModel& model = *fitted;
  QCOMPARE(model.type(), std::string("arx"));
  QCOMPARE(model.parameterCount(), Eigen::Index(s.regressorSize() + 1));
  const Eigen::VectorXd got = model.engineeringCoefficients();
  const double error = maxAbs(got - theta);
  QVERIFY2(error <= 1e-10, qPrintable(QString("max coefficient error %1").arg(error)));

  // OSA and MPO of the recovered model reproduce a fresh noise-free record of the same system.
  const TimeSeries test = arxRecord(s, theta, 300, 0.0, random);
  const double scale = maxAbs(test.y());
  const Eigen::VectorXd osa = model.predictOsa(test);
  const Eigen::VectorXd mpo = model.simulate(test);
  const Eigen::VectorXd measured = test.y().head(s.maxLag());
  QCOMPARE(Eigen::VectorXd(osa.head(s.maxLag())), measured);
  QCOMPARE(Eigen::VectorXd(mpo.head(s.maxLag())), measured);
  QVERIFY(maxAbs(osa - test.y()) <= 1e-10 * scale);
  QVERIFY(maxAbs(mpo - test.y()) <= 1e-9 * scale);
}

void TestArx::noisyWithinStandardErrors() {
  const NarxStructure s{2, 2, 1, 2};
  const Eigen::VectorXd theta = vec({1.5, -0.7, 0.5, 0.3, -0.2, 0.1, 2.0});
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    Random random(seed);
    auto fitted = ArxModel::fit(s, arxRecord(s, theta, 4000, 0.1, random));
    QVERIFY(fitted.ok());
    const Eigen::VectorXd got = fitted->engineeringCoefficients();
    const Eigen::VectorXd se = fitted->engineeringStandardErrors();
    QCOMPARE(se.size(), theta.size());
    QVERIFY((se.array() > 0.0).all());
    for (Eigen::Index i = 0; i < theta.size(); ++i) {
      QVERIFY2(std::abs(got(i) - theta(i)) <= 3.0 * se(i),
               qPrintable(QString("seed %1, coefficient %2: %3 vs %4 +- %5")
                              .arg(seed)
                              .arg(i)
                              .arg(got(i))
                              .arg(theta(i))
                              .arg(se(i))));
    }
  }
}

void TestArx::covarianceIsSigmaSquaredXtXInverse() {
  // The QR route (P R^-1 R^-T P') against the normal equations, in normalised units.
  const NarxStructure s{2, 2, 1, 2};
  Random random(5);
  const TimeSeries data =
      arxRecord(s, vec({1.5, -0.7, 0.5, 0.3, -0.2, 0.1, 2.0}), 1000, 0.2, random);
  auto fitted = ArxModel::fit(s, data);
  QVERIFY(fitted.ok());
  const auto& n = fitted->normalisation();
  Eigen::MatrixXd x = airmotor::narxRegressors(s, airmotor::normalisedInputs(n, data),
                                               airmotor::normalisedOutput(n, data));
  x.conservativeResize(Eigen::NoChange, x.cols() + 1);
  x.col(x.cols() - 1).setOnes();
  const Eigen::VectorXd t = airmotor::narxTargets(s, airmotor::normalisedOutput(n, data));
  const Eigen::VectorXd theta = solveSymmetric(x.transpose() * x, x.transpose() * t);
  QVERIFY(maxAbs(theta - fitted->coefficients()) <= 1e-10);
  const double sigma2 = (x * theta - t).squaredNorm() / static_cast<double>(x.rows() - x.cols());
  QVERIFY(std::abs(sigma2 - fitted->residualVariance()) <= 1e-10 * sigma2);
  const Eigen::MatrixXd expected = sigma2 * inverseOf(x.transpose() * x);
  const Eigen::MatrixXd& got = fitted->covariance();
  QVERIFY((got - expected).norm() <= 1e-8 * expected.norm());
  QVERIFY(maxAbs(fitted->standardErrors() - expected.diagonal().cwiseSqrt()) <= 1e-8);
}

void TestArx::standardErrorsMatchMonteCarloSpread() {
  // Over many noise realisations the spread of the estimates is what the standard errors say.
  const NarxStructure s{1, 1, 0, 2};
  const Eigen::VectorXd theta = vec({0.8, 1.0, -0.5, 0.3});
  const int runs = 200;
  Eigen::MatrixXd estimates(runs, theta.size());
  Eigen::VectorXd meanSe = Eigen::VectorXd::Zero(theta.size());
  Random random(99);
  for (int r = 0; r < runs; ++r) {
    auto fitted = ArxModel::fit(s, arxRecord(s, theta, 500, 0.3, random));
    QVERIFY(fitted.ok());
    estimates.row(r) = fitted->engineeringCoefficients().transpose();
    meanSe += fitted->engineeringStandardErrors() / runs;
  }
  const Eigen::RowVectorXd mean = estimates.colwise().mean();
  for (Eigen::Index i = 0; i < theta.size(); ++i) {
    const double spread =
        std::sqrt((estimates.col(i).array() - mean(i)).square().sum() / (runs - 1));
    const double ratio = spread / meanSe(i);
    QVERIFY2(ratio > 0.8 && ratio < 1.2,
             qPrintable(QString("coefficient %1: spread / standard error = %2").arg(i).arg(ratio)));
    QVERIFY(std::abs(mean(i) - theta(i)) <= 4.0 * meanSe(i) / std::sqrt(double(runs)));
  }
}

void TestArx::fromPartsAndSetParameters() {
  const NarxStructure s{2, 2, 1, 2};
  Random random(4);
  const TimeSeries data =
      arxRecord(s, vec({1.5, -0.7, 0.5, 0.3, -0.2, 0.1, 2.0}), 300, 0.05, random);
  auto fitted = ArxModel::fit(s, data);
  QVERIFY(fitted.ok());
  auto loaded = ArxModel::fromParts(s, fitted->normalisation(), fitted->parameters());
  QVERIFY(loaded.ok());
  QCOMPARE(loaded->simulate(data), fitted->simulate(data));
  QCOMPARE(loaded->predictOsa(data), fitted->predictOsa(data));
  QCOMPARE(loaded->covariance().size(), Eigen::Index(0));
  QCOMPARE(loaded->engineeringStandardErrors().size(), Eigen::Index(0));
  QCOMPARE(loaded->engineeringCoefficients(), fitted->engineeringCoefficients());

  auto wrongSize = ArxModel::fromParts(s, fitted->normalisation(), vec({1, 2}));
  QVERIFY(!wrongSize.ok() && isSentence(wrongSize.message()));
  QVERIFY(!ArxModel::fromParts({2, 2, 1, 3}, fitted->normalisation(), fitted->parameters()).ok());

  ArxModel copy = *fitted;
  Eigen::VectorXd w = copy.parameters();
  w(0) += 0.01;
  copy.setParameters(w);
  QCOMPARE(copy.parameters(), w);
  QCOMPARE(copy.covariance().size(), Eigen::Index(0));
  std::unique_ptr<airmotor::Model> clone = copy.clone();
  QCOMPARE(clone->parameters(), w);
}

void TestArx::rejectsUnusableData() {
  const NarxStructure s{2, 2, 1, 1};
  Random random(6);
  const TimeSeries good = arxRecord(s, vec({0.5, 0.2, 1.0, 0.5, 0.0}), 100, 0.0, random);
  QVERIFY(ArxModel::fit(s, good).ok());

  auto check = [](const airmotor::Result<ArxModel>& r) {
    return !r.ok() && isSentence(r.message());
  };
  QVERIFY(check(ArxModel::fit({-1, 2, 1, 1}, good)));
  QVERIFY(check(ArxModel::fit({2, 2, 1, 2}, good)));   // the data has one input
  QVERIFY(check(ArxModel::fit(s, good.slice(0, 7))));  // 5 rows for 5 coefficients
  QVERIFY(check(ArxModel::fit(s, TimeSeries())));
  auto constant =
      good.withChannels({{"u1", "V", Eigen::VectorXd::Constant(100, 2.0)}}, good.outputs());
  QVERIFY(constant.ok());
  auto rank = ArxModel::fit(s, *constant);
  QVERIFY(check(rank));
  QVERIFY2(rank.message().find("rank") != std::string::npos, rank.message().c_str());
}

namespace {

using Poles = std::vector<std::complex<double>>;

// An ARX model of one input with the output coefficients a (ny = a.size(), nu = 1, nk = 1),
// b = 0.3, c = 0, identity scaling: its poles are the roots of z^ny - a_1 z^(ny-1) - ... - a_ny.
ArxModel arxWithA(const std::vector<double>& a) {
  airmotor::Normalisation n;
  n.inputs = {airmotor::MinMaxScaling{}};
  n.outputs = {airmotor::MinMaxScaling{}};
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(Eigen::Index(a.size()) + 2);
  for (std::size_t i = 0; i < a.size(); ++i)
    theta(Eigen::Index(i)) = a[i];
  theta(Eigen::Index(a.size())) = 0.3;
  auto m = ArxModel::fromParts({int(a.size()), 1, 1, 1}, n, theta);
  Q_ASSERT(m.ok());
  return *m;
}

}  // namespace

Q_DECLARE_METATYPE(Poles)

void TestArx::polesAreTheRootsOfA_data() {
  QTest::addColumn<std::vector<double>>("a");
  QTest::addColumn<Poles>("poles");  // the closed form, in the documented order
  QTest::addColumn<bool>("stable");
  // y(k) = 1.2 y(k-1) + 0.3 u(k-1): A(q) = 1 - 1.2 q^-1, the pole 1.2.
  QTest::newRow("first order, unstable") << std::vector<double>{1.2} << Poles{{1.2, 0.0}} << false;
  QTest::newRow("first order, stable") << std::vector<double>{-0.5} << Poles{{-0.5, 0.0}} << true;
  QTest::newRow("integrator") << std::vector<double>{1.0} << Poles{{1.0, 0.0}} << false;
  // z^2 - 2 r cos(w) z + r^2: the pair r e^(+-iw).
  for (const auto& [r, w, stable] : {std::tuple{0.9, 0.7, true}, std::tuple{1.05, 2.1, false}}) {
    QTest::addRow("complex pair r=%g w=%g", r, w)
        << std::vector<double>{2.0 * r * std::cos(w), -r * r}
        << Poles{{r * std::cos(w), r * std::sin(w)}, {r * std::cos(w), -r * std::sin(w)}} << stable;
  }
  // (z - 1.5)(z - 0.5)(z + 0.3) = z^3 - 1.7 z^2 + 0.15 z + 0.225.
  QTest::newRow("three real") << std::vector<double>{1.7, -0.15, -0.225}
                              << Poles{{1.5, 0.0}, {0.5, 0.0}, {-0.3, 0.0}} << false;
  QTest::newRow("ny = 0 (FIR)") << std::vector<double>{} << Poles{} << true;
}

void TestArx::polesAreTheRootsOfA() {
  QFETCH(std::vector<double>, a);
  QFETCH(Poles, poles);
  QFETCH(bool, stable);
  const ArxModel m = arxWithA(a);
  const Poles got = m.poles();
  QCOMPARE(got.size(), poles.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    QVERIFY2(std::abs(got[i] - poles[i]) <= 1e-12,
             qPrintable(QString("pole %1: %2%3%4i, expected %5%6%7i")
                            .arg(i)
                            .arg(got[i].real(), 0, 'g', 17)
                            .arg(got[i].imag() < 0 ? "" : "+")
                            .arg(got[i].imag(), 0, 'g', 17)
                            .arg(poles[i].real(), 0, 'g', 17)
                            .arg(poles[i].imag() < 0 ? "" : "+")
                            .arg(poles[i].imag(), 0, 'g', 17)));
  }
  QCOMPARE(m.isStable(), stable);
  // Each pole is a root of z^ny A(z).
  for (const std::complex<double>& z : got) {
    std::complex<double> value = std::pow(z, int(a.size()));
    for (std::size_t i = 0; i < a.size(); ++i)
      value -= a[i] * std::pow(z, int(a.size() - 1 - i));
    QVERIFY(std::abs(value) <= 1e-12);
  }
}

void TestArx::fittedPolesAreTheSystemsPoles() {
  // y(k) = 1.5 y(k-1) - 0.7 y(k-2) + ...: z^2 - 1.5 z + 0.7, the pair 0.75 +- i sqrt(0.1375).
  const NarxStructure s{2, 2, 1, 1};
  Random random(8);
  const TimeSeries data = arxRecord(s, vec({1.5, -0.7, 0.5, 0.3, 2.0}), 300, 0.0, random);
  auto fitted = ArxModel::fit(s, data);
  QVERIFY(fitted.ok());
  const Poles p = fitted->poles();
  QCOMPARE(p.size(), std::size_t(2));
  QVERIFY(std::abs(p[0] - std::complex<double>(0.75, std::sqrt(0.1375))) < 1e-9);
  QVERIFY(std::abs(p[1] - std::complex<double>(0.75, -std::sqrt(0.1375))) < 1e-9);
  QVERIFY(fitted->isStable());
  // A coefficient that is not finite gives NaN poles, and not a stable verdict.
  ArxModel broken = *fitted;
  Eigen::VectorXd w = broken.parameters();
  w(1) = std::nan("");
  broken.setParameters(w);
  QVERIFY(std::isnan(broken.poles()[0].real()));
  QVERIFY(!broken.isStable());
}

QTEST_APPLESS_MAIN(TestArx)
#include "test_arx.moc"
