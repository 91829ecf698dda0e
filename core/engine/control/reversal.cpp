#include "control/reversal.h"

#include <algorithm>
#include <cmath>

#include "common/numbers.h"

namespace airmotor {

std::string ReversalOptions::validate() const {
  if (!(limit > 0.0) || !std::isfinite(limit))
    return "the limit must be a positive |u - rest| in input units";
  if (!(deadBand >= 0.0) || !(deadBand < limit))
    return "the dead band must be >= 0 and below the limit " + messageNumber(limit);
  if (!(stopSpeed > 0.0) || !std::isfinite(stopSpeed))
    return "the stop speed must be positive (output units)";
  if (!(stopTime >= 0.0) || !std::isfinite(stopTime)) return "the stop time must be >= 0 s";
  if (!(zeroBand >= 0.0) || !std::isfinite(zeroBand)) return "the zero band must be >= 0";
  if (!std::isfinite(restInput)) return "the rest input must be finite";
  return {};
}

DirectionSwitch::DirectionSwitch(const ReversalOptions& options, double ts)
    : options_(options),
      restNeeded_(std::max<long long>(1, std::llround(std::ceil(options.stopTime / ts - 1e-9)))) {}

void DirectionSwitch::reset() {
  state_ = State::Resting;
  side_ = 0;
  restedSamples_ = 0;
  signedSpeed_ = 0.0;
  drove_ = false;
  still_ = false;
}

double DirectionSwitch::output(PiController& pi, double r, double y) {
  const ReversalOptions& o = options_;
  const int want = r > o.zeroBand ? 1 : (r < -o.zeroBand ? -1 : 0);
  const bool still = std::abs(y) <= o.stopSpeed;
  signedSpeed_ = (side_ < 0 ? -1.0 : 1.0) * std::abs(y);
  drove_ = false;
  if (state_ == State::Driving && want != side_) {
    state_ = want == 0 ? State::Resting : State::Stopping;
    restedSamples_ = 0;
  }
  if (state_ != State::Driving) {
    if (want != 0 && want == side_) {
      state_ = State::Driving;  // the same side again: no reversal
    } else if (want != 0 && still && (side_ == 0 || restedSamples_ >= restNeeded_)) {
      side_ = want;  // stopped long enough: the other side, the PI from 0
      pi.reset();
      state_ = State::Driving;
      signedSpeed_ = side_ * std::abs(y);
    } else {
      still_ = still;  // applied() counts the sample if the actuator really rested
      return o.restInput;
    }
  }
  drove_ = true;
  // The switch never asks for the other side: the PI's magnitude is kept within [0, limit - d0]
  // here (the loop's limit stage then holds |u - rest| <= limit).
  const double m = std::clamp(pi.output(std::abs(r), std::abs(y)), 0.0, magnitudeLimit());
  return o.restInput + side_ * (o.deadBand + m);
}

void DirectionSwitch::applied(PiController& pi, double u) {
  if (!drove_) {
    // At rest: only a sample whose applied u is the rest input (a rate limit may still be
    // taking it there) with the shaft still counts towards stopTime.
    restedSamples_ = still_ && u == options_.restInput ? restedSamples_ + 1 : 0;
    return;
  }
  pi.applied(side_ * (u - options_.restInput) - options_.deadBand);
}

PiOptions reversalPiOptions(const PiOptions& signedOptions, const ReversalOptions& reversal) {
  PiOptions o = signedOptions;
  o.kp = std::abs(signedOptions.kp);
  o.ki = std::abs(signedOptions.ki);
  o.uMin = 0.0;
  o.uMax = reversal.limit - reversal.deadBand;
  o.initialOutput = 0.0;
  return o;
}

}  // namespace airmotor
