#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

namespace airmotor {

struct StepMetricsOptions {
  double settlingBand = 0.02;  ///< settling: |y - r| within this share of the step size
  double steadyShare = 0.1;    ///< steady-state error: from the mean of this last share of y
  /// Sustained oscillation: looked for in this last share of the range (issue 23).
  double oscillationShare = 0.4;
};

/// How a loop answered a setpoint step (issue 7's step metrics). Times are s from the start of
/// the range; NaN where the response never got there (no rise, never settled, no step).
struct StepMetrics {
  double overshootPercent = 0.0;  ///< (peak - r) / (r - y0) * 100, 0 if it never passes r
  double riseTime = 0.0;          ///< from 10 % to 90 % of the step r - y0, first crossings
  double settlingTime = 0.0;      ///< the last time |y - r| was outside the band, + one sample
  double peakTime = 0.0;          ///< of the largest excursion towards (and past) r
  double steadyStateError = 0.0;  ///< r - mean of y over the last steadyShare of the range
  double iae = 0.0;               ///< sum |e| ts, e = r - y
  double ise = 0.0;               ///< sum e^2 ts
  double itae = 0.0;              ///< sum t |e| ts
  double maxAbsU = 0.0;           ///< max |u|
  double timeSaturated = 0.0;     ///< ts times the samples where the limit stage changed u
  double totalVariation = 0.0;    ///< sum |u(k) - u(k-1)|: control effort (Skogestad's TV)
  /// How far the response went towards r at its peak, % of the step (100 = reached it, above =
  /// overshoot, near 0 = it never moved: a limit below a motor's breakaway); NaN without a step.
  double peakResponsePercent = std::numeric_limits<double>::quiet_NaN();
  /// A sustained oscillation (a limit cycle) in the last oscillationShare of the range: half
  /// its peak-to-peak swing, in y's units, and its period in s. Sustained means at least two
  /// whole periods whose swing leaves the settling band and does not die out (the swing of the
  /// window's second half at least half that of its first). Amplitude 0 and period NaN when
  /// there is none.
  double oscillationAmplitude = 0.0;
  double oscillationPeriod = std::numeric_limits<double>::quiet_NaN();
};

/// The verdicts a run's metrics call for, one sentence each (English; the GUI translates its
/// own): "never reached 10 % of the step" and "sustained oscillation of +-A with a period of P
/// s". Empty when there is nothing to warn of.
std::vector<std::string> stepVerdicts(const StepMetrics& metrics);

/// Metrics of the response y to the setpoint r over samples [from, size): the step is from
/// y(from) to the final setpoint r(size - 1). u is the applied input, uUnsat the controller's
/// request (same size as y; either may be empty, which leaves the input metrics 0).
StepMetrics stepMetrics(const Eigen::VectorXd& r, const Eigen::VectorXd& y,
                        const Eigen::VectorXd& u, const Eigen::VectorXd& uUnsat, double ts,
                        Eigen::Index from = 0, const StepMetricsOptions& options = {});

}  // namespace airmotor
