#include "train/trust_region.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

namespace airmotor {

LevenbergStep levenbergStep(const Eigen::MatrixXd& jtj, const Eigen::VectorXd& jtr, double delta,
                            double par, const NormalProduct* product) {
  LevenbergWorkspace workspace;
  return levenbergStep(jtj, jtr, delta, par, product, workspace);
}

LevenbergStep levenbergStep(const Eigen::MatrixXd& jtj, const Eigen::VectorXd& jtr, double delta,
                            double par, const NormalProduct* product,
                            LevenbergWorkspace& workspace) {
  constexpr double dwarf = std::numeric_limits<double>::min();
  LevenbergStep out;
  // The solve of J'J + par I errs by at most eps * cond(J'J + par I) <= eps * (trace + par) /
  // par relative: with par above 1e-6 of J'J's trace that is below 2e-10, and refining would
  // buy nothing. Smaller par (and Gauss-Newton steps) are refined.
  const double refineBelow = 1e-6 * jtj.trace();
  const auto refine = [&](double at) { return product && !(at > refineBelow); };
  // The Gauss-Newton step first: when it fits in the region, par = 0 and it is the answer.
  // Its Cholesky factor also gives the lower bound of par (Moré's eq. 5.6).
  double parLow = 0.0;
  double fp = std::numeric_limits<double>::max();  // phi = ||d|| - delta of the last solve
  const Eigen::LLT<Eigen::MatrixXd>& gaussNewton = workspace.gaussNewton.compute(jtj);
  if (gaussNewton.info() == Eigen::Success) {
    Eigen::VectorXd d = gaussNewton.solve(-jtr);
    if (d.allFinite()) {
      const double norm = d.norm();
      fp = norm - delta;
      if (fp <= 0.1 * delta) {
        if (refine(0.0)) refineStep(gaussNewton, jtr, 0.0, *product, d);
        out.step = std::move(d);
        out.ok = true;
        return out;
      }
      const double t = gaussNewton.matrixL().solve(d / norm).norm();
      parLow = fp / delta / t / t;
    }
  }
  const double gradient = jtr.norm();
  double parHigh = gradient / delta;
  if (parHigh == 0.0) parHigh = dwarf / std::min(delta, 0.1);
  par = std::clamp(par, parLow, parHigh);
  if (par == 0.0) par = gradient / delta;

  Eigen::MatrixXd& lhs = workspace.lhs;
  for (int iteration = 1; iteration <= 10; ++iteration) {
    if (par == 0.0) par = std::max(dwarf, 1e-3 * parHigh);
    lhs = jtj;
    lhs.diagonal().array() += par;
    const Eigen::LLT<Eigen::MatrixXd>& llt = workspace.damped.compute(lhs);
    Eigen::VectorXd d;
    if (llt.info() == Eigen::Success) d = llt.solve(-jtr);
    if (d.size() == 0 || !d.allFinite()) {
      // J'J + par I is not numerically positive definite (par far below J'J's rounding):
      // par is too small, so it becomes a lower bound.
      parLow = std::max(parLow, par);
      par = std::max(10.0 * par, 1e-3 * parHigh);
      continue;
    }
    const double norm = d.norm();
    const double fpOld = fp;
    fp = norm - delta;
    out.step = std::move(d);
    out.par = par;
    out.ok = true;
    if (std::abs(fp) <= 0.1 * delta || (parLow == 0.0 && fp <= fpOld && fpOld < 0.0) ||
        iteration == 10) {
      // Only the step returned is refined: par needs ||d|| to Moré's 10 %, not to eps.
      if (refine(par)) refineStep(llt, jtr, par, *product, out.step);
      return out;
    }
    // Newton's correction of phi(par) from phi'(par) = -||L^-1 d||^2 / ||d||.
    const double t = llt.matrixL().solve(out.step / norm).norm();
    const double correction = fp / delta / t / t;
    if (fp > 0.0) parLow = std::max(parLow, par);
    if (fp < 0.0) parHigh = std::min(parHigh, par);
    par = std::max(parLow, par + correction);
  }
  return out;
}

const LevenbergStep& TrustRegion::propose(const Eigen::MatrixXd& jtj, const Eigen::VectorXd& jtr,
                                          const Eigen::VectorXd& w, const NormalProduct* product) {
  if (!started_) {
    delta_ = factor_ * w.norm();
    if (delta_ == 0.0) delta_ = factor_;
  }
  step_ = levenbergStep(jtj, jtr, delta_, parStart_, product, workspace_);
  if (!started_ && step_.ok) {
    delta_ = std::min(delta_, step_.step.norm());
    started_ = true;
  }
  return step_;
}

bool TrustRegion::judge(double sseBefore, double sseAfter, const Eigen::MatrixXd& jtj) {
  const double fnorm = std::sqrt(sseBefore);
  const double fnorm1 =
      std::isfinite(sseAfter) ? std::sqrt(sseAfter) : std::numeric_limits<double>::infinity();
  const Eigen::VectorXd& d = step_.step;
  const double dnorm = d.norm();
  // Actual and predicted relative reductions of ||r||^2 (lmder's actred, prered, dirder).
  const double actual = 0.1 * fnorm1 < fnorm ? 1.0 - (fnorm1 / fnorm) * (fnorm1 / fnorm) : -1.0;
  const double t1 = std::sqrt(std::max(0.0, d.dot(jtj * d))) / fnorm;
  const double t2 = std::sqrt(step_.par) * dnorm / fnorm;
  const double predicted = t1 * t1 + 2.0 * t2 * t2;
  const double directional = -(t1 * t1 + t2 * t2);
  ratio_ = predicted != 0.0 && std::isfinite(predicted) ? actual / predicted : 0.0;
  double par = step_.par;
  if (ratio_ <= 0.25) {
    double shrink = actual >= 0.0 ? 0.5 : 0.5 * directional / (directional + 0.5 * actual);
    if (0.1 * fnorm1 >= fnorm || !(shrink >= 0.1)) shrink = 0.1;
    delta_ = shrink * std::min(delta_, dnorm / 0.1);
    par /= shrink;
  } else if (par == 0.0 || ratio_ >= 0.75) {
    delta_ = dnorm / 0.5;
    par *= 0.5;
  }
  parStart_ = par;
  return ratio_ >= 1e-4;
}

bool TrustRegion::exhausted(const Eigen::VectorXd& w) const {
  return !(delta_ > stepTolerance_ * w.norm()) && started_;
}

}  // namespace airmotor
