#include "plant/sample_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <sstream>
#include <thread>

namespace airmotor {

std::string SampleLoopOptions::validate() const {
  if (samples < 1) return "samples must be at least 1, got " + std::to_string(samples);
  if (!(progressInterval > 0.0)) return "progressInterval must be positive";
  return {};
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
  const auto finish = [&](LoopEnd end, std::string message) {
    summary.wallSeconds = seconds(Clock::now() - start);
    summary.end = end;
    summary.message = std::move(message);
    plant.makeSafe();
    return summary;
  };
  if (std::string e = options.validate(); !e.empty()) return finish(LoopEnd::Failed, e);

  const double ts = plant.ts();
  const SignalInfo limits = plant.input();
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(ts));
  Clock::time_point lastProgress = start;

  try {
    for (Eigen::Index k = 0; k < options.samples; ++k) {
      if (stop.stop_requested()) return finish(LoopEnd::Cancelled, "stopped on request");
      const Clock::time_point deadline = start + k * period;
      if (options.realtime) {
        std::this_thread::sleep_until(deadline);
        summary.maxLatency = std::max(summary.maxLatency, seconds(Clock::now() - deadline));
      }
      LoopSample s;
      s.k = k;
      s.t = static_cast<double>(k) * ts;
      s.y = plant.measure();
      if (!std::isfinite(s.y))
        return finish(LoopEnd::Failed, "the plant's output is not finite " + atSample(k, s.t));
      s.uUnsat = source(k, s.t, s.y);
      if (!std::isfinite(s.uUnsat))
        return finish(LoopEnd::Failed, "the input is not finite " + atSample(k, s.t));
      s.u = std::clamp(s.uUnsat, limits.min, limits.max);
      if (options.sink) {
        if (Status st = options.sink(s); !st) return finish(LoopEnd::Failed, st.message());
      }
      plant.step(s.u);
      summary.samples = k + 1;
      const Clock::time_point now = Clock::now();
      if (options.realtime && now > deadline + period) ++summary.overruns;
      if (options.progress && seconds(now - lastProgress) >= options.progressInterval) {
        lastProgress = now;
        options.progress(summary.samples, options.samples);
      }
    }
  } catch (const std::exception& e) {
    return finish(LoopEnd::Failed, std::string("the loop failed: ") + e.what());
  }
  if (options.progress) options.progress(summary.samples, options.samples);
  return finish(LoopEnd::Completed, {});
}

}  // namespace airmotor
