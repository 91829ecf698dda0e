#include "control/pi_controller.h"

#include <algorithm>
#include <cmath>

namespace airmotor {

const char* antiWindupName(AntiWindup mode) {
  switch (mode) {
    case AntiWindup::None:
      return "none";
    case AntiWindup::Clamp:
      return "clamp";
    case AntiWindup::BackCalculation:
      return "backcalc";
  }
  return "none";
}

std::optional<AntiWindup> parseAntiWindup(const std::string& name) {
  for (AntiWindup m : {AntiWindup::None, AntiWindup::Clamp, AntiWindup::BackCalculation})
    if (name == antiWindupName(m)) return m;
  return std::nullopt;
}

std::string PiOptions::validate() const {
  if (!std::isfinite(kp)) return "kp must be finite";
  if (!std::isfinite(ki)) return "ki must be finite";
  if (kp * ki < 0.0)
    return "kp and ki must have the same sign (both negative for a plant whose output falls as "
           "its input rises)";
  if (!(ts > 0.0) || !std::isfinite(ts)) return "ts must be a positive sample time in s";
  if (!std::isfinite(setpointWeight)) return "setpointWeight must be finite";
  if (!(filterTime >= 0.0) || !std::isfinite(filterTime))
    return "filterTime must be finite and >= 0 (0 = no filter)";
  if (std::isnan(uMin) || std::isnan(uMax) || !(uMin <= uMax))
    return "the limits must satisfy uMin <= uMax";
  if (!(tt >= 0.0) || !std::isfinite(tt)) return "tt must be finite and >= 0 (0 = default)";
  if (!std::isfinite(initialOutput)) return "initialOutput must be finite";
  return {};
}

double PiOptions::ti() const {
  return ki != 0.0 ? kp / ki : std::numeric_limits<double>::infinity();
}

double PiOptions::trackingTime() const {
  if (tt > 0.0) return std::max(tt, ts);
  const double t = ti();
  return std::isfinite(t) && t > 0.0 ? std::max(0.5 * t, ts) : ts;
}

PiController::PiController(const PiOptions& options) : options_(options) {
  reset();
}

void PiController::reset() {
  state_ = options_.initialOutput;
  haveFiltered_ = false;
  lastP_ = 0.0;
  pending_ = false;
}

double PiController::output(double r, double y) {
  if (options_.filterTime > 0.0 && haveFiltered_) {
    const double a = std::exp(-options_.ts / options_.filterTime);
    filtered_ = a * filtered_ + (1.0 - a) * y;
  } else {
    filtered_ = y;
  }
  haveFiltered_ = true;
  e_ = r - filtered_;
  p_ = proportionalInput(r, filtered_);
  const double integral = options_.ki * options_.ts * e_;
  if (manual_) {
    v_ = manualU_;
  } else if (options_.form == PiForm::Position) {
    v_ = options_.kp * p_ + state_ + integral;
  } else {
    v_ = state_ + options_.kp * (p_ - lastP_) + integral;
  }
  pending_ = true;
  return v_;
}

void PiController::applied(double u) {
  if (!pending_) return;
  pending_ = false;
  lastP_ = p_;
  if (manual_) {
    // Track the manual output: the next automatic sample continues from it.
    state_ = options_.form == PiForm::Position ? u - options_.kp * p_ : u;
    return;
  }
  const double integral = options_.ki * options_.ts * e_;
  if (options_.form == PiForm::Velocity) {
    state_ = options_.antiWindup == AntiWindup::None ? v_ : u;
    return;
  }
  switch (options_.antiWindup) {
    case AntiWindup::None:
      state_ += integral;
      break;
    case AntiWindup::Clamp: {
      const bool high = u < v_ && integral > 0.0;  // limited above and pushing further up
      const bool low = u > v_ && integral < 0.0;
      if (!high && !low) state_ += integral;
      break;
    }
    case AntiWindup::BackCalculation:
      state_ += integral + options_.ts / options_.trackingTime() * (u - v_);
      break;
  }
}

void PiController::setGains(double kp, double ki) {
  // Position form: keep Kp p + I unchanged at the last sample's p, so u does not jump.
  if (options_.form == PiForm::Position && !manual_) state_ += (options_.kp - kp) * lastP_;
  options_.kp = kp;
  options_.ki = ki;
}

void PiController::setAntiWindup(AntiWindup mode, double tt) {
  options_.antiWindup = mode;
  options_.tt = tt;
}

void PiController::setLimits(double uMin, double uMax) {
  options_.uMin = uMin;
  options_.uMax = uMax;
}

void PiController::setManual(double u) {
  manual_ = true;
  manualU_ = u;
}

void PiController::setAutomatic() {
  manual_ = false;
}

}  // namespace airmotor
