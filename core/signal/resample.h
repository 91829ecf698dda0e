#pragma once

#include <Eigen/Core>

#include "common/result.h"
#include "signal/time_series.h"

namespace airmotor {

/// Values of the columns of `values` (one row per time in t, t strictly increasing) linearly
/// interpolated onto the regular grid t(0) + k * ts, k = 0 .. floor((t(end) - t(0)) / ts).
/// Fails when t is not strictly increasing, has fewer than two samples or ts is not positive.
Result<Eigen::MatrixXd> interpolateOnGrid(const Eigen::VectorXd& t, const Eigen::MatrixXd& values,
                                          double ts);

/// The series resampled to a new sample time by linear interpolation between samples; the new
/// record starts at the same t0 and ends at or before the old last sample. When ts is longer than
/// the old one, low-pass the channels first (filters.h) to avoid aliasing.
Result<TimeSeries> resample(const TimeSeries& series, double ts);

/// The samples whose time lies in [tBegin, tEnd] seconds; fails when none does.
Result<TimeSeries> selectTimeRange(const TimeSeries& series, double tBegin, double tEnd);

}  // namespace airmotor
