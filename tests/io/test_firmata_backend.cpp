// FirmataBackend against a scripted board on a pseudo-terminal: a std::thread that speaks
// StandardFirmata 2.5 byte for byte as an Arduino Uno does (answers written from the Firmata
// protocol and StandardFirmata.ino, not from the codec under test), reports analog channel 0 at
// the sampling interval with a value that follows the PWM written to pin 9, and records every
// byte the host sends. Also boards that never answer, send garbage, or are unplugged.
#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <QtTest>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <thread>

#include "io/firmata_backend.h"

using namespace airmotor;
using Bytes = std::vector<std::uint8_t>;

namespace {

// An Uno's capability response as StandardFirmata 2.5 sends it (its capability loop over
// TOTAL_PINS = 20 with Boards.h's Uno macros): pins 0 and 1 (RX, TX) are not digital pins for
// Firmata, so only the 0x7F terminator; pins 2..19: INPUT 1, PULLUP 1, OUTPUT 1, then ANALOG 10
// for A0..A5 (pins 14..19), PWM 8 for pins 3, 5, 6, 9, 10, 11, SERVO 14, I2C 1 for A4, A5
// (SDA, SCL = pins 18, 19), then 0x7F.
Bytes unoCapabilityResponse() {
  Bytes out{0xF0, 0x6C};
  for (int pin = 0; pin < 20; ++pin) {
    const bool digital = pin >= 2;
    const bool analog = pin >= 14;
    const bool pwm = pin == 3 || pin == 5 || pin == 6 || pin == 9 || pin == 10 || pin == 11;
    const bool i2c = pin == 18 || pin == 19;
    if (digital) out.insert(out.end(), {0x00, 0x01, 0x0B, 0x01, 0x01, 0x01});
    if (analog) out.insert(out.end(), {0x02, 0x0A});
    if (pwm) out.insert(out.end(), {0x03, 0x08});
    if (digital) out.insert(out.end(), {0x04, 0x0E});
    if (i2c) out.insert(out.end(), {0x06, 0x01});
    out.push_back(0x7F);
  }
  out.push_back(0xF7);
  return out;
}

// F0 6A, then for each pin its analog channel or 0x7F, F7.
Bytes unoAnalogMappingResponse() {
  Bytes out{0xF0, 0x6A};
  for (int pin = 0; pin < 20; ++pin)
    out.push_back(pin >= 14 ? static_cast<std::uint8_t>(pin - 14) : 0x7F);
  out.push_back(0xF7);
  return out;
}

// F0 79 major minor, then "StandardFirmata.ino" as 7-bit pairs (LSB, MSB), F7.
Bytes firmwareReport() {
  Bytes out{0xF0, 0x79, 0x02, 0x05};
  for (char c : std::string("StandardFirmata.ino")) {
    out.push_back(static_cast<std::uint8_t>(c) & 0x7F);
    out.push_back(static_cast<std::uint8_t>(c) >> 7);
  }
  out.push_back(0xF7);
  return out;
}

Bytes analogMessage(int channel, int value) {
  return {static_cast<std::uint8_t>(0xE0 | channel), static_cast<std::uint8_t>(value & 0x7F),
          static_cast<std::uint8_t>((value >> 7) & 0x7F)};
}

std::string hex(const Bytes& bytes) {
  std::string s;
  char buf[4];
  for (std::uint8_t b : bytes) {
    std::snprintf(buf, sizeof buf, "%02X ", b);
    s += buf;
  }
  if (!s.empty()) s.pop_back();
  return s;
}

RigProfile unoProfile() {
  Result<RigProfile> p = builtinRigProfile("arduino-uno");
  if (!p) qFatal("%s", p.message().c_str());
  return *p;
}

/// A board on the master side of a pseudo-terminal, run on its own thread.
class ScriptedBoard {
 public:
  enum class Behaviour { StandardFirmata, Silent };

