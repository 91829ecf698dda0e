#pragma once
// Least-squares problems with known optima, shared by the trainer tests (as ensmallen's
// problems/): linear, the NIST StRD exponential curves, Rosenbrock, a sum of tanh units on many
// rows, and scripted problems whose trial outcomes the test decides.

#include <Eigen/Core>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <mutex>
#include <set>
#include <thread>
#include <utility>
#include <vector>

#include "common/random.h"
#include "support/dense_truth.h"
#include "train/least_squares.h"

namespace airmotor::test {

/// Shared plumbing: parameters, a count of evaluate() calls and an optional hook run first.
class TestProblem : public LeastSquaresProblem {
 public:
  explicit TestProblem(Eigen::VectorXd w) : w_(std::move(w)) {}
  Eigen::Index parameterCount() const override { return w_.size(); }
  Eigen::VectorXd parameters() const override { return w_; }
  void setParameters(const Eigen::VectorXd& w) override { w_ = w; }

  void evaluate(Eigen::Index begin, Eigen::Index end, Eigen::VectorXd& r,
                Eigen::MatrixXd* j) const final {
    ++calls_;
    if (onEvaluate) onEvaluate(begin, end, j != nullptr);
    r.resize(end - begin);
    if (j) j->resize(end - begin, w_.size());
    compute(begin, end, r, j);
  }

  int calls() const { return calls_; }
  /// Called at the start of every evaluate() with the rows and whether a Jacobian is wanted.
  std::function<void(Eigen::Index, Eigen::Index, bool)> onEvaluate;

 protected:
  virtual void compute(Eigen::Index begin, Eigen::Index end, Eigen::VectorXd& r,
                       Eigen::MatrixXd* j) const = 0;
  Eigen::VectorXd w_;

 private:
  mutable std::atomic<int> calls_{0};
};

/// r = A w - b: the minimum is the solution of the normal equations A'A w = A'b.
class LinearProblem : public TestProblem {
 public:
  LinearProblem(Eigen::MatrixXd a, Eigen::VectorXd b, Eigen::VectorXd w0)
      : TestProblem(std::move(w0)), a_(std::move(a)), b_(std::move(b)) {}
  Eigen::Index residualCount() const override { return a_.rows(); }
  /// The least-squares solution (by QR, not through the normal equations).
  Eigen::VectorXd solution() const { return leastSquaresByQr(a_, b_); }
  const Eigen::MatrixXd& a() const { return a_; }
  const Eigen::VectorXd& b() const { return b_; }

 protected:
  void compute(Eigen::Index begin, Eigen::Index end, Eigen::VectorXd& r,
               Eigen::MatrixXd* j) const override {
    r = a_.middleRows(begin, end - begin) * w_ - b_.segment(begin, end - begin);
    if (j) *j = a_.middleRows(begin, end - begin);
  }

 private:
  Eigen::MatrixXd a_;
  Eigen::VectorXd b_;
};

/// A random rows x cols linear problem (seeded), started at zero.
inline LinearProblem randomLinear(Eigen::Index rows, Eigen::Index cols, std::uint64_t seed) {
  Random random(seed);
  Eigen::MatrixXd a(rows, cols);
  Eigen::VectorXd b(rows);
  for (Eigen::Index i = 0; i < rows; ++i) {
    for (Eigen::Index c = 0; c < cols; ++c)
      a(i, c) = random.uniform(-1.0, 1.0);
    b(i) = random.uniform(-2.0, 2.0);
  }
  return LinearProblem(std::move(a), std::move(b), Eigen::VectorXd::Zero(cols));
}

/// y = b1 (1 - exp(-b2 x)), the model of NIST StRD Misra1a and BoxBOD; r = model - y.
class SaturationCurve : public TestProblem {
 public:
  SaturationCurve(std::vector<double> x, std::vector<double> y, Eigen::VectorXd w0)
      : TestProblem(std::move(w0)), x_(std::move(x)), y_(std::move(y)) {}
  Eigen::Index residualCount() const override { return static_cast<Eigen::Index>(x_.size()); }

 protected:
  void compute(Eigen::Index begin, Eigen::Index end, Eigen::VectorXd& r,
               Eigen::MatrixXd* j) const override {
    for (Eigen::Index i = begin; i < end; ++i) {
      const double x = x_[static_cast<std::size_t>(i)];
      const double e = std::exp(-w_(1) * x);
      r(i - begin) = w_(0) * (1.0 - e) - y_[static_cast<std::size_t>(i)];
      if (j) {
        (*j)(i - begin, 0) = 1.0 - e;
        (*j)(i - begin, 1) = w_(0) * x * e;
      }
    }
  }

 private:
  std::vector<double> x_, y_;
};

/// Rosenbrock as residuals: r1 = 10 (w2 - w1^2), r2 = 1 - w1; minimum 0 at (1, 1).
class Rosenbrock : public TestProblem {
 public:
  explicit Rosenbrock(Eigen::VectorXd w0) : TestProblem(std::move(w0)) {}
  Eigen::Index residualCount() const override { return 2; }

 protected:
  void compute(Eigen::Index begin, Eigen::Index end, Eigen::VectorXd& r,
               Eigen::MatrixXd* j) const override {
    for (Eigen::Index i = begin; i < end; ++i) {
      r(i - begin) = i == 0 ? 10.0 * (w_(1) - w_(0) * w_(0)) : 1.0 - w_(0);
      if (j) {
        (*j)(i - begin, 0) = i == 0 ? -20.0 * w_(0) : -1.0;
        (*j)(i - begin, 1) = i == 0 ? 10.0 : 0.0;
      }
    }
  }
};

/// y = sum_k a_k tanh(b_k x) + 0.05 sin(17 x) on `rows` points in [-2, 2], fitted by three
/// units (6 parameters): a nonlinear problem with many rows, for the blocked accumulation.
/// Records the threads evaluate() ran on.
class TanhSum : public TestProblem {
 public:
  explicit TanhSum(Eigen::Index rows)
      : TestProblem((Eigen::VectorXd(6) << 0.5, 0.3, -0.4, 1.1, 0.2, 2.5).finished()),
        rows_(rows) {}
  Eigen::Index residualCount() const override { return rows_; }
  std::size_t threadsSeen() const {
    std::lock_guard lock(mutex_);
    return threads_.size();
  }

 protected:
  void compute(Eigen::Index begin, Eigen::Index end, Eigen::VectorXd& r,
               Eigen::MatrixXd* j) const override {
    {
      std::lock_guard lock(mutex_);
      threads_.insert(std::this_thread::get_id());
    }
    for (Eigen::Index i = begin; i < end; ++i) {
      const double x = -2.0 + 4.0 * static_cast<double>(i) / static_cast<double>(rows_ - 1);
      const double y =
          1.5 * std::tanh(0.7 * x) - 0.8 * std::tanh(2.0 * x) + 0.05 * std::sin(17 * x);
      double f = 0.0;
      for (int k = 0; k < 3; ++k) {
        const double t = std::tanh(w_(2 * k + 1) * x);
        f += w_(2 * k) * t;
        if (j) {
          (*j)(i - begin, 2 * k) = t;
          (*j)(i - begin, 2 * k + 1) = w_(2 * k) * (1.0 - t * t) * x;
        }
      }
      r(i - begin) = f - y;
    }
  }

 private:
  Eigen::Index rows_;
  mutable std::mutex mutex_;
  mutable std::set<std::thread::id> threads_;
};

}  // namespace airmotor::test
