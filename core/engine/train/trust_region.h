#pragma once
// The trust-region step control of Levenberg-Marquardt after Moré (1978), "The Levenberg-
// Marquardt algorithm: implementation and theory" (Lecture Notes in Mathematics 630), the
// strategy of MINPACK's lmder/lmpar with identity scaling (scipy's least_squares(method='lm')
// with x_scale=1). Instead of multiplying mu by fixed factors, it keeps a radius delta, finds
// the Levenberg parameter that makes ||dx|| about delta, and grows or shrinks delta by how well
// the linear model predicted the actual reduction of the error.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <functional>

namespace airmotor {

/// J'(J d) formed from the Jacobian J itself (RowAccumulator::normalProduct), for refinement.
using NormalProduct = std::function<Eigen::VectorXd(const Eigen::VectorXd& d)>;

/// One step of iterative refinement of a solution d of (J'J + par I) d = -J'r whose factor
/// `llt` came from the formed J'J: d += (J'J + par I)^-1 (-J'r - J'(J d) - par d), with J'(J d)
/// from `product`. Forming J'J rounds at eps * cond(J)^2 relative to the step; the residual
/// formed through J rounds at eps * cond(J), and one correction brings the step to about that
/// accuracy, that of a QR solve of [J; sqrt(par) I] d = -[r; 0] (as MINPACK's lmpar), while
/// eps * cond(J'J + par I) < 1. A correction that is not finite is not applied.
template <typename Factor>
void refineStep(const Factor& llt, const Eigen::VectorXd& jtr, double par,
                const NormalProduct& product, Eigen::VectorXd& d) {
  const Eigen::VectorXd residual = -jtr - product(d) - par * d;
  const Eigen::VectorXd correction = llt.solve(residual);
  if (correction.allFinite()) d += correction;
}

/// The step d minimising ||J d + r|| subject to ||d|| <= delta (within 10 %), and its Levenberg
/// parameter par: (J'J + par I) d = -J'r, par = 0 when the Gauss-Newton step fits. Solved on the
/// normal equations jtj = J'J, jtr = J'r by Moré's safeguarded Newton iteration on
/// phi(par) = ||d(par)|| - delta (at most 10 iterations), starting from `par` (the previous
/// epoch's value). `ok` is false when no finite step could be formed. With `product` the step
/// returned is refined once (refineStep), so that it is the step of J, not of J'J's rounding,
/// unless par > 1e-6 trace(J'J), where the damping already bounds that rounding by 2e-10.
struct LevenbergStep {
  Eigen::VectorXd step;
  double par = 0.0;
  bool ok = false;
};
LevenbergStep levenbergStep(const Eigen::MatrixXd& jtj, const Eigen::VectorXd& jtr, double delta,
                            double par, const NormalProduct* product = nullptr);

/// The matrices levenbergStep() factors, kept by a caller that solves many steps of one size, so
/// that a step allocates no P x P matrix (TrustRegion keeps one).
struct LevenbergWorkspace {
  Eigen::LLT<Eigen::MatrixXd> gaussNewton;
  Eigen::LLT<Eigen::MatrixXd> damped;
  Eigen::MatrixXd lhs;
};
/// levenbergStep() in `workspace`'s matrices: the same step, the same bits.
LevenbergStep levenbergStep(const Eigen::MatrixXd& jtj, const Eigen::VectorXd& jtr, double delta,
                            double par, const NormalProduct* product,
                            LevenbergWorkspace& workspace);

/// Moré's radius update. Use: at each epoch call propose() with the normal equations at the
/// current parameters w, evaluate the SSE at w + step, then judge(); repeat propose/judge while
/// judge() rejects (the normal equations do not change), until exhausted().
class TrustRegion {
 public:
  /// `factor` scales the initial radius, delta0 = factor * ||w0|| (factor when w0 = 0);
  /// MINPACK's default is 100. `stepTolerance`: exhausted() once delta <= stepTolerance * ||w||.
  explicit TrustRegion(double factor = 100.0, double stepTolerance = 1e-12)
      : factor_(factor), stepTolerance_(stepTolerance) {}

  /// The next trial step at w (see levenbergStep, refined with `product` when given). On the
  /// first call the radius is set from ||w|| and then clipped to the length of the first step
  /// (as lmder).
  const LevenbergStep& propose(const Eigen::MatrixXd& jtj, const Eigen::VectorXd& jtr,
                               const Eigen::VectorXd& w, const NormalProduct* product = nullptr);

  /// Judges the last proposed step from the SSE before (at w) and after (at w + step):
  /// ratio = actual / predicted reduction; ratio <= 1/4 shrinks delta (by 1/2, or by the
  /// quadratic-interpolation factor of lmder when the error grew, at least by 1/10), ratio >=
  /// 3/4 (or par = 0) doubles it over ||step||. Returns whether to accept it (ratio >= 1e-4).
  /// `jtj` must be the matrix propose() was given.
  bool judge(double sseBefore, double sseAfter, const Eigen::MatrixXd& jtj);

  /// The last ratio of actual to predicted reduction (0 before the first judge()).
  double ratio() const { return ratio_; }
  double radius() const { return delta_; }
  /// The Levenberg parameter of the last step: the "mu" of this strategy.
  double par() const { return step_.par; }
  /// The radius collapsed: delta <= stepTolerance * ||w|| (or is not a positive number).
  bool exhausted(const Eigen::VectorXd& w) const;

 private:
  double factor_;
  double stepTolerance_;
  double delta_ = 0.0;
  double parStart_ = 0.0;
  bool started_ = false;
  double ratio_ = 0.0;
  LevenbergStep step_;
  LevenbergWorkspace workspace_;
};

}  // namespace airmotor
