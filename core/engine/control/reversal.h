#pragma once
// Reversal through zero (issue 25): a PI on the speed's magnitude, a direction switch that
// changes the H-bridge's side only with the shaft stopped and the bridge at rest in between, and a
// dead-band compensation, so that a signed setpoint can take the motor from one direction to
// the other.

#include <string>

#include "control/pi_controller.h"

namespace airmotor {

struct ReversalOptions {
  /// d0, input units (>= 0): added to the PI's magnitude whenever the bridge drives, so that
  /// the PI works above the command at which the motor starts to turn (its breakaway, found on
  /// the static map). 0 = no compensation.
  double deadBand = 0.0;
  /// |y| at or below this counts as stopped, output units (> 0): the F2V reads a magnitude, so
  /// the side may change only once the shaft is (nearly) still.
  double stopSpeed = 5.0;
  /// s the shaft must stay stopped, with the bridge at rest, before the other side is driven
  /// (>= 0; covers the sensor's lag); at least one sample whatever it is.
  double stopTime = 0.25;
  /// |r| at or below this asks for a stop, output units (>= 0): the bridge rests.
  double zeroBand = 0.0;
  /// The input that drives neither side (the plant's safe input: 0 counts on the simulator).
  double restInput = 0.0;
  /// The largest |u - restInput| (the loop's limit), input units; d0 must lie below it.
  double limit = 0.0;

  /// Empty when valid, else a sentence naming the field.
  std::string validate() const;
};

/// The direction switch around a PI whose gains are positive on magnitudes (more |u|, more
/// speed): it drives the side of the setpoint's sign with u = restInput + s (d0 + m), s = +1
/// forward (u above rest), -1 reverse, m >= 0 the PI's output on e = |r| - |y|, limited to
/// [0, limit - d0] (its anti-windup range). When the setpoint's sign changes (or |r| falls into
/// the zero band) it rests the bridge (u = restInput) until |y| <= stopSpeed has held for
/// stopTime, then drives the new side with the PI restarted from 0, so that u never goes from one
/// side to the other without at least stopTime at rest in between (samples whose applied u was
/// the rest input: a rate limit may take a while to get there). The measurement is a
/// magnitude (the F2V); the signed speed is |y| with the sign of the side that drove it last.
class DirectionSwitch {
 public:
  enum class State { Resting, Driving, Stopping };

  /// `options` must pass validate(); ts the loop's sample time, s.
  DirectionSwitch(const ReversalOptions& options, double ts);
  const ReversalOptions& options() const { return options_; }

  /// The signed input for the signed setpoint r and the measured magnitude y (one call per
  /// sample, then applied()). `pi` is the magnitude PI (its uMin 0, uMax limit - d0).
  double output(PiController& pi, double r, double y);
  /// The input the actuator really got; tells the PI its magnitude when it drove.
  void applied(PiController& pi, double u);

  State state() const { return state_; }
  int side() const { return side_; }  ///< +1 forward, -1 reverse, 0 never driven yet
  /// |y| of the last sample with the sign of the side that drove it last (0 before any).
  double signedSpeed() const { return signedSpeed_; }
  /// The PI range the switch expects: [0, limit - d0].
  double magnitudeLimit() const { return options_.limit - options_.deadBand; }
  void reset();

 private:
  ReversalOptions options_;
  long long
      restNeeded_;  // samples at rest and still before the other side: ceil(stopTime / ts), >= 1
  State state_ = State::Resting;
  int side_ = 0;
  long long restedSamples_ = 0;
  double signedSpeed_ = 0.0;
  bool drove_ = false;  // this sample's output came from the PI
  bool still_ = false;  // this sample's |y| <= stopSpeed (while resting)
};

/// PI options for the magnitude PI of a direction switch: |kp|, |ki| of the given ones, its
/// range [0, limit - d0], at rest at 0.
PiOptions reversalPiOptions(const PiOptions& signedOptions, const ReversalOptions& reversal);

}  // namespace airmotor
