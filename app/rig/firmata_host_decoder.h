#pragma once
// The virtual rig's Firmata side, host to board: what a host sends to a StandardFirmata board,
// decoded (core/io/firmata.h decodes the other direction).

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <variant>
#include <vector>

namespace airmotor::rig {

namespace host {
struct VersionQuery {};        ///< F9
struct FirmwareQuery {};       ///< F0 79 F7
struct CapabilityQuery {};     ///< F0 6B F7
struct AnalogMappingQuery {};  ///< F0 69 F7
struct SystemReset {};         ///< FF
struct PinStateQuery {         ///< F0 6D pin F7
  int pin = 0;
};
struct SetPinMode {  ///< F4 pin mode
  int pin = 0;
  int mode = 0;
};
struct ReportAnalog {  ///< C0|channel 0/1
  int channel = 0;
  bool enable = false;
};
struct ReportDigital {  ///< D0|port 0/1
  int port = 0;
  bool enable = false;
};
struct AnalogWrite {  ///< E0|pin LSB MSB, or F0 6F pin b0 [b1 [b2]] F7
  int pin = 0;
  int value = 0;
};
struct DigitalPortWrite {  ///< 90|port LSB MSB
  int port = 0;
  int mask = 0;
};
struct SetDigitalPin {  ///< F5 pin 0/1
  int pin = 0;
  bool high = false;
};
struct SamplingInterval {  ///< F0 7A LSB MSB F7
  int ms = 0;
};
}  // namespace host

using HostCommand =
    std::variant<host::VersionQuery, host::FirmwareQuery, host::CapabilityQuery,
                 host::AnalogMappingQuery, host::SystemReset, host::PinStateQuery, host::SetPinMode,
                 host::ReportAnalog, host::ReportDigital, host::AnalogWrite, host::DigitalPortWrite,
                 host::SetDigitalPin, host::SamplingInterval>;

/// Decodes the host's byte stream however it is cut into reads. Data bytes outside a message,
/// unknown commands and sysex messages it does not know (or too long) are dropped and counted;
/// a command byte ends an unfinished message (dropped) and starts the next.
class FirmataHostDecoder {
 public:
  static constexpr std::size_t kMaxSysexBytes = 1024;

  std::vector<HostCommand> feed(std::span<const std::uint8_t> bytes);
  void reset();
  std::uint64_t dropped() const { return dropped_; }

 private:
  void finishSysex(std::vector<HostCommand>& out);

  std::uint8_t command_ = 0;  ///< with its nibble; 0: none
  std::array<std::uint8_t, 2> data_{};
  std::size_t dataCount_ = 0;
  bool inSysex_ = false;
  bool sysexTooLong_ = false;
  std::vector<std::uint8_t> sysex_;
  std::uint64_t dropped_ = 0;
};

}  // namespace airmotor::rig