  explicit ScriptedBoard(Behaviour behaviour = Behaviour::StandardFirmata) : behaviour_(behaviour) {
    master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master_ < 0 || ::grantpt(master_) != 0 || ::unlockpt(master_) != 0)
      qFatal("cannot make a pseudo-terminal");
    char name[128];
    if (::ptsname_r(master_, name, sizeof name) != 0) qFatal("ptsname_r failed");
    path_ = name;
    // Held open so that the terminal lives while the backend has not opened it (or closed it);
    // raw, so that nothing is echoed or translated before the backend configures it.
    slave_ = ::open(name, O_RDWR | O_NOCTTY);
    if (slave_ < 0) qFatal("cannot open %s", name);
    termios tio{};
    ::tcgetattr(slave_, &tio);
    ::cfmakeraw(&tio);
    ::tcsetattr(slave_, TCSANOW, &tio);
    thread_ = std::thread([this] { run(); });
  }

  ~ScriptedBoard() {
    stop_ = true;
    thread_.join();
    if (master_ >= 0) ::close(master_);
    ::close(slave_);
  }

  const std::string& path() const { return path_; }

  /// Every byte the host sent so far.
  Bytes received() const {
    std::lock_guard lock(mutex_);
    return received_;
  }
  /// The bytes received since the last call.
  Bytes takeReceived() {
    std::lock_guard lock(mutex_);
    Bytes out(received_.begin() + static_cast<std::ptrdiff_t>(taken_), received_.end());
    taken_ = received_.size();
    return out;
  }
  /// Waits until `n` new bytes (since the last takeReceived) arrived, then takes them.
  Bytes takeReceived(std::size_t n, int ms = 2000) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
    while (std::chrono::steady_clock::now() < until) {
      {
        std::lock_guard lock(mutex_);
        if (received_.size() - taken_ >= n) break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // and nothing more
    return takeReceived();
  }

  /// Sent before the next analog report.
  void inject(const Bytes& bytes) {
    std::lock_guard lock(mutex_);
    inject_.insert(inject_.end(), bytes.begin(), bytes.end());
  }
  /// Sends this raw value instead of the one following the PWM (-1: follow again).
  void setOverride(int raw) { override_ = raw; }
  /// Closes the master side, as when the USB cable is pulled.
  void unplug() {
    unplug_ = true;
    while (master_ >= 0)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }

  /// Stops the analog reports for good, as a hung board would: a report request the host sent
  /// earlier and the board parses only now (on a loaded machine) does not start them again.
  void stopReporting() { hung_ = true; }

  int samplingInterval() const { return interval_; }
  int reportsSent() const { return reportsSent_; }

 private:
  void send(const Bytes& bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::write(master_, bytes.data() + done, bytes.size() - done);
      if (n <= 0) return;
      done += static_cast<std::size_t>(n);
    }
  }

  int analogValue() const {
    if (override_ >= 0) return override_;
    return std::min(1023, pwm9_ * 4);
  }

  // The host's messages, decoded as StandardFirmata's FirmataParser does.
  void onByte(std::uint8_t b) {
    if (inSysex_) {
      if (b == 0xF7) {
        inSysex_ = false;
        onSysex();
      } else {
        sysex_.push_back(b);
      }
      return;
    }
    if (b & 0x80) {
      command_ = b;
      data_.clear();
      if (b == 0xF0) {
        inSysex_ = true;
        sysex_.clear();
      } else if (b == 0xF9) {
        if (behaviour_ == Behaviour::StandardFirmata) send({0xF9, 0x02, 0x05});
        command_ = 0;
      } else if (b == 0xFF) {
        command_ = 0;
      }
      return;
    }
    if (command_ == 0) return;
    data_.push_back(b);
    const std::uint8_t kind = command_ < 0xF0 ? command_ & 0xF0 : command_;
    const std::size_t need = (kind == 0xC0 || kind == 0xD0) ? 1 : 2;
    if (data_.size() < need) return;
    const int nibble = command_ & 0x0F;
    if (kind == 0xE0) {
      if (nibble == 9) pwm9_ = data_[0] | (data_[1] << 7);
    } else if (kind == 0xC0) {
      if (nibble == 0) {
        reportA0_ = data_[0] != 0;
        if (reporting()) reportNow();  // StandardFirmata answers at once
      }
    } else if (kind == 0xF4) {
      // Setting an analog pin's mode turns its report on (ANALOG) or off.
      if (data_[0] == 14) {
        reportA0_ = data_[1] == 0x02;
        if (reporting()) reportNow();
      }
    }
    data_.clear();  // running status: the next data bytes repeat the command
  }

