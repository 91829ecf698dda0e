#pragma once
// Gradient descent training: MATLAB's traingd, traingdm (momentum) and traingda (adaptive
// learning rate).

#include <Eigen/Core>
#include <stop_token>
#include <string>

#include "train/least_squares.h"
#include "train/training.h"

namespace airmotor {

/// Settings of trainGradientDescent(); the defaults are MATLAB traingd's / traingda's.
struct GradientDescentOptions {
  int maxEpochs = 1000;
  double goal = 0.0;            ///< stop when the training MSE is <= goal (problem's units^2)
  double minGradient = 1e-5;    ///< stop when ||grad MSE|| = 2 ||J'r|| / N <= minGradient
  double learningRate = 0.01;   ///< initial learning rate, on the MSE objective
  bool adaptive = false;        ///< traingda: adapt the learning rate, reject bad steps
  double rateIncrease = 1.05;   ///< adaptive: rate *= rateIncrease after a lowering step
  double rateDecrease = 0.7;    ///< adaptive: rate *= rateDecrease after a rejected step
  double maxErrorRatio = 1.04;  ///< adaptive: reject a step that raises the MSE above this ratio
  double momentum = 0.0;        ///< momentum constant mc in [0, 1); 0 = none
  int maxFail = 6;              ///< validation checks: consecutive validation-error increases
  double patience = 0.0;  ///< checks grow with the best epoch (LevenbergMarquardtOptions::patience)
  Eigen::Index blockRows = 2048;  ///< rows per Jacobian block: memory O(blockRows * P)
  int threads = 0;                ///< 0 = automatic (see resolveThreads())

  /// Empty when valid, else which option is wrong and why.
  std::string validate() const;
};

/// Trains `train` by gradient descent on the MSE objective E(w) = SSE / N (N =
/// residualCount()), as MATLAB does, so the learning rate does not depend on the data length:
/// grad E = 2 J'r / N (J'r formed in row blocks on options.threads threads), and the step is
///   v = mc v - (1 - mc) lr grad E,  w = w + v   (v = 0 at the start; mc = 0: w -= lr grad E).
/// The gradient norm reported and compared with minGradient is ||grad E||.
///
/// Adaptive (traingda): each epoch tries one step; when the new MSE exceeds maxErrorRatio times
/// the old one, or is not finite, the step is rejected (w stays, v is reset to 0) and the rate
/// is multiplied by rateDecrease; otherwise the step is kept, and the rate is multiplied by
/// rateIncrease if the MSE went down (unchanged if it rose by no more than the ratio). Rejected
/// epochs count as epochs. With momentum the rule can accept a slow divergence for ever (every
/// epoch raising the MSE by less than maxErrorRatio); maxErrorRatio = 1 forbids any rise.
/// Without adaptation every step is kept; a non-finite error or
/// gradient then ends the run with NumericalFailure and the last finite parameters.
///
/// mu in a record is the learning rate after the epoch. Everything else (history from epoch 0,
/// progress while the problems hold the epoch's parameters, validation checks and best-
/// validation parameters, the stop order, cancellation between blocks with epochs = the last
/// completed epoch, invalid options) is as for trainLevenbergMarquardt(). A validation error that
/// stays above the best through a rejected epoch counts another failure, as in MATLAB.
TrainingSummary trainGradientDescent(LeastSquaresProblem& train, LeastSquaresProblem* validation,
                                     const GradientDescentOptions& options,
                                     const ProgressCallback& progress = {},
                                     std::stop_token stop = {});

}  // namespace airmotor
