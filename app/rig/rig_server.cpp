#include "rig/rig_server.h"

#include <QModbusDataUnit>
#include <QTcpServer>
#include <algorithm>
#include <cmath>

#include "io/modbus_backend.h"
#include "plant/air_motor.h"

namespace airmotor::rig {

namespace {

std::pair<double, double> rawRange(const LinearScaling& s) {
  return {std::min(s.raw[0], s.raw[1]), std::max(s.raw[0], s.raw[1])};
}

/// Whether one raw step of the scaling is `lsb` engineering units (to 1e-9 of it).
bool sameLsb(const LinearScaling& s, double lsb) {
  const double step = std::abs((s.units[1] - s.units[0]) / (s.raw[1] - s.raw[0]));
  return std::isfinite(step) && std::abs(step - lsb) <= 1e-9 * lsb;
}

}  // namespace

ModbusRigServer::ModbusRigServer(const RigProfile& profile, std::unique_ptr<Plant> plant)
    : profile_(profile), plant_(std::move(plant)) {}

ModbusRigServer::~ModbusRigServer() {
  timer_.stop();
  server_.disconnectDevice();
}

Result<std::unique_ptr<ModbusRigServer>> ModbusRigServer::start(const RigProfile& profile,
                                                                std::unique_ptr<Plant> plant,
                                                                const std::string& host, int port) {
  if (profile.kind != RigProfile::Kind::Modbus)
    return Error{"rig profile '" + profile.name + "' is not a Modbus profile"};
  if (std::string e = profile.validate(); !e.empty())
    return Error{"rig profile '" + profile.name + "': " + e};
  // Fine steps of about 1 ms, as the Firmata endpoint's (rig/firmata_rig.cpp: the speed moves
  // on between the host's samples, whatever the phase of the host's clock).
  const int fineSteps = std::max(1, int(std::lround(profile.ts / 1e-3)));
  if (Status st = plant->setTs(profile.ts / fineSteps); !st) return Error{st.message()};
  std::unique_ptr<ModbusRigServer> rig(new ModbusRigServer(profile, std::move(plant)));
  rig->fineSteps_ = fineSteps;
  // The simulator's A/D code passes through exactly when the profile's A/D is the simulator's
  // (the virtual profiles); a profile with another A/D (an Uno's 10 bits, a module's mV)
  // converts the measured speed through its own scaling, as that converter would.
  if (auto* motor = dynamic_cast<AirMotor*>(rig->plant_.get());
      motor != nullptr && sameLsb(profile.outputScaling, motor->speedLsb()))
    rig->speedLsb_ = motor->speedLsb();

  // One block per table, from address 0 to the highest address the profile uses.
  const ModbusMap& m = profile.modbus;
  int sizes[3] = {0, 0, 0};  // input, holding, coils
  const auto need = [&sizes](const ModbusRegister& r, int count) {
    const int index = r.table == ModbusRegister::Table::Input     ? 0
                      : r.table == ModbusRegister::Table::Holding ? 1
                                                                  : 2;
    sizes[index] = std::max(sizes[index], r.address + count);
  };
  need(m.speed, 1);
  need(m.command, 1);
  ModbusRegister valves = m.valves;
  valves.table = ModbusRegister::Table::Coils;
  need(valves, 4);
  QModbusDataUnitMap map;
  if (sizes[0] > 0)
    map.insert(QModbusDataUnit::InputRegisters,
               QModbusDataUnit(QModbusDataUnit::InputRegisters, 0, quint16(sizes[0])));
  if (sizes[1] > 0)
    map.insert(QModbusDataUnit::HoldingRegisters,
               QModbusDataUnit(QModbusDataUnit::HoldingRegisters, 0, quint16(sizes[1])));
  map.insert(QModbusDataUnit::Coils, QModbusDataUnit(QModbusDataUnit::Coils, 0, quint16(sizes[2])));
  WriteNotingTcpServer& server = rig->server_;
  if (!server.setMap(map))
    return Error{"cannot set the register map: " + server.errorString().toStdString()};
  server.setServerAddress(m.unit);

  // Port 0: take a free port from the system (the server does not report the one it got).
  int listenPort = port;
  if (listenPort == 0) {
    QTcpServer probe;
    if (!probe.listen(QHostAddress(QString::fromStdString(host)), 0))
      return Error{host + ": cannot listen: " + probe.errorString().toStdString()};
    listenPort = probe.serverPort();
  }
  server.setConnectionParameter(QModbusDevice::NetworkAddressParameter,
                                QString::fromStdString(host));
  server.setConnectionParameter(QModbusDevice::NetworkPortParameter, listenPort);
  if (!server.connectDevice() || server.state() != QModbusDevice::ConnectedState)
    return Error{host + ":" + std::to_string(listenPort) +
                 ": cannot listen: " + server.errorString().toStdString()};
  rig->host_ = host;
  rig->port_ = listenPort;

  ModbusRigServer* self = rig.get();
  // Every command write feeds the watchdog, the same value again included.
  server.written = [self](QModbusDataUnit::RegisterType table, int address, int size) {
    const ModbusRegister& c = self->profile_.modbus.command;
    if (self->internalWrite_ || table != modbusTable(c.table)) return;
    if (c.address >= address && c.address < address + size) {
      self->lastCommandMs_ = self->clock_.elapsed();
      self->safeByWatchdog_ = false;
    }
  };
  self->publishSpeed();
  self->clock_.start();
  self->timer_.setTimerType(Qt::PreciseTimer);
  self->timer_.setInterval(
      std::max(1, int(std::lround(std::min(profile.ts * 1000.0, 10.0) / 5.0))));
  QObject::connect(&self->timer_, &QTimer::timeout, &server, [self] { self->tick(); });
  self->timer_.start();
  return rig;
}

double ModbusRigServer::commandNow() const {
  const ModbusRegister& c = profile_.modbus.command;
  quint16 word = 0;
  if (!server_.data(modbusTable(c.table), quint16(c.address), &word)) return profile_.safeInput;
  const LinearScaling& s = profile_.inputScaling;
  const bool signedScale = std::min(s.units[0], s.units[1]) < 0.0;
  if (c.isSigned) {
    const double raw = static_cast<std::int16_t>(word);
    return signedScale ? s.rawToUnits(raw) : std::copysign(s.rawToUnits(std::abs(raw)), raw);
  }
  const double magnitude = s.rawToUnits(double(word));
  std::array<int, 4> valves{};
  for (int i = 0; i < 4; ++i) {
    quint16 v = 0;
    (void)server_.data(QModbusDataUnit::Coils, quint16(profile_.modbus.valves.address + i), &v);
    valves[std::size_t(i)] = v != 0 ? 1 : 0;
  }
  if (valves == profile_.bridge.forward) return std::abs(magnitude);
  if (valves == profile_.bridge.reverse) return -std::abs(magnitude);
  return 0.0;
}

void ModbusRigServer::publishSpeed() {
  const ModbusRegister& r = profile_.modbus.speed;
  const double y = plant_->measure();
  double raw = speedLsb_ > 0.0 ? std::round(y / speedLsb_)
                               : std::round(profile_.outputScaling.unitsToRaw(y));
  const auto [lo, hi] = rawRange(profile_.outputScaling);
  raw = std::clamp(raw, lo, hi);
  const quint16 word =
      r.isSigned ? static_cast<quint16>(static_cast<std::int16_t>(raw)) : static_cast<quint16>(raw);
  internalWrite_ = true;
  server_.setData(modbusTable(r.table), quint16(r.address), word);
  internalWrite_ = false;
}

void ModbusRigServer::tick() {
  const qint64 now = clock_.elapsed();
  // The watchdog: no command for watchdog_ms -> the command register goes to the safe value.
  if (!safeByWatchdog_ && now - lastCommandMs_ > profile_.modbus.watchdogMs) {
    safeByWatchdog_ = true;
    ++watchdogTrips_;
    const ModbusRegister& c = profile_.modbus.command;
    const double raw = std::round(profile_.inputScaling.unitsToRaw(profile_.safeInput));
    internalWrite_ = true;
    server_.setData(modbusTable(c.table), quint16(c.address),
                    static_cast<quint16>(static_cast<std::int16_t>(raw)));
    for (int i = 0; i < 4; ++i)
      server_.setData(QModbusDataUnit::Coils, quint16(profile_.modbus.valves.address + i),
                      quint16(profile_.bridge.stop[std::size_t(i)] != 0 ? 1 : 0));
    internalWrite_ = false;
  }
  // Every fine step that has passed is one step (late ticks catch up).
  const auto due =
      static_cast<std::int64_t>(double(now) * fineSteps_ / (profile_.ts * 1000.0) + 1e-9);
  if (due <= steps_) return;
  const double fineMs = profile_.ts * 1000.0 / fineSteps_;
  // Counted while a host drives the rig (not the start, before the event loop runs).
  if (!safeByWatchdog_)
    maxLatenessMs_ = std::max(maxLatenessMs_, double(now) - double(steps_ + 1) * fineMs);
  const double u = safeByWatchdog_ ? profile_.safeInput : commandNow();
  const SignalInfo in = plant_->input();
  while (steps_ < due) {
    plant_->step(std::clamp(u, in.min, in.max));
    ++steps_;
  }
  publishSpeed();
}

}  // namespace airmotor::rig
