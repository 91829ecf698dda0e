#include "control/relay.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <vector>

#include "common/numbers.h"
#include "plant/static_map.h"

namespace airmotor {

namespace {

// File-local names are unique within airmotor_core (unity build): hence the relay prefix.

constexpr int kRelayMapLevels = 9;  // as suggestPiGains' static map

std::string relayNumber(double v) {
  return roundedNumber(v, 4);
}

std::string validateRelayOptions(const RelayOptions& o) {
  if (!(std::isfinite(o.limits.min) && std::isfinite(o.limits.max) && o.limits.min < o.limits.max))
    return "The relay test needs a finite actuator range with min < max, not " +
           relayNumber(o.limits.min) + " .. " + relayNumber(o.limits.max) + ".";
  if (!std::isfinite(o.setpoint)) return "The relay test's setpoint must be finite.";
  if (!std::isnan(o.bias) && !std::isfinite(o.bias))
    return "The relay's bias must be finite (or NaN to find it).";
  if (!(std::isfinite(o.amplitude) && o.amplitude >= 0.0))
    return "The relay's amplitude must be finite and >= 0 (0 = 10 % of the range), not " +
           relayNumber(o.amplitude) + ".";
  if (!std::isnan(o.hysteresis) && !(std::isfinite(o.hysteresis) && o.hysteresis >= 0.0))
    return "The relay's hysteresis must be finite and >= 0 (or NaN to take it from the noise), "
           "not " +
           relayNumber(o.hysteresis) + ".";
  if (o.cycles < 1)
    return "The relay test needs at least 1 cycle to measure, not " + std::to_string(o.cycles) +
           ".";
  if (!(std::isfinite(o.maxDuration) && o.maxDuration > 0.0))
    return "The relay test's maximum duration must be a positive time in s, not " +
           relayNumber(o.maxDuration) + ".";
  if (!(std::isfinite(o.settle) && o.settle >= 0.0))
    return "The relay test's settling time must be >= 0 s (0 = 5 s), not " + relayNumber(o.settle) +
           ".";
  return {};
}

// Mean of y[end - n, end), n a fifth of `length` (at least 1): the settled output of a hold.
double relayTailMean(const std::vector<double>& y, std::size_t end, std::size_t length) {
  const std::size_t n = std::max<std::size_t>(1, length / 5);
  double sum = 0.0;
  for (std::size_t i = end - n; i < end; ++i)
    sum += y[i];
  return sum / static_cast<double>(n);
}

// Standard deviation of y[begin, end) about its least-squares straight line: the noise of a
// hold that may still be settling slowly.
double relayDetrendedStd(const std::vector<double>& y, std::size_t begin, std::size_t end) {
  const auto n = static_cast<double>(end - begin);
  if (end - begin < 3) return 0.0;
  double sx = 0.0, sy = 0.0;
  for (std::size_t i = begin; i < end; ++i) {
    sx += static_cast<double>(i - begin);
    sy += y[i];
  }
  const double mx = sx / n, my = sy / n;
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t i = begin; i < end; ++i) {
    const double dx = static_cast<double>(i - begin) - mx;
    sxx += dx * dx;
    sxy += dx * (y[i] - my);
  }
  const double slope = sxx > 0.0 ? sxy / sxx : 0.0;
  double sse = 0.0;
  for (std::size_t i = begin; i < end; ++i) {
    const double e = y[i] - my - slope * (static_cast<double>(i - begin) - mx);
    sse += e * e;
  }
  return std::sqrt(sse / (n - 2.0));
}

// A switch of the relay: when (interpolated), at which sample, to which side (+1: e > eps).
struct RelaySwitch {
  double t = 0.0;
  std::size_t k = 0;
  int side = 0;
};

// A full period of the cycle, switch to switch in the same direction: its length (s) and half
// the peak-to-peak of y within it.
struct RelayPeriod {
  double length = 0.0;
  double swing = 0.0;
};

// Whether the periods from `from` on are a steady cycle (the approach to it is over): their
// lengths spread (max - min) by at most kRelaySteady of their mean or two samples, whichever is
// more (a sampled cycle may alternate between periods a sample apart), and their swings by at
// most kRelaySteady of their mean or 6 noise deviations (the peaks of a noisy output scatter).
constexpr double kRelaySteady = 0.02;
bool relaySteady(const std::vector<RelayPeriod>& periods, std::size_t from, double ts,
                 double noise) {
  double pMin = kInf, pMax = -kInf, aMin = kInf, aMax = -kInf, pSum = 0.0, aSum = 0.0;
  for (std::size_t i = from; i < periods.size(); ++i) {
    pMin = std::min(pMin, periods[i].length);
    pMax = std::max(pMax, periods[i].length);
    aMin = std::min(aMin, periods[i].swing);
    aMax = std::max(aMax, periods[i].swing);
    pSum += periods[i].length;
    aSum += periods[i].swing;
  }
  const auto n = static_cast<double>(periods.size() - from);
  return pMax - pMin <= std::max(kRelaySteady * pSum / n, 2.0 * ts) &&
         aMax - aMin <= std::max(kRelaySteady * aSum / n, 6.0 * noise);
}

}  // namespace

