#include "io/firmata_backend.h"

#include "common/numbers.h"

#include <QEventLoop>
#include <QSerialPort>
#include <QThread>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <exception>
#include <utility>

namespace airmotor {

namespace {

int elapsedMs(std::chrono::steady_clock::time_point since) {
  return static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(
                              std::chrono::steady_clock::now() - since)
                              .count());
}

bool lostConnection(QSerialPort::SerialPortError e) {
  return e == QSerialPort::ResourceError || e == QSerialPort::ReadError ||
         e == QSerialPort::WriteError || e == QSerialPort::NotOpenError ||
         e == QSerialPort::DeviceNotFoundError;
}

std::string portError(const QSerialPort& port) {
  std::string s = port.errorString().toStdString();
  if (s.empty()) return "unknown error";
  if (s.size() > 1 && std::isupper(static_cast<unsigned char>(s[0])) &&
      !std::isupper(static_cast<unsigned char>(s[1])))
    s[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(s[0])));
  return s;
}

}  // namespace

FirmataBackend::FirmataBackend(std::string uri, std::string portPath, int baud, RigProfile profile)
    : uri_(std::move(uri)),
      portPath_(std::move(portPath)),
      baud_(baud),
      profile_(std::move(profile)) {}

FirmataBackend::~FirmataBackend() {
  close();
}

std::string FirmataBackend::fail(const std::string& message) const {
  return uri_ + ": " + message;
}

std::string FirmataBackend::closedMessage() const {
  return fail(portPath_ + ": the port was closed (unplugged?)");
}

bool FirmataBackend::isOpen() const {
  return open_ && !lost_ && port_ != nullptr && port_->isOpen();
}

BackendStats FirmataBackend::stats() const {
  return stats_;
}

void FirmataBackend::updateMalformed() {
  const FirmataParserCounters& c = parser_.counters();
  stats_.malformed = malformedBase_ + static_cast<std::int64_t>(
                                          c.skippedBytes + c.truncatedMessages + c.oversizedSysex +
                                          c.malformedSysex + c.unknownCommands);
}

Status FirmataBackend::checkThread() const {
  if (port_ == nullptr || !open_) return Error{fail("not open")};
  if (port_->thread() != QThread::currentThread())
    return Error{
        fail("used from another thread than the one that opened it (open, read, write "
             "and safe must run on one thread)")};
  if (lost_ || !port_->isOpen()) return Error{closedMessage()};
  return {};
}

void FirmataBackend::markClosed() {
  lost_ = true;
}

void FirmataBackend::handle(const FirmataMessage& message) {
  if (const auto* a = std::get_if<AnalogMessage>(&message)) {
    if (a->channel == profile_.firmata.speedChannel) {
      lastRaw_ = a->value;
      lastReportAt_ = Clock::now();
      ++reports_;
    }
  } else if (const auto* v = std::get_if<ProtocolVersion>(&message)) {
    version_ = *v;
  } else if (const auto* f = std::get_if<FirmwareReport>(&message)) {
    firmware_ = *f;
  } else if (const auto* c = std::get_if<CapabilityResponse>(&message)) {
    capabilities_ = *c;
  } else if (const auto* m = std::get_if<AnalogMappingResponse>(&message)) {
    mapping_ = *m;
  } else if (const auto* s = std::get_if<StringData>(&message)) {
    boardText_ = s->text;
  }
}

Status FirmataBackend::pump(int waitMs) {
  if (lost_ || port_ == nullptr || !port_->isOpen()) return Error{closedMessage()};
  port_->waitForReadyRead(std::max(0, waitMs));
  // Take whatever else the driver holds (a few calls at most: each reads all that is there).
  for (int i = 0; i < 64 && port_->waitForReadyRead(0); ++i) {
  }
  const QSerialPort::SerialPortError error = port_->error();
  const QByteArray data = port_->readAll();
  if (!data.isEmpty()) {
    for (const FirmataMessage& m :
         parser_.feed(reinterpret_cast<const std::uint8_t*>(data.constData()),
                      static_cast<std::size_t>(data.size())))
      handle(m);
    updateMalformed();
  }
  if (lostConnection(error)) {
    markClosed();
    return Error{closedMessage()};
  }
  if (error != QSerialPort::NoError) port_->clearError();
  return {};
}

