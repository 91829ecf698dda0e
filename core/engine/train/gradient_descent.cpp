#include "train/gradient_descent.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "train/training_support.h"

namespace airmotor {

std::string GradientDescentOptions::validate() const {
  auto finite = [](double x) { return std::isfinite(x); };
  if (maxEpochs < 0) return "maxEpochs must be >= 0, got " + std::to_string(maxEpochs);
  if (!(goal >= 0.0) || !finite(goal)) return "goal must be a finite MSE >= 0";
  if (!(minGradient >= 0.0) || !finite(minGradient)) return "minGradient must be finite and >= 0";
  if (!(learningRate > 0.0) || !finite(learningRate))
    return "learningRate must be finite and positive";
  if (!(rateIncrease >= 1.0) || !finite(rateIncrease))
    return "rateIncrease must be finite and >= 1";
  if (!(rateDecrease > 0.0 && rateDecrease < 1.0)) return "rateDecrease must lie in (0, 1)";
  if (!(maxErrorRatio >= 1.0) || !finite(maxErrorRatio))
    return "maxErrorRatio must be finite and >= 1";
  if (!(momentum >= 0.0 && momentum < 1.0)) return "momentum must lie in [0, 1)";
  if (maxFail < 1) return "maxFail must be at least 1, got " + std::to_string(maxFail);
  if (!(patience >= 0.0 && patience <= 1e6))
    return "patience must be in [0, 1e6], got " + std::to_string(patience);
  if (blockRows < 1) return "blockRows must be at least 1, got " + std::to_string(blockRows);
  if (threads < 0) return "threads must be >= 0 (0 = automatic), got " + std::to_string(threads);
  return {};
}

TrainingSummary trainGradientDescent(LeastSquaresProblem& train, LeastSquaresProblem* validation,
                                     const GradientDescentOptions& options,
                                     const ProgressCallback& progress, std::stop_token stop) {
  EpochLog log(progress);
  if (std::string e = options.validate(); !e.empty())
    return log.finish(StopReason::InvalidOptions, "Invalid options: " + e + ".", 0);
  const auto rows = static_cast<double>(train.residualCount());
  if (train.residualCount() == 0)
    return log.finish(StopReason::NumericalFailure, "The training set has no residuals.", 0);

  RowAccumulator accumulator(options.blockRows, usefulThreads(options.threads, train, validation));
  ValidationTracker checks(options.maxFail, options.patience);
  Eigen::VectorXd w = train.parameters();  // the last kept (finite) parameters
  Eigen::VectorXd velocity = Eigen::VectorXd::Zero(w.size());
  double rate = options.learningRate;
  int epoch = 0;

  auto end = [&](StopReason reason, std::string message) {
    const bool best = validation && checks.bestEpoch() >= 0;
    const Eigen::VectorXd& kept = best ? checks.bestParameters() : w;
    train.setParameters(kept);
    if (validation) validation->setParameters(kept);
    return log.finish(reason, std::move(message), best ? checks.bestEpoch() : epoch);
  };
  const std::string cancelled = "Training was cancelled.";
  auto validationMse = [&](const Eigen::VectorXd& at, bool& wasCancelled) {
    validation->setParameters(at);
    Accumulation v = accumulator.accumulate(*validation, Accumulate::Sse, stop);
    wasCancelled = v.cancelled;
    return v.sse / static_cast<double>(validation->residualCount());
  };
  // grad E = 2 J'r / N for E = MSE.
  auto gradientOf = [&](const Accumulation& sums) -> Eigen::VectorXd {
    return (2.0 / rows) * sums.jtr;
  };

  train.setParameters(w);
  Accumulation a = accumulator.accumulate(train, Accumulate::Gradient, stop);
  if (a.cancelled) return end(StopReason::Cancelled, cancelled);
  if (!a.finite())
    return end(StopReason::NumericalFailure,
               "The training error or its gradient is not finite at the initial parameters.");
  Eigen::VectorXd gradient = gradientOf(a);
  double valMse = -1.0;
  if (validation) {
    bool wasCancelled = false;
    valMse = validationMse(w, wasCancelled);
    if (wasCancelled) return end(StopReason::Cancelled, cancelled);
    checks.observe(0, valMse, w);
  }
  log.add({0, a.sse / rows, valMse, gradient.norm(), rate, 0.0});

  for (;;) {
    const double mse = a.sse / rows;
    const double gradientNorm = gradient.norm();
    if (stop.stop_requested()) return end(StopReason::Cancelled, cancelled);
    if (mse <= options.goal)
      return end(StopReason::Goal, "The training MSE " + formatValue(mse) + " reached the goal " +
                                       formatValue(options.goal) + ".");
    if (epoch >= options.maxEpochs)
      return end(StopReason::MaxEpochs,
                 "Reached the maximum of " + std::to_string(options.maxEpochs) + " epochs.");
    if (gradientNorm <= options.minGradient)
      return end(StopReason::MinGradient, "The gradient norm " + formatValue(gradientNorm) +
                                              " fell to the minimum " +
                                              formatValue(options.minGradient) + ".");
    if (validation && checks.exhausted())
      return end(StopReason::ValidationChecks,
                 "The validation error has not improved for " + std::to_string(checks.failures()) +
                     " epochs; the parameters of epoch " + std::to_string(checks.bestEpoch()) +
                     " are kept.");

    Eigen::VectorXd step =
        options.momentum * velocity - ((1.0 - options.momentum) * rate) * gradient;
    Eigen::VectorXd trial = w + step;
    train.setParameters(trial);
    Accumulation t = accumulator.accumulate(train, Accumulate::Gradient, stop);
    if (t.cancelled) return end(StopReason::Cancelled, cancelled);

    bool keep = true;
    if (options.adaptive) {
      if (!t.finite() || t.sse > options.maxErrorRatio * a.sse) {
        keep = false;
        rate *= options.rateDecrease;
      } else if (t.sse < a.sse) {
        rate *= options.rateIncrease;
      }
    } else if (!t.finite()) {
      return end(StopReason::NumericalFailure,
                 "The training error or its gradient is not finite after the step of epoch " +
                     std::to_string(epoch + 1) + "; the parameters of epoch " +
                     std::to_string(epoch) + " are kept (try a smaller learning rate).");
    }

    if (keep) {
      if (validation) {
        bool wasCancelled = false;
        valMse = validationMse(trial, wasCancelled);
        if (wasCancelled) return end(StopReason::Cancelled, cancelled);
      }
      w = std::move(trial);
      velocity = std::move(step);
      a = std::move(t);
      gradient = gradientOf(a);
    } else {
      train.setParameters(w);
      velocity.setZero();
    }
    ++epoch;
    if (validation) checks.observe(epoch, valMse, w);
    log.add({epoch, a.sse / rows, valMse, gradient.norm(), rate, 0.0});
  }
}

}  // namespace airmotor
