// Tests of Moré's trust-region step (train/trust_region.h) against an independent solution of
// the secular equation by eigen-decomposition and bisection.

#include <QTest>
#include <cmath>

#include "common/random.h"
#include "support/dense_truth.h"
#include "test_support.h"
#include "train/trust_region.h"

using airmotor::test::leastSquaresByQr;
using airmotor::test::orthonormalColumns;
using airmotor::test::symmetricEigen;
using airmotor::test::SymmetricEigen;
using namespace airmotor;

namespace {

struct Normal {
  Eigen::MatrixXd jtj;
  Eigen::VectorXd jtr;
  Eigen::MatrixXd j;
  Eigen::VectorXd r;
};

Normal randomNormal(Eigen::Index rows, Eigen::Index cols, std::uint64_t seed) {
  Random random(seed);
  Normal n;
  n.j.resize(rows, cols);
  n.r.resize(rows);
  for (Eigen::Index i = 0; i < rows; ++i) {
    for (Eigen::Index c = 0; c < cols; ++c)
      n.j(i, c) = random.uniform(-1.0, 1.0) * (1.0 + static_cast<double>(c));
    n.r(i) = random.uniform(-1.0, 1.0);
  }
  n.jtj = n.j.transpose() * n.j;
  n.jtr = n.j.transpose() * n.r;
  return n;
}

// ||d(par)|| with d(par) = -(J'J + par I)^-1 J'r from the eigen-decomposition of J'J.
double stepNorm(const SymmetricEigen& eig, const Eigen::VectorXd& jtr, double par) {
  const Eigen::VectorXd c = eig.vectors.transpose() * jtr;
  return (c.array() / (eig.values.array() + par)).matrix().norm();
}

// The par > 0 at which ||d(par)|| = target, by bisection on the monotone step norm.
double parFor(const SymmetricEigen& eig, const Eigen::VectorXd& jtr, double target) {
  double lo = 0.0, hi = 1.0;
  while (stepNorm(eig, jtr, hi) > target)
    hi *= 2.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (stepNorm(eig, jtr, mid) > target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

class TestTrustRegion : public QObject {
  Q_OBJECT

 private slots:
  void gaussNewtonStepWhenItFits();
  void constrainedStepSolvesTheSecularEquation_data();
  void constrainedStepSolvesTheSecularEquation();
  void rankDeficientJacobian();
  void ratioIsOneOnALinearProblem();
  void badStepShrinksTheRegion();
  void refinementGivesTheStepOfJ_data();
  void refinementGivesTheStepOfJ();
};

void TestTrustRegion::gaussNewtonStepWhenItFits() {
  const Normal n = randomNormal(30, 5, 1);
  const Eigen::VectorXd gaussNewton = leastSquaresByQr(n.j, -n.r);
  const LevenbergStep s = levenbergStep(n.jtj, n.jtr, 1.5 * gaussNewton.norm(), 0.3);
  QVERIFY(s.ok);
  QCOMPARE(s.par, 0.0);
  QVERIFY((s.step - gaussNewton).norm() <= 1e-10 * gaussNewton.norm());
}

void TestTrustRegion::constrainedStepSolvesTheSecularEquation_data() {
  QTest::addColumn<double>("share");  // delta as a share of the Gauss-Newton step's length
  QTest::addColumn<double>("startPar");
  QTest::newRow("half, from 0") << 0.5 << 0.0;
  QTest::newRow("1 %, from 0") << 0.01 << 0.0;
  QTest::newRow("1e-6, from a large par") << 1e-6 << 1e6;
  QTest::newRow("80 %, from a tiny par") << 0.8 << 1e-12;
}

void TestTrustRegion::constrainedStepSolvesTheSecularEquation() {
  QFETCH(double, share);
  QFETCH(double, startPar);
  const Normal n = randomNormal(50, 7, 2);
  const SymmetricEigen eig = symmetricEigen(n.jtj);
  const double full = stepNorm(eig, n.jtr, 0.0);
  const double delta = share * full;
  const LevenbergStep s = levenbergStep(n.jtj, n.jtr, delta, startPar);
  QVERIFY(s.ok);
  // Moré's acceptance band: | ||d|| - delta | <= 0.1 delta, so par lies between the pars of the
  // band's ends, which the bisection finds independently.
  QVERIFY2(std::abs(s.step.norm() - delta) <= 0.1 * delta + 1e-15,
           QByteArray::number(s.step.norm() / delta).constData());
  QVERIFY(s.par >= parFor(eig, n.jtr, 1.1 * delta) * (1 - 1e-9));
  QVERIFY(s.par <= parFor(eig, n.jtr, 0.9 * delta) * (1 + 1e-9));
  // And the step is the damped normal equations' solution at that par.
  Eigen::MatrixXd lhs = n.jtj;
  lhs.diagonal().array() += s.par;
  QVERIFY((lhs * s.step + n.jtr).norm() <= 1e-10 * n.jtr.norm());
}

void TestTrustRegion::rankDeficientJacobian() {
  Normal n = randomNormal(20, 4, 3);
  n.j.col(3) = n.j.col(1);  // two equal columns: J'J is singular
  n.jtj = n.j.transpose() * n.j;
  n.jtr = n.j.transpose() * n.r;
  for (double delta : {1e-3, 0.1, 10.0}) {
    const LevenbergStep s = levenbergStep(n.jtj, n.jtr, delta, 0.0);
    QVERIFY(s.ok);
    QVERIFY(s.step.allFinite());
    QVERIFY(s.step.norm() <= 1.1 * delta);
    // The step lowers the linearised error.
    QVERIFY((n.r + n.j * s.step).norm() < n.r.norm());
  }
}

void TestTrustRegion::ratioIsOneOnALinearProblem() {
  // For r(w) = J w + r0 the linear model is exact: actual reduction = predicted, ratio = 1, and
  // Moré's rule doubles the radius over the step and halves par.
  const Normal n = randomNormal(40, 5, 4);
  TrustRegion region(0.01);  // a small first radius, so that the step is constrained
  const Eigen::VectorXd w = Eigen::VectorXd::Constant(5, 1.0);
  const Eigen::VectorXd r0 = n.r - n.j * w;  // r(w) = n.r at w
  const LevenbergStep step = region.propose(n.jtj, n.jtr, w);
  QVERIFY(step.ok && step.par > 0.0);
  const double par = step.par;
  const double stepLength = step.step.norm();
  const double after = (n.j * (w + step.step) + r0).squaredNorm();
  QVERIFY(region.judge(n.r.squaredNorm(), after, n.jtj));
  QVERIFY2(std::abs(region.ratio() - 1.0) < 1e-10, QByteArray::number(region.ratio()).constData());
  QVERIFY(std::abs(region.radius() - 2.0 * stepLength) <= 1e-14 * stepLength);
  const LevenbergStep next = region.propose(n.jtj, n.jtr, w);
  Q_UNUSED(next);
  QVERIFY(region.par() <= par);  // started from par / 2
}

void TestTrustRegion::badStepShrinksTheRegion() {
  const Normal n = randomNormal(40, 5, 5);
  TrustRegion region;
  const Eigen::VectorXd w = Eigen::VectorXd::Constant(5, 1.0);
  region.propose(n.jtj, n.jtr, w);
  const double before = region.radius();
  const double sse = n.r.squaredNorm();
  QVERIFY(!region.judge(sse, 2.0 * sse, n.jtj));  // the error grew: reject
  QVERIFY(region.ratio() < 0.0);
  QVERIFY(region.radius() <= 0.5 * before);
  QVERIFY(region.radius() >= 0.1 * std::min(before, 10.0 * before));
  QVERIFY(!region.judge(sse, std::nan(""), n.jtj));  // a NaN error: reject, shrink by 10
  QVERIFY(!region.exhausted(w));
  for (int i = 0; i < 400 && !region.exhausted(w); ++i) {
    region.propose(n.jtj, n.jtr, w);
    region.judge(sse, 2.0 * sse, n.jtj);
  }
  QVERIFY(region.exhausted(w));
}

void TestTrustRegion::refinementGivesTheStepOfJ_data() {
  QTest::addColumn<double>("share");  // delta as a share of the Gauss-Newton step's length
  QTest::newRow("Gauss-Newton step") << 2.0;
  QTest::newRow("constrained to 10 %") << 0.1;
  QTest::newRow("constrained to 1e-4") << 1e-4;
}

void TestTrustRegion::refinementGivesTheStepOfJ() {
  // J = U S V' with singular values from 1 down to 1e-6 (cond(J) = 1e6, cond(J'J) = 1e12),
  // as the Jacobians of saturated tanh units are. The truth: the step of J itself from that
  // SVD, d(par) = -V diag(s / (s^2 + par)) U'r, at the par the step chose.
  QFETCH(double, share);
  constexpr Eigen::Index rows = 200, cols = 12;
  const Normal base = randomNormal(rows, cols, 7);
  const Eigen::MatrixXd u = orthonormalColumns(base.j);
  const Eigen::MatrixXd v = orthonormalColumns(randomNormal(cols, cols, 8).j);
  Eigen::VectorXd s(cols);
  for (Eigen::Index i = 0; i < cols; ++i)
    s(i) = std::pow(10.0, -6.0 * static_cast<double>(i) / static_cast<double>(cols - 1));
  Normal n;
  n.j = u * s.asDiagonal() * v.transpose();
  n.r = base.r;
  n.jtj = n.j.transpose() * n.j;
  n.jtr = n.j.transpose() * n.r;
  // The SVD is known by construction (forming J in floating point moves the exact step by about
  // eps * cond(J) = 2e-10 relative, far below what is checked).
  auto exact = [&](double par) -> Eigen::VectorXd {
    const Eigen::ArrayXd c = (u.transpose() * n.r).array();
    return -v * (s.array() * c / (s.array().square() + par)).matrix();
  };
  const double delta = share * exact(0.0).norm();
  const NormalProduct product = [&](const Eigen::VectorXd& d) -> Eigen::VectorXd {
    return n.j.transpose() * (n.j * d);
  };
  const LevenbergStep plain = levenbergStep(n.jtj, n.jtr, delta, 0.0);
  const LevenbergStep refined = levenbergStep(n.jtj, n.jtr, delta, 0.0, &product);
  QVERIFY(plain.ok && refined.ok);
  const double plainError = (plain.step - exact(plain.par)).norm() / exact(plain.par).norm();
  const double refinedError =
      (refined.step - exact(refined.par)).norm() / exact(refined.par).norm();
  qInfo("relative error of the step: normal equations %.2g, refined %.2g", plainError,
        refinedError);
  QVERIFY2(refinedError < 1e-7, QByteArray::number(refinedError).constData());
  // The plain normal equations are measurably worse wherever the damping does not hide J'J's
  // rounding (a tight region's large par does).
  if (share >= 0.1) QVERIFY(plainError > 100.0 * refinedError);
}

QTEST_APPLESS_MAIN(TestTrustRegion)
#include "test_trust_region.moc"
