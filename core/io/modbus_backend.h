#pragma once

#include <QModbusDataUnit>
#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "io/backend.h"
#include "io/rig_profile.h"

class QModbusClient;
class QModbusReply;

namespace airmotor {

/// Where a Modbus server is: TCP (host, port) or RTU (serial port, baud rate), and its unit.
struct ModbusEndpoint {
  enum class Transport { Tcp, Rtu };
  Transport transport = Transport::Tcp;
  std::string host = "127.0.0.1";  ///< TCP
  int port = 502;                  ///< TCP
  std::string device;              ///< RTU: "/dev/ttyUSB0"
  int baud = 19200;                ///< RTU, 8N1
  int unit = 1;                    ///< the server's unit (slave) id
};

/// A rig behind a Modbus TCP or RTU server (QtSerialBus's QModbusClient), mapped by the rig
/// profile's "modbus" section (DESIGN.md section 7): the speed is read from one register (raw A/D
/// count -> engineering units through profile.outputScaling), the signed command goes to one
/// holding register (signed counts when that register is signed; else its magnitude, with the
/// four H-bridge valve coils set from profile.bridge).
///
/// Every call blocks the calling thread, which needs no event loop of its own: each request runs
/// a local QEventLoop until the reply, the profile's timeout (then up to `retries` more attempts)
/// or a lost connection. The QModbusClient lives in the thread that opened the backend; a call
/// from another thread reconnects from that thread.
class ModbusBackend : public Backend {
 public:
  ModbusBackend(std::string uri, ModbusEndpoint endpoint, RigProfile profile);
  ~ModbusBackend() override;

  std::string uri() const override { return uri_; }
  Status open() override;
  void close() override;
  bool isOpen() const override;
  Result<double> read() override;
  Status write(double u) override;
  Status safe() override;
  BackendStats stats() const override { return stats_; }

  const ModbusEndpoint& endpoint() const { return endpoint_; }
  const RigProfile& profile() const { return profile_; }

 private:
  Status connectClient();
  Status ensureThread();
  /// Sends one request (read when `write` is false) with the profile's timeout and retries;
  /// on success a read's values are in `unit`.
  Status transact(QModbusDataUnit& unit, bool write, const std::string& what);
  Status writeCommand(double u);
  Status writeBridge(const std::array<int, 4>& valves);
  /// The safe command and, for an unsigned command register, the stop valves.
  Status writeSafe();
  std::string fail(const std::string& message) const;

  std::string uri_;
  ModbusEndpoint endpoint_;
  RigProfile profile_;
  QModbusClient* client_ = nullptr;
  bool open_ = false;
  std::optional<std::array<int, 4>> lastBridge_;
  BackendStats stats_;
};

/// "input register 0", "holding register 3", "coil 0".
std::string modbusRegisterName(const ModbusRegister& reg);
/// Qt's register type for a profile's table (the backend's requests and the virtual rig's map).
QModbusDataUnit::RegisterType modbusTable(ModbusRegister::Table table);
/// "illegal data address" for exception code 2, and so on; "unknown exception" otherwise.
std::string modbusExceptionName(int code);

}  // namespace airmotor