  void onSysex() {
    if (behaviour_ != Behaviour::StandardFirmata || sysex_.empty()) return;
    switch (sysex_[0]) {
      case 0x79:
        send(firmwareReport());
        break;
      case 0x6B:
        send(unoCapabilityResponse());
        break;
      case 0x69:
        send(unoAnalogMappingResponse());
        break;
      case 0x7A:
        if (sysex_.size() >= 3) interval_ = std::max(1, sysex_[1] | (sysex_[2] << 7));
        break;
      default:
        break;
    }
  }

  bool reporting() const { return reportA0_ && !hung_; }

  void reportNow() {
    Bytes pending;
    {
      std::lock_guard lock(mutex_);
      pending.swap(inject_);
    }
    if (!pending.empty()) send(pending);
    send(analogMessage(0, analogValue()));
    ++reportsSent_;
    lastReport_ = std::chrono::steady_clock::now();
  }

  void run() {
    lastReport_ = std::chrono::steady_clock::now();
    while (!stop_) {
      if (unplug_) {
        ::close(master_);
        master_ = -1;
        return;
      }
      pollfd p{master_, POLLIN, 0};
      const int r = ::poll(&p, 1, 2);
      if (r > 0 && (p.revents & POLLIN)) {
        std::uint8_t buf[256];
        const ssize_t n = ::read(master_, buf, sizeof buf);
        if (n > 0) {
          {
            std::lock_guard lock(mutex_);
            received_.insert(received_.end(), buf, buf + n);
          }
          for (ssize_t i = 0; i < n; ++i)
            onByte(buf[i]);
        }
      }
      if (behaviour_ == Behaviour::StandardFirmata && reporting() &&
          std::chrono::steady_clock::now() - lastReport_ >=
              std::chrono::milliseconds(interval_.load()))
        reportNow();
    }
  }

  Behaviour behaviour_;
  int master_ = -1;
  int slave_ = -1;
  std::string path_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> unplug_{false};
  mutable std::mutex mutex_;
  Bytes received_;
  std::size_t taken_ = 0;
  Bytes inject_;
  std::atomic<int> override_{-1};
  std::atomic<int> interval_{19};  // StandardFirmata's default
  std::atomic<int> reportsSent_{0};
  std::atomic<bool> reportA0_{false};
  std::atomic<bool> hung_{false};
  // Board thread only.
  bool inSysex_ = false;
  Bytes sysex_;
  std::uint8_t command_ = 0;
  Bytes data_;
  int pwm9_ = 0;
  std::chrono::steady_clock::time_point lastReport_;
};

std::unique_ptr<Backend> backendFor(const ScriptedBoard& board, const RigProfile& profile) {
  const std::string uri = "firmata://" + board.path() + "?baud=57600";
  Result<std::unique_ptr<Backend>> b = makeFirmataBackend(uri, board.path(), 57600, profile);
  if (!b) qFatal("%s", b.message().c_str());
  return std::move(b).value();
}

/// The speed for `raw` as the arduino-uno profile defines it: 0..1023 -> 0..5 V -> 0..750 rev/min.
double unoSpeed(int raw) {
  return (raw * 5.0 / 1023.0) * (750.0 / 5.0);
}

/// Reads until the value is `expected` (the board follows a write at its next report).
bool readsValue(Backend& backend, double expected, int ms = 1000) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
  while (std::chrono::steady_clock::now() < until) {
    Result<double> y = backend.read();
    if (y && std::abs(*y - expected) <= 1e-9 * std::max(1.0, std::abs(expected))) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

// The handshake the backend must send for the arduino-uno profile.
const Bytes kQueries = {0xF9, 0xF0, 0x79, 0xF7};
const Bytes kDescribe = {0xF0, 0x6B, 0xF7, 0xF0, 0x69, 0xF7};
const Bytes kSetup = {
    0xF4, 0x09, 0x03,                                            // pin 9 PWM
    0xF4, 0x02, 0x01, 0xF4, 0x03, 0x01, 0xF4, 0x04, 0x01, 0xF4,  // valves 2..5 OUTPUT
    0x05, 0x01,                                                  //
    0xF4, 0x0E, 0x02,                                            // A0 (pin 14) ANALOG
    0xF0, 0x7A, 0x0A, 0x00, 0xF7,                                // sampling 10 ms
    0xC0, 0x01,                                                  // report A0
};
const Bytes kSafe = {0xE9, 0x00, 0x00, 0x90, 0x00, 0x00};  // PWM 9 = 0, port 0 all off

Bytes concat(std::initializer_list<Bytes> parts) {
  Bytes out;
  for (const Bytes& p : parts)
    out.insert(out.end(), p.begin(), p.end());
  return out;
}

}  // namespace

