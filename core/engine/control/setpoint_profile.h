#pragma once
// Setpoint profiles (issue 25): steps, staircases and ramps for every controller, so that one run
// can cross the operating regions; and the step metrics of each step of such a run.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "common/result.h"
#include "control/step_metrics.h"

namespace airmotor {

/// r(t) through the points (times[i], values[i]), times increasing from 0: held from each point
/// to the next (steps), or linear between them (ramps); before the first point its value, after
/// the last point held.
struct SetpointProfile {
  std::vector<double> times;   ///< s, strictly increasing, the first 0
  std::vector<double> values;  ///< output units
  bool linear = false;         ///< ramps between the points instead of steps
  double end = 0.0;            ///< the profile's natural length, s (a staircase's last dwell ends)

  double at(double t) const;
  /// Empty when valid, else a sentence naming the point.
  std::string validate() const;
};

/// The profile a text gives (the CLI's --profile; output units and s):
///   R                       a step to R at t = 0 (end 0: the run's duration decides)
///   steps:T0=R0,T1=R1,...   held from Ti to T(i+1); T0 must be 0
///   ramp:T0=R0,T1=R1,...    linear from point to point, held after the last
///   staircase:R0,R1,...,Rn/DWELL   each level for DWELL s (end (n+1) DWELL)
/// Fails naming the text and what is wrong with it.
Result<SetpointProfile> parseSetpointProfile(const std::string& text);

/// One step of a run under a profile: the samples [from, to) after a change of the setpoint,
/// measured as a step from y(from) to r(to - 1) with time from the step (so that a late step's
/// ITAE weighs like an early one's).
struct ProfileStep {
  Eigen::Index from = 0;
  Eigen::Index to = 0;
  double t = 0.0;          ///< s, when the setpoint changed
  double fromValue = 0.0;  ///< r before the change (y(0) for the first step)
  double toValue = 0.0;    ///< r after it
  StepMetrics metrics;
};

/// The steps of a run: a new step wherever r changes by more than 1e-9 of its span and holds
/// (a ramp is one step, from its start to the next hold's end). One step for a constant r.
std::vector<ProfileStep> profileSteps(const Eigen::VectorXd& r, const Eigen::VectorXd& y,
                                      const Eigen::VectorXd& u, const Eigen::VectorXd& uUnsat,
                                      double ts, const StepMetricsOptions& options = {});

}  // namespace airmotor
