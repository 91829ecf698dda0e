#include "io/modbus_backend.h"

#include "common/numbers.h"

#include <QEventLoop>
#include <QModbusDataUnit>
#include <QModbusReply>
#include <QModbusRtuSerialClient>
#include <QModbusTcpClient>
#include <QSerialPort>
#include <QThread>
#include <QTimer>
#include <QVariant>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <utility>

namespace airmotor {

namespace {

/// "TCP socket error (Connection refused)." -> "connection refused".
std::string deviceMessage(const QString& text) {
  QString s = text.trimmed();
  const qsizetype open = s.indexOf(QLatin1Char('(')), close = s.lastIndexOf(QLatin1Char(')'));
  if (open >= 0 && close > open + 1) s = s.mid(open + 1, close - open - 1);
  while (s.endsWith(QLatin1Char('.')))
    s.chop(1);
  if (s.isEmpty()) return "unknown error";
  if (s.size() > 1 && s[0].isUpper() && !s[1].isUpper()) s[0] = s[0].toLower();
  return s.toStdString();
}

}  // namespace

QModbusDataUnit::RegisterType modbusTable(ModbusRegister::Table table) {
  switch (table) {
    case ModbusRegister::Table::Input:
      return QModbusDataUnit::InputRegisters;
    case ModbusRegister::Table::Holding:
      return QModbusDataUnit::HoldingRegisters;
    case ModbusRegister::Table::Coils:
      return QModbusDataUnit::Coils;
  }
  return QModbusDataUnit::Invalid;
}

std::string modbusRegisterName(const ModbusRegister& reg) {
  const char* table = reg.table == ModbusRegister::Table::Input     ? "input register "
                      : reg.table == ModbusRegister::Table::Holding ? "holding register "
                                                                    : "coil ";
  return table + std::to_string(reg.address);
}

std::string modbusExceptionName(int code) {
  switch (code) {
    case 1:
      return "illegal function";
    case 2:
      return "illegal data address";
    case 3:
      return "illegal data value";
    case 4:
      return "server device failure";
    case 5:
      return "acknowledge";
    case 6:
      return "server device busy";
    case 8:
      return "memory parity error";
    case 10:
      return "gateway path unavailable";
    case 11:
      return "gateway target device failed to respond";
    default:
      return "unknown exception";
  }
}

ModbusBackend::ModbusBackend(std::string uri, ModbusEndpoint endpoint, RigProfile profile)
    : uri_(std::move(uri)), endpoint_(std::move(endpoint)), profile_(std::move(profile)) {}

ModbusBackend::~ModbusBackend() {
  close();
}

std::string ModbusBackend::fail(const std::string& message) const {
  return uri_ + ": " + message;
}

bool ModbusBackend::isOpen() const {
  return open_ && client_ != nullptr && client_->state() == QModbusDevice::ConnectedState;
}

Status ModbusBackend::open() {
  const ModbusMap& m = profile_.modbus;
  if (m.speed.table == ModbusRegister::Table::Coils)
    return Error{fail("the rig profile's speed must be an input or holding register")};
  if (m.command.table != ModbusRegister::Table::Holding)
    return Error{fail("the rig profile's command must be a holding register")};
  if (m.timeoutMs < 1) return Error{fail("the rig profile's timeout_ms must be positive")};
  if (open_) close();
  if (Status st = connectClient(); !st) return st;
  open_ = true;
  lastBridge_.reset();
  if (Status st = safe(); !st) {
    open_ = false;  // no second safe write: the first has just failed
    close();
    return st;
  }
  return {};
}

Status ModbusBackend::connectClient() {
  if (client_ != nullptr) {
    client_->disconnect();
    if (client_->thread() == QThread::currentThread()) {
      client_->disconnectDevice();  // frees the serial port for the new client
      delete client_;
    } else {
      client_->deleteLater();
    }
    client_ = nullptr;
  }
  if (endpoint_.transport == ModbusEndpoint::Transport::Tcp) {
    auto* tcp = new QModbusTcpClient();
    tcp->setConnectionParameter(QModbusDevice::NetworkAddressParameter,
                                QString::fromStdString(endpoint_.host));
    tcp->setConnectionParameter(QModbusDevice::NetworkPortParameter, endpoint_.port);
    client_ = tcp;
  } else {
    auto* rtu = new QModbusRtuSerialClient();
    rtu->setConnectionParameter(QModbusDevice::SerialPortNameParameter,
                                QString::fromStdString(endpoint_.device));
    rtu->setConnectionParameter(QModbusDevice::SerialBaudRateParameter, endpoint_.baud);
    rtu->setConnectionParameter(QModbusDevice::SerialDataBitsParameter, QSerialPort::Data8);
    rtu->setConnectionParameter(QModbusDevice::SerialParityParameter, QSerialPort::NoParity);
    rtu->setConnectionParameter(QModbusDevice::SerialStopBitsParameter, QSerialPort::OneStop);
    client_ = rtu;
  }
  // Retries are ours, so that each one is counted.
  client_->setTimeout(std::max(10, profile_.modbus.timeoutMs));
  client_->setNumberOfRetries(0);

  if (!client_->connectDevice()) return Error{fail(deviceMessage(client_->errorString()))};
  if (client_->state() != QModbusDevice::ConnectedState) {
    const int waitMs = std::max(1000, profile_.modbus.timeoutMs * (1 + profile_.modbus.retries));
    QEventLoop loop;
    QTimer timer;
    timer.setSingleShot(true);
    QObject::connect(&timer, &QTimer::timeout, &loop, &QEventLoop::quit);
    QObject::connect(client_, &QModbusDevice::stateChanged, &loop, [&loop](QModbusDevice::State s) {
      if (s == QModbusDevice::ConnectedState || s == QModbusDevice::UnconnectedState) loop.quit();
    });
    QObject::connect(client_, &QModbusDevice::errorOccurred, &loop,
                     [&loop](QModbusDevice::Error e) {
                       if (e != QModbusDevice::NoError) loop.quit();
                     });
    timer.start(waitMs);
    loop.exec();
    if (client_->state() != QModbusDevice::ConnectedState) {
      const std::string why = client_->error() != QModbusDevice::NoError
                                  ? deviceMessage(client_->errorString())
                                  : "no connection within " + std::to_string(waitMs) + " ms";
      client_->disconnectDevice();
      return Error{fail(why)};
    }
  }
  return {};
}

Status ModbusBackend::ensureThread() {
  if (!open_ || client_ == nullptr) return Error{fail("not open")};
  if (client_->thread() == QThread::currentThread()) return {};
  // The client belongs to the thread that opened it; talk to the server from this one.
  lastBridge_.reset();
  return connectClient();
}

void ModbusBackend::close() {
  if (client_ == nullptr) {
    open_ = false;
    return;
  }
  if (open_) (void)safe();
  open_ = false;
  client_->disconnect();
  if (client_->thread() == QThread::currentThread()) {
    client_->disconnectDevice();
    delete client_;
  } else {
    client_->deleteLater();
  }
  client_ = nullptr;
}

Status ModbusBackend::transact(QModbusDataUnit& unit, bool write, const std::string& what) {
  if (Status st = ensureThread(); !st) return st;
  const int attempts = 1 + std::max(0, profile_.modbus.retries);
  const int timeoutMs = profile_.modbus.timeoutMs;
  for (int attempt = 0; attempt < attempts; ++attempt) {
    if (attempt > 0) ++stats_.retries;
    if (client_->state() != QModbusDevice::ConnectedState)
      return Error{fail("the connection was closed (" + what + ")")};
    const auto start = std::chrono::steady_clock::now();
    QModbusReply* reply = write ? client_->sendWriteRequest(unit, endpoint_.unit)
                                : client_->sendReadRequest(unit, endpoint_.unit);
    if (reply == nullptr)
      return Error{fail(deviceMessage(client_->errorString()) + " (" + what + ")")};
    bool lost = false;
    if (!reply->isFinished()) {
      QEventLoop loop;
      QTimer guard;  // the client's own timer ends the request at timeoutMs; this is a backstop
      guard.setSingleShot(true);
      QObject::connect(&guard, &QTimer::timeout, &loop, &QEventLoop::quit);
      QObject::connect(reply, &QModbusReply::finished, &loop, &QEventLoop::quit);
      QObject::connect(client_, &QModbusDevice::stateChanged, &loop,
                       [&loop, &lost](QModbusDevice::State s) {
                         if (s == QModbusDevice::UnconnectedState) {
                           lost = true;
                           loop.quit();
                         }
                       });
      guard.start(timeoutMs + 100);
      loop.exec();
    }
    const double latency =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const bool finished = reply->isFinished();
    const QModbusDevice::Error error = reply->error();
    const QModbusResponse raw = reply->rawResult();
    const QModbusDataUnit result = reply->result();
    const QString errorText = reply->errorString();
    reply->disconnect();
    // An unfinished request is still in the client's queue, and deleting its reply there is not
    // safe: Qt 6.4's RTU client dereferences the queued reply when a late or garbled response
    // arrives (a crash seen under load). Such a reply goes with its client (it is its child).
    if (finished) reply->deleteLater();

    if (finished && error == QModbusDevice::NoError) {
      if (!write && result.valueCount() != unit.valueCount()) {
        ++stats_.malformed;
        return Error{fail("malformed reply for " + what + ": " +
                          std::to_string(result.valueCount()) + " values instead of " +
                          std::to_string(unit.valueCount()))};
      }
      if (!write) unit = result;
      stats_.lastLatency = latency;
      stats_.maxLatency = std::max(stats_.maxLatency, latency);
      return {};
    }
    if (lost || error == QModbusDevice::ConnectionError ||
        client_->state() != QModbusDevice::ConnectedState)
      return Error{fail("the connection was closed (" + what + ")")};
    if (!finished) {  // the backstop ended the wait: a new client takes the next attempt
      ++stats_.timeouts;
      if (Status st = connectClient(); !st) return st;
      continue;
    }
    if (error == QModbusDevice::TimeoutError) {
      ++stats_.timeouts;
      continue;
    }
    // An exception reply: its one data byte is the exception code. Read from data(), not with
    // QModbusPdu::isException()/exceptionCode(): Qt keeps the reply's function code with the
    // exception bit set (0x80 | fc) in its FunctionCode enum, and loading that enum value is
    // undefined behaviour that UBSan stops on.
    if (error == QModbusDevice::ProtocolError && raw.data().size() == 1) {
      const int code = static_cast<unsigned char>(raw.data().at(0));
      return Error{fail("the server answered with exception " + std::to_string(code) + " (" +
                        modbusExceptionName(code) + ") for " + what)};
    }
    ++stats_.malformed;
    return Error{fail("malformed reply for " + what + " (" + deviceMessage(errorText) + ")")};
  }
  return Error{fail("no reply within " + std::to_string(timeoutMs) + " ms (" +
                    std::to_string(attempts) + (attempts == 1 ? " attempt)" : " attempts)"))};
}

Result<double> ModbusBackend::read() {
  const ModbusRegister& reg = profile_.modbus.speed;
  QModbusDataUnit unit(modbusTable(reg.table), reg.address, 1);
  if (Status st = transact(unit, false, modbusRegisterName(reg)); !st) return Error{st.message()};
  ++stats_.reads;
  const quint16 word = unit.value(0);
  const double raw = reg.isSigned ? double(static_cast<std::int16_t>(word)) : double(word);
  const LinearScaling& s = profile_.outputScaling;
  const double lo = std::min(s.raw[0], s.raw[1]), hi = std::max(s.raw[0], s.raw[1]);
  if (raw < lo || raw > hi) {
    ++stats_.outOfRange;
    return Error{fail("raw value " + messageNumber(raw) + " of " + modbusRegisterName(reg) +
                      " is outside the rig profile's range " + messageNumber(lo) + ".." +
                      messageNumber(hi))};
  }
  return s.rawToUnits(raw);
}

Status ModbusBackend::writeCommand(double u) {
  const ModbusRegister& reg = profile_.modbus.command;
  const LinearScaling& s = profile_.inputScaling;
  const bool signedScale = std::min(s.units[0], s.units[1]) < 0.0;
  double raw = 0.0;
  if (reg.isSigned && signedScale)
    raw = s.unitsToRaw(u);
  else if (reg.isSigned)
    raw = std::copysign(s.unitsToRaw(std::abs(u)), u);
  else
    raw = s.unitsToRaw(std::abs(u));
  if (!std::isfinite(raw)) return Error{fail("cannot write the command " + std::to_string(u))};
  raw = std::round(raw);
  const double lo = std::min(s.raw[0], s.raw[1]), hi = std::max(s.raw[0], s.raw[1]);
  if (reg.isSigned && signedScale)
    raw = std::clamp(raw, lo, hi);
  else if (reg.isSigned)
    raw = std::clamp(raw, -hi, hi);
  else
    raw = std::clamp(raw, std::max(0.0, lo), hi);
  raw = reg.isSigned ? std::clamp(raw, -32768.0, 32767.0) : std::clamp(raw, 0.0, 65535.0);
  const quint16 word = reg.isSigned ? static_cast<quint16>(static_cast<std::int16_t>(raw))
                                    : static_cast<quint16>(raw);
  QModbusDataUnit unit(modbusTable(reg.table), reg.address, QList<quint16>{word});
  if (Status st = transact(unit, true, modbusRegisterName(reg)); !st) return st;
  ++stats_.writes;
  return {};
}

Status ModbusBackend::writeBridge(const std::array<int, 4>& valves) {
  if (lastBridge_ && *lastBridge_ == valves) return {};
  ModbusRegister reg = profile_.modbus.valves;
  QList<quint16> values;
  for (int v : valves)
    values.append(v != 0 ? 1 : 0);
  QModbusDataUnit unit(QModbusDataUnit::Coils, reg.address, values);
  reg.table = ModbusRegister::Table::Coils;
  if (Status st =
          transact(unit, true,
                   "coils " + std::to_string(reg.address) + ".." + std::to_string(reg.address + 3));
      !st) {
    lastBridge_.reset();
    return st;
  }
  ++stats_.writes;
  lastBridge_ = valves;
  return {};
}

Status ModbusBackend::write(double u) {
  if (!std::isfinite(u)) return Error{fail("the command is not a number")};
  if (Status st = writeCommand(u); !st) return st;
  if (profile_.modbus.command.isSigned) return {};
  const BridgeMap& b = profile_.bridge;
  return writeBridge(u > 0.0 ? b.forward : u < 0.0 ? b.reverse : b.stop);
}

Status ModbusBackend::writeSafe() {
  Status command = writeCommand(profile_.safeInput);
  if (profile_.modbus.command.isSigned) return command;
  lastBridge_.reset();  // always written
  Status bridge = writeBridge(profile_.bridge.stop);
  return !command ? command : bridge;
}

Status ModbusBackend::safe() {
  try {
    Status st = writeSafe();
    const bool connected = client_ != nullptr && client_->state() == QModbusDevice::ConnectedState;
    if (st || !open_ || connected) return st;
    // The connection is gone but the device may be alive and driven (a dropped TCP connection,
    // a restarted gateway): connect once more for the safe value. A device that merely stopped
    // answering keeps its connection and gets no second try here (it would time out again).
    if (Status again = connectClient(); !again)
      return Error{st.message() +
                   "; connecting again for the safe value failed: " + again.message()};
    ++stats_.reconnects;
    lastBridge_.reset();
    if (Status written = writeSafe(); !written)
      return Error{st.message() +
                   "; connected again, but the safe value failed: " + written.message()};
    return {};
  } catch (const std::exception& e) {
    return Error{fail(std::string("cannot make the rig safe: ") + e.what())};
  } catch (...) {
    return Error{fail("cannot make the rig safe")};
  }
}

}  // namespace airmotor
