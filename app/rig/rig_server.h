#pragma once

#include <QElapsedTimer>
#include <QModbusTcpServer>
#include <QTimer>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "common/result.h"
#include "io/rig_profile.h"
#include "plant/plant.h"

namespace airmotor::rig {

/// The virtual rig's Modbus TCP endpoint (DESIGN.md section 7): serves a plant (the built-in
/// simulator) in real time with the register map of a Modbus rig profile. The speed register
/// holds the measurement as the profile's A/D count (the simulator's own code when the profile's
/// A/D is the simulator's), the command register the command the plant gets (signed counts when
/// it is signed; else its magnitude, the direction from the bridge coils). The plant steps in
/// fine steps of about 1 ms on the Qt event loop (catching up when a tick is late); without a
/// command write for the profile's watchdog_ms the command goes to the safe value.
/// A Modbus TCP server that says every write request it serves, whether or not the values
/// change: QModbusServer's dataWritten is emitted only for a change, so a host holding a constant
/// command would look silent to a watchdog fed by it (found by the libmodbus client, issue 26).
class WriteNotingTcpServer : public QModbusTcpServer {
 public:
  std::function<void(QModbusDataUnit::RegisterType table, int address, int size)> written;

 protected:
  bool writeData(const QModbusDataUnit& unit) override {
    const bool ok = QModbusTcpServer::writeData(unit);
    if (ok && written) written(unit.registerType(), unit.startAddress(), int(unit.valueCount()));
    return ok;
  }
};

class ModbusRigServer {
 public:
  /// Listens on host:port (port 0: a free one) and starts the clock.
  static Result<std::unique_ptr<ModbusRigServer>> start(const RigProfile& profile,
                                                        std::unique_ptr<Plant> plant,
                                                        const std::string& host, int port);
  ~ModbusRigServer();

  std::string host() const { return host_; }
  int port() const { return port_; }
  /// Simulator (fine) steps so far, and how often the watchdog made the rig safe.
  std::int64_t steps() const { return steps_; }
  std::int64_t watchdogTrips() const { return watchdogTrips_; }
  /// The latest a simulator step came after its due time while a host drove the rig, ms (the
  /// event loop's delay).
  double maxLatenessMs() const { return maxLatenessMs_; }

 private:
  ModbusRigServer(const RigProfile& profile, std::unique_ptr<Plant> plant);
  void tick();
  double commandNow() const;
  void publishSpeed();

  RigProfile profile_;
  std::unique_ptr<Plant> plant_;
  WriteNotingTcpServer server_;
  QTimer timer_;
  QElapsedTimer clock_;
  std::string host_;
  int port_ = 0;
  int fineSteps_ = 1;       ///< simulator steps per sample time
  std::int64_t steps_ = 0;  ///< simulator (fine) steps so far
  std::int64_t watchdogTrips_ = 0;
  double maxLatenessMs_ = 0.0;
  qint64 lastCommandMs_ = 0;
  bool safeByWatchdog_ = true;
  bool internalWrite_ = false;
  double speedLsb_ = 0.0;  ///< the simulator's A/D step, rev/min (0: use the profile's scaling)
};

}  // namespace airmotor::rig
