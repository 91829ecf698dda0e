#include "plant/sample_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <sstream>
#include <thread>

namespace airmotor {

std::string InputLimits::validate() const {
  if (std::isnan(min) || std::isnan(max) || !(min <= max))
    return "the input limits must satisfy min <= max, got " + std::to_string(min) + " .. " +
           std::to_string(max);
  if (!(rate >= 0.0) || !std::isfinite(rate))
    return "the rate limit must be finite and >= 0 (0 = none), got " + std::to_string(rate);
  return {};
}

double InputLimits::apply(double u, double previous, double ts, double plantMin,
                          double plantMax) const {
  if (rate > 0.0 && std::isfinite(previous)) {
    const double step = rate * ts;
    u = std::clamp(u, previous - step, previous + step);
  }
  // The plant's range last: when the two ranges do not meet, the plant's own end wins.
  return std::clamp(std::clamp(u, min, max), plantMin, plantMax);
}

std::string SampleLoopOptions::validate() const {
  if (samples < 1) return "samples must be at least 1, got " + std::to_string(samples);
  if (!(progressInterval > 0.0)) return "progressInterval must be positive";
  return limits.validate();
}

TimingStats timingStats(std::vector<double>& values) {
  TimingStats s;
  if (values.empty()) return s;
  const auto rank = [&](double q) {
    const auto n = values.size();
    auto i = static_cast<std::size_t>(std::ceil(q * static_cast<double>(n)));
    i = std::clamp<std::size_t>(i, 1, n) - 1;
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(i), values.end());
    return values[i];
  };
  s.p50 = rank(0.5);
  s.p99 = rank(0.99);
  s.max = *std::max_element(values.begin(), values.end());
  return s;
}

Result<TimeSeries> loopRecord(double ts, const SignalInfo& input, const SignalInfo& output,
                              Eigen::VectorXd u, Eigen::VectorXd y) {
  return TimeSeries::create(ts, {{"u", input.unit, std::move(u)}},
                            {{"y", output.unit, std::move(y)}});
}

InputSource playSignal(Eigen::VectorXd signal) {
  return [signal = std::move(signal)](Eigen::Index k, double, double) {
    if (signal.size() == 0) return 0.0;
    return signal[std::min<Eigen::Index>(k, signal.size() - 1)];
  };
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

std::string atSample(Eigen::Index k, double t) {
  std::ostringstream s;
  s << "at sample " << k << " (t = " << t << " s)";
  return s.str();
}

}  // namespace

SampleLoopSummary runSampleLoop(Plant& plant, const InputSource& source,
                                const SampleLoopOptions& options, std::stop_token stop) {
  SampleLoopSummary summary;
  const Clock::time_point start = Clock::now();
  std::vector<double> latencies, jitters;  // realtime runs: every wake-up's lateness, period error
  const auto finish = [&](LoopEnd end, std::string message) {
    summary.wallSeconds = seconds(Clock::now() - start);
    summary.end = end;
    summary.message = std::move(message);
    summary.safeStop = plant.makeSafe();
    summary.latency = timingStats(latencies);
    summary.jitter = timingStats(jitters);
    return summary;
  };
  if (std::string e = options.validate(); !e.empty()) return finish(LoopEnd::Failed, e);

  const double ts = plant.ts();
  const SignalInfo limits = plant.input();
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(ts));
  Clock::time_point lastProgress = start;
  if (options.realtime) {
    latencies.reserve(static_cast<std::size_t>(options.samples));
    jitters.reserve(static_cast<std::size_t>(options.samples));
  }
  Clock::time_point lastWake{};
  const auto spinLead = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(std::min(0.1 * ts, 0.5e-3)));
  double previous = plant.safeInput();
  try {
    for (Eigen::Index k = 0; k < options.samples; ++k) {
      if (stop.stop_requested()) return finish(LoopEnd::Cancelled, "stopped on request");
      const Clock::time_point deadline = start + k * period;
      if (options.realtime) {
        // Sleep to just before the deadline, then poll: the kernel's wake-up is late by up to
        // a few hundred microseconds (more on a busy machine); the last stretch is timed here.
        std::this_thread::sleep_until(deadline - spinLead);
        while (Clock::now() < deadline)
          std::this_thread::yield();
        const Clock::time_point woke = Clock::now();
        const double late = seconds(woke - deadline);
        summary.maxLatency = std::max(summary.maxLatency, late);
        latencies.push_back(late);
        if (k > 0) jitters.push_back(std::abs(seconds(woke - lastWake) - ts));
        lastWake = woke;
      }
      LoopSample s;
      s.k = k;
      s.t = static_cast<double>(k) * ts;
      if (Status taken = plant.sample(); !taken)
        return finish(LoopEnd::Failed, taken.message() + " " + atSample(k, s.t));
      s.y = plant.measure();
      if (!std::isfinite(s.y))
        return finish(LoopEnd::Failed, "the plant's output is not finite " + atSample(k, s.t));
      s.uUnsat = source(k, s.t, s.y);
      if (!std::isfinite(s.uUnsat))
        return finish(LoopEnd::Failed, "the input is not finite " + atSample(k, s.t));
      s.u = options.limits.apply(s.uUnsat, previous, ts, limits.min, limits.max);
      previous = s.u;
      if (options.applied) options.applied(s.u);
      if (options.sink) {
        if (Status st = options.sink(s); !st) return finish(LoopEnd::Failed, st.message());
      }
      // The sample is recorded: it counts even when the plant then fails to take u (a rig lost
      // while writing it), so that the count matches the rows on disk.
      summary.samples = k + 1;
      plant.step(s.u);
      const Clock::time_point now = Clock::now();
      if (options.realtime && now > deadline + period) ++summary.overruns;
      if (options.progress && seconds(now - lastProgress) >= options.progressInterval) {
        lastProgress = now;
        options.progress(summary.samples, options.samples);
      }
    }
  } catch (const std::exception& e) {
    return finish(LoopEnd::Failed, std::string("the loop failed: ") + e.what());
  } catch (...) {
    return finish(LoopEnd::Failed, "the loop failed: an unknown exception");
  }
  if (options.progress) options.progress(summary.samples, options.samples);
  return finish(LoopEnd::Completed, {});
}

}  // namespace airmotor
