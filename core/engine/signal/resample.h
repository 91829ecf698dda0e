#pragma once

#include <Eigen/Core>

#include "common/result.h"
#include "signal/time_series.h"

namespace airmotor {

/// Values of the columns of `values` (one row per time in t, t strictly increasing) linearly
/// interpolated onto the regular grid t(0) + k * ts, k = 0 .. floor((t(end) - t(0)) / ts), where
/// the floor forgives a relative 1e-9 so that an end point a whole number of steps away is kept
/// despite rounding (a grid point past t(end) by rounding takes the last row). Fails when t is
/// not finite and strictly increasing, has fewer than two samples, values has not one row per
/// sample, or ts is not positive.
Result<Eigen::MatrixXd> interpolateOnGrid(const Eigen::VectorXd& t, const Eigen::MatrixXd& values,
                                          double ts);

/// The same grid as interpolateOnGrid, each grid time taking the values of the last sample at or
/// before it (zero-order hold: a sampled command held until the next sample, as a DAC holds it),
/// so a step stays a step and no value appears that was not recorded. Fails as
/// interpolateOnGrid does.
Result<Eigen::MatrixXd> holdOnGrid(const Eigen::VectorXd& t, const Eigen::MatrixXd& values,
                                   double ts);

/// The series resampled to a new sample time by linear interpolation between samples; the new
/// record starts at the same t0 and ends at or before the old last sample. When ts is longer than
/// the old one, low-pass the channels first (filters.h) to avoid aliasing.
Result<TimeSeries> resample(const TimeSeries& series, double ts);

/// The samples whose time lies in [tBegin, tEnd] seconds (bounds widened by 1e-9 ts against the
/// rounding of t0 + k ts); t0 moves to the first one. Fails when none does, when tBegin > tEnd
/// or when a bound is NaN.
Result<TimeSeries> selectTimeRange(const TimeSeries& series, double tBegin, double tEnd);

}  // namespace airmotor
