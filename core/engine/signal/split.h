#pragma once

#include "common/result.h"
#include "signal/records.h"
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

/// The estimation and test parts of several records (issue 22; docs/validation.md section 6).
struct RecordSplit {
  RecordSet estimation;
  RecordSet test;
};

/// The first floor(fraction * N) of the N samples of all records laid end to end for estimation,
/// the rest for test (RecordSet::slice): whole records first, the record where the cut falls cut
/// in two, each piece then its own record with its own initial conditions. On one record exactly
/// splitByFraction(TimeSeries). Fails as that does.
Result<RecordSplit> splitByFraction(const RecordSet& records, double fraction);

/// Estimation and test from separate record sets (--data and --validation files). On one record
/// each exactly splitByRecords(TimeSeries, TimeSeries); otherwise fails, naming the first test
/// record and the difference, unless the test records have the estimation records' channel names
/// and their sample time within RecordSet::kSampleTimeTolerance. Either set empty fails too.
Result<RecordSplit> splitByRecords(RecordSet estimation, RecordSet test);

}  // namespace airmotor
