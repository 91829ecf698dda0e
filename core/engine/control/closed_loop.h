#pragma once

#include <Eigen/Core>
#include <functional>
#include <stop_token>
#include <string>

#include "common/result.h"
#include "control/pi_controller.h"
#include "control/step_metrics.h"
#include "plant/plant.h"
#include "plant/sample_loop.h"

namespace airmotor {

class DirectionSwitch;
class GainScheduler;

/// An actuator range [min, max] in the plant's input units.
struct InputRange {
  double min = 0.0;
  double max = 0.0;
};

/// The range a `--limit` text gives for a plant with input range `input` at rest at `rest`:
/// "L" is |u| <= L; "L%" keeps that share of the travel from rest to either end of the range,
/// [rest - L (rest - min), rest + L (max - rest)] (the study's 33 % of the actuator range);
/// "LO:HI" is the range itself. Always intersected with `input`. Fails naming the text.
Result<InputRange> parseLimit(const std::string& text, const SignalInfo& input, double rest);

/// PI options for a loop on `plant`: its sample time, `limits` as the controller's range and
/// the plant's rest input (safeInput(), clamped into the range) as the initial output, so that a
/// loop started from rest starts without a bump.
PiOptions loopPiOptions(const Plant& plant, double kp, double ki, const InputRange& limits,
                        AntiWindup antiWindup, double tt = 0.0);

/// The most samples one closed-loop run holds (its five columns in memory, 400 MB): 6 days at
/// the study's 55 ms, 2.8 hours at 1 ms. A longer run is refused before it starts (issue 17).
inline constexpr Eigen::Index kMaxLoopSamples = 10'000'000;

struct ClosedLoopOptions {
  double duration = 0.0;  ///< s; the loop runs round(duration / ts) <= kMaxLoopSamples samples
  std::function<double(double t)> setpoint;  ///< r(t), output units (required)
  double rateLimit = 0.0;  ///< largest |du/dt| at the limit stage, input units per s; 0 = none
  bool realtime = false;   ///< pace to the plant's ts (hardware), else as fast as it computes
  /// Called at every sample before the controller, on the loop's thread: the place to apply
  /// gain, setpoint and mode changes from elsewhere (a GUI) safely. May change r.
  std::function<void(Eigen::Index k, double t, PiController& controller, double& r)> beforeSample;
  /// Every sample as it happens (t, r, y, u, u_unsat), to write it to disk at once.
  std::function<Status(double t, double r, double y, double u, double uUnsat)> sink;
  std::function<void(Eigen::Index done, Eigen::Index total)> progress;
  StepMetricsOptions metrics;
  /// A gain schedule (control/gain_schedule.h), not owned; null = fixed gains. At every sample,
  /// after beforeSample and before the controller, the gains and range it gives for the setpoint
  /// or the measurement y(k) are applied bumplessly (PiController::setGains, setLimits), and the
  /// limit stage takes the region's range (always within the controller's range at the start).
  GainScheduler* scheduler = nullptr;
  /// A direction switch (control/reversal.h), not owned; null = none. The setpoint is then
  /// signed, the controller is the magnitude PI (reversalPiOptions), the switch gives u, the
  /// limit stage holds |u - rest| <= its limit, and the run's y is the signed speed. Not with a
  /// scheduler (the run fails, saying so).
  DirectionSwitch* reversal = nullptr;
};

/// A run of the loop: the columns of `airmotor control`'s output and the step metrics.
struct ClosedLoopRun {
  Eigen::VectorXd t, r, y, u, uUnsat;
  Eigen::VectorXi region;  ///< with a scheduler: the region in force at each sample, else empty
  /// With a direction switch: s the setpoint asked for motion (|r| above the zero band) while
  /// the shaft stood still (|y| <= the stop speed): the reversals' dwell and any breakaway.
  double stuckSeconds = 0.0;
  StepMetrics metrics;
  SampleLoopSummary loop;
};

/// The PI loop around `plant` (its present state: reset it first for a run from rest): at each
/// sample y(k) = measure(), v = controller.output(r(k), y(k)), the limit stage (the
/// controller's uMin/uMax, the rate limit and the plant's own input range) gives u(k), the
/// controller is told u(k), and the plant holds it one sample. Metrics are of the whole run,
/// measured as a step from y(0) to the final setpoint. However it ends, the plant is left safe.
ClosedLoopRun runClosedLoop(Plant& plant, PiController& controller,
                            const ClosedLoopOptions& options, std::stop_token stop = {});

}  // namespace airmotor
