#pragma once
// Levenberg-Marquardt training (the study's eq. 13-15) with MATLAB trainlm's damping rule.

#include <Eigen/Core>
#include <stop_token>
#include <string>

#include "train/least_squares.h"
#include "train/training.h"

namespace airmotor {

/// How the damping of the steps is controlled.
enum class LmStrategy {
  Trainlm,      ///< MATLAB trainlm: mu times muIncrease after a rejected step, times muDecrease
                ///< after an accepted one (the study's eq. 13-15)
  TrustRegion,  ///< Moré (1978) / MINPACK lmder: a trust radius adapted to how well the linear
                ///< model predicted each step (train/trust_region.h)
};

/// "trainlm", "trust-region" (the CLI's --lm-strategy).
const char* lmStrategyName(LmStrategy strategy);

/// Settings of trainLevenbergMarquardt(); the defaults are MATLAB trainlm's.
struct LevenbergMarquardtOptions {
  LmStrategy strategy = LmStrategy::Trainlm;
  int maxEpochs = 500;
  /// When > 0, also stop (MaxEvaluations) once this many error evaluations were made, counting
  /// the initial one and every trial step, accepted or not: MINPACK's maxfev, scipy's max_nfev.
  /// An epoch is one Jacobian; a budget of evaluations compares like with like against lmder.
  int maxEvaluations = 0;
  double goal = 0.0;            ///< stop when the training MSE is <= goal (problem's units^2)
  double minGradient = 1e-7;    ///< stop when ||J'r|| <= minGradient
  double mu = 1e-3;             ///< initial damping
  double muDecrease = 0.1;      ///< mu *= muDecrease after an accepted step (0 < . < 1)
  double muIncrease = 10.0;     ///< mu *= muIncrease after a rejected step (> 1)
  double muMax = 1e10;          ///< stop (MaxMu) when mu exceeds it
  double radiusFactor = 100.0;  ///< TrustRegion: initial radius = radiusFactor * ||w0||
  double stepTolerance = 1e-8;  ///< TrustRegion: stop (MinStep) when radius <= this * ||w||
  int maxFail = 6;              ///< validation checks: consecutive validation-error increases
  /// Validation checks grow with the best epoch: training stops once the validation error has
  /// not improved for max(maxFail, patience * best epoch) epochs (0 = maxFail alone, as MATLAB;
  /// 1 = run to at least twice the best epoch, the "patience increase" of Bengio 2012).
  double patience = 0.0;
  Eigen::Index blockRows = 2048;  ///< rows per Jacobian block: memory O(P^2 + blockRows * P)
  int threads = 0;                ///< 0 = automatic (see resolveThreads())
  /// Refine every step once through the Jacobian itself (refineStep in train/trust_region.h),
  /// so that it has the accuracy of a QR solve and not that of the normal equations: one
  /// product with J (kept when it fits in RowAccumulator::kKeptJacobianBytes, else evaluated
  /// again) per step. Off: the plain normal equations, as MATLAB's trainlm solves them.
  bool refineSteps = true;
  /// Weight decay lambda >= 0: minimise SSE + lambda ||w||^2 instead of the SSE (Trainlm only).
  double weightDecay = 0.0;
  /// Bayesian regularisation as MATLAB's trainbr (MacKay 1992, in the Gauss-Newton form of
  /// Foresee & Hagan 1997; Trainlm only): minimise F = beta SSE + alpha ||w||^2, where after
  /// every accepted step gamma = P - alpha tr((beta J'J + alpha I)^-1) (the effective number of
  /// parameters), alpha = gamma / (2 ||w||^2) and beta = (N - gamma) / (2 SSE). Validation data
  /// is then watched but stops nothing (the last parameters are kept, as trainbr's max_fail is
  /// off by default).
  bool bayesian = false;

  /// Empty when valid, else which option is wrong and why.
  std::string validate() const;
};

/// The damping rule alone (the trust-region strategy of the minimiser): mu grows by muIncrease
/// after a rejected step and shrinks by muDecrease after an accepted one, never below kMinMu (so
/// that a long run of accepted steps cannot underflow mu to 0, where no rejection could raise it
/// again). The loop stops trying once exhausted().
class LmDamping {
 public:
  static constexpr double kMinMu = 1e-20;

  explicit LmDamping(const LevenbergMarquardtOptions& options)
      : mu_(options.mu),
        decrease_(options.muDecrease),
        increase_(options.muIncrease),
        max_(options.muMax) {}

  double mu() const { return mu_; }
  /// mu = max(mu * muDecrease, kMinMu).
  void accepted() { mu_ = mu_ * decrease_ < kMinMu ? kMinMu : mu_ * decrease_; }
  /// mu = mu * muIncrease.
  void rejected() { mu_ *= increase_; }
  /// mu > muMax: no further step may be tried.
  bool exhausted() const { return mu_ > max_; }

 private:
  double mu_;
  double decrease_;
  double increase_;
  double max_;
};

/// Trains `train` by Levenberg-Marquardt, dx = -(J'J + mu I)^-1 J'r, with MATLAB trainlm's
/// semantics: every epoch forms J'J, J'r and SSE at w (in row blocks, on options.threads
/// threads), then tries steps with growing mu until the SSE decreases (accepted: mu shrinks) or
/// mu exceeds muMax (the epoch is not counted; StopReason::MaxMu). A step whose Cholesky
/// factorisation fails or that is not finite, or whose SSE is not finite, counts as rejected.
/// With LmStrategy::TrustRegion the trial steps come from TrustRegion instead (mu is its
/// Levenberg parameter par; a step is accepted when its reduction ratio is >= 1e-4), and the
/// run stops with MinStep when the radius collapses; muMax is not used.
///
/// Units: MSE = SSE / residualCount(); the gradient reported and compared with minGradient is
/// ||J'r||, the gradient of 1/2 SSE (not of the MSE), in the problem's residual units times
/// d r / d w.
///
/// The history holds epoch 0 (the start) and every accepted epoch; `progress` is called with each
/// record, while the problems hold that epoch's parameters. mu in a record is the damping after
/// the epoch's updates. `validation` (may be null) has the same parameter vector; it is set with
/// setParameters() before it is evaluated. With validation, training stops after maxFail
/// consecutive validation-error increases (ValidationChecks), and every run ends with the
/// best-validation parameters in both problems (bestEpoch); without, with the last accepted ones.
///
/// Stop order at the start of each epoch: cancelled, goal, max epochs, min gradient, validation
/// checks. `stop` is also checked between trial steps and between row blocks: a stop requested
/// during epoch e ends the run with epochs = e - 1 (the last completed one); one requested from
/// the callback of epoch e ends it with epochs = e. A non-finite SSE, J'r or J'J ends the run with
/// NumericalFailure and the last parameters at which they were finite (the start's when there
/// were none). Invalid options (validate() not empty) end it at once, with InvalidOptions and
/// the reason in the message.
TrainingSummary trainLevenbergMarquardt(LeastSquaresProblem& train, LeastSquaresProblem* validation,
                                        const LevenbergMarquardtOptions& options,
                                        const ProgressCallback& progress = {},
                                        std::stop_token stop = {});

}  // namespace airmotor
