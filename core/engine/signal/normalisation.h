#pragma once

#include <Eigen/Core>
#include <vector>

#include "common/result.h"
#include "signal/time_series.h"

namespace airmotor {

/// Min-max scaling of one channel to [yMin, yMax] (default [-1, 1]), as MATLAB's mapminmax:
///   y = (yMax - yMin) * (x - xMin) / (xMax - xMin) + yMin,
/// and its inverse (exact to a few ulps; xMin <-> yMin and xMax <-> yMax exactly). yMin < yMax is
/// required (programmer error otherwise). A constant channel (xMax == xMin, or a range so small
/// that the gain would exceed 1e14) gets gain 1 and offset yMin, as mapminmax does since Neural
/// Network Toolbox 7 (+mapminmax/create.m: gain(fix) = 1, xoffset(fix) = ymin), so it passes
/// through unchanged (y = x) in both directions, without dividing by zero.
struct MinMaxScaling {
  double xMin = -1.0;
  double xMax = 1.0;
  double yMin = -1.0;
  double yMax = 1.0;

  /// Parameters fitted to the values x (which must not be empty).
  static MinMaxScaling fit(const Eigen::VectorXd& x, double yMin = -1.0, double yMax = 1.0);
  /// (yMax - yMin) / (xMax - xMin), or 1 for a constant channel.
  double gain() const;
  double apply(double x) const;
  double invert(double y) const;
  Eigen::VectorXd apply(const Eigen::VectorXd& x) const;
  Eigen::VectorXd invert(const Eigen::VectorXd& y) const;

  /// The same four numbers, exactly.
  bool operator==(const MinMaxScaling&) const = default;
};

/// The scaling of every input and output channel of a data set, fitted on one series
/// (normally the estimation half) and applied to others.
struct Normalisation {
  std::vector<MinMaxScaling> inputs;
  std::vector<MinMaxScaling> outputs;

  /// Fits one scaling per channel of `series` (which must not be empty).
  static Normalisation fit(const TimeSeries& series, double yMin = -1.0, double yMax = 1.0);
  /// Scales / unscales every channel; fails when the channel counts differ from the fit.
  Result<TimeSeries> apply(const TimeSeries& series) const;
  Result<TimeSeries> invert(const TimeSeries& series) const;

  /// Every channel's scaling the same, exactly (models fitted on the same data).
  bool operator==(const Normalisation&) const = default;
};

}  // namespace airmotor