class TestFirmataBackend : public QObject {
  Q_OBJECT

 private slots:
  void init() {
    // QSerialPort on a thread without a dispatcher, or from the wrong thread, says so here.
    QTest::failOnWarning(QRegularExpression(".*"));
  }

  void scriptedBoardIsAnUno() {
    // The scripted board's responses are what describeBoard and checkPinAssignment expect of an
    // Uno: 193 bytes between F0 and F7 (firmata.h), PWM on 3, 5, 6, 9, 10, 11.
    const Bytes caps = unoCapabilityResponse();
    QCOMPARE(caps.size(), std::size_t(195));
    FirmataParser parser;
    const auto messages = parser.feed(concat({caps, unoAnalogMappingResponse()}));
    QCOMPARE(messages.size(), std::size_t(2));
    Result<BoardDescription> board = describeBoard(std::get<CapabilityResponse>(messages[0]),
                                                   std::get<AnalogMappingResponse>(messages[1]));
    QVERIFY2(board.ok(), board.ok() ? "" : board.message().c_str());
    std::vector<int> pwm;
    for (const PwmPin& p : board->pwmPins)
      pwm.push_back(p.pin);
    QCOMPARE(pwm, (std::vector<int>{3, 5, 6, 9, 10, 11}));
    QCOMPARE(board->analogChannel(0)->pin, std::uint8_t(14));
    QCOMPARE(board->analogChannel(5)->pin, std::uint8_t(19));
  }

  void handshakeBytes() {
    ScriptedBoard board;
    auto backend = backendFor(board, unoProfile());
    Status st = backend->open();
    QVERIFY2(st.ok(), st.message().c_str());
    QVERIFY(backend->isOpen());
    const Bytes sent =
        board.takeReceived(kQueries.size() + kDescribe.size() + kSetup.size() + kSafe.size());
    QCOMPARE(hex(sent), hex(concat({kQueries, kDescribe, kSetup, kSafe})));
    QCOMPARE(board.samplingInterval(), 10);

    auto* fb = dynamic_cast<FirmataBackend*>(backend.get());
    QVERIFY(fb != nullptr);
    QCOMPARE(fb->protocolVersion()->major, std::uint8_t(2));
    QCOMPARE(fb->protocolVersion()->minor, std::uint8_t(5));
    QVERIFY(fb->firmware().has_value());
    QCOMPARE(fb->firmware()->name, std::string("StandardFirmata.ino"));
    // min(ts, 10 ms): the report a sample takes is at most 10 ms old, not up to ts = 55 ms.
    QCOMPARE(fb->samplingIntervalMs(), 10);
    QVERIFY(fb->notes().empty());
    QCOMPARE(backend->stats().malformed, std::int64_t(0));
  }

