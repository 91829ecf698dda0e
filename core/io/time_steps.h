#pragma once
// Internal to airmotor_io: the sample time of a time column, which the CSV and the MAT readers
// both derive (csv_timing.cpp, mat_read.cpp) and then word their own messages about: the
// conversion to seconds, the check that time increases, the statistics of the steps and the
// judgement of them against a declared sample time.

#include <Eigen/Core>
#include <optional>
#include <string>

namespace airmotor::io_detail {

/// The time grid of a series.
struct Timing {
  double ts = 0.0;        ///< sample time in s
  double t0 = 0.0;        ///< time of the first sample in s
  bool resample = false;  ///< put the values onto the grid t0 + k ts
};

struct TimeSteps {
  double median = 0.0;          ///< median step
  double mean = 0.0;            ///< (t[n-1] - t[0]) / (n - 1): not biased by printed rounding
  double min = 0.0, max = 0.0;  ///< smallest and largest step
  Eigen::Index worst = 0;       ///< the step furthest from the median (it ends at row worst + 1)
  double worstDeviation = 0.0;  ///< |step(worst) - median| / median
};

/// The steps of `t`, which must have at least two rows and increase strictly.
TimeSteps timeSteps(const Eigen::VectorXd& t);

/// Converts `t` from `unit` to seconds in place: "" and "s" leave it, "ms", "us" (or "µs") and
/// "ns" divide it by 1e3, 1e6, 1e9 (exact where multiplying by 0.001 is not), "min" and "h"
/// multiply it by 60 and 3600. False, `t` untouched, for any other unit.
bool toSeconds(const std::string& unit, Eigen::VectorXd& t);

/// The first row k >= 1 whose time is not after row k - 1's, or 0 when `t` increases strictly.
Eigen::Index firstNotAfter(const Eigen::VectorXd& t);

/// What the steps of a time vector say about its timing, before a reader words a problem.
struct StepJudgement {
  enum Problem {
    None,
    NoSampleTime,      ///< a single row and no declared sample time
    Irregular,         ///< a step deviates from the median by more than the tolerance
    Disagrees,         ///< the declared sample time is not the mean step within the tolerance
    FirstTimeDiffers,  ///< the declared first time is not t[0] within tolerance * ts
  } problem = None;
  Timing timing;    ///< with None; t0 is t[0] with every problem
  TimeSteps steps;  ///< when `t` has two or more rows
};

/// Judges `t` (seconds, at least one row, increasing strictly) against the sample time
/// `declared` (0: none) and the first time `t0` (nothing: none): the mean step is the sample
/// time unless one is declared, which must agree with it, and steps must be regular, within
/// `tolerance` (a share of the step); with `resample`, irregular or disagreeing steps ask for
/// resampling (at the declared sample time, else the median step) instead of failing. A single
/// row needs a declared sample time. A declared first time must agree with t[0] within
/// tolerance * ts and then replaces it (not with a single row, nor when resampling).
StepJudgement judgeSteps(const Eigen::VectorXd& t, double declared, std::optional<double> t0,
                         double tolerance, bool resample);

}  // namespace airmotor::io_detail
