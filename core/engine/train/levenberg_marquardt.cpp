#include "train/levenberg_marquardt.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "train/training_support.h"
#include "train/trust_region.h"

namespace airmotor {

const char* lmStrategyName(LmStrategy strategy) {
  return strategy == LmStrategy::TrustRegion ? "trust-region" : "trainlm";
}

std::string LevenbergMarquardtOptions::validate() const {
  auto finite = [](double x) { return std::isfinite(x); };
  if (maxEpochs < 0) return "maxEpochs must be >= 0, got " + std::to_string(maxEpochs);
  if (maxEvaluations < 0)
    return "maxEvaluations must be >= 0 (0 = no limit), got " + std::to_string(maxEvaluations);
  if (!(goal >= 0.0) || !finite(goal)) return "goal must be a finite MSE >= 0";
  if (!(minGradient >= 0.0) || !finite(minGradient)) return "minGradient must be finite and >= 0";
  if (!(mu > 0.0) || !finite(mu)) return "mu must be finite and positive";
  if (!(muDecrease > 0.0 && muDecrease < 1.0)) return "muDecrease must lie in (0, 1)";
  if (!(muIncrease > 1.0) || !finite(muIncrease)) return "muIncrease must be finite and > 1";
  if (!(muMax >= mu) || !finite(muMax)) return "muMax must be finite and >= mu";
  if (maxFail < 1) return "maxFail must be at least 1, got " + std::to_string(maxFail);
  if (!(patience >= 0.0 && patience <= 1e6))
    return "patience must be in [0, 1e6], got " + std::to_string(patience);
  if (!(radiusFactor > 0.0) || !finite(radiusFactor))
    return "radiusFactor must be finite and positive";
  if (!(stepTolerance >= 0.0) || !finite(stepTolerance))
    return "stepTolerance must be finite and >= 0";
  if (blockRows < 1) return "blockRows must be at least 1, got " + std::to_string(blockRows);
  if (threads < 0) return "threads must be >= 0 (0 = automatic), got " + std::to_string(threads);
  if (!(weightDecay >= 0.0) || !finite(weightDecay)) return "weightDecay must be finite and >= 0";
  if ((bayesian || weightDecay > 0.0) && strategy != LmStrategy::Trainlm)
    return "weight decay and Bayesian regularisation take the trainlm strategy";
  if (bayesian && weightDecay > 0.0)
    return "Bayesian regularisation chooses its own weight decay: give one or the other";
  return {};
}

TrainingSummary trainLevenbergMarquardt(LeastSquaresProblem& train, LeastSquaresProblem* validation,
                                        const LevenbergMarquardtOptions& options,
                                        const ProgressCallback& progress, std::stop_token stop) {
  EpochLog log(progress);
  if (std::string e = options.validate(); !e.empty())
    return log.finish(StopReason::InvalidOptions, "Invalid options: " + e + ".", 0);
  const auto rows = static_cast<double>(train.residualCount());
  if (train.residualCount() == 0)
    return log.finish(StopReason::NumericalFailure, "The training set has no residuals.", 0);

  RowAccumulator accumulator(options.blockRows, usefulThreads(options.threads, train, validation));
  const bool trustRegion = options.strategy == LmStrategy::TrustRegion;
  LmDamping damping(options);
  TrustRegion region(options.radiusFactor, options.stepTolerance);
  auto currentMu = [&] { return trustRegion ? region.par() : damping.mu(); };
  ValidationTracker checks(options.maxFail, options.patience);
  Eigen::VectorXd w = train.parameters();  // the last accepted (finite) parameters
  // J'(J d) at w, for refining the steps.
  const NormalProduct product = [&](const Eigen::VectorXd& d) {
    train.setParameters(w);
    return accumulator.normalProduct(train, d);
  };
  // The refinement is of the plain normal equations: not for the regularised ones.
  const bool regularised = options.bayesian || options.weightDecay > 0.0;
  const NormalProduct* refine = options.refineSteps && !regularised ? &product : nullptr;
  // The objective F = beta SSE + alpha ||w||^2 (beta 1, alpha the weight decay, unless Bayesian).
  double alpha = options.weightDecay, beta = 1.0, gamma = -1.0;
  const auto objective = [&](double sse, const Eigen::VectorXd& at) {
    return regularised ? beta * sse + alpha * at.squaredNorm() : sse;
  };
  // MacKay's re-estimation at w from its J'J and SSE (Foresee & Hagan's step 4).
  const auto reestimate = [&](const Accumulation& at) {
    const auto P = static_cast<double>(w.size());
    Eigen::MatrixXd h = beta * at.jtj;
    h.diagonal().array() += alpha;
    const Eigen::LLT<Eigen::MatrixXd> hl(h);
    if (alpha > 0.0 && hl.info() == Eigen::Success) {
      const Eigen::MatrixXd inverse = hl.solve(Eigen::MatrixXd::Identity(h.rows(), h.cols()));
      gamma = std::clamp(P - alpha * inverse.trace(), 0.0, P);
    } else {
      gamma = P;
    }
    const double ssw = w.squaredNorm();
    if (ssw > 0.0) alpha = gamma / (2.0 * ssw);
    if (at.sse > 0.0 && rows > gamma) beta = (rows - gamma) / (2.0 * at.sse);
  };
  int epoch = 0;
  int evaluations = 1;  // the error at the initial parameters
  auto budgetSpent = [&] {
    return options.maxEvaluations > 0 && evaluations >= options.maxEvaluations;
  };
  const auto budgetMessage = [&] {
    return "Spent the budget of " + std::to_string(options.maxEvaluations) +
           " error evaluations in " + std::to_string(epoch) + " epochs.";
  };

  // Every exit leaves both problems at the parameters kept: the best-validation ones when
  // there is a validation set, else the last accepted ones.
  auto end = [&](StopReason reason, std::string message) {
    const bool best = validation && !options.bayesian && checks.bestEpoch() >= 0;
    const Eigen::VectorXd& kept = best ? checks.bestParameters() : w;
    train.setParameters(kept);
    if (validation) validation->setParameters(kept);
    TrainingSummary s = log.finish(reason, std::move(message), best ? checks.bestEpoch() : epoch);
    if (options.bayesian) {
      s.effectiveParameters = gamma;
      s.alpha = alpha;
      s.beta = beta;
    }
    return s;
  };
  const std::string cancelled = "Training was cancelled.";
  // Validation MSE at `at`. A NaN is a (failing) value, so cancellation comes through the flag.
  auto validationMse = [&](const Eigen::VectorXd& at, bool& wasCancelled) {
    validation->setParameters(at);
    Accumulation v = accumulator.accumulate(*validation, Accumulate::Sse, stop);
    wasCancelled = v.cancelled;
    return v.sse / static_cast<double>(validation->residualCount());
  };

  train.setParameters(w);
  Accumulation a = accumulator.accumulate(train, Accumulate::NormalEquations, stop);
  if (a.cancelled) return end(StopReason::Cancelled, cancelled);
  if (!a.finite())
    return end(StopReason::NumericalFailure,
               "The training error or its Jacobian is not finite at the initial parameters.");
  double valMse = -1.0;
  if (validation) {
    bool wasCancelled = false;
    valMse = validationMse(w, wasCancelled);
    if (wasCancelled) return end(StopReason::Cancelled, cancelled);
    checks.observe(0, valMse, w);
  }
  if (options.bayesian) {
    // trainbr's start: gamma = P, then alpha and beta from it (alpha 0 at zero weights).
    gamma = static_cast<double>(w.size());
    const double ssw = w.squaredNorm();
    alpha = ssw > 0.0 ? gamma / (2.0 * ssw) : 0.0;
    beta = a.sse > 0.0 && rows > gamma ? (rows - gamma) / (2.0 * a.sse) : 1.0;
  }
  // The gradient of F / 2 (of SSE / 2 without regularisation).
  const auto gradientOf = [&](const Accumulation& at) {
    return regularised ? Eigen::VectorXd(beta * at.jtr + alpha * w) : at.jtr;
  };
  log.add({0, a.sse / rows, valMse, gradientOf(a).norm(), trustRegion ? 0.0 : damping.mu(), 0.0});

  // Buffers every epoch reuses (a P x P matrix allocated and freed per epoch goes back to the
  // kernel while glibc's trim threshold is at its initial 128 KiB, as in the first fit of a
  // process, and every epoch then pays its page faults again): the damped matrix and its
  // factor, and the next epoch's sums, swapped with a's.
  Eigen::MatrixXd lhs;
  Eigen::LLT<Eigen::MatrixXd> llt;
  Accumulation next;
  for (;;) {
    const double mse = a.sse / rows;
    const double gradient = gradientOf(a).norm();
    if (stop.stop_requested()) return end(StopReason::Cancelled, cancelled);
    if (mse <= options.goal)
      return end(StopReason::Goal, "The training MSE " + formatValue(mse) + " reached the goal " +
                                       formatValue(options.goal) + ".");
    if (epoch >= options.maxEpochs)
      return end(StopReason::MaxEpochs,
                 "Reached the maximum of " + std::to_string(options.maxEpochs) + " epochs.");
    if (budgetSpent()) return end(StopReason::MaxEvaluations, budgetMessage());
    if (gradient <= options.minGradient)
      return end(StopReason::MinGradient, "The gradient norm " + formatValue(gradient) +
                                              " fell to the minimum " +
                                              formatValue(options.minGradient) + ".");
    if (validation && !options.bayesian && checks.exhausted())
      return end(StopReason::ValidationChecks,
                 "The validation error has not improved for " + std::to_string(checks.failures()) +
                     " epochs; the parameters of epoch " + std::to_string(checks.bestEpoch()) +
                     " are kept.");

    Eigen::VectorXd trial;
    if (trustRegion) {
      // Trial steps in a shrinking region until one reduces the error enough (lmder's inner
      // loop; the normal equations stay those of w).
      for (;;) {
        if (stop.stop_requested()) return end(StopReason::Cancelled, cancelled);
        if (region.exhausted(w))
          return end(StopReason::MinStep, "The trust region shrank below " +
                                              formatValue(options.stepTolerance) +
                                              " of the parameter norm: converged.");
        const LevenbergStep& step = region.propose(a.jtj, a.jtr, w, refine);
        if (!step.ok)
          return end(StopReason::NumericalFailure,
                     "No finite Levenberg-Marquardt step could be formed at epoch " +
                         std::to_string(epoch + 1) + ".");
        trial = w + step.step;
        train.setParameters(trial);
        const Accumulation t = accumulator.accumulate(train, Accumulate::Sse, stop);
        if (t.cancelled) return end(StopReason::Cancelled, cancelled);
        ++evaluations;
        if (region.judge(a.sse, t.sse, a.jtj)) break;
        if (budgetSpent()) return end(StopReason::MaxEvaluations, budgetMessage());
      }
    } else {
      // Trial steps with growing mu until the error decreases (MATLAB trainlm's inner loop).
      bool accepted = false;
      while (!damping.exhausted()) {
        if (stop.stop_requested()) return end(StopReason::Cancelled, cancelled);
        if (regularised) {
          lhs = beta * a.jtj;
          lhs.diagonal().array() += alpha + damping.mu();
        } else {
          lhs = a.jtj;
          lhs.diagonal().array() += damping.mu();
        }
        llt.compute(lhs);
        if (llt.info() == Eigen::Success) {
          Eigen::VectorXd dx = llt.solve(-gradientOf(a));
          if (refine && dx.allFinite()) refineStep(llt, a.jtr, damping.mu(), *refine, dx);
          if (dx.allFinite()) {
            trial = w + dx;
            train.setParameters(trial);
            const Accumulation t = accumulator.accumulate(train, Accumulate::Sse, stop);
            if (t.cancelled) return end(StopReason::Cancelled, cancelled);
            ++evaluations;
            if (std::isfinite(t.sse) && objective(t.sse, trial) < objective(a.sse, w)) {
              accepted = true;
              damping.accepted();
              break;
            }
            if (budgetSpent()) return end(StopReason::MaxEvaluations, budgetMessage());
          }
        }
        damping.rejected();
      }
      if (!accepted)
        return end(StopReason::MaxMu,
                   "The damping mu exceeded mu_max = " + formatValue(options.muMax) +
                       " without a step that lowers the error.");
    }

    accumulator.accumulate(train, Accumulate::NormalEquations, next, stop);
    if (next.cancelled) return end(StopReason::Cancelled, cancelled);
    if (!next.finite())
      return end(StopReason::NumericalFailure,
                 "The Jacobian or the error is not finite after the step of epoch " +
                     std::to_string(epoch + 1) + "; the parameters of epoch " +
                     std::to_string(epoch) + " are kept.");
    if (validation) {
      bool wasCancelled = false;
      valMse = validationMse(trial, wasCancelled);
      if (wasCancelled) return end(StopReason::Cancelled, cancelled);
    }
    // The epoch is complete: commit it.
    w = std::move(trial);
    std::swap(a, next);
    ++epoch;
    if (options.bayesian) reestimate(a);
    if (validation) checks.observe(epoch, valMse, w);
    log.add({epoch, a.sse / rows, valMse, gradientOf(a).norm(), currentMu(), 0.0});
  }
}

}  // namespace airmotor
