#pragma once

#include <cstdint>
#include <string>

#include "common/result.h"

namespace airmotor {

/// The shortest sample time any plant runs at, s (issue 17): a microsecond, far below what the
/// air motor's dynamics (time constants of milliseconds to seconds) or any rig for it samples
/// at, and what keeps a run's sample count, duration / ts, within reach of memory for any
/// duration a user types. Files that give a sample time (model data, simulator presets) are
/// checked against it when read.
inline constexpr double kMinPlantTs = 1e-6;

/// Name, unit and range of a plant's input or output ("u", "counts", -2048, 2047).
struct SignalInfo {
  std::string name;
  std::string unit;
  double min = 0.0;
  double max = 0.0;
};

/// What Plant::makeSafe() did: nothing was needed (a simulator or a model has no actuator to
/// stop), the safe value was written to the device (perhaps after reconnecting to it), or it
/// could not be. `message` says so in a sentence for the run's log ("the actuator was set to
/// its safe value 0 counts"); empty when nothing was needed.
struct SafeStop {
  enum class Outcome { NotNeeded, Written, Failed };
  Outcome outcome = Outcome::NotNeeded;
  std::string message;

  bool failed() const { return outcome == Outcome::Failed; }
};

/// A sampled single-input single-output plant: the simulator, an identified model wrapped as a
/// plant, or a hardware backend wrapped for the real-time runner.
///
/// Timing convention (DESIGN.md section 6): at sample k the caller reads y(k) with measure(),
/// computes u(k) and calls step(u(k)), which holds u(k) for one sample time and returns y(k+1).
class Plant {
 public:
  virtual ~Plant() = default;

  /// Short description for logs and file metadata ("sim:low air motor").
  virtual std::string name() const = 0;
  /// Sample time in s.
  virtual double ts() const = 0;
  /// Changes the sample time; fails (naming the value) when the plant cannot run at it.
  virtual Status setTs(double ts) = 0;
  /// The input: name, unit and the actuator's limits. step() clamps its argument to them.
  virtual SignalInfo input() const = 0;
  /// The measured output: name, unit and the sensor's range.
  virtual SignalInfo output() const = 0;
  /// The input value that leaves the actuator safe (valves closed / vented, no drive).
  virtual double safeInput() const = 0;

  /// Back to the initial state (at rest); `seed` seeds every random effect (noise, supply
  /// fluctuation), so two runs from the same seed and inputs give the same outputs.
  virtual void reset(std::uint64_t seed) = 0;
  /// Takes the measurement of this sample: the sampled loop calls it at every sample time,
  /// right before measure(). Hardware reads the device here; a simulator or a model has nothing
  /// to do. A failure (a lost device, a timeout) ends the run with its message.
  virtual Status sample() { return {}; }
  /// The current measurement y(k), in output units.
  virtual double measure() const = 0;
  /// Holds u (clamped to input().min..max) for one sample time; returns y(k+1).
  virtual double step(double u) = 0;
  /// Puts the actuator at safeInput() now, without advancing time (hardware writes it at once,
  /// reconnecting once when the connection was lost). Called on stop, signal, error and
  /// disconnect; never throws. A simulator has nothing to do.
  virtual SafeStop makeSafe() { return {}; }
};

}  // namespace airmotor
