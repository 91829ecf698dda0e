#include "rig/firmata_host_decoder.h"

#include "io/firmata.h"

namespace airmotor::rig {
namespace {
namespace fm = airmotor::firmata;
}  // namespace

void FirmataHostDecoder::reset() {
  command_ = 0;
  dataCount_ = 0;
  inSysex_ = false;
  sysexTooLong_ = false;
  sysex_.clear();
}

std::vector<HostCommand> FirmataHostDecoder::feed(std::span<const std::uint8_t> bytes) {
  std::vector<HostCommand> out;
  for (const std::uint8_t b : bytes) {
    if (inSysex_) {
      if (b == fm::kEndSysex) {
        inSysex_ = false;
        if (sysexTooLong_)
          ++dropped_;
        else
          finishSysex(out);
        continue;
      }
      if ((b & 0x80) == 0) {
        if (sysex_.size() >= kMaxSysexBytes)
          sysexTooLong_ = true;
        else
          sysex_.push_back(b);
        continue;
      }
      ++dropped_;  // a command byte inside a sysex: the sysex was cut short
      inSysex_ = false;
    }
    if (b & 0x80) {
      if (command_ != 0) ++dropped_;  // the previous message was not complete
      command_ = 0;
      dataCount_ = 0;
      const std::uint8_t kind = b < 0xF0 ? std::uint8_t(b & 0xF0) : b;
      switch (kind) {
        case fm::kStartSysex:
          inSysex_ = true;
          sysexTooLong_ = false;
          sysex_.clear();
          break;
        case fm::kReportVersion:
          out.emplace_back(host::VersionQuery{});
          break;
        case fm::kSystemReset:
          out.emplace_back(host::SystemReset{});
          break;
        case fm::kDigitalMessage:
        case fm::kReportAnalog:
        case fm::kReportDigital:
        case fm::kAnalogMessage:
        case fm::kSetPinMode:
        case fm::kSetDigitalPinValue:
          command_ = b;
          break;
        default:
          ++dropped_;
          break;
      }
      continue;
    }
    if (command_ == 0) {
      ++dropped_;
      continue;
    }
    data_[dataCount_++] = b;
    const std::uint8_t kind = command_ < 0xF0 ? std::uint8_t(command_ & 0xF0) : command_;
    const std::size_t need = (kind == fm::kReportAnalog || kind == fm::kReportDigital) ? 1 : 2;
    if (dataCount_ < need) continue;
    const int nibble = command_ & 0x0F;
    const int value14 = data_[0] | (data_[1] << 7);
    switch (kind) {
      case fm::kDigitalMessage:
        out.emplace_back(host::DigitalPortWrite{nibble, value14 & 0xFF});
        break;
      case fm::kReportAnalog:
        out.emplace_back(host::ReportAnalog{nibble, data_[0] != 0});
        break;
      case fm::kReportDigital:
        out.emplace_back(host::ReportDigital{nibble, data_[0] != 0});
        break;
      case fm::kAnalogMessage:
        out.emplace_back(host::AnalogWrite{nibble, value14});
        break;
      case fm::kSetPinMode:
        out.emplace_back(host::SetPinMode{data_[0], data_[1]});
        break;
      case fm::kSetDigitalPinValue:
        out.emplace_back(host::SetDigitalPin{data_[0], data_[1] != 0});
        break;
      default:
        break;
    }
    command_ = 0;
    dataCount_ = 0;
  }
  return out;
}

void FirmataHostDecoder::finishSysex(std::vector<HostCommand>& out) {
  if (sysex_.empty()) {
    ++dropped_;
    return;
  }
  const std::uint8_t command = sysex_[0];
  const std::size_t n = sysex_.size() - 1;
  const std::uint8_t* d = sysex_.data() + 1;
  switch (command) {
    case fm::kReportFirmware:
      out.emplace_back(host::FirmwareQuery{});
      return;
    case fm::kCapabilityQuery:
      out.emplace_back(host::CapabilityQuery{});
      return;
    case fm::kAnalogMappingQuery:
      out.emplace_back(host::AnalogMappingQuery{});
      return;
    case fm::kPinStateQuery:
      if (n >= 1) {
        out.emplace_back(host::PinStateQuery{d[0]});
        return;
      }
      break;
    case fm::kSamplingInterval:
      if (n >= 2) {
        out.emplace_back(host::SamplingInterval{d[0] | (d[1] << 7)});
        return;
      }
      break;
    case fm::kExtendedAnalog:
      // pin, then up to three 7-bit groups (StandardFirmata reads no more).
      if (n >= 2) {
        int value = 0;
        for (std::size_t i = 1; i < n && i <= 3; ++i)
          value |= d[i] << (7 * (i - 1));
        out.emplace_back(host::AnalogWrite{d[0], value});
        return;
      }
      break;
    default:
      break;
  }
  ++dropped_;
}

}  // namespace airmotor::rig
