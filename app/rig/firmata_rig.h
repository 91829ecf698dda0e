#pragma once

#include <QElapsedTimer>
#include <QSocketNotifier>
#include <QTimer>
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "common/result.h"
#include "io/firmata.h"
#include "io/rig_profile.h"
#include "plant/plant.h"
#include "rig/firmata_host_decoder.h"

namespace airmotor::rig {

/// The virtual rig's Firmata endpoint (DESIGN.md section 7): the plant (the built-in simulator)
/// as a board running StandardFirmata 2.5 on the master side of a pseudo-terminal, wired as the
/// Firmata rig profile says. It answers the version, firmware, capability, analog-mapping and
/// pin-state queries (an Uno-like board: pins 0..19, A0..A5 on pins 14..19 with 12-bit analog,
/// PWM pins 3, 5, 6, 9, 10, 11 plus the profile's PCV pin, at least 12 bits and enough for
/// pwm_max), takes pin modes, the sampling interval (1 ms at least, as StandardFirmata 2.5) and
/// analog reporting, and reports the speed channel every sampling interval as the profile's A/D
/// count (the simulator's own code when the profile's A/D is the simulator's, as in
/// virtual-firmata). The command the plant gets is the PCV pin's PWM value through the profile's
/// input scaling, its sign from the valves (the bridge's forward or reverse pattern; anything else
/// is 0). The plant steps in fine steps of about 1 ms on the Qt event loop; without a PWM or valve
/// write for kWatchdogMs the PWM goes to 0 and the valves to the stop pattern. The rig holds the
/// slave side open itself, so the terminal survives a host closing it and another host can open it.
class FirmataRigServer {
 public:
  static constexpr int kWatchdogMs = 500;
  static constexpr int kDefaultSamplingMs = 19;  ///< StandardFirmata's
  static constexpr int kMinSamplingMs = 1;  ///< StandardFirmata 2.5's MINIMUM_SAMPLING_INTERVAL
  static constexpr int kPins = 20;

  /// Makes the pseudo-terminal (raw mode) and starts the clock.
  static Result<std::unique_ptr<FirmataRigServer>> start(const RigProfile& profile,
                                                         std::unique_ptr<Plant> plant);
  ~FirmataRigServer();
  FirmataRigServer(const FirmataRigServer&) = delete;
  FirmataRigServer& operator=(const FirmataRigServer&) = delete;

  /// The slave's path, /dev/pts/N: what a host opens.
  const std::string& path() const { return path_; }
  std::int64_t steps() const { return steps_; }
  std::int64_t watchdogTrips() const { return watchdogTrips_; }
  /// The latest a simulator step came after its due time while a host drove the rig, ms (the
  /// event loop's delay).
  double maxLatenessMs() const { return maxLatenessMs_; }
  /// The signed command the plant gets now, in the profile's input units.
  double command() const;

 private:
  FirmataRigServer(const RigProfile& profile, std::unique_ptr<Plant> plant);
  void onReadable();
  void handle(const HostCommand& command);
  void tick();
  void resetBoard();
  void send(const FirmataBytes& bytes);
  void reportSpeed(int channel);
  FirmataBytes capabilityResponse() const;
  FirmataBytes analogMappingResponse() const;
  FirmataBytes firmwareReport() const;
  FirmataBytes pinStateResponse(int pin) const;
  bool pinOutputHigh(int pin) const;
  void commandWritten();

  RigProfile profile_;
  std::unique_ptr<Plant> plant_;
  int master_ = -1;
  int slave_ = -1;
  std::string path_;
  std::unique_ptr<QSocketNotifier> notifier_;
  QTimer timer_;
  QElapsedTimer clock_;
  FirmataHostDecoder decoder_;
  int pwmBits_ = 12;
  double speedLsb_ = 0.0;

  // The board's state.
  std::array<int, kPins> modes_{};
  std::array<int, kPins> pwm_{};
  std::array<int, 3> ports_{};  ///< the digital ports as written (pins 0..23)
  std::uint16_t reportMask_ = 0;
  int samplingMs_ = kDefaultSamplingMs;
  qint64 reportSlot_ = 0;  ///< the rig clock's last sampling-interval slot that reported

  int fineSteps_ = 1;       ///< simulator steps per sample time
  std::int64_t steps_ = 0;  ///< simulator (fine) steps so far
  std::int64_t watchdogTrips_ = 0;
  double maxLatenessMs_ = 0.0;
  qint64 lastCommandMs_ = 0;
  bool safeByWatchdog_ = true;
};

}  // namespace airmotor::rig
