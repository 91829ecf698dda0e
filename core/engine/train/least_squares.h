#pragma once

#include <Eigen/Core>

namespace airmotor {

/// A nonlinear least-squares problem min_w 1/2 sum_i r_i(w)^2 as the trainers see it: a network
/// on a regressor matrix (MLP NARX, OSA), an Elman network through time, or a textbook problem.
/// Residuals are r_i = prediction_i - target_i.
class LeastSquaresProblem {
 public:
  virtual ~LeastSquaresProblem() = default;

  virtual Eigen::Index parameterCount() const = 0;
  virtual Eigen::Index residualCount() const = 0;
  virtual Eigen::VectorXd parameters() const = 0;
  virtual void setParameters(const Eigen::VectorXd& w) = 0;

  /// Whether evaluate() may be called for disjoint row blocks concurrently (true for networks
  /// on independent regressor rows; false for recurrent networks, whose rows depend on all
  /// earlier ones, which must be evaluated in one call with begin = 0, end = residualCount()).
  virtual bool rowsIndependent() const { return true; }

  /// Residuals of rows [begin, end) into `residuals` (size end - begin), and when `jacobian` is
  /// not null their Jacobian d r_i / d w into it ((end - begin) x parameterCount()). Must be
  /// thread-safe for disjoint blocks when rowsIndependent().
  virtual void evaluate(Eigen::Index begin, Eigen::Index end, Eigen::VectorXd& residuals,
                        Eigen::MatrixXd* jacobian) const = 0;
};

}  // namespace airmotor
