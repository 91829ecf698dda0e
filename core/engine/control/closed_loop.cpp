#include "control/closed_loop.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/numbers.h"
#include "control/gain_schedule.h"
#include "control/reversal.h"

namespace airmotor {

Result<InputRange> parseLimit(const std::string& text, const SignalInfo& input, double rest) {
  const auto bad = [&](const std::string& why) { return Error{"--limit '" + text + "': " + why}; };
  InputRange range;
  double value = 0.0;
  if (const auto colon = text.find(':'); colon != std::string::npos) {
    if (!parseFiniteNumber(text.substr(0, colon), range.min) ||
        !parseFiniteNumber(text.substr(colon + 1), range.max) || range.min > range.max)
      return bad("expected LO:HI with LO <= HI");
  } else if (!text.empty() && text.back() == '%') {
    if (!parseFiniteNumber(text.substr(0, text.size() - 1), value) || value <= 0.0 || value > 100.0)
      return bad("a share must lie in (0, 100] %");
    const double share = value / 100.0;
    const double at = std::clamp(rest, input.min, input.max);
    range.min = at - share * (at - input.min);
    range.max = at + share * (input.max - at);
  } else {
    if (!parseFiniteNumber(text, value) || value <= 0.0)
      return bad("expected a positive limit L (|u| <= L), a share like 33% or a range LO:HI");
    range.min = -value;
    range.max = value;
  }
  range.min = std::max(range.min, input.min);
  range.max = std::min(range.max, input.max);
  if (range.min > range.max)
    return bad("the range does not meet the plant's input range " + std::to_string(input.min) +
               " .. " + std::to_string(input.max) + " " + input.unit);
  return range;
}

PiOptions loopPiOptions(const Plant& plant, double kp, double ki, const InputRange& limits,
                        AntiWindup antiWindup, double tt) {
  PiOptions o;
  o.kp = kp;
  o.ki = ki;
  o.ts = plant.ts();
  o.uMin = limits.min;
  o.uMax = limits.max;
  o.antiWindup = antiWindup;
  o.tt = tt;
  o.initialOutput = std::clamp(plant.safeInput(), limits.min, limits.max);
  return o;
}

ClosedLoopRun runClosedLoop(Plant& plant, PiController& controller,
                            const ClosedLoopOptions& options, std::stop_token stop) {
  ClosedLoopRun run;
  const double ts = plant.ts();
  const double wanted = std::round(options.duration / ts);
  if (!(wanted <= double(kMaxLoopSamples))) {
    run.loop.end = LoopEnd::Failed;
    run.loop.message = "the duration " + messageNumber(options.duration) + " s at " +
                       messageNumber(ts) + " s a sample asks for " + messageNumber(wanted) +
                       " samples; a run holds at most " + std::to_string(kMaxLoopSamples);
    run.loop.safeStop = plant.makeSafe();
    return run;
  }
  const auto samples = static_cast<Eigen::Index>(wanted);
  std::vector<double> t, r, y, u, uUnsat;
  // Room for the whole run up to a million samples (40 MB); a longer run grows as it goes.
  t.reserve(static_cast<std::size_t>(std::clamp<Eigen::Index>(samples, 0, 1 << 20)));
  r.reserve(t.capacity());
  y.reserve(t.capacity());
  u.reserve(t.capacity());
  uUnsat.reserve(t.capacity());

  std::vector<int> region;
  double stuck = 0.0;
  double setpoint = 0.0;
  int inForce = 0;
  SampleLoopOptions loop;
  InputSource source = [&](Eigen::Index k, double time, double measured) {
    setpoint = options.setpoint ? options.setpoint(time) : 0.0;
    if (options.beforeSample) options.beforeSample(k, time, controller, setpoint);
    if (options.scheduler != nullptr) {
      const bool onSetpoint = options.scheduler->schedule().variable == ScheduleVariable::Setpoint;
      inForce = applySchedule(*options.scheduler, onSetpoint ? setpoint : measured, controller);
      // The limit stage reads its range at every sample: the region's from this one on.
      loop.limits.min = controller.options().uMin;
      loop.limits.max = controller.options().uMax;
    }
    if (options.reversal != nullptr)
      return options.reversal->output(controller, setpoint, measured);
    return controller.output(setpoint, measured);
  };
  loop.samples = samples;
  loop.realtime = options.realtime;
  loop.progress = options.progress;
  loop.limits.min = controller.options().uMin;
  loop.limits.max = controller.options().uMax;
  loop.limits.rate = options.rateLimit;
  if (options.reversal != nullptr) {
    const ReversalOptions& o = options.reversal->options();
    loop.limits.min = o.restInput - o.limit;
    loop.limits.max = o.restInput + o.limit;
  }
  loop.applied = [&](double applied) {
    if (options.reversal != nullptr)
      options.reversal->applied(controller, applied);
    else
      controller.applied(applied);
  };
  loop.sink = [&](const LoopSample& s) -> Status {
    const double measured = options.reversal != nullptr ? options.reversal->signedSpeed() : s.y;
    t.push_back(s.t);
    r.push_back(setpoint);
    y.push_back(measured);
    u.push_back(s.u);
    uUnsat.push_back(s.uUnsat);
    if (options.scheduler != nullptr) region.push_back(inForce);
    if (options.reversal != nullptr) {
      const ReversalOptions& o = options.reversal->options();
      if (std::abs(setpoint) > o.zeroBand && std::abs(measured) <= o.stopSpeed) stuck += ts;
    }
    if (options.sink) return options.sink(s.t, setpoint, measured, s.u, s.uUnsat);
    return {};
  };
  if (options.reversal != nullptr && options.scheduler != nullptr) {
    run.loop.end = LoopEnd::Failed;
    run.loop.message = "a direction switch and a gain schedule cannot run in one loop";
    run.loop.safeStop = plant.makeSafe();
    return run;
  }
  if (samples < 1) {
    run.loop.end = LoopEnd::Failed;
    run.loop.message = "the duration must give at least one sample of " + std::to_string(ts) + " s";
    run.loop.safeStop = plant.makeSafe();
    return run;
  }
  run.loop = runSampleLoop(plant, source, loop, stop);
  const auto column = [](const std::vector<double>& v) {
    return Eigen::VectorXd(
        Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
  };
  run.t = column(t);
  run.r = column(r);
  run.y = column(y);
  run.u = column(u);
  run.uUnsat = column(uUnsat);
  run.stuckSeconds = stuck;
  run.region = Eigen::Map<const Eigen::VectorXi>(region.data(), Eigen::Index(region.size()));
  if (run.y.size() > 0)
    run.metrics = stepMetrics(run.r, run.y, run.u, run.uUnsat, ts, 0, options.metrics);
  return run;
}

}  // namespace airmotor
