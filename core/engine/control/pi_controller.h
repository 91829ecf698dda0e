#pragma once

#include <limits>
#include <optional>
#include <string>

namespace airmotor {

/// How the integral is kept from winding up while the actuator is limited.
enum class AntiWindup {
  None,             ///< the integral runs on regardless (the study's baseline)
  Clamp,            ///< conditional integration: held while it would push further into the limit
  BackCalculation,  ///< the integral is pulled back by (u - v) / Tt (Astrom and Hagglund)
};

/// "none", "clamp", "backcalc" (the CLI's --anti-windup values).
const char* antiWindupName(AntiWindup mode);
std::optional<AntiWindup> parseAntiWindup(const std::string& name);

/// Position form u = Kp e + Ki Ts sum e (the study's eq. 22-24), or its increments.
enum class PiForm { Position, Velocity };

struct PiOptions {
  double kp = 0.0;  ///< proportional gain, input units per output unit (negative for a plant
                    ///< whose output falls as its input rises)
  double ki = 0.0;  ///< integral gain, input units per output unit and second (same sign as kp)
  double ts = 0.0;  ///< sample time, s (> 0)
  PiForm form = PiForm::Position;
  double setpointWeight = 1.0;  ///< b in the proportional term Kp (b r - y); 1 = error feedback
  double filterTime = 0.0;      ///< first-order filter of the measurement, s; 0 = none
  /// The actuator range the controller assumes (the loop's limit stage enforces it; the
  /// controller needs it for anti-windup).
  double uMin = -std::numeric_limits<double>::infinity();
  double uMax = std::numeric_limits<double>::infinity();
  AntiWindup antiWindup = AntiWindup::None;
  double tt = 0.0;  ///< back-calculation tracking time constant, s; 0 = trackingTime()'s default
  /// The state before the first sample, I(-1) or w(-1) (with p(-1) = 0): the output at rest,
  /// so that a loop starts from rest without a bump. 0 gives the study's u = Kp e + Ki Ts sum e.
  double initialOutput = 0.0;

  std::string validate() const;
  /// The integral time Ti = Kp / Ki, s (infinite when Ki = 0).
  double ti() const;
  /// The tracking time constant used: tt when set, else Ti / 2. Astrom and Hagglund's rule of
  /// thumb Tt = sqrt(Ti Td) needs a Td; their bound Td < Tt < Ti leaves (0, Ti) for PI, and
  /// Ti / 2 is its middle. Never below ts (the discrete update would overshoot).
  double trackingTime() const;
};

/// A discrete PI controller with anti-windup, setpoint weighting, measurement filtering and
/// bumpless manual/automatic and gain changes. Each sample: v = output(r, y) gives the
/// unlimited output; the loop's limit stage turns it into the applied u, which applied(u) feeds
/// back so that anti-windup and the velocity form track the real actuator (also when something
/// outside the controller limited it further).
///
/// Position form: v(k) = Kp (b r(k) - y(k)) + I(k-1) + Ki Ts e(k), e = r - y; then
///   None:            I(k) = I(k-1) + Ki Ts e(k)
///   Clamp:           the same, unless u(k) != v(k) and Ki e(k) pushes v further beyond the limit
///   BackCalculation: I(k) = I(k-1) + Ki Ts e(k) + (Ts / Tt) (u(k) - v(k))
/// Velocity form: v(k) = w(k-1) + Kp (p(k) - p(k-1)) + Ki Ts e(k), p = b r - y, with w the
/// applied u(k-1) (every mode but None, which integrates its own unlimited v) -- without
/// limits both forms give the same u.
class PiController {
 public:
  /// `options` must pass validate() (the callers check it and report the message).
  explicit PiController(const PiOptions& options);

  const PiOptions& options() const { return options_; }

  /// The unlimited output v(k) for setpoint r and measurement y at this sample. Call once per
  /// sample, then applied().
  double output(double r, double y);
  /// The u(k) the actuator really got (after every limit); completes the sample.
  void applied(double u);

  /// New gains from the next sample on, without a jump in u (the integral absorbs the change
  /// of the proportional term).
  void setGains(double kp, double ki);
  void setAntiWindup(AntiWindup mode, double tt = 0.0);
  /// A new actuator range for anti-windup from the next sample on (a gain schedule's region;
  /// the loop's limit stage follows it). uMin <= uMax.
  void setLimits(double uMin, double uMax);

  /// Manual mode: output() returns `u`, and the integral tracks it so that switching back to
  /// automatic is bumpless.
  void setManual(double u);
  void setAutomatic();
  bool manual() const { return manual_; }

  /// The integral state I (position form) or the held output w (velocity form).
  double state() const { return state_; }
  /// Back to the start: the state at initialOutput, the filter empty.
  void reset();

 private:
  double proportionalInput(double r, double yf) const { return options_.setpointWeight * r - yf; }

  PiOptions options_;
  double state_ = 0.0;  // I(k-1), or w(k-1) in the velocity form
  double filtered_ = 0.0;
  bool haveFiltered_ = false;
  double lastP_ = 0.0;  // p(k-1) = b r - y_f of the last sample (0 before the first)
  // Of the current sample, between output() and applied():
  double e_ = 0.0, p_ = 0.0, v_ = 0.0;
  bool pending_ = false;
  bool manual_ = false;
  double manualU_ = 0.0;
};

}  // namespace airmotor
