#pragma once

#include "common/result.h"
#include "signal/time_series.h"

namespace airmotor {

/// The estimation (training) and test records of an identification.
struct DataSplit {
  TimeSeries estimation;
  TimeSeries test;
};

/// The first floor(fraction * N) samples for estimation (the floor forgiving a relative 1e-9, so
/// that 0.29 of 100 samples is 29), the rest for test. Fails unless 0 < fraction < 1 and both
/// parts have at least one sample.
Result<DataSplit> splitByFraction(const TimeSeries& series, double fraction);

/// Estimation and test from two records (a second file). Fails, naming the difference, unless
/// both have the same input and output channel names and the same sample time (relative 1e-9).
Result<DataSplit> splitByRecords(TimeSeries estimation, TimeSeries test);

}  // namespace airmotor
