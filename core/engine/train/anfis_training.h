#pragma once
// Training of first-order TSK ANFIS models: Jang's hybrid learning (1993) — per epoch, the
// consequents by least squares with the premises fixed, then the premises by gradient descent
// with Jang's step-size rule — or plain backpropagation of every parameter.

#include <Eigen/Core>
#include <stop_token>
#include <string>

#include "common/result.h"
#include "model/anfis.h"
#include "train/training.h"

namespace airmotor {

struct AnfisTrainingOptions {
  int maxEpochs = 500;
  double goal = 0.0;          ///< stop when the training MSE is <= goal
  bool hybrid = true;         ///< false: gradient descent on premises and consequents alike
  double stepSize = 0.01;     ///< initial length of a premise step (MATLAB anfis's default)
  double stepDecrease = 0.9;  ///< after two increase-decrease alternations of the error
  double stepIncrease = 1.1;  ///< after four consecutive decreases of the error
  double minWidth = 1e-9;     ///< smallest bell width / slope and Gaussian sigma kept
  /// Step the gbell slopes b in units of 1 / (their input's range) rather than 1, so that the
  /// step treats every premise parameter in the same units as the input (b r, like a and c).
  /// MATLAB's anfis (false) mixes the dimensionless slopes with widths and centres in engineering
  /// units: on inputs spanning hundreds of counts the slopes take almost the whole step and
  /// collapse to minWidth (a flat 0.5 membership) while the centres barely move. With it the
  /// training is equivariant to scaling an input by k (widths and centres scale by k, slopes
  /// and outputs stay) when stepSize scales by k too. Gaussian, triangle and trapezoid premises
  /// are stepped as MATLAB's either way.
  bool rangeScaledSlopes = true;
  /// Ridge of the least-squares consequents on the column-equilibrated normal equations (unit
  /// diagonal): keeps them positive definite when rules barely fire on the data.
  double ridge = 1e-9;

  /// Empty when valid, else which option is wrong and why.
  std::string validate() const;
};

/// The least-squares consequents for the premises as they are (the "refit consequents" of an
/// edited model): min ||A c - t|| with A = model.consequentDesign(X), its columns scaled to unit
/// norm, by the normal equations with `ridge` (column-pivoting QR when they fail). Fails when the
/// solution is not finite.
/// `design` (may be null) is a buffer for the design matrix, kept by callers that refit often.
Status refitConsequents(Anfis& model, const Eigen::MatrixXd& X, const Eigen::VectorXd& t,
                        double ridge = 1e-9, Eigen::MatrixXd* design = nullptr);

/// Trains `model` on rows X (N x inputs) with targets t. Each epoch: (hybrid) the consequents by
/// refitConsequents, then the premise gradient; the epoch's training MSE is recorded, then the
/// premises take a step of length stepSize along the negative gradient (Jang's update
/// delta = -kappa g / ||g||; with rangeScaledSlopes in the coordinates p_i / s_i, s_i = 1 but
/// for gbell slopes 1 / the range of their input, so delta_i = -kappa s_i^2 g_i / ||s g||), kept
/// valid by Anfis::constrain. Jang's step-size rule: kappa *= stepIncrease after four consecutive
/// decreases of the training error, *= stepDecrease after two consecutive increase-then-decrease
/// pairs. With checking data (checkX, checkT), every epoch's checking MSE is recorded and the run
/// ends with the parameters of the best checking epoch (bestEpoch), as MATLAB's anfis returns its
/// checking FIS; without, with the last. EpochRecord: trainMse, validationMse (checking; -1
/// without), gradientNorm (premises, ||s g|| with rangeScaledSlopes), mu = the step size. Stops on
/// maxEpochs, goal, a zero gradient (MinGradient), cancel (`stop`, checked every epoch) or a
/// non-finite error (NumericalFailure, the last finite parameters kept).
TrainingSummary trainAnfis(Anfis& model, const Eigen::MatrixXd& X, const Eigen::VectorXd& t,
                           const Eigen::MatrixXd* checkX, const Eigen::VectorXd* checkT,
                           const AnfisTrainingOptions& options,
                           const ProgressCallback& progress = {}, std::stop_token stop = {});

}  // namespace airmotor
