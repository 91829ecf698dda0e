#pragma once
// The least-squares problem of several records (issue 22): one problem per record on one
// parameter vector, their residual rows one after the other.

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "train/least_squares.h"

namespace airmotor {

/// Several problems that share one parameter vector, their residuals stacked: part 0's rows,
/// then part 1's, ... A recurrent network (Elman) or a free run on several records is one part
/// per record, so that its context and its fed-back outputs start afresh from each record's
/// own initial conditions instead of running on across a join.
///
/// rowsIndependent() holds when it holds for every part; otherwise the trainers evaluate all
/// rows in one call, and each part is evaluated once over all of its own rows. setParameters()
/// sets every part (parts that share a network set it once per part: harmless).
class StackedProblem final : public LeastSquaresProblem {
 public:
  /// At least one part, all with the same parameter count (programmer errors otherwise); every
  /// part is set to part 0's parameters.
  explicit StackedProblem(std::vector<std::unique_ptr<LeastSquaresProblem>> parts);

  Eigen::Index parameterCount() const override { return parts_.front()->parameterCount(); }
  Eigen::Index residualCount() const override { return offsets_.back(); }
  Eigen::VectorXd parameters() const override { return parts_.front()->parameters(); }
  void setParameters(const Eigen::VectorXd& w) override;
  bool rowsIndependent() const override { return independent_; }
  /// Rows [begin, end) of the stack: each part's share of them from that part, into place.
  void evaluate(Eigen::Index begin, Eigen::Index end, Eigen::VectorXd& residuals,
                Eigen::MatrixXd* jacobian) const override;

  std::size_t partCount() const { return parts_.size(); }
  const LeastSquaresProblem& part(std::size_t i) const { return *parts_[i]; }

 private:
  std::vector<std::unique_ptr<LeastSquaresProblem>> parts_;
  std::vector<Eigen::Index> offsets_;  // part i's rows start at offsets_[i]; back() = all rows
  bool independent_ = true;
};

}  // namespace airmotor
