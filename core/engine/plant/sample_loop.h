#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <limits>
#include <stop_token>
#include <string>
#include <vector>

#include "common/result.h"
#include "plant/plant.h"
#include "signal/time_series.h"

namespace airmotor {

/// One sample of a running loop: at time t (s from the start) the plant measured y, and u was
/// applied until the next sample. u_unsat is what the input source asked for before the limit.
struct LoopSample {
  Eigen::Index k = 0;
  double t = 0.0;
  double y = 0.0;
  double u = 0.0;
  double uUnsat = 0.0;
};

/// Gives u(k) from the sample index, its time and the measurement y(k): an excitation (which
/// ignores y) or a controller.
using InputSource = std::function<double(Eigen::Index k, double t, double y)>;

/// The limit stage between every input source (excitation or controller) and the actuator: the
/// one place where u is limited. A range inside the plant's own input range, and optionally a
/// rate limit.
struct InputLimits {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  double rate = 0.0;  ///< largest |u(k) - u(k-1)| / ts, input units per s; 0 = no rate limit

  std::string validate() const;
  /// The applied input for the requested `u`: first moved at most rate * ts from `previous`,
  /// then clamped to [min, max] and to [plantMin, plantMax], so the range always holds.
  double apply(double u, double previous, double ts, double plantMin, double plantMax) const;
};

struct SampleLoopOptions {
  Eigen::Index samples = 0;  ///< how many samples to run (>= 1)
  /// Pace the loop to the plant's sample time on std::chrono::steady_clock (absolute deadlines),
  /// as a real rig needs; false runs as fast as the plant computes.
  bool realtime = false;
  /// Called with every sample as soon as it exists (to write it to disk at once); returning a
  /// failed Status ends the run with that error.
  std::function<Status(const LoopSample&)> sink;
  /// Called at most every progressInterval seconds of wall time, with the samples done.
  std::function<void(Eigen::Index done, Eigen::Index total)> progress;
  double progressInterval = 0.05;
  /// The limit stage (besides the plant's own input range, which always applies). The rate
  /// limit starts from the plant's safeInput().
  InputLimits limits;
  /// Called with the applied u(k) right after the limit stage, before the plant steps (a
  /// controller's anti-windup tracks the actuator with it).
  std::function<void(double u)> applied;

  std::string validate() const;
};

enum class LoopEnd { Completed, Cancelled, Failed };

/// Percentiles of a timing quantity over a realtime run, s.
struct TimingStats {
  double p50 = 0.0;
  double p99 = 0.0;
  double max = 0.0;
};

/// What a run did. In realtime runs `overruns` counts samples whose work ended after the next
/// deadline, `maxLatency` is the worst lateness of a wake-up in s, `latency` its percentiles
/// and `jitter` those of |actual period - ts| between consecutive wake-ups.
struct SampleLoopSummary {
  LoopEnd end = LoopEnd::Completed;
  std::string message;       ///< why it failed or was cancelled; empty when completed
  Eigen::Index samples = 0;  ///< samples measured and recorded (the sink took them)
  Eigen::Index overruns = 0;
  double maxLatency = 0.0;
  TimingStats latency;
  TimingStats jitter;
  double wallSeconds = 0.0;
  /// What the plant's makeSafe() did when the run ended (however it ended).
  SafeStop safeStop;
};

/// p50, p99 and max of `values` (nearest rank); zeros for none. Reorders `values`.
TimingStats timingStats(std::vector<double>& values);

/// Runs the sampled loop: at each k, plant.sample() (the device is read), y(k) = plant.measure(),
/// u(k) = source(k, t, y(k)) through the limit stage (options.limits and the plant's input range)
/// -- the one place where the limits are enforced, whatever the source -- then applied(u(k)),
/// sink(sample), and plant.step(u(k)). A stop request ends the run after the current sample
/// (Cancelled). A source or plant that throws (anything), a non-finite u or y, or a failing sink
/// ends it Failed. However it ends, plant.makeSafe() is called last and its outcome is in
/// summary.safeStop.
SampleLoopSummary runSampleLoop(Plant& plant, const InputSource& source,
                                const SampleLoopOptions& options, std::stop_token stop = {});

/// The record of a loop as DESIGN.md section 6 writes it: input "u" and output "y" in the plant's
/// units (from its SignalInfo), at sample time ts. Empty vectors give the layout for a file head.
Result<TimeSeries> loopRecord(double ts, const SignalInfo& input, const SignalInfo& output,
                              Eigen::VectorXd u = {}, Eigen::VectorXd y = {});

/// An InputSource that plays a precomputed signal (holding its last value past the end).
InputSource playSignal(Eigen::VectorXd signal);

}  // namespace airmotor