Result<Fopdt> relayFopdt(double processGain, double ultimateGain, double ultimatePeriod) {
  if (!(std::isfinite(processGain) && std::isfinite(ultimateGain) &&
        std::isfinite(ultimatePeriod) && ultimateGain > 0.0 && ultimatePeriod > 0.0))
    return Error{
        "A first-order model from a relay test needs a finite process gain and a "
        "positive ultimate gain and period, not K = " +
        relayNumber(processGain) + ", Ku = " + relayNumber(ultimateGain) +
        ", Pu = " + relayNumber(ultimatePeriod) + " s."};
  const double kku = std::abs(processGain) * ultimateGain;
  if (!(kku > 1.0))
    return Error{"No first-order model with delay fits the relay test: |K| Ku = " +
                 relayNumber(kku) + " (K = " + relayNumber(processGain) +
                 ", Ku = " + relayNumber(ultimateGain) + ", Pu = " + relayNumber(ultimatePeriod) +
                 " s) must exceed 1, the static gain its gain at the phase crossover; the "
                 "process gain is likely mismeasured (a hold too short to settle?)."};
  const double wu = 2.0 * std::numbers::pi / ultimatePeriod;
  Fopdt m;
  m.gain = processGain;
  m.timeConstant = std::sqrt(kku * kku - 1.0) / wu;
  m.deadTime = (std::numbers::pi - std::atan(wu * m.timeConstant)) / wu;
  return m;
}

const char* relayRuleName(RelayRule rule) {
  switch (rule) {
    case RelayRule::ZieglerNichols:
      return "zn";
    case RelayRule::TyreusLuyben:
      return "tl";
    case RelayRule::Simc:
      return "simc";
  }
  return "zn";
}

std::optional<RelayRule> parseRelayRule(const std::string& name) {
  if (name == "zn") return RelayRule::ZieglerNichols;
  if (name == "tl") return RelayRule::TyreusLuyben;
  if (name == "simc") return RelayRule::Simc;
  return std::nullopt;
}

PiGains relayPiGains(const RelayResult& result, RelayRule rule, double ts, double tauC) {
  if (rule == RelayRule::Simc) return simcPi(result.model, tauC, ts);
  const double sign = result.processGain < 0.0 ? -1.0 : 1.0;
  const double ku = result.ultimateGain, pu = result.ultimatePeriod;
  double kp = 0.0, ti = 0.0;
  if (rule == RelayRule::TyreusLuyben) {
    kp = ku / 3.2;
    ti = 2.2 * pu;
  } else {
    kp = 0.45 * ku;
    ti = pu / 1.2;
  }
  return {sign * kp, sign * kp / ti};
}

double relayMapSeconds(double settle) {
  return kRelayMapLevels * 0.5 * settle;
}

Result<std::vector<StaticMapPoint>> relayStaticMap(Plant& plant, const InputRange& limits,
                                                   double settle, std::uint64_t seed,
                                                   std::stop_token stop, bool realtime) {
  plant.reset(seed);
  const double lo = limits.min, hi = limits.max;
  const double rest = std::clamp(plant.safeInput(), lo, hi);
  const bool restAtLow = std::abs(rest - lo) <= std::abs(rest - hi);
  StaticMapOptions map;
  map.from = restAtLow ? lo : hi;
  map.to = restAtLow ? hi : lo;
  map.levels = kRelayMapLevels;
  map.settle = 0.4 * settle;
  map.average = 0.1 * settle;
  map.downToo = false;
  map.realtime = realtime;
  Result<std::vector<StaticMapPoint>> points = sweepStaticMap(plant, map, {}, stop);
  if (!points) return Error{"The relay test's static map failed: " + points.message()};
  return points;
}

Result<RelayResult> runRelayTest(const std::function<Result<std::unique_ptr<Plant>>()>& makePlant,
                                 const RelayOptions& options, std::stop_token stop) {
  if (std::string e = validateRelayOptions(options); !e.empty()) return Error{e};
  Result<std::unique_ptr<Plant>> made = makePlant();
  if (!made) return made.error();
  return runRelayTest(**made, options, stop);
}

