#pragma once
// Relay auto-tuning (Astrom and Hagglund, "Automatic tuning of simple regulators with
// specifications on phase and amplitude margins", Automatica 20 (1984) 645-651): a relay in
// the loop in place of the controller makes the plant oscillate in a limit cycle near its phase
// crossover, and the cycle's period and amplitude give the ultimate gain and period without a
// model. The describing function of a relay of amplitude d with hysteresis eps, driven by a
// sinusoid of amplitude a, is N(a) = 4 d / (pi a) (sqrt(1 - (eps / a)^2) - j eps / a); the cycle
// is where G(jw) = -1 / N(a): without hysteresis at the phase crossover w_u, with
// |G(j w_u)| = pi a / (4 d) = 1 / Ku; with hysteresis where arg G(jw) = -pi + asin(eps / a), a
// little below w_u (keep eps small against a).

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "common/result.h"
#include "control/closed_loop.h"
#include "control/tuning.h"
#include "plant/plant.h"
#include "plant/sample_loop.h"
#include "plant/static_map.h"

namespace airmotor {

/// How to run a relay test. Output units are the plant's measurement's, input units its
/// actuator's.
struct RelayOptions {
  /// r, output units: the operating point the relay oscillates about.
  double setpoint = 0.0;
  /// u0, input units: the relay's centre. NaN = where the static output meets the setpoint, as
  /// suggestPiGains finds its operating input: a staircase of 9 levels across the limits from
  /// the rest end (relayStaticMap: each level held settle / 2 s and averaged over its last
  /// fifth; the adapting bias corrects what the short levels miss), interpolated between the two
  /// levels that bracket r.
  double bias = std::numeric_limits<double>::quiet_NaN();
  /// d > 0, input units: the relay switches between u0 + d and u0 - d. 0 = 10 % of
  /// (limits.max - limits.min). Either is reduced so that u0 +- d stays within the limits.
  double amplitude = 0.0;
  /// eps >= 0, output units: the relay switches up only when e = r - y > eps and down only when
  /// e < -eps (noise then cannot chatter it). NaN = 3 x the standard deviation of y while held
  /// at u0 (the noise: about its straight-line trend over the hold's last fifth, so that a slow
  /// tail of settling is not taken for noise), at least 0.2 % of the span of the output seen
  /// before the relay starts (the static map's and the run's).
  double hysteresis = std::numeric_limits<double>::quiet_NaN();
  /// Full periods averaged for the estimate (>= 1), after at least one discarded: the test
  /// stops as soon as the last `cycles` periods are steady (lengths within 2 % of their mean
  /// or two samples, half peak-to-peaks within 2 % or 6 noise deviations), since a relay
  /// started at rest at the setpoint builds its cycle up over several periods (on 1 / (s + 1)^3
  /// about four: with just one discarded, Ku came out 30 % high).
  int cycles = 4;
  /// s of plant time the relay runs at most (the static map and the holds before it come on
  /// top): the test stops after that, an error if fewer than 1 + cycles periods were seen;
  /// with enough but not steady ones the last `cycles` are taken (the summary says so).
  double maxDuration = 60.0;
  /// s held at u0 before the relay starts (and the gain step when the bias is given; each
  /// static-map level is held half of it); 0 = 5 s. It should cover the plant's settling: the
  /// process gain is measured from it.
  double settle = 0.0;
  /// After each period, move u0 by d (t_high - t_low) / (t_high + t_low) (to the mean input of
  /// the period, t_high and t_low the times u spent at u0 + d and at u0 - d), clamped so that
  /// u0 +- d stays within the limits: the cycle becomes symmetric about the input that holds r.
  bool adaptBias = true;
  /// The actuator range (intersected with the plant's input range); the relay never asks
  /// outside it, and it is the sample loop's limit stage.
  InputRange limits;
  /// A static map already measured within the limits (relayStaticMap, rising), used for the
  /// bias instead of sweeping one: a gain schedule's regions share one. Empty = sweep it.
  std::vector<StaticMapPoint> map;
  /// Pace the map and the test to the plant's sample time (a rig), else as fast as it computes.
  bool realtime = false;
  /// Every plant (the map's and the test's) is reset with it.
  std::uint64_t seed = 1;
  /// Each sample of the test's run as it happens (t in s from the run's start, r, y, u): the
  /// GUI's live plot. Called on the thread that runs the test; not for the static map.
  std::function<void(double t, double r, double y, double u)> sample;
};

/// What a relay test measured.
struct RelayResult {
  /// Ku = 4 d / (pi a), input units per output unit (> 0; the sign is processGain's): the
  /// describing function's gain at the limit cycle.
  double ultimateGain = 0.0;
  /// Pu, s: the mean period of the measured (the last `cycles`) periods, from the relay's switch
  /// times (each interpolated linearly within its sample to where e crossed +-eps).
  double ultimatePeriod = 0.0;
  /// a, output units: half the peak-to-peak of y within each measured period, their mean.
  double oscillationAmplitude = 0.0;
  double amplitude = 0.0;   ///< d used, input units
  double hysteresis = 0.0;  ///< eps used, output units
  double bias = 0.0;        ///< the final u0 used (after adaptation), input units
  /// K, output units per input unit, sign included: the static map's slope between the two
  /// levels around u0, or, for a given bias, the shift of the settled mean of y between the hold
  /// at u0 + d and the hold at u0 over the shift d of u.
  double processGain = 0.0;
  int cycles = 0;  ///< periods measured
  /// relayFopdt(processGain, ultimateGain, ultimatePeriod).
  Fopdt model;
  /// The whole test's run on its plant (the gain step when the bias is given, the hold at u0,
  /// the relay), one entry a sample: t in s from the run's start, r, y and the applied u.
  Eigen::VectorXd t, r, y, u;
  SampleLoopSummary loop;  ///< the run's; safeStop says what the plant's makeSafe() did
  /// s of plant time the test took: the static map it swept (levels x settle / 2; 0 when given one
  /// or a bias) and its run.
  double simulatedSeconds = 0.0;
  std::string summary;  ///< one English sentence for the CLI and the GUI
};

/// RelayOptions::settle's default, s.
inline constexpr double kRelayDefaultSettle = 5.0;

/// s of plant time relayStaticMap takes with `settle`.
double relayMapSeconds(double settle);

/// The static map a relay test finds its bias on: 9 levels across `limits` from the rest end,
/// each held 0.4 settle s and averaged over 0.1 settle s (9 x settle / 2 in all: 22.5 s for the
/// default 5 s), on `plant` reset with `seed`.
Result<std::vector<StaticMapPoint>> relayStaticMap(Plant& plant, const InputRange& limits,
                                                   double settle, std::uint64_t seed,
                                                   std::stop_token stop = {},
                                                   bool realtime = false);

/// The FOPDT K e^(-theta s) / (tau s + 1) whose phase crossover is at wu = 2 pi / Pu with
/// |G(j wu)| = 1 / Ku (for K < 0, arg(G / sign K) = -pi there): tau = sqrt((K Ku)^2 - 1) / wu,
/// theta = (pi - atan(wu tau)) / wu; rmse 0 (it is not a fit). Fails, naming the numbers, when
/// they are not finite, Ku or Pu is not positive, or |K| Ku <= 1 (no first-order lag with delay
/// has a static gain at most its gain at the phase crossover).
Result<Fopdt> relayFopdt(double processGain, double ultimateGain, double ultimatePeriod);

enum class RelayRule {
  ZieglerNichols,  ///< Ziegler and Nichols (1942): Kp = 0.45 Ku, Ti = Pu / 1.2
  TyreusLuyben,    ///< Tyreus and Luyben (1992): Kp = Ku / 3.2, Ti = 2.2 Pu (less oscillatory)
  Simc,            ///< Skogestad's SIMC (simcPi) on the relay's FOPDT
};
const char* relayRuleName(RelayRule rule);  ///< "zn", "tl", "simc" (the CLI's values)
std::optional<RelayRule> parseRelayRule(const std::string& name);

/// PI gains from a relay test: ZN Kp = 0.45 Ku, Ti = Pu / 1.2; TL Kp = Ku / 3.2, Ti = 2.2 Pu
/// (Tyreus and Luyben, Ind. Eng. Chem. Res. 31 (1992) 2625-2628); Ki = Kp / Ti; SIMC =
/// simcPi(result.model, tauC, ts) (ts its hold, tauC <= 0 its tight default; ZN and TL ignore
/// both). The sign is processGain's: a plant whose output falls as its input rises gets
/// negative gains, as everywhere else.
PiGains relayPiGains(const RelayResult& result, RelayRule rule, double ts, double tauC = 0.0);

/// Runs a relay test on a plant from makePlant (reset with options.seed; the static map, when
/// the bias is to be found, first on the same plant): for a given bias u0 + d held settle s (the
/// gain step), then u0 held settle s, then the relay u = u0 + s d when e = r - y > eps, u0 - s d
/// when e < -eps, unchanged in between (s = sign K: a reverse-acting plant swaps the sides; it
/// starts on the side of e's sign), all through runSampleLoop with the limits as its limit stage,
/// as fast as the plant computes. A period runs from a switch to the next in the same direction.
/// Stops by itself once at least 1 + cycles periods were seen and the last `cycles` are steady
/// (RelayOptions::cycles), or on maxDuration, the stop token, or a plant or limit failure;
/// however it ends, the loop leaves the plant safe. Fails with a sentence for invalid options,
/// a setpoint the static map cannot reach within the limits, a plant that does not respond to
/// the gain step, no oscillation within maxDuration (saying how many switches were seen, and
/// when y never crossed r), |K| Ku <= 1 (relayFopdt), a failed run, or cancellation.
Result<RelayResult> runRelayTest(const std::function<Result<std::unique_ptr<Plant>>()>& makePlant,
                                 const RelayOptions& options, std::stop_token stop = {});
/// The same on `plant` itself (a rig the caller holds open): the static map and the test run on
/// it one after the other, each from plant.reset(options.seed) (a simulator: from its start; a
/// rig: from where it is, the hold at u0 settling it).
Result<RelayResult> runRelayTest(Plant& plant, const RelayOptions& options,
                                 std::stop_token stop = {});

}  // namespace airmotor
