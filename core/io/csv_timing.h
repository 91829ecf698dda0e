#pragma once

// Internal to airmotor_io (see csv_text.h): the sample time of a CSV file from its time column.

#include <Eigen/Core>
#include <string>

#include "common/result.h"
#include "io/csv.h"
#include "io/csv_head.h"
#include "io/time_steps.h"

namespace airmotor::csv_detail {

/// The time grid of a series (the MAT reader's too).
using io_detail::Timing;

/// Derives the timing from the time column `t` (header column `col`, row 0 on line `firstLine`):
/// converts `t` to seconds in place (its unit from columnUnit), checks that it increases strictly
/// and that its steps are regular within options.jitterTolerance and agree with options.ts or
/// the file's '# ts=' / '# t0=' lines (io_detail::judgeSteps); with options.resample an
/// irregular or disagreeing column asks for resampling instead of failing.
Result<Timing> timingFromColumn(const Head& head, const std::string& file,
                                const CsvReadOptions& options, int col, Eigen::VectorXd& t,
                                int firstLine);

}  // namespace airmotor::csv_detail