Status FirmataBackend::send(const FirmataBytes& bytes, const std::string& what) {
  if (lost_ || port_ == nullptr || !port_->isOpen()) return Error{closedMessage()};
  const auto start = Clock::now();
  const qint64 n =
      port_->write(reinterpret_cast<const char*>(bytes.data()), static_cast<qint64>(bytes.size()));
  if (n != static_cast<qint64>(bytes.size())) {
    if (lostConnection(port_->error())) {
      markClosed();
      return Error{closedMessage()};
    }
    return Error{fail("cannot write " + what + " to " + portPath_ + ": " + portError(*port_))};
  }
  while (port_->bytesToWrite() > 0) {
    const int left = kWriteTimeoutMs - elapsedMs(start);
    if (left <= 0 || !port_->waitForBytesWritten(left)) {
      const QSerialPort::SerialPortError error = port_->error();
      if (lostConnection(error)) {
        markClosed();
        return Error{closedMessage()};
      }
      if (port_->bytesToWrite() == 0) break;
      port_->clearError();
      ++stats_.timeouts;
      return Error{fail("cannot write " + what + " to " + portPath_ + ": not sent within " +
                        std::to_string(kWriteTimeoutMs) + " ms")};
    }
  }
  const double latency = std::chrono::duration<double>(Clock::now() - start).count();
  stats_.lastLatency = latency;
  stats_.maxLatency = std::max(stats_.maxLatency, latency);
  return {};
}

Status FirmataBackend::open() {
  const FirmataMap& m = profile_.firmata;
  if (profile_.kind != RigProfile::Kind::Firmata)
    return Error{fail("the rig profile '" + profile_.name + "' is a " + rigKindName(profile_.kind) +
                      " profile, not a Firmata one")};
  if (std::string e = profile_.validate(); !e.empty())
    return Error{fail("rig profile '" + profile_.name + "': " + e)};
  if (m.pwmMax < 1) return Error{fail("the rig profile's pwm_max must be positive")};
  if (open_ || port_ != nullptr) close();

  // QSerialPort's socket notifiers need an event dispatcher in this thread, which a std::thread
  // does not have until a QEventLoop is made in it (no loop is run: every call blocks in
  // waitForReadyRead / waitForBytesWritten).
  { QEventLoop ensureDispatcher; }

  port_ = std::make_unique<QSerialPort>();
  port_->setPortName(QString::fromStdString(portPath_));
  if (!port_->setBaudRate(baud_))
    return Error{fail(portPath_ + ": cannot use " + std::to_string(baud_) + " baud")};
  port_->setDataBits(QSerialPort::Data8);
  port_->setParity(QSerialPort::NoParity);
  port_->setStopBits(QSerialPort::OneStop);
  port_->setFlowControl(QSerialPort::NoFlowControl);
  if (!port_->open(QIODevice::ReadWrite)) {
    const std::string why = portError(*port_);
    port_.reset();
    return Error{fail("cannot open " + portPath_ + ": " + why)};
  }
  open_ = true;
  lost_ = false;
  malformedBase_ = stats_.malformed;
  parser_.reset();
  parser_.resetCounters();
  version_.reset();
  firmware_.reset();
  capabilities_.reset();
  mapping_.reset();
  board_ = {};
  notes_.clear();
  boardText_.clear();
  lastRaw_.reset();
  reports_ = 0;
  portState_.fill(0);
  portsKnown_ = false;

  Status st = handshake();
  if (!st) {
    // Nothing is configured before the board passed the checks, and safe() is the last step.
    port_->close();
    port_.reset();
    open_ = false;
    return st;
  }
  return {};
}

