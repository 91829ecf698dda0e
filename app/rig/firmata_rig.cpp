#include "rig/firmata_rig.h"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "plant/air_motor.h"

namespace airmotor::rig {

namespace {

namespace fm = airmotor::firmata;

constexpr int kFirstAnalogPin = 14;
constexpr int kAnalogChannels = 6;
constexpr int kAnalogBits = 12;
constexpr int kServoBits = 14;
constexpr std::array<int, 6> kUnoPwmPins{3, 5, 6, 9, 10, 11};
constexpr const char* kFirmwareName = "StandardFirmata.ino";

bool isAnalogPin(int pin) {
  return pin >= kFirstAnalogPin && pin < kFirstAnalogPin + kAnalogChannels;
}

int bitsFor(int value) {
  int bits = 0;
  while (bits < 31 && (1LL << bits) - 1 < value)
    ++bits;
  return bits;
}

/// The rig steps its simulator in fine steps of about 1 ms (ts / this many), so that its speed
/// moves on between the host's samples as a real motor's does. Stepped once per ts, the speed
/// would jump at the rig's own sample instants, and a host sampling at the same ts but another
/// phase would read it one sample late or not by chance, whenever the two clocks' phases came
/// within their jitter (tests/cli/test_cli_rig_equivalence.cpp). The simulator integrates in
/// 1 ms steps either way, its supply fluctuation is exact for any step and its sensor noise is
/// drawn per measurement with the same variance, so a fine-stepped run is the same experiment
/// (a sim run at 1 ms, the input held 55 steps, lies as far from one at 55 ms as two seeds do).
int fineStepsPerSample(double ts) {
  return std::max(1, int(std::lround(ts / 1e-3)));
}

/// Whether one raw step of the scaling is `lsb` engineering units (to 1e-9 of it).
bool sameLsb(const LinearScaling& s, double lsb) {
  const double step = std::abs((s.units[1] - s.units[0]) / (s.raw[1] - s.raw[0]));
  return std::isfinite(step) && std::abs(step - lsb) <= 1e-9 * lsb;
}

}  // namespace

FirmataRigServer::FirmataRigServer(const RigProfile& profile, std::unique_ptr<Plant> plant)
    : profile_(profile), plant_(std::move(plant)) {}

FirmataRigServer::~FirmataRigServer() {
  timer_.stop();
  notifier_.reset();
  if (master_ >= 0) ::close(master_);
  if (slave_ >= 0) ::close(slave_);
}

Result<std::unique_ptr<FirmataRigServer>> FirmataRigServer::start(const RigProfile& profile,
                                                                  std::unique_ptr<Plant> plant) {
  if (profile.kind != RigProfile::Kind::Firmata)
    return Error{"rig profile '" + profile.name + "' is not a Firmata profile"};
  if (std::string e = profile.validate(); !e.empty())
    return Error{"rig profile '" + profile.name + "': " + e};
  const FirmataMap& m = profile.firmata;
  if (m.speedChannel < 0 || m.speedChannel >= kAnalogChannels)
    return Error{"rig profile '" + profile.name + "': speed channel A" +
                 std::to_string(m.speedChannel) + ": the virtual board has A0..A5"};
  const auto digitalPin = [](int pin) { return pin >= 2 && pin < kPins; };
  if (!digitalPin(m.pcvPin))
    return Error{"rig profile '" + profile.name + "': PCV pin " + std::to_string(m.pcvPin) +
                 ": the virtual board's pins are 2..19"};
  for (int pin : m.valvePins)
    if (!digitalPin(pin))
      return Error{"rig profile '" + profile.name + "': valve pin " + std::to_string(pin) +
                   ": the virtual board's pins are 2..19"};
  if (m.pwmMax < 1) return Error{"rig profile '" + profile.name + "': pwm_max must be positive"};
  const int fineSteps = fineStepsPerSample(profile.ts);
  if (Status st = plant->setTs(profile.ts / fineSteps); !st) return Error{st.message()};

  std::unique_ptr<FirmataRigServer> rig(new FirmataRigServer(profile, std::move(plant)));
  rig->fineSteps_ = fineSteps;
  // The simulator's A/D code passes through exactly when the profile's A/D is the simulator's
  // (the virtual profiles); a profile with another A/D (an Uno's 10 bits, a module's mV)
  // converts the measured speed through its own scaling, as that converter would.
  if (auto* motor = dynamic_cast<AirMotor*>(rig->plant_.get());
      motor != nullptr && sameLsb(profile.outputScaling, motor->speedLsb()))
    rig->speedLsb_ = motor->speedLsb();
  rig->pwmBits_ = std::max(12, bitsFor(m.pwmMax));

  rig->master_ = ::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (rig->master_ < 0 || ::grantpt(rig->master_) != 0 || ::unlockpt(rig->master_) != 0)
    return Error{std::string("cannot make a pseudo-terminal: ") + std::strerror(errno)};
  char name[128];
  if (::ptsname_r(rig->master_, name, sizeof name) != 0)
    return Error{std::string("cannot name the pseudo-terminal: ") + std::strerror(errno)};
  rig->path_ = name;
  // Held open by the rig: the terminal lives on while no host has it open, and the master never
  // sees a hang-up when a host closes it.
  rig->slave_ = ::open(name, O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (rig->slave_ < 0) return Error{"cannot open " + rig->path_ + ": " + std::strerror(errno)};
  termios tio{};
  if (::tcgetattr(rig->slave_, &tio) != 0)
    return Error{"cannot configure " + rig->path_ + ": " + std::strerror(errno)};
  ::cfmakeraw(&tio);
  ::cfsetispeed(&tio, B57600);
  ::cfsetospeed(&tio, B57600);
  if (::tcsetattr(rig->slave_, TCSANOW, &tio) != 0)
    return Error{"cannot configure " + rig->path_ + ": " + std::strerror(errno)};

  FirmataRigServer* self = rig.get();
  self->resetBoard();
  self->notifier_ = std::make_unique<QSocketNotifier>(self->master_, QSocketNotifier::Read);
  QObject::connect(self->notifier_.get(), &QSocketNotifier::activated, self->notifier_.get(),
                   [self] { self->onReadable(); });
  self->clock_.start();
  self->timer_.setTimerType(Qt::PreciseTimer);
  // A fifth of the interval a host asks for (min(ts, 10 ms)); a shorter one speeds it up.
  self->timer_.setInterval(
      std::max(1, int(std::lround(std::min(profile.ts * 1000.0, 10.0) / 5.0))));
  QObject::connect(&self->timer_, &QTimer::timeout, &self->timer_, [self] { self->tick(); });
  self->timer_.start();
  return rig;
}

void FirmataRigServer::resetBoard() {
  for (int pin = 0; pin < kPins; ++pin)
    modes_[std::size_t(pin)] = int(isAnalogPin(pin) ? PinMode::Analog
                                   : pin >= 2       ? PinMode::Output
                                                    : PinMode::Input);
  pwm_.fill(0);
  ports_.fill(0);
  reportMask_ = 0;
  samplingMs_ = kDefaultSamplingMs;
}

void FirmataRigServer::send(const FirmataBytes& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(master_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += std::size_t(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    return;  // full (no host reading): dropped, as a board's bytes on an unread line
  }
}

void FirmataRigServer::onReadable() {
  std::uint8_t buf[512];
  for (;;) {
    const ssize_t n = ::read(master_, buf, sizeof buf);
    if (n > 0) {
      for (const HostCommand& c : decoder_.feed(std::span<const std::uint8_t>(buf, std::size_t(n))))
        handle(c);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    return;  // EAGAIN: all read
  }
}

void FirmataRigServer::commandWritten() {
  lastCommandMs_ = clock_.elapsed();
  safeByWatchdog_ = false;
}

void FirmataRigServer::handle(const HostCommand& command) {
  const FirmataMap& m = profile_.firmata;
  if (std::holds_alternative<host::VersionQuery>(command)) {
    // A host starts with this: what the terminal still holds from before it is stale.
    ::tcflush(slave_, TCIFLUSH);
    send({fm::kReportVersion, 0x02, 0x05});
  } else if (std::holds_alternative<host::FirmwareQuery>(command)) {
    send(firmwareReport());
  } else if (std::holds_alternative<host::CapabilityQuery>(command)) {
    send(capabilityResponse());
  } else if (std::holds_alternative<host::AnalogMappingQuery>(command)) {
    send(analogMappingResponse());
  } else if (std::holds_alternative<host::SystemReset>(command)) {
    resetBoard();
    commandWritten();  // the PWM and the valves are at rest now
  } else if (const auto* q = std::get_if<host::PinStateQuery>(&command)) {
    send(pinStateResponse(q->pin));
  } else if (const auto* s = std::get_if<host::SetPinMode>(&command)) {
    if (s->pin < 2 || s->pin >= kPins) return;  // 0 and 1 are RX/TX
    const std::size_t pin = std::size_t(s->pin);
    const bool wasPwm = modes_[pin] == int(PinMode::Pwm);
    modes_[pin] = s->mode;
    if (wasPwm || s->mode == int(PinMode::Pwm)) pwm_[pin] = 0;
    if (isAnalogPin(s->pin)) {
      // Setting an analog pin's mode turns its report on (ANALOG) or off, as StandardFirmata.
      const int channel = s->pin - kFirstAnalogPin;
      if (s->mode == int(PinMode::Analog)) {
        reportMask_ = std::uint16_t(reportMask_ | (1u << channel));
        reportSpeed(channel);
      } else {
        reportMask_ = std::uint16_t(reportMask_ & ~(1u << channel));
      }
    }
  } else if (const auto* r = std::get_if<host::ReportAnalog>(&command)) {
    if (r->channel >= kAnalogChannels) return;
    if (r->enable) {
      reportMask_ = std::uint16_t(reportMask_ | (1u << r->channel));
      reportSpeed(r->channel);  // StandardFirmata sends the value at once
    } else {
      reportMask_ = std::uint16_t(reportMask_ & ~(1u << r->channel));
    }
  } else if (const auto* a = std::get_if<host::AnalogWrite>(&command)) {
    if (a->pin < 0 || a->pin >= kPins) return;
    const std::size_t pin = std::size_t(a->pin);
    if (modes_[pin] != int(PinMode::Pwm)) return;  // analogWrite only drives PWM pins
    pwm_[pin] = std::min(a->value, (1 << pwmBits_) - 1);
    if (a->pin == m.pcvPin) commandWritten();
  } else if (const auto* d = std::get_if<host::DigitalPortWrite>(&command)) {
    if (d->port < 0 || d->port >= int(ports_.size())) return;
    ports_[std::size_t(d->port)] = d->mask;
    for (int pin : m.valvePins)
      if (pin / 8 == d->port) {
        commandWritten();
        break;
      }
  } else if (const auto* p = std::get_if<host::SetDigitalPin>(&command)) {
    if (p->pin < 0 || p->pin >= kPins) return;
    int& port = ports_[std::size_t(p->pin / 8)];
    port = p->high ? (port | (1 << (p->pin % 8))) : (port & ~(1 << (p->pin % 8)));
    if (std::find(m.valvePins.begin(), m.valvePins.end(), p->pin) != m.valvePins.end())
      commandWritten();
  } else if (const auto* i = std::get_if<host::SamplingInterval>(&command)) {
    samplingMs_ = std::max(kMinSamplingMs, i->ms);
    reportSlot_ = clock_.elapsed() / samplingMs_;  // the next report at the next multiple
    // A report at most a fifth of an interval late: tick faster for a short interval.
    timer_.setInterval(std::max(1, std::min(timer_.interval(), samplingMs_ / 5)));
  }
  // ReportDigital: the virtual board has no digital inputs to report.
}

bool FirmataRigServer::pinOutputHigh(int pin) const {
  if (pin < 0 || pin >= kPins || modes_[std::size_t(pin)] != int(PinMode::Output)) return false;
  return (ports_[std::size_t(pin / 8)] >> (pin % 8)) & 1;
}

double FirmataRigServer::command() const {
  const FirmataMap& m = profile_.firmata;
  std::array<int, 4> valves{};
  for (std::size_t i = 0; i < valves.size(); ++i)
    valves[i] = pinOutputHigh(m.valvePins[i]) ? 1 : 0;
  const BridgeMap& b = profile_.bridge;
  if (valves != b.forward && valves != b.reverse) return 0.0;
  const int pwm =
      modes_[std::size_t(m.pcvPin)] == int(PinMode::Pwm) ? pwm_[std::size_t(m.pcvPin)] : 0;
  const double magnitude = std::abs(profile_.inputScaling.rawToUnits(double(pwm)));
  if (!std::isfinite(magnitude)) return 0.0;
  return valves == b.forward ? magnitude : -magnitude;
}

void FirmataRigServer::reportSpeed(int channel) {
  int raw = 0;
  if (channel == profile_.firmata.speedChannel) {
    const double y = plant_->measure();
    double r = speedLsb_ > 0.0 ? std::round(y / speedLsb_)
                               : std::round(profile_.outputScaling.unitsToRaw(y));
    const LinearScaling& s = profile_.outputScaling;
    const double lo = std::min(s.raw[0], s.raw[1]);
    const double hi = std::min(std::max(s.raw[0], s.raw[1]), double((1 << kAnalogBits) - 1));
    if (!std::isfinite(r)) r = lo;
    raw = int(std::clamp(r, lo, hi));
  }
  raw = std::clamp(raw, 0, fm::kMax14Bit);
  send({std::uint8_t(fm::kAnalogMessage | channel), std::uint8_t(raw & 0x7F),
        std::uint8_t((raw >> 7) & 0x7F)});
}

void FirmataRigServer::tick() {
  const qint64 now = clock_.elapsed();
  const FirmataMap& m = profile_.firmata;
  // The watchdog: no PWM or valve write for kWatchdogMs -> PWM 0, the valves at stop.
  if (!safeByWatchdog_ && now - lastCommandMs_ > kWatchdogMs) {
    safeByWatchdog_ = true;
    ++watchdogTrips_;
    pwm_[std::size_t(m.pcvPin)] = 0;
    for (std::size_t i = 0; i < m.valvePins.size(); ++i) {
      const int pin = m.valvePins[i];
      int& port = ports_[std::size_t(pin / 8)];
      port = profile_.bridge.stop[i] != 0 ? (port | (1 << (pin % 8))) : (port & ~(1 << (pin % 8)));
    }
  }
  // Every fine step that has passed is one step (late ticks catch up).
  const auto due =
      static_cast<std::int64_t>(double(now) * fineSteps_ / (profile_.ts * 1000.0) + 1e-9);
  if (due > steps_) {
    const double fineMs = profile_.ts * 1000.0 / fineSteps_;
    // Counted while a host drives the rig (not the start, before the event loop runs).
    if (!safeByWatchdog_)
      maxLatenessMs_ = std::max(maxLatenessMs_, double(now) - double(steps_ + 1) * fineMs);
    const SignalInfo in = plant_->input();
    const double u = std::clamp(safeByWatchdog_ ? profile_.safeInput : command(), in.min, in.max);
    while (steps_ < due) {
      plant_->step(u);
      ++steps_;
    }
  }
  // The analog reports, at the rig clock's multiples of the sampling interval (the speed of the
  // latest fine step: at most a tick old).
  if (const qint64 slot = now / samplingMs_; slot > reportSlot_) {
    reportSlot_ = slot;
    for (int channel = 0; channel < kAnalogChannels; ++channel)
      if (reportMask_ & (1u << channel)) reportSpeed(channel);
  }
}

FirmataBytes FirmataRigServer::firmwareReport() const {
  FirmataBytes out{fm::kStartSysex, fm::kReportFirmware, 0x02, 0x05};
  for (const char* c = kFirmwareName; *c != '\0'; ++c) {
    const auto v = static_cast<unsigned char>(*c);
    out.push_back(std::uint8_t(v & 0x7F));
    out.push_back(std::uint8_t(v >> 7));
  }
  out.push_back(fm::kEndSysex);
  return out;
}

FirmataBytes FirmataRigServer::capabilityResponse() const {
  const FirmataMap& m = profile_.firmata;
  FirmataBytes out{fm::kStartSysex, fm::kCapabilityResponse};
  const auto mode = [&out](PinMode pm, int bits) {
    out.push_back(std::uint8_t(pm));
    out.push_back(std::uint8_t(bits));
  };
  for (int pin = 0; pin < kPins; ++pin) {
    if (pin >= 2) {  // 0 and 1 are RX/TX
      mode(PinMode::Input, 1);
      mode(PinMode::Output, 1);
      if (isAnalogPin(pin)) mode(PinMode::Analog, kAnalogBits);
      const bool pwm = pin == m.pcvPin ||
                       std::find(kUnoPwmPins.begin(), kUnoPwmPins.end(), pin) != kUnoPwmPins.end();
      if (pwm) mode(PinMode::Pwm, pwmBits_);
      // As the genuine StandardFirmata on the Uno answers (issue 26: firmata.js compared both):
      // servo on every pin from 2 on, the analog ones too, and I2C on A4 and A5 (SDA, SCL).
      mode(PinMode::Servo, kServoBits);
      if (pin == kFirstAnalogPin + 4 || pin == kFirstAnalogPin + 5) mode(PinMode::I2c, 1);
      mode(PinMode::Pullup, 1);
    }
    out.push_back(fm::kNoneMarker);
  }
  out.push_back(fm::kEndSysex);
  return out;
}

FirmataBytes FirmataRigServer::analogMappingResponse() const {
  FirmataBytes out{fm::kStartSysex, fm::kAnalogMappingResponse};
  for (int pin = 0; pin < kPins; ++pin)
    out.push_back(isAnalogPin(pin) ? std::uint8_t(pin - kFirstAnalogPin) : fm::kNoneMarker);
  out.push_back(fm::kEndSysex);
  return out;
}

FirmataBytes FirmataRigServer::pinStateResponse(int pin) const {
  FirmataBytes out{fm::kStartSysex, fm::kPinStateResponse, std::uint8_t(pin & 0x7F)};
  if (pin >= 0 && pin < kPins) {
    const std::size_t p = std::size_t(pin);
    out.push_back(std::uint8_t(modes_[p] & 0x7F));
    unsigned state = 0;
    if (modes_[p] == int(PinMode::Pwm))
      state = unsigned(pwm_[p]);
    else if (modes_[p] == int(PinMode::Output) || modes_[p] == int(PinMode::Input))
      state = unsigned((ports_[p / 8] >> (pin % 8)) & 1);
    out.push_back(std::uint8_t(state & 0x7F));
    for (state >>= 7; state != 0; state >>= 7)
      out.push_back(std::uint8_t(state & 0x7F));
  }
  out.push_back(fm::kEndSysex);
  return out;
}

}  // namespace airmotor::rig
