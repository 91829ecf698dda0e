#include "train/stacked_problem.h"

#include <algorithm>
#include <cassert>
#include <utility>

namespace airmotor {

StackedProblem::StackedProblem(std::vector<std::unique_ptr<LeastSquaresProblem>> parts)
    : parts_(std::move(parts)) {
  assert(!parts_.empty());
  offsets_.push_back(0);
  for (const auto& p : parts_) {
    assert(p && p->parameterCount() == parts_.front()->parameterCount());
    offsets_.push_back(offsets_.back() + p->residualCount());
    independent_ = independent_ && p->rowsIndependent();
  }
  setParameters(parts_.front()->parameters());
}

void StackedProblem::setParameters(const Eigen::VectorXd& w) {
  for (const auto& p : parts_)
    p->setParameters(w);
}

void StackedProblem::evaluate(Eigen::Index begin, Eigen::Index end, Eigen::VectorXd& residuals,
                              Eigen::MatrixXd* jacobian) const {
  assert(0 <= begin && begin <= end && end <= residualCount());
  residuals.resize(end - begin);
  if (jacobian) jacobian->resize(end - begin, parameterCount());
  Eigen::VectorXd r;
  Eigen::MatrixXd j;
  for (std::size_t i = 0; i < parts_.size(); ++i) {
    const Eigen::Index from = std::max(begin, offsets_[i]), to = std::min(end, offsets_[i + 1]);
    if (from >= to) continue;
    parts_[i]->evaluate(from - offsets_[i], to - offsets_[i], r, jacobian ? &j : nullptr);
    residuals.segment(from - begin, to - from) = r;
    if (jacobian) jacobian->middleRows(from - begin, to - from) = j;
  }
}

}  // namespace airmotor