Status FirmataBackend::handshake() {
  const FirmataMap& m = profile_.firmata;

  // 1. Version and firmware, resent each second: an Uno resets when the port opens and its boot
  //    loader swallows the first bytes; StandardFirmata also reports itself when it starts.
  FirmataBytes query = encodeReportVersionRequest();
  const FirmataBytes firmwareQuery = encodeFirmwareQuery();
  query.insert(query.end(), firmwareQuery.begin(), firmwareQuery.end());
  const auto start = Clock::now();
  int sentAt = -1000;
  while (!version_) {
    const int elapsed = elapsedMs(start);
    if (elapsed >= kHandshakeTimeoutMs)
      return Error{fail("no Firmata board answered on " + portPath_ + " within " +
                        std::to_string(kHandshakeTimeoutMs / 1000) + " s at " +
                        std::to_string(baud_) + " baud: is StandardFirmata loaded?")};
    if (elapsed - sentAt >= 1000) {
      if (Status st = send(query, "the version query"); !st) return st;
      sentAt = elapsed;
    }
    if (Status st = pump(std::min(50, kHandshakeTimeoutMs - elapsed)); !st) return st;
  }
  if (version_->major < 2 || (version_->major == 2 && version_->minor < 2))
    return Error{fail("the board on " + portPath_ + " speaks Firmata " +
                      std::to_string(version_->major) + "." + std::to_string(version_->minor) +
                      "; capability queries need 2.2 or later (StandardFirmata 2.5)")};

  // 2. What its pins can do.
  FirmataBytes describe = encodeCapabilityQuery();
  const FirmataBytes mappingQuery = encodeAnalogMappingQuery();
  describe.insert(describe.end(), mappingQuery.begin(), mappingQuery.end());
  if (Status st = send(describe, "the capability query"); !st) return st;
  const auto asked = Clock::now();
  while (!capabilities_ || !mapping_) {
    const int left = kQueryTimeoutMs - elapsedMs(asked);
    if (left <= 0)
      return Error{fail("the board on " + portPath_ + " did not answer the " +
                        (capabilities_ ? "analog-mapping" : "capability") + " query within " +
                        std::to_string(kQueryTimeoutMs) + " ms")};
    if (Status st = pump(std::min(50, left)); !st) return st;
  }
  Result<BoardDescription> board = describeBoard(*capabilities_, *mapping_);
  if (!board) return Error{fail("the board on " + portPath_ + ": " + board.message())};
  board_ = std::move(board).value();
  PinAssignment assignment;
  assignment.speedChannel = m.speedChannel;
  assignment.pwmPin = m.pcvPin;
  assignment.valvePins = m.valvePins;
  if (Status st = checkPinAssignment(board_, assignment); !st)
    return Error{fail("the rig profile '" + profile_.name + "' does not fit the board on " +
                      portPath_ + ": " + st.message())};
  const std::uint8_t bits = board_.resolution(m.pcvPin, PinMode::Pwm).value_or(0);
  const long long fullScale = bits >= 31 ? (1LL << 31) - 1 : (1LL << bits) - 1;
  if (m.pwmMax > fullScale)
    return Error{fail("the rig profile's pwm_max " + std::to_string(m.pwmMax) +
                      " does not fit PWM pin " + std::to_string(m.pcvPin) + " on " + portPath_ +
                      " (" + std::to_string(bits) + " bits, 0.." + std::to_string(fullScale) +
                      ")")};
  const std::optional<AnalogPin> speedPin = board_.analogChannel(m.speedChannel);

  // 3. Pin modes, the sampling interval and the speed report.
  // The board reports on its own clock, so a report is up to one interval old when a sample
  // takes it: asking for every ts would add up to a whole sample of dead time to a loop. Every
  // 10 ms costs 3 bytes / 10 ms = 300 B/s, 5 % of the 5760 B/s of 57600 baud.
  const double tsMs = profile_.ts * 1000.0;
  samplingMs_ =
      static_cast<int>(std::clamp(std::lround(std::min(tsMs, double(kMaxSamplingIntervalMs))),
                                  long(kMinSamplingIntervalMs), long(kMaxSamplingIntervalMs)));
  if (samplingMs_ < 10 && firmware_ &&
      (firmware_->major < 2 || (firmware_->major == 2 && firmware_->minor < 5))) {
    notes_.push_back("ts " + messageNumber(tsMs) + " ms: the firmware " + firmware_->name + " " +
                     std::to_string(firmware_->major) + "." + std::to_string(firmware_->minor) +
                     " (before StandardFirmata 2.5) reports no faster than every 10 ms");
  }
  FirmataBytes setup;
  auto append = [&setup](const Result<FirmataBytes>& bytes) -> Status {
    if (!bytes) return Error{bytes.message()};
    setup.insert(setup.end(), bytes->begin(), bytes->end());
    return {};
  };
  Status st = append(encodeSetPinMode(m.pcvPin, PinMode::Pwm));
  for (int pin : m.valvePins)
    if (st) st = append(encodeSetPinMode(pin, PinMode::Output));
  if (st) st = append(encodeSetPinMode(speedPin->pin, PinMode::Analog));
  if (st) st = append(encodeSamplingInterval(samplingMs_));
  if (st) st = append(encodeReportAnalog(m.speedChannel, true));
  if (!st) return Error{fail(st.message())};
  if (Status sent = send(setup, "the pin configuration"); !sent) return sent;

  // 4. The actuator at rest.
  return safe();
}

