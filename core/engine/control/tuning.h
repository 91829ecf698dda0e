#pragma once

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "common/result.h"
#include "control/closed_loop.h"
#include "control/pi_controller.h"
#include "plant/plant.h"

namespace airmotor {

/// A first-order-plus-dead-time model K e^(-theta s) / (tau s + 1) of a step response.
struct Fopdt {
  double gain = 0.0;          ///< K, output units per input unit
  double timeConstant = 0.0;  ///< tau, s
  double deadTime = 0.0;      ///< theta, s
  double rmse = 0.0;          ///< of the fit, output units
};

/// The least-squares FOPDT of the response y (sampled at ts, y(0) at rest before the step) to
/// an input step of size du applied at sample 0: y(t) = y(0) + K du (1 - e^(-(t - theta) / tau))
/// for t > theta. theta is searched on the sample grid, tau by golden section, K in closed form.
Result<Fopdt> fitFopdt(const Eigen::VectorXd& y, double ts, double du);

/// Skogestad's SIMC PI rule (J. Process Control 13 (2003) 291-309, for a first-order model with
/// delay): Kc = tau / (K (tauC + theta)), Ti = min(tau, 4 (tauC + theta)), Ki = Kc / Ti; tauC =
/// theta is his "tight" default (tauC <= 0 selects it). A controller sampled at ts adds about
/// ts / 2 of delay (the hold), so theta is taken as the model's dead time + ts / 2: a fitted
/// dead time of 0 then still gives finite gains.
struct PiGains {
  double kp = 0.0;
  double ki = 0.0;
};
PiGains simcPi(const Fopdt& model, double tauC = 0.0, double ts = 0.0);

/// Stability margins of the loop L(s) = (kp + ki / s) K e^(-theta s) / (tau s + 1), theta the
/// model's dead time + ts / 2 (the hold, as simcPi), as a PID tuner shows them.
struct LoopMargins {
  /// 1 / |L| where the phase of L is -180 deg; +infinity when it never gets there (no delay).
  double gainMargin = 0.0;
  double phaseMargin = 0.0;              ///< 180 + arg L (deg) where |L| = 1
  double crossoverFrequency = 0.0;       ///< rad/s, |L| = 1; 0 when |L| < 1 everywhere
  double phaseCrossoverFrequency = 0.0;  ///< rad/s, arg L = -180 deg; +infinity when none
};
/// Fails when the gains do not oppose the plant (kp K <= 0 or ki K < 0: positive feedback, whose
/// margins mean nothing) or the model is not a finite FOPDT with tau > 0. |L| falls
/// monotonically (one gain crossover); the phase need not (the PI's zero lifts it), so the phase
/// crossover is the first one on a grid of 200 points per decade; both are then refined by
/// bisection on log frequency to rounding. With Ti = tau (ki = kp / tau) it is the closed form L =
/// kp K e^(-theta s) / (tau s): crossover kp K / tau, phase margin 90 deg - theta wc, gain margin
/// pi tau / (2 theta kp K); SIMC's tight tuning gives 3.14 and 61.4 deg (Skogestad 2003).
Result<LoopMargins> piMargins(const Fopdt& model, const PiGains& gains, double ts = 0.0);

enum class TuningMethod { Simc, Itae };
const char* tuningMethodName(TuningMethod method);  ///< "simc", "itae" (--auto-tune values)
std::optional<TuningMethod> parseTuningMethod(const std::string& name);

/// What to tune for: the loop the gains will run in.
struct TuningRequest {
  TuningMethod method = TuningMethod::Simc;
  double setpoint = 0.0;  ///< output units: the operating point of the step test / the step
  /// The ITAE search's step starts here: the loop holds this setpoint for `duration`, then
  /// steps to `setpoint`, scored from the step on (a gain schedule's region, entered from its
  /// neighbour). NaN: the step from rest.
  double from = std::numeric_limits<double>::quiet_NaN();
  double duration = 0.0;  ///< s, of each closed-loop evaluation and of each open-loop hold
  InputRange limits;      ///< the actuator range the loop will have
  AntiWindup antiWindup = AntiWindup::Clamp;
  double tt = 0.0;
  double tauC = 0.0;           ///< SIMC closed-loop time constant, s; 0 = theta
  double overshootMax = 10.0;  ///< ITAE: largest acceptable overshoot, %
  int maxEvaluations = 120;    ///< ITAE: closed-loop simulations at most
  std::uint64_t seed = 1;      ///< every plant is reset with it
};

/// The suggestion, with how it was found.
struct TuningResult {
  PiGains gains;
  double ts = 0.0;                ///< the plant's sample time, s (simcPi's hold)
  Fopdt model;                    ///< the FOPDT of the step test (both methods start from SIMC)
  double operatingInput = 0.0;    ///< u where the static output meets the setpoint
  double itae = 0.0;              ///< of the suggested gains' closed-loop step
  double overshootPercent = 0.0;  ///< of the same step
  int evaluations = 0;            ///< plant simulations used
  std::string summary;            ///< one sentence for the GUI and the CLI
};

/// Gains for a PI loop on the plants `makePlant` gives (a fresh one per simulation, reset with
/// the request's seed): SIMC from an FOPDT fitted to an open-loop step around the input that
/// holds the setpoint (found on the static map within the limits), or those refined by
/// Nelder-Mead for the least ITAE of the closed-loop step with the request's limits and
/// anti-windup, subject to overshoot <= overshootMax. Fails when the setpoint cannot be reached
/// within the limits, the step test shows no response, or it is cancelled.
Result<TuningResult> suggestPiGains(
    const std::function<Result<std::unique_ptr<Plant>>()>& makePlant, const TuningRequest& request,
    std::stop_token stop = {});

/// What gains would do before they are applied (issue 23, as MATLAB's PID Tuner): their
/// closed-loop step on the plant itself (the request's setpoint, duration, limits, anti-windup
/// and seed), its metrics, the margins on the FOPDT, and the warnings they call for.
struct GainPreview {
  PiGains gains;
  ClosedLoopRun run;                        ///< the step on a fresh plant, from rest
  Result<LoopMargins> margins = Error{""};  ///< on the FOPDT, or why there are none
  /// One sentence each (English): stepVerdicts of the run (never moved: the limit below the
  /// plant's breakaway or inside its dead band; a sustained oscillation), margins below a gain
  /// margin of 1.7 or a phase margin of 30 deg, a loop that does not settle within the run.
  std::vector<std::string> warnings;
  /// The conditions behind the warnings, for a caller that words them itself (the Control dock,
  /// in the interface's language), so that the rules live here alone. The oscillation verdict
  /// is stepVerdicts' (control/step_metrics.h).
  bool neverMoved = false;    ///< at a limit over half the run with under 10 % of the response
  bool smallMargins = false;  ///< a gain margin under 1.7 or a phase margin under 30 deg
  bool unsettled = false;     ///< no settling time within the run
};
Result<GainPreview> previewPiGains(const std::function<Result<std::unique_ptr<Plant>>()>& makePlant,
                                   const TuningRequest& request, const PiGains& gains,
                                   const Fopdt& model, double ts, std::stop_token stop = {});

}  // namespace airmotor
