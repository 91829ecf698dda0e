#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

namespace airmotor {

/// Why a training run ended.
enum class StopReason {
  MaxEpochs,         ///< the epoch limit was reached
  Goal,              ///< the training MSE reached the goal
  MinGradient,       ///< the gradient norm fell below the minimum
  MaxMu,             ///< Levenberg-Marquardt's mu exceeded mu_max
  ValidationChecks,  ///< the validation error rose max_fail epochs in a row (best weights kept)
  Cancelled,         ///< the stop token was triggered
  NumericalFailure,  ///< a non-finite error, gradient or step that no damping could cure
  Solved,            ///< solved in closed form (linear least squares: ARX), no iterations
  MinStep,           ///< the trust region shrank below the step tolerance (converged)
  MaxEvaluations,    ///< the budget of error evaluations was spent (MINPACK's maxfev)
  InvalidOptions,    ///< the options were refused before training (the message says which)
};

/// "max_epochs", "goal", "min_gradient", "max_mu", "validation_checks", "cancelled",
/// "numerical_failure", "solved", "min_step", "max_evaluations", "invalid_options" (the
/// `stop_reason` of `airmotor train --json`).
const char* stopReasonName(StopReason reason);
/// True for the reasons that leave no trained model: NumericalFailure and InvalidOptions.
bool trainingFailed(StopReason reason);

/// One epoch as reported to the progress callback and kept in the history.
struct EpochRecord {
  int epoch = 0;
  double trainMse = 0.0;        ///< on the training rows, in the problem's (normalised) units
  double validationMse = -1.0;  ///< -1 when there is no validation set
  double gradientNorm = 0.0;
  double mu = 0.0;       ///< LM damping, or the learning rate for gradient descent
  double elapsed = 0.0;  ///< s since the start of training
};

using ProgressCallback = std::function<void(const EpochRecord&)>;

/// What a training call returns besides the trained parameters (which it leaves in the problem).
struct TrainingSummary {
  StopReason reason = StopReason::MaxEpochs;
  std::string message;  ///< human explanation of the reason
  int epochs = 0;
  int bestEpoch = 0;  ///< epoch whose weights were kept (best validation when there is one)
  double seconds = 0.0;
  /// Bayesian regularisation (LevenbergMarquardtOptions::bayesian): the effective number of
  /// parameters gamma and the hyperparameters alpha (weights) and beta (data) at the end; -1
  /// otherwise.
  double effectiveParameters = -1.0;
  double alpha = -1.0;
  double beta = -1.0;
  std::vector<EpochRecord> history;
};

}  // namespace airmotor