void FirmataBackend::close() {
  if (port_ == nullptr) {
    open_ = false;
    return;
  }
  const bool ownThread = port_->thread() == QThread::currentThread();
  if (open_ && !lost_ && ownThread) (void)safe();
  if (ownThread) {
    port_->close();
    port_.reset();
  } else {
    port_.release()->deleteLater();
  }
  open_ = false;
  lost_ = false;
}

Result<double> FirmataBackend::read() {
  if (Status st = checkThread(); !st) return Error{st.message()};
  const auto start = Clock::now();
  const std::uint64_t before = reports_;
  if (Status st = pump(0); !st) return Error{st.message()};
  // The board sends a report every interval, so the latest one is at most an interval old
  // while it keeps up: one up to 2 intervals old (a report missed) is used as it is; an older
  // one would add dead time unseen (2 intervals + 100 ms would pass a report 12 intervals
  // late), so read() waits for the next report instead. It gives up after 2 intervals plus
  // kReportTimeoutMs, which covers a busy host, the rig's scheduling and USB latency.
  const auto stale = std::chrono::milliseconds(2 * samplingMs_);
  const auto limit = std::chrono::milliseconds(2 * samplingMs_ + kReportTimeoutMs);
  const bool fresh = reports_ != before || (lastRaw_ && Clock::now() - lastReportAt_ <= stale);
  if (!fresh) {
    // Nothing recent: wait for the next report.
    const std::uint64_t waitingFrom = reports_;
    while (reports_ == waitingFrom) {
      const int left = static_cast<int>(limit.count()) - elapsedMs(start);
      if (left <= 0) {
        ++stats_.timeouts;
        return Error{fail("no analog report of A" + std::to_string(profile_.firmata.speedChannel) +
                          " from " + portPath_ + " within " + std::to_string(limit.count()) +
                          " ms (sampling interval " + std::to_string(samplingMs_) + " ms)")};
      }
      if (Status st = pump(left); !st) return Error{st.message()};
    }
  }
  const double latency = std::chrono::duration<double>(Clock::now() - start).count();
  stats_.lastLatency = latency;
  stats_.maxLatency = std::max(stats_.maxLatency, latency);
  ++stats_.reads;
  const double raw = *lastRaw_;
  const LinearScaling& s = profile_.outputScaling;
  const double lo = std::min(s.raw[0], s.raw[1]), hi = std::max(s.raw[0], s.raw[1]);
  if (raw < lo || raw > hi) {
    ++stats_.outOfRange;
    return Error{fail("raw value " + messageNumber(raw) + " of analog channel A" +
                      std::to_string(profile_.firmata.speedChannel) +
                      " is outside the rig profile's range " + messageNumber(lo) + ".." +
                      messageNumber(hi))};
  }
  return s.rawToUnits(raw);
}

int FirmataBackend::pwmFor(double u) const {
  const double raw = profile_.inputScaling.unitsToRaw(std::abs(u));
  if (!std::isfinite(raw)) return 0;
  return static_cast<int>(std::clamp(std::round(raw), 0.0, double(profile_.firmata.pwmMax)));
}

