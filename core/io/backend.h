#pragma once

#include <cstdint>
#include <string>

#include "common/result.h"

namespace airmotor {

/// What a backend has done so far, for the run's log and the GUI's counters.
struct BackendStats {
  std::int64_t reads = 0;
  std::int64_t writes = 0;
  std::int64_t timeouts = 0;    ///< requests that timed out (each retry counts)
  std::int64_t retries = 0;     ///< requests repeated after a timeout
  std::int64_t malformed = 0;   ///< frames or replies that could not be decoded
  std::int64_t outOfRange = 0;  ///< readings outside the profile's raw range
  std::int64_t reconnects = 0;  ///< connections made again by safe() after a lost one
  double lastLatency = 0.0;     ///< s, of the last completed request
  double maxLatency = 0.0;      ///< s
};

/// A connection to rig hardware (DESIGN.md section 7), in the rig profile's engineering units:
/// the speed it reads and the signed valve command it writes (the backend splits it into the
/// pressure-control-valve magnitude and the H-bridge valves). Used from one thread at a time --
/// the real-time runner's -- and blocking: every call returns when the device answered, the
/// profile's timeout (and retries) passed, or the connection failed.
class Backend {
 public:
  virtual ~Backend() = default;

  /// The URI it was made from ("modbus-tcp://127.0.0.1:1502?unit=1").
  virtual std::string uri() const = 0;
  /// Connects and configures the device; then puts the actuator at its safe value. Fails with a
  /// message naming the device and what went wrong (absent, refused, wrong firmware, ...).
  virtual Status open() = 0;
  /// Puts the actuator at its safe value (best effort) and disconnects.
  virtual void close() = 0;
  virtual bool isOpen() const = 0;
  /// The measured output now, engineering units. Fails on a timeout after the retries, a lost
  /// connection, a malformed reply or a raw value outside the profile's range.
  virtual Result<double> read() = 0;
  /// Applies u (engineering units; the caller has limited it) to the actuator.
  virtual Status write(double u) = 0;
  /// Writes the profile's safe value now. When the connection was lost while the device may
  /// still be alive (a dropped TCP connection, a serial port that came back), connects once
  /// more for this write (counted in stats().reconnects). Must not throw; failing is reported,
  /// not fatal.
  virtual Status safe() = 0;
  virtual BackendStats stats() const = 0;
};

}  // namespace airmotor