  void readScalesExactly() {
    ScriptedBoard board;
    auto backend = backendFor(board, unoProfile());
    QVERIFY(backend->open().ok());
    QVERIFY(readsValue(*backend, 0.0));
    for (int raw : {1, 512, 700, 1023}) {
      board.setOverride(raw);
      QVERIFY2(readsValue(*backend, unoSpeed(raw)), std::to_string(raw).c_str());
    }
    // A raw value beyond the profile's 0..1023 is an error, counted; reading goes on.
    board.setOverride(1500);
    bool rejected = false;
    for (int i = 0; i < 100 && !rejected; ++i) {
      Result<double> y = backend->read();
      if (!y) {
        QCOMPARE(y.message(), "firmata://" + board.path() +
                                  "?baud=57600: raw value 1500 of analog channel A0 is outside "
                                  "the rig profile's range 0..1023");
        rejected = true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    QVERIFY(rejected);
    QVERIFY(backend->stats().outOfRange >= 1);
    board.setOverride(100);
    QVERIFY(readsValue(*backend, unoSpeed(100)));
    QVERIFY(backend->stats().reads > 0);
    QCOMPARE(backend->stats().timeouts, std::int64_t(0));
    QVERIFY(backend->stats().maxLatency < 0.5);
  }

  void writeBytesAndRoundTrip() {
    ScriptedBoard board;
    auto backend = backendFor(board, unoProfile());
    QVERIFY(backend->open().ok());
    (void)board.takeReceived(kQueries.size() + kDescribe.size() + kSetup.size() + kSafe.size());

    // u = 1000 counts = 4.8828125 V = 124.51 -> PWM 125; forward: V1 (pin 2) + V4 (pin 5).
    QVERIFY(backend->write(1000.0).ok());
    QCOMPARE(hex(board.takeReceived(6)), hex({0xE9, 0x7D, 0x00, 0x90, 0x24, 0x00}));
    QVERIFY(readsValue(*backend, unoSpeed(500)));  // the board reads 4 x PWM
    // The same direction again: the PWM only.
    QVERIFY(backend->write(1024.0).ok());  // 127.5 -> 128
    QCOMPARE(hex(board.takeReceived(3)), hex({0xE9, 0x00, 0x01}));
    QVERIFY(readsValue(*backend, unoSpeed(512)));

    // u < 0: the magnitude, reverse: V2 (pin 3) + V3 (pin 4).
    QVERIFY(backend->write(-2048.0).ok());
    QCOMPARE(hex(board.takeReceived(6)), hex({0xE9, 0x7F, 0x01, 0x90, 0x18, 0x00}));
    QVERIFY(readsValue(*backend, unoSpeed(1020)));
    // Beyond full scale: clamped to pwm_max 255.
    QVERIFY(backend->write(-5000.0).ok());
    QCOMPARE(hex(board.takeReceived(3)), hex({0xE9, 0x7F, 0x01}));
    // A small command rounds: 4 counts = 0.498 PWM -> 0; 5 counts = 0.62 -> 1.
    QVERIFY(backend->write(-5.0).ok());
    QCOMPARE(hex(board.takeReceived(3)), hex({0xE9, 0x01, 0x00}));

    // u = 0: stop, all valves off.
    QVERIFY(backend->write(0.0).ok());
    QCOMPARE(hex(board.takeReceived(6)), hex({0xE9, 0x00, 0x00, 0x90, 0x00, 0x00}));
    QVERIFY(backend->write(0.0).ok());
    QCOMPARE(hex(board.takeReceived(3)), hex({0xE9, 0x00, 0x00}));
    QVERIFY(readsValue(*backend, 0.0));

    // safe() writes the valves even when they are already stopped.
    QVERIFY(backend->write(300.0).ok());
    QCOMPARE(hex(board.takeReceived(6)), hex({0xE9, 0x25, 0x00, 0x90, 0x24, 0x00}));  // 37
    QVERIFY(backend->safe().ok());
    QCOMPARE(hex(board.takeReceived(6)), hex(kSafe));
    QVERIFY(backend->safe().ok());
    QCOMPARE(hex(board.takeReceived(6)), hex(kSafe));

    QVERIFY(!backend->write(std::nan("")).ok());
    QCOMPARE(backend->stats().writes,
             std::int64_t(11));  // open's safe, 8 writes, 2 safe(); NaN refused

    // close() makes it safe.
    QVERIFY(backend->write(-100.0).ok());
    (void)board.takeReceived(6);
    backend->close();
    QVERIFY(!backend->isOpen());
    QCOMPARE(hex(board.takeReceived(6)), hex(kSafe));
  }

  void otherPorts() {
    // Valves on two ports: pins 7, 8, 12, 13 (port 0 bit 7; port 1 bits 0, 4, 5).
    RigProfile profile = unoProfile();
    profile.firmata.valvePins = {7, 8, 12, 13};
    profile.firmata.pcvPin = 10;
    ScriptedBoard board;
    auto backend = backendFor(board, profile);
    Status st = backend->open();
    QVERIFY2(st.ok(), st.message().c_str());
    const Bytes setup = board.takeReceived(kQueries.size() + kDescribe.size() + 24 + 9);
    const Bytes expectedTail = {0xF4, 0x0A, 0x03, 0xF4, 0x07, 0x01, 0xF4, 0x08, 0x01,
                                0xF4, 0x0C, 0x01, 0xF4, 0x0D, 0x01, 0xF4, 0x0E, 0x02,
                                0xF0, 0x7A, 0x0A, 0x00, 0xF7, 0xC0, 0x01, 0xEA, 0x00,
                                0x00, 0x90, 0x00, 0x00, 0x91, 0x00, 0x00};
    QCOMPARE(
        hex(Bytes(setup.end() - static_cast<std::ptrdiff_t>(expectedTail.size()), setup.end())),
        hex(expectedTail));
    // Forward {1,0,0,1}: pins 7 and 13 -> port 0 = 0x80 (LSB 0x00, MSB 0x01), port 1 = 0x20.
    QVERIFY(backend->write(2000.0).ok());
    QCOMPARE(hex(board.takeReceived(9)),
             hex({0xEA, 0x79, 0x01, 0x90, 0x00, 0x01, 0x91, 0x20, 0x00}));  // 249
    // Reverse {0,1,1,0}: pins 8 and 12 -> port 0 = 0, port 1 = 0x11.
    QVERIFY(backend->write(-2000.0).ok());
    QCOMPARE(hex(board.takeReceived(9)),
             hex({0xEA, 0x79, 0x01, 0x90, 0x00, 0x00, 0x91, 0x11, 0x00}));
    backend->close();
  }

  void profileThatDoesNotFit() {
    ScriptedBoard board;
    RigProfile profile = unoProfile();
    profile.firmata.pcvPin = 7;  // not a PWM pin on an Uno
    auto backend = backendFor(board, profile);
    Status st = backend->open();
    QVERIFY(!st.ok());
    QVERIFY2(QString::fromStdString(st.message()).contains("pin 7 does not support PWM"),
             st.message().c_str());
    QVERIFY(!backend->isOpen());

    profile = unoProfile();
    profile.firmata.pwmMax = 1023;  // the Uno's PWM has 8 bits
    backend = backendFor(board, profile);
    st = backend->open();
    QVERIFY(!st.ok());
    QVERIFY2(QString::fromStdString(st.message())
                 .contains("pwm_max 1023 does not fit PWM pin 9 on " +
                           QString::fromStdString(board.path()) + " (8 bits, 0..255)"),
             st.message().c_str());
  }

  void shortSampleTime() {
    ScriptedBoard board;
    RigProfile profile = unoProfile();
    profile.ts = 0.004;
    auto backend = backendFor(board, profile);
    QVERIFY(backend->open().ok());
    auto* fb = dynamic_cast<FirmataBackend*>(backend.get());
    // StandardFirmata 2.5 takes intervals down to 1 ms: the board reports every ts.
    QCOMPARE(fb->samplingIntervalMs(), 4);
    QVERIFY(fb->notes().empty());
    const Bytes sent =
        board.takeReceived(kQueries.size() + kDescribe.size() + kSetup.size() + kSafe.size());
    const Bytes interval = {0xF0, 0x7A, 0x04, 0x00, 0xF7};
    QVERIFY(std::search(sent.begin(), sent.end(), interval.begin(), interval.end()) != sent.end());
  }

  void silentBoard() {
    ScriptedBoard board(ScriptedBoard::Behaviour::Silent);
    auto backend = backendFor(board, unoProfile());
    QElapsedTimer clock;
    clock.start();
    Status st = backend->open();
    const qint64 ms = clock.elapsed();
    QVERIFY(!st.ok());
    QCOMPARE(st.message(), "firmata://" + board.path() +
                               "?baud=57600: no Firmata board answered on " + board.path() +
                               " within 3 s at 57600 baud: is StandardFirmata loaded?");
    QVERIFY2(ms >= 2900 && ms < 4000, std::to_string(ms).c_str());
    QVERIFY(!backend->isOpen());
    // The queries were sent, and resent once a second, nothing else.
    QCOMPARE(hex(board.received()), hex(concat({kQueries, kQueries, kQueries})));
  }

  void noPort() {
    Result<std::unique_ptr<Backend>> b = makeFirmataBackend(
        "firmata:///dev/nonexistent-tty", "/dev/nonexistent-tty", 57600, unoProfile());
    QVERIFY(b.ok());
    Status st = (*b)->open();
    QVERIFY(!st.ok());
    QVERIFY2(st.message().starts_with(
                 "firmata:///dev/nonexistent-tty: cannot open /dev/nonexistent-tty: "),
             st.message().c_str());
    Result<RigProfile> modbus = builtinRigProfile("virtual-modbus");
    QVERIFY(modbus.ok());
    Result<std::unique_ptr<Backend>> wrong =
        makeFirmataBackend("firmata:///dev/ttyACM0", "/dev/ttyACM0", 57600, *modbus);
    QVERIFY(!wrong.ok());
    QCOMPARE(wrong.message(), std::string("firmata:///dev/ttyACM0: the rig profile "
                                          "'virtual-modbus' is a modbus profile, not a Firmata "
                                          "one"));
  }

  void reportsStop() {
    ScriptedBoard board;
    auto backend = backendFor(board, unoProfile());
    QVERIFY(backend->open().ok());
    QVERIFY(readsValue(*backend, 0.0));
    // The board stops reporting (a hung firmware): the last report is older than 2 intervals
    // (20 ms), so read() waits for another, 2 x 10 + 100 ms, then fails.
    board.stopReporting();
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    QElapsedTimer clock;
    clock.start();
    Result<double> y = backend->read();
    // Reports the board sent before it stopped can still be in the pty: the first read takes
    // them all (it reads whatever the driver holds) and is answered from them. Then nothing
    // arrives.
    if (y.ok()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
      clock.restart();
      y = backend->read();
    }
    QVERIFY(!y.ok());
    QCOMPARE(y.message(), "firmata://" + board.path() +
                              "?baud=57600: no analog report of A0 from " + board.path() +
                              " within 120 ms (sampling interval 10 ms)");
    QVERIFY2(clock.elapsed() >= 110 && clock.elapsed() < 1000,
             std::to_string(clock.elapsed()).c_str());
    QCOMPARE(backend->stats().timeouts, std::int64_t(1));
  }

  void garbageFromTheBoard() {
    ScriptedBoard board;
    auto backend = backendFor(board, unoProfile());
    QVERIFY(backend->open().ok());
    board.setOverride(321);
    QVERIFY(readsValue(*backend, unoSpeed(321)));
    QCOMPARE(backend->stats().malformed, std::int64_t(0));
    // 12 34: 2 stray data bytes; E0 10 cut by 85: 1 truncated; 85: 1 unknown command;
    // 56: 1 stray byte; F0 F7: 1 empty (malformed) sysex; F7: 1 unknown; F0 6C 01 02 cut by the
    // next analog report: 1 truncated. 8 in all; the report after them is read.
    const int before = board.reportsSent();
    board.inject({0x12, 0x34, 0xE0, 0x10, 0x85, 0x56, 0xF0, 0xF7, 0xF7, 0xF0, 0x6C, 0x01, 0x02});
    board.setOverride(654);
    QVERIFY(readsValue(*backend, unoSpeed(654)));
    QVERIFY(board.reportsSent() > before);
    QCOMPARE(backend->stats().malformed, std::int64_t(8));
    // Reading continues.
    board.setOverride(655);
    QVERIFY(readsValue(*backend, unoSpeed(655)));
    QCOMPARE(backend->stats().malformed, std::int64_t(8));
  }

  void unplugged() {
    auto board = std::make_unique<ScriptedBoard>();
    auto backend = backendFor(*board, unoProfile());
    QVERIFY(backend->open().ok());
    QVERIFY(readsValue(*backend, 0.0));
    QVERIFY(backend->write(500.0).ok());
    board->unplug();
    const std::string closed = "firmata://" + board->path() + "?baud=57600: " + board->path() +
                               ": the port was closed (unplugged?)";
    // The next read or write fails with it (a read may still return the last report first).
    std::string message;
    for (int i = 0; i < 50 && message.empty(); ++i) {
      Result<double> y = backend->read();
      if (!y) message = y.message();
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    QCOMPARE(message, closed);
    QVERIFY(!backend->isOpen());
    Status w = backend->write(100.0);
    QCOMPARE(w.message(), closed);
    // The safe stop tries the port once more: it is gone for good here.
    Status s = backend->safe();
    QVERIFY(!s.ok());
    QVERIFY2(
        s.message().rfind(
            closed + "; opening " + board->path() + " again for the safe value failed: ", 0) == 0,
        s.message().c_str());
    QCOMPARE(backend->stats().reconnects, std::int64_t(0));
    backend->close();
    backend->close();
  }

  // Issue 17: the port goes away while the valves are driven and comes back under the same name
  // (a loose USB cable, a hub reset; here a link to a second pseudo-terminal): the safe stop
  // opens it once more and the board gets the safe command.
  void aPortThatComesBackGetsTheSafeValue() {
    QTemporaryDir dir;
    const std::string link = dir.filePath("ttyACM0").toStdString();
    auto first = std::make_unique<ScriptedBoard>();
    QVERIFY(::symlink(first->path().c_str(), link.c_str()) == 0);
    Result<std::unique_ptr<Backend>> made =
        makeFirmataBackend("firmata://" + link, link, 57600, unoProfile());
    QVERIFY(made.ok());
    Backend& backend = **made;
    QVERIFY(backend.open().ok());
    QVERIFY(backend.write(-500.0).ok());
    first->unplug();
    std::string message;
    for (int i = 0; i < 50 && message.empty(); ++i) {
      Result<double> y = backend.read();
      if (!y) message = y.message();
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    QVERIFY2(message.find("the port was closed") != std::string::npos, message.c_str());
    ScriptedBoard second;
    QVERIFY(::unlink(link.c_str()) == 0);
    QVERIFY(::symlink(second.path().c_str(), link.c_str()) == 0);
    Status s = backend.safe();
    QVERIFY2(s.ok(), s.message().c_str());
    QCOMPARE(backend.stats().reconnects, std::int64_t(1));
    QCOMPARE(hex(second.takeReceived(kSafe.size())), hex(kSafe));
    backend.close();
  }

  void unpluggedWhileWriting() {
    auto board = std::make_unique<ScriptedBoard>();
    auto backend = backendFor(*board, unoProfile());
    QVERIFY(backend->open().ok());
    board->unplug();
    std::string message;
    for (int i = 0; i < 50 && message.empty(); ++i) {
      Status w = backend->write(i % 2 ? 300.0 : -300.0);
      if (!w) message = w.message();
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    QCOMPARE(message, "firmata://" + board->path() + "?baud=57600: " + board->path() +
                          ": the port was closed (unplugged?)");
    QVERIFY(!backend->safe().ok());
  }

  void fromAStdThread() {
    // The real-time runner's way: open, read, write and close on a std::thread without an
    // event loop. (init() fails the test on any Qt warning, e.g. about socket notifiers.)
    ScriptedBoard board;
    auto backend = backendFor(board, unoProfile());
    Status opened = Error{"not run"}, written = Error{"not run"};
    bool readBack = false;
    std::thread runner([&] {
      opened = backend->open();
      if (!opened) return;
      written = backend->write(1000.0);
      readBack = readsValue(*backend, unoSpeed(500));
      backend->close();
    });
    runner.join();
    QVERIFY2(opened.ok(), opened.message().c_str());
    QVERIFY2(written.ok(), written.message().c_str());
    QVERIFY(readBack);
    QVERIFY(!backend->isOpen());
    const Bytes expected =
        concat({kQueries, kDescribe, kSetup, kSafe, {0xE9, 0x7D, 0x00, 0x90, 0x24, 0x00}, kSafe});
    const Bytes sent = board.takeReceived(expected.size());
    QCOMPARE(hex(sent), hex(expected));

    // Used from another thread than open()'s: refused, not undefined.
    QVERIFY(backend->open().ok());
    Status other = Error{"not run"};
    std::thread([&] { other = backend->write(10.0); }).join();
    QVERIFY(!other.ok());
    QVERIFY2(QString::fromStdString(other.message()).contains("another thread"),
             other.message().c_str());
    backend->close();
  }
};

QTEST_GUILESS_MAIN(TestFirmataBackend)
#include "test_firmata_backend.moc"