Status FirmataBackend::valveBytes(const std::array<int, 4>& pattern, bool always,
                                  FirmataBytes& out) {
  std::array<int, firmata::kMaxPort + 1> next = portState_;
  std::array<bool, firmata::kMaxPort + 1> touched{};
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    const int pin = profile_.firmata.valvePins[i];
    const int port = pin / 8, bit = 1 << (pin % 8);
    if (port > firmata::kMaxPort)
      return Error{fail("valve pin " + std::to_string(pin) + " is beyond the digital ports")};
    next[static_cast<std::size_t>(port)] = pattern[i] != 0
                                               ? (next[static_cast<std::size_t>(port)] | bit)
                                               : (next[static_cast<std::size_t>(port)] & ~bit);
    touched[static_cast<std::size_t>(port)] = true;
  }
  for (std::size_t port = 0; port < next.size(); ++port) {
    if (!touched[port]) continue;
    if (!always && portsKnown_ && next[port] == portState_[port]) continue;
    Result<FirmataBytes> bytes = encodeDigitalPortWrite(static_cast<int>(port), next[port]);
    if (!bytes) return Error{fail(bytes.message())};
    out.insert(out.end(), bytes->begin(), bytes->end());
  }
  portState_ = next;
  return {};
}

Status FirmataBackend::sendCommand(double u, const std::array<int, 4>& pattern, bool always) {
  Result<FirmataBytes> bytes = encodeAnalogWrite(profile_.firmata.pcvPin, pwmFor(u));
  if (!bytes) return Error{fail(bytes.message())};
  FirmataBytes out = std::move(bytes).value();
  const auto savedPorts = portState_;
  if (Status st = valveBytes(pattern, always, out); !st) return st;
  if (Status st = send(out, "the valve command"); !st) {
    portState_ = savedPorts;
    portsKnown_ = false;  // unknown what reached the board: write the valves next time
    return st;
  }
  portsKnown_ = true;
  ++stats_.writes;
  return {};
}

Status FirmataBackend::write(double u) {
  if (Status st = checkThread(); !st) return st;
  if (!std::isfinite(u)) return Error{fail("the command is not a number")};
  const BridgeMap& b = profile_.bridge;
  return sendCommand(u, u > 0.0 ? b.forward : u < 0.0 ? b.reverse : b.stop, false);
}

Status FirmataBackend::safe() {
  try {
    Status st = checkThread();
    if (st) st = sendCommand(profile_.safeInput, profile_.bridge.stop, true);
    if (st || !open_ || !lost_ || port_ == nullptr || port_->thread() != QThread::currentThread())
      return st;
    // The port went away (a loose USB cable, a hub reset): when it is back under the same name,
    // open it once more for the safe value. An Uno that reset on the way has every pin an input
    // (nothing driven) and ignores the bytes until its boot loader is done; a board that kept
    // its power still has its pin modes and takes them at once.
    port_->close();
    if (!port_->open(QIODevice::ReadWrite))
      return Error{st.message() + "; opening " + portPath_ +
                   " again for the safe value failed: " + portError(*port_)};
    lost_ = false;
    portsKnown_ = false;
    ++stats_.reconnects;
    if (Status written = sendCommand(profile_.safeInput, profile_.bridge.stop, true); !written)
      return Error{st.message() +
                   "; opened again, but the safe value failed: " + written.message()};
    return {};
  } catch (const std::exception& e) {
    return Error{fail(std::string("cannot make the rig safe: ") + e.what())};
  } catch (...) {
    return Error{fail("cannot make the rig safe")};
  }
}

Result<std::unique_ptr<Backend>> makeFirmataBackend(const std::string& uri,
                                                    const std::string& portPath, int baud,
                                                    const RigProfile& profile) {
  if (portPath.empty()) return Error{uri + ": no serial port (firmata:///dev/ttyACM0)"};
  if (baud < 50 || baud > 4'000'000)
    return Error{uri + ": baud " + std::to_string(baud) + ": expected 50..4000000"};
  if (profile.kind != RigProfile::Kind::Firmata)
    return Error{uri + ": the rig profile '" + profile.name + "' is a " +
                 rigKindName(profile.kind) + " profile, not a Firmata one"};
  if (std::string e = profile.validate(); !e.empty())
    return Error{uri + ": rig profile '" + profile.name + "': " + e};
  return std::unique_ptr<Backend>(std::make_unique<FirmataBackend>(uri, portPath, baud, profile));
}

}  // namespace airmotor
