#pragma once
// Gain scheduling (issue 25): a PI's gains and actuator range chosen per operating point from
// the setpoint or the measured output, switched between regions or interpolated, applied by
// runClosedLoop through the PI's own bumpless gain change.

#include <limits>
#include <string>
#include <vector>

#include "common/result.h"
#include "control/closed_loop.h"
#include "control/tuning.h"

namespace airmotor {

/// One operating point of a schedule: the gains tuned there and the region's actuator range.
struct ScheduledPoint {
  std::string name;  ///< "low", "medium", ... (shown on the plot and in the run's region column)
  double at = 0.0;   ///< the scheduling variable's value at the operating point, output units
  double kp = 0.0;   ///< the PI's gains there (PiOptions' units and signs)
  double ki = 0.0;
  /// The region's actuator range; NaN = the loop's whole range (the run's --limit).
  double uMin = std::numeric_limits<double>::quiet_NaN();
  double uMax = std::numeric_limits<double>::quiet_NaN();
  /// Switched schedules: the top of this region (where the next one begins), output units;
  /// NaN = halfway to the next point's `at`. Ignored for the last point.
  double upTo = std::numeric_limits<double>::quiet_NaN();
};

enum class ScheduleVariable { Setpoint, Measurement };
enum class ScheduleBlend { Switched, Interpolated };
const char* scheduleVariableName(ScheduleVariable v);  ///< "setpoint", "measurement"
const char* scheduleBlendName(ScheduleBlend b);        ///< "switched", "interpolated"

struct GainSchedule {
  std::vector<ScheduledPoint> points;  ///< in increasing `at`, at least one
  ScheduleVariable variable = ScheduleVariable::Setpoint;
  ScheduleBlend blend = ScheduleBlend::Switched;
  /// Switched: a region is left only when the variable is this far beyond its boundary (output
  /// units, >= 0), so that a noisy measurement at a boundary does not chatter between gains.
  double hysteresis = 0.0;

  /// Empty when valid, else a sentence naming the point and field ("points[1].ki: ..."):
  /// points in strictly increasing `at`, finite gains of one sign (kp ki >= 0, every kp of the
  /// same sign), uMin <= uMax where both are given, upTo between its point and the next.
  std::string validate() const;
  /// The top of region i (switched), +infinity for the last.
  double boundary(std::size_t i) const;
};

/// The gains and range in force at one sample.
struct ScheduledGains {
  double kp = 0.0;
  double ki = 0.0;
  InputRange limits;  ///< within the loop's whole range
  int region = 0;     ///< the point in force (interpolated: the nearest one)
};

/// Picks the gains sample by sample. Switched: the region whose band holds the variable (bands
/// split at boundary(i)), with the schedule's hysteresis at each boundary. Interpolated: kp, ki
/// and the range linear in the variable between neighbouring points, held beyond the first and
/// the last. A point's NaN range is the loop's `whole` range; a range is always intersected with
/// `whole` (never leaves it).
class GainScheduler {
 public:
  /// `schedule` must pass validate().
  GainScheduler(GainSchedule schedule, const InputRange& whole);
  const GainSchedule& schedule() const { return schedule_; }
  /// The gains for the variable's value `v` (the setpoint or the measurement of this sample).
  ScheduledGains at(double v);
  /// Forget the region in force (a new run).
  void reset() { region_ = last_ = -1; }
  /// The region the last at() gave (-1 before the first).
  int lastRegion() const { return last_; }

 private:
  InputRange rangeOf(const ScheduledPoint& p) const;
  ScheduledGains pick(double v);

  GainSchedule schedule_;
  InputRange whole_;
  int region_ = -1;  // switched: the region in force, -1 before the first sample
  int last_ = -1;
};

/// The simulator's speed regions named (simPreset: "low", "medium", "high") as schedule points:
/// each at the middle of its preset's speed band, up to the band's top (left NaN, halfway, when
/// that top does not lie below the next point). Fails naming a name that is not a preset's.
Result<std::vector<ScheduledPoint>> simulatorRegions(const std::vector<std::string>& names);

/// What point i of a schedule is tuned with: `base` at the point's `at`, its step from the point
/// below (TuningRequest::from: the step a staircase makes into the region), the first from rest.
TuningRequest regionTuningRequest(const TuningRequest& base,
                                  const std::vector<ScheduledPoint>& points, std::size_t i);

/// ClosedLoopOptions::beforeSample for a schedule on the setpoint, and the loop's `scheduled`
/// hook for one on the measurement, are both served by this: the gains of `scheduler` at
/// `variable`, applied to `controller` bumplessly (PiController::setGains, setLimits) when they
/// differ from the present ones. Returns the region in force.
int applySchedule(GainScheduler& scheduler, double variable, PiController& controller);

}  // namespace airmotor
