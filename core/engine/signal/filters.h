#pragma once

#include <Eigen/Core>

#include "common/result.h"

namespace airmotor {

// Derived channels a lab computes before identification. Each takes the samples of one channel
// and returns a vector of the same length; invalid parameters are an Error naming them.

/// Back-difference derivative, the study's eq. (16): d(k) = (v(k) - v(k-1)) / ts for k >= 1.
/// d(0) repeats d(1) so the first sample carries no artificial step (0 for a single sample).
/// Units: those of v per second. Fails when ts is not positive.
Result<Eigen::VectorXd> backDifference(const Eigen::VectorXd& v, double ts);

/// Moving average over `window` samples (>= 1). Causal (trailing): mean of x(k-window+1..k),
/// over the samples available at the start. Centred: mean of x(k-h..k+h) with h = window / 2
/// (window must then be odd), shrunk symmetrically at the ends.
Result<Eigen::VectorXd> movingAverage(const Eigen::VectorXd& x, Eigen::Index window,
                                      bool centred = false);

/// First-order low-pass with time constant tau (s), discretised exactly for a piecewise-constant
/// input: y(k) = y(k-1) + a (x(k) - y(k-1)), a = 1 - exp(-ts / tau), y(0) = x(0).
Result<Eigen::VectorXd> lowPass(const Eigen::VectorXd& x, double ts, double tau);

enum class DetrendKind { Constant, Linear };

/// Removes the mean (Constant) or the least-squares straight line in the sample index (Linear),
/// as MATLAB's detrend.
Eigen::VectorXd detrend(const Eigen::VectorXd& x, DetrendKind kind = DetrendKind::Linear);

}  // namespace airmotor