Result<RelayResult> runRelayTest(Plant& plant, const RelayOptions& options, std::stop_token stop) {
  if (std::string e = validateRelayOptions(options); !e.empty()) return Error{e};
  const Error cancelled{"The relay test was cancelled."};
  const double ts = plant.ts();
  const SignalInfo in = plant.input(), out = plant.output();
  const double lo = std::max(options.limits.min, in.min), hi = std::min(options.limits.max, in.max);
  if (!(lo < hi))
    return Error{"The relay's limits " + relayNumber(options.limits.min) + " .. " +
                 relayNumber(options.limits.max) + " do not overlap the plant's input range " +
                 relayNumber(in.min) + " .. " + relayNumber(in.max) + " " + in.unit + "."};
  const double settle = options.settle > 0.0 ? options.settle : kRelayDefaultSettle;
  const auto nSettle = static_cast<std::size_t>(std::max<long long>(1, std::llround(settle / ts)));
  const auto nRelay =
      static_cast<std::size_t>(std::max<long long>(1, std::llround(options.maxDuration / ts)));
  const double r = options.setpoint;

  // 1. The bias: given, or where the static map on 9 levels meets the setpoint (its slope
  //    there is the process gain).
  double u0 = options.bias, gain = 0.0, mapSpan = 0.0;
  const bool mapped = std::isnan(options.bias);
  double mapSeconds = 0.0;
  if (mapped) {
    Result<std::vector<StaticMapPoint>> points = options.map;
    if (options.map.empty()) {
      points = relayStaticMap(plant, {lo, hi}, settle, options.seed, stop, options.realtime);
      if (stop.stop_requested()) return cancelled;
      if (!points) return points.error();
      if (points->size() != static_cast<std::size_t>(kRelayMapLevels)) return cancelled;
      mapSeconds = relayMapSeconds(settle);
    }
    bool found = false;
    for (std::size_t i = 0; i + 1 < points->size() && !found; ++i) {
      const StaticMapPoint &p0 = (*points)[i], &p1 = (*points)[i + 1];
      if ((p0.y - r) * (p1.y - r) <= 0.0 && p0.y != p1.y) {
        u0 = p0.u + (r - p0.y) / (p1.y - p0.y) * (p1.u - p0.u);
        gain = (p1.y - p0.y) / (p1.u - p0.u);
        found = true;
      }
    }
    const auto [mn, mx] = std::minmax_element(
        points->begin(), points->end(),
        [](const StaticMapPoint& a, const StaticMapPoint& b) { return a.y < b.y; });
    mapSpan = mx->y - mn->y;
    if (!found) {
      if (!(mapSpan > 0.0))
        return Error{"The output does not move anywhere within the limits " + relayNumber(lo) +
                     " .. " + relayNumber(hi) + " (it settles at " + relayNumber(mn->y) + " " +
                     out.unit + " at every input): no relay test is possible. Widen the limit."};
      return Error{"The setpoint " + relayNumber(r) + " " + out.unit +
                   " cannot be reached within the limits " + relayNumber(lo) + " .. " +
                   relayNumber(hi) + ": the settled output spans " + relayNumber(mn->y) + " .. " +
                   relayNumber(mx->y) + " " + out.unit + "."};
    }
  } else if (u0 < lo || u0 > hi) {
    return Error{"The relay's bias " + relayNumber(u0) + " lies outside the limits " +
                 relayNumber(lo) + " .. " + relayNumber(hi) + "."};
  }
  double d = options.amplitude > 0.0 ? options.amplitude : 0.1 * (hi - lo);
  d = std::min({d, u0 - lo, hi - u0});
  if (!(d > 1e-9 * (hi - lo)))
    return Error{"The relay's bias " + relayNumber(u0) + " lies at the limit of " +
                 relayNumber(lo) + " .. " + relayNumber(hi) +
                 ": there is no room for the relay's amplitude."};

  // 2. The run: [u0 + d for the gain step,] u0, then the relay; one loop, so that the limit
  //    stage and the safe stop cover all of it.
  plant.reset(options.seed);  // the test from the plant's start (a rig: where the map left it)
  const std::size_t stepEnd = mapped ? 0 : nSettle, holdEnd = stepEnd + nSettle;
  const std::size_t total = holdEnd + nRelay;
  if (static_cast<double>(total) > static_cast<double>(kMaxLoopSamples))
    return Error{"The relay test of " + relayNumber(static_cast<double>(total) * ts) + " s at " +
                 relayNumber(ts) + " s a sample asks for " + std::to_string(total) +
                 " samples; a run holds at most " + std::to_string(kMaxLoopSamples) + "."};
  const auto cycles = static_cast<std::size_t>(options.cycles);
  std::vector<double> times, ys, us;
  times.reserve(std::min<std::size_t>(total, 1 << 20));
  ys.reserve(times.capacity());
  us.reserve(times.capacity());
  std::vector<RelaySwitch> switches;
  std::vector<RelayPeriod> periods;
  double eps = 0.0, noise = 0.0, sign = 1.0, previousE = 0.0, seenMin = kInf, seenMax = -kInf;
  int side = 1;
  bool finished = false;
  std::string failure;
  std::stop_source own;
  std::stop_callback forward(stop, [&own] { own.request_stop(); });

  const auto outputAt = [&] { return u0 + sign * side * d; };
  const auto startRelay = [&](double y) {
    noise = relayDetrendedStd(ys, holdEnd - std::max<std::size_t>(1, nSettle / 5), holdEnd);
    if (!mapped) {
      const double yStep = relayTailMean(ys, stepEnd, nSettle);
      const double yHold = relayTailMean(ys, holdEnd, nSettle);
      gain = (yStep - yHold) / d;
      const double range = out.max - out.min;
      const double floor =
          std::max({3.0 * noise, std::isfinite(range) ? 1e-3 * std::abs(range) : 0.0, 1e-12});
      if (!(std::abs(yStep - yHold) > floor) || !std::isfinite(gain)) {
        failure = "The step from " + relayNumber(u0 + d) + " to " + relayNumber(u0) +
                  " shows no response of the output (it settles at " + relayNumber(yStep) +
                  " and " + relayNumber(yHold) + " " + out.unit + "): no relay test is possible.";
        return;
      }
    }
    sign = gain < 0.0 ? -1.0 : 1.0;
    if (std::isnan(options.hysteresis)) {
      eps = std::max(3.0 * noise, 0.002 * std::max(mapSpan, seenMax - seenMin));
    } else {
      eps = options.hysteresis;
    }
    previousE = r - y;
    side = previousE >= 0.0 ? 1 : -1;
  };
  const auto relay = [&](std::size_t k, double time, double y) {
    const double e = r - y;
    int next = side;
    if (e > eps) next = 1;
    if (e < -eps) next = -1;
    if (next != side) {
      // Where e crossed +-eps between the previous sample and this one.
      const double level = next * eps;
      const double share =
          e != previousE ? std::clamp((level - previousE) / (e - previousE), 0.0, 1.0) : 1.0;
      switches.push_back({time - ts + share * ts, k, next});
      side = next;
      const std::size_t n = switches.size();
      if (n >= 3 && n % 2 == 1) {
        // A full period: switch n - 3 to n - 1; its first half is on switch n - 3's side. The
        // samples before this one are recorded (the sink runs after the source).
        const RelaySwitch &begin = switches[n - 3], &middle = switches[n - 2];
        const double first = middle.t - begin.t, second = switches[n - 1].t - middle.t;
        const auto [mn, mx] = std::minmax_element(ys.begin() + static_cast<std::ptrdiff_t>(begin.k),
                                                  ys.begin() + static_cast<std::ptrdiff_t>(k));
        periods.push_back({first + second, 0.5 * (*mx - *mn)});
        if (options.adaptBias) {
          const bool firstHigh = sign * begin.side > 0.0;
          const double high = firstHigh ? first : second, low = firstHigh ? second : first;
          if (high + low > 0.0)
            u0 = std::clamp(u0 + d * (high - low) / (high + low), lo + d, hi - d);
        }
        if (periods.size() >= 1 + cycles &&
            relaySteady(periods, periods.size() - cycles, ts, noise)) {
          finished = true;
          own.request_stop();
        }
      }
    }
    previousE = e;
  };
  InputSource source = [&](Eigen::Index index, double time, double y) {
    const auto k = static_cast<std::size_t>(index);
    if (!failure.empty()) return u0;
    if (k < stepEnd) return u0 + d;
    if (k < holdEnd) return u0;
    if (k == holdEnd) {
      startRelay(y);
      if (!failure.empty()) {
        own.request_stop();
        return u0;
      }
    } else {
      relay(k, time, y);
    }
    return outputAt();
  };
  SampleLoopOptions loop;
  loop.samples = static_cast<Eigen::Index>(total);
  loop.realtime = options.realtime;
  loop.limits.min = lo;
  loop.limits.max = hi;
  loop.sink = [&](const LoopSample& s) -> Status {
    times.push_back(s.t);
    ys.push_back(s.y);
    us.push_back(s.u);
    if (static_cast<std::size_t>(s.k) < holdEnd) {
      seenMin = std::min(seenMin, s.y);
      seenMax = std::max(seenMax, s.y);
    }
    if (options.sample) options.sample(s.t, r, s.y, s.u);
    return {};
  };
  RelayResult result;
  result.loop = runSampleLoop(plant, source, loop, own.get_token());
  const auto column = [](const std::vector<double>& v) {
    return Eigen::VectorXd(
        Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
  };
  result.t = column(times);
  result.y = column(ys);
  result.u = column(us);
  result.r = Eigen::VectorXd::Constant(result.y.size(), r);
  const auto withSafeStop = [&](std::string message) {
    if (result.loop.safeStop.failed()) message += " " + result.loop.safeStop.message;
    return Error{std::move(message)};
  };
  if (result.loop.end == LoopEnd::Failed)
    return withSafeStop("The relay test failed: " + result.loop.message + ".");
  if (!failure.empty()) return withSafeStop(failure);
  if (!finished && (stop.stop_requested() || result.loop.end == LoopEnd::Cancelled))
    return withSafeStop(cancelled.message);
  if (!finished && periods.size() < 1 + cycles) {
    std::ostringstream s;
    s << "No sustained oscillation within the " << relayNumber(options.maxDuration)
      << " s of the relay test: the relay switched " << switches.size() << " times, "
      << periods.size() << " full periods, " << 1 + cycles << " were needed (one discarded, "
      << cycles << " measured).";
    double relayMin = kInf, relayMax = -kInf;
    for (std::size_t k = holdEnd; k < ys.size(); ++k) {
      relayMin = std::min(relayMin, ys[k]);
      relayMax = std::max(relayMax, ys[k]);
    }
    if (relayMin > r - eps || relayMax < r + eps)
      s << " The output (" << relayNumber(relayMin) << " .. " << relayNumber(relayMax) << " "
        << out.unit << ") never crossed the setpoint " << relayNumber(r) << " +- "
        << relayNumber(eps) << " " << out.unit << ": widen the relay's amplitude " << relayNumber(d)
        << " or narrow its hysteresis, or check that u = " << relayNumber(u0)
        << " holds the setpoint.";
    else
      s << " Allow a longer test or a smaller hysteresis.";
    return withSafeStop(s.str());
  }
  result.loop.end = LoopEnd::Completed;  // stopped by the relay itself, not by the caller
  result.loop.message.clear();

  // 3. The estimate from the last `cycles` periods: a steady cycle, or the last at maxDuration.
  double length = 0.0, swing = 0.0;
  for (std::size_t p = periods.size() - cycles; p < periods.size(); ++p) {
    length += periods[p].length;
    swing += periods[p].swing;
  }
  result.oscillationAmplitude = swing / static_cast<double>(cycles);
  result.ultimatePeriod = length / static_cast<double>(cycles);
  if (!(result.oscillationAmplitude > 0.0))
    return withSafeStop("The relay test's output did not swing: no ultimate gain.");
  result.ultimateGain = 4.0 * d / (std::numbers::pi * result.oscillationAmplitude);
  result.amplitude = d;
  result.hysteresis = eps;
  result.bias = u0;
  result.processGain = gain;
  result.cycles = options.cycles;
  Result<Fopdt> model = relayFopdt(gain, result.ultimateGain, result.ultimatePeriod);
  if (!model) return withSafeStop(model.message());
  result.model = *model;
  result.simulatedSeconds = mapSeconds + static_cast<double>(result.loop.samples) * ts;
  std::ostringstream s;
  s.precision(4);
  s << "Relay test: Ku = " << result.ultimateGain << ", Pu = " << result.ultimatePeriod
    << " s from " << result.cycles << " cycles of +-" << result.oscillationAmplitude << " "
    << out.unit << " about " << r << " " << out.unit << " (relay +-" << d << " " << in.unit
    << " about u = " << u0 << ", hysteresis " << eps << " " << out.unit << "); K = " << gain << " "
    << out.unit << " per input unit, FOPDT tau = " << result.model.timeConstant
    << " s, theta = " << result.model.deadTime << " s; " << result.simulatedSeconds
    << " s of plant time.";
  if (!finished)
    s << " The cycle had not settled within the " << options.maxDuration
      << " s; these are its last " << cycles << " periods.";
  result.summary = s.str();
  if (result.loop.safeStop.failed()) result.summary += " " + result.loop.safeStop.message;
  return result;
}

}  // namespace airmotor
