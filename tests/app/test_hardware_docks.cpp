// The Acquisition and Control docks on hardware, connected through the Hardware... choice: the
// virtual rig (airmotor-rig) over Modbus TCP on loopback at a free port and as a Firmata board on
// a pseudo-terminal, and an independent Modbus RTU server (pymodbus, tests/io/
// modbus_peer_server.py) on one end of a socat pseudo-terminal pair.
#include <QCheckBox>
#include <QJsonArray>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include "docks/acquisition_dock.h"
#include "docks/control_dock.h"
#include "docks/hardware_panel.h"
#include "emulated_uno.h"
#include "excitation/excitation_designer.h"
#include "io/csv.h"
#include "rig_process.h"
#include "rtu_peer.h"
#include "test_skip.h"

using namespace airmotor;

namespace {

/// airmotor-rig serving Modbus TCP on a free loopback port (tests/rig_process.h).
struct Rig : airmotor::test::RigProcess {
  QString uri;
  QString start() {
    const QString why = RigProcess::start(QStringLiteral(AIRMOTOR_RIG));
    uri = modbusUri;
    return why;
  }
};

/// airmotor-rig serving only its Firmata board (firmata:///dev/pts/N).
struct FirmataRig : airmotor::test::RigProcess {
  QString start() { return RigProcess::start(QStringLiteral(AIRMOTOR_RIG), {"--firmata-pty"}); }
};

using airmotor::test::RtuPeer;  // tests/rtu_peer.h

/// The study's PRBS of the low region in the dock's excitation.
void studyPrbs(AcquisitionDock& dock) {
  ExcitationSpec s = dock.excitationDesigner()->spec();
  s.kind = SignalKind::Prbs;
  s.min = -850.0;
  s.max = -650.0;
  dock.excitationDesigner()->setSpec(s);
}

// Waits (event loop running) until the panel leaves "connecting", at most 30 s.
HardwarePanel::State settle(HardwarePanel* panel) {
  // Its result is the state returned: Connecting after 30 s is the caller's failure.
  (void)QTest::qWaitFor([panel] { return panel->state() != HardwarePanel::State::Connecting; },
                        30000);
  return panel->state();
}

// The Acquisition dock on the hardware plant at `uri`, recording into `folder`: connects and
// returns the state it settles in.
HardwarePanel::State connectAcquisition(AcquisitionDock& dock, const QString& folder,
                                        const QString& uri) {
  dock.setRecordFolder(folder);
  dock.setPlant(AcquisitionDock::hardwareSpec());
  dock.hardwarePanel()->setUri(uri);
  dock.hardwarePanel()->connectRig();
  return settle(dock.hardwarePanel());
}

}  // namespace

class TestHardwareDocks : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName("AirMotorWorkbenchTest");
    QCoreApplication::setApplicationName("test_hardware_docks");
  }

  // Nothing listens: the check fails with a message naming the URI, and the GUI stays live.
  void aRigThatIsNotThereIsAnError() {
    AcquisitionDock dock;
    dock.setPlant(AcquisitionDock::hardwareSpec());
    QVERIFY(dock.isHardware());
    HardwarePanel* panel = dock.hardwarePanel();
    QCOMPARE(panel->state(), HardwarePanel::State::Disconnected);
    // A port nothing listens on: the rig's, after it is gone.
    Rig rig;
    QVERIFY(rig.start().isEmpty());
    const QString uri = rig.uri;
    rig.kill();
    panel->setUri(uri);
    panel->connectRig();
    QCOMPARE(panel->state(), HardwarePanel::State::Connecting);  // returns at once
    QCOMPARE(settle(panel), HardwarePanel::State::Error);
    QVERIFY2(panel->stateText().contains(uri), qPrintable(panel->stateText()));
    QVERIFY(!dock.start());  // not connected
    QVERIFY(dock.statusText().contains("Connect"));
    panel->setUri("bogus://x");
    panel->connectRig();
    QCOMPARE(panel->state(), HardwarePanel::State::Error);
  }

  // Connect, a paced acquisition, then the rig dies during a second run; a new rig connects.
  void acquiresLosesTheRigAndReconnects() {
    QTemporaryDir dir;
    Rig rig;
    const QString why = rig.start();
    QVERIFY2(why.isEmpty(), qPrintable(why));
    AcquisitionDock dock;
    dock.show();
    QCOMPARE(connectAcquisition(dock, dir.path(), rig.uri), HardwarePanel::State::Connected);
    HardwarePanel* panel = dock.hardwarePanel();
    QVERIFY2(panel->stateText().contains("rev/min"), qPrintable(panel->stateText()));
    // Paced, and the check box cannot be turned off.
    dock.setTiming(0.055, 2.0, false);
    QSignalSpy live(&dock, &AcquisitionDock::liveRecord);
    QSignalSpy finished(&dock, &AcquisitionDock::recordFinished);
    QElapsedTimer wall;
    wall.start();
    QVERIFY2(dock.start(), qPrintable(dock.statusText()));
    QVERIFY(finished.wait(60000));
    QVERIFY2(wall.elapsed() >= 1800,
             qPrintable(dock.statusText()));  // paced: 36 samples at 55 ms take ~2 s
    QVERIFY(live.count() >= 2);
    const auto record = finished.first().at(0).value<TimeSeries>();
    const QString path = finished.first().at(1).toString();
    QCOMPARE(record.size(), Eigen::Index(36));  // floor(2 / 0.055)
    QCOMPARE(record.outputs().front().unit, std::string("rev/min"));
    for (Eigen::Index k = 0; k < record.size(); ++k)
      QVERIFY(record.y()[k] >= 0.0 && record.y()[k] <= 750.0);
    Result<TimeSeries> onDisk = readCsv(path);
    QVERIFY(onDisk.ok());
    QCOMPARE(onDisk->size(), record.size());
    const QString counters = panel->countersText();
    QVERIFY2(counters.startsWith("samples 36 · dropped 0"), qPrintable(counters));
    QVERIFY2(counters.contains("latency"), qPrintable(counters));
    QVERIFY2(dock.statusText().contains("Recorded 36 samples") &&
                 dock.statusText().contains("samples 36"),
             qPrintable(dock.statusText()));
    QVERIFY(panel->isConnected());

    // A long run; the rig is killed once some samples are in.
    dock.setTiming(0.055, 600.0, false);
    finished.clear();
    live.clear();
    QVERIFY2(dock.start(), qPrintable(dock.statusText()));
    QElapsedTimer clock;
    clock.start();
    while (live.isEmpty() || live.last().at(0).value<TimeSeries>().size() < 10) {
      live.clear();
      QVERIFY2(live.wait(10000), qPrintable(dock.statusText()));
      QVERIFY(clock.elapsed() < 60000);
    }
    QVERIFY(panel->countersText().contains("samples"));
    rig.kill();
    QVERIFY(finished.wait(60000));
    QVERIFY(!dock.isRunning());
    const auto partial = finished.first().at(0).value<TimeSeries>();
    QVERIFY2(partial.size() >= 10 && partial.size() < 10000, qPrintable(dock.statusText()));
    QCOMPARE(readCsv(finished.first().at(1).toString())->size(), partial.size());
    QCOMPARE(panel->state(), HardwarePanel::State::Error);
    QVERIFY2(panel->stateText().contains(rig.uri), qPrintable(panel->stateText()));
    QVERIFY2(dock.statusText().startsWith("Failed: ") && dock.statusText().contains(rig.uri),
             qPrintable(dock.statusText()));
    QVERIFY(!dock.start());  // the error stands until a new connection

    // A new rig (on a new port): connect again without a restart.
    Rig again;
    QVERIFY(again.start().isEmpty());
    panel->setUri(again.uri);
    panel->connectRig();
    QCOMPARE(settle(panel), HardwarePanel::State::Connected);
    dock.setTiming(0.055, 0.5, false);
    finished.clear();
    QVERIFY2(dock.start(), qPrintable(dock.statusText()));
    QVERIFY(finished.wait(60000));
    QCOMPARE(finished.first().at(0).value<TimeSeries>().size(), Eigen::Index(9));
  }

  // A short PI step on the rig: kept, with its metrics, paced, its counters in the status.
  void runsAPiStepOnTheRig() {
    QTemporaryDir dir;
    Rig rig;
    const QString why = rig.start();
    QVERIFY2(why.isEmpty(), qPrintable(why));
    ControlDock dock;
    dock.setRunFolder(dir.path());
    QVERIFY(dock.setPlant(ControlDock::hardwareKey()));
    QVERIFY(dock.isHardware());
    QVERIFY(dock.pacedBox()->isChecked());
    QVERIFY(!dock.pacedBox()->isEnabled());
    QVERIFY(!dock.start());  // not connected yet
    HardwarePanel* panel = dock.hardwarePanel();
    panel->setUri(rig.uri);
    panel->connectRig();
    QCOMPARE(settle(panel), HardwarePanel::State::Connected);
    dock.setGains(-0.5, -3.0);
    dock.setSetpoint(200.0);
    dock.setLimit("780");
    dock.setDuration(3.0);
    QSignalSpy finished(&dock, &ControlDock::runFinished);
    QVERIFY2(dock.start(), qPrintable(dock.statusText()));
    QVERIFY(finished.wait(60000));
    QCOMPARE(finished.first().at(0).toInt(), 0);
    QCOMPARE(dock.runCount(), 1);
    const ControlDock::RunRecord& run = dock.runs().front();
    QCOMPARE(run.result.loop.end, LoopEnd::Completed);
    QVERIFY(run.result.y.size() >= 50);  // 3 s at 55 ms
    QVERIFY(std::isfinite(run.result.metrics.itae));
    QVERIFY(run.result.metrics.itae > 0.0);
    QCOMPARE(run.output.unit, std::string("rev/min"));
    QVERIFY(run.result.loop.wallSeconds >= 2.5);  // paced
    QVERIFY2(dock.statusText().contains("completed") && dock.statusText().contains("samples "),
             qPrintable(dock.statusText()));
    QCOMPARE(readCsv(run.recordPath)->size(), run.result.y.size());
    QVERIFY(dock.metricsTable()->rowCount() == 1);
    QVERIFY(!dock.pacedBox()->isEnabled());
    // No gain suggestion on the rig.
    QVERIFY(!dock.suggestGains(TuningMethod::Simc));
  }

  // The same over Firmata: the rig's board on its pseudo-terminal (virtual-firmata profile, the
  // default for firmata://), a paced PRBS acquisition and then a PI step.
  void acquiresAndRunsAPiStepOverFirmata() {
    QTemporaryDir dir;
    FirmataRig rig;
    const QString why = rig.start();
    QVERIFY2(why.isEmpty(), qPrintable(why));
    {
      AcquisitionDock dock;
      dock.show();
      QCOMPARE(connectAcquisition(dock, dir.path(), rig.firmataUri),
               HardwarePanel::State::Connected);
      HardwarePanel* panel = dock.hardwarePanel();
      QVERIFY2(panel->stateText().contains("rev/min"), qPrintable(panel->stateText()));
      QCOMPARE(panel->profile()->name, std::string("virtual-firmata"));
      studyPrbs(dock);
      dock.setTiming(0.055, 3.0, false);
      QSignalSpy live(&dock, &AcquisitionDock::liveRecord);
      QSignalSpy finished(&dock, &AcquisitionDock::recordFinished);
      QElapsedTimer wall;
      wall.start();
      QVERIFY2(dock.start(), qPrintable(dock.statusText()));
      QVERIFY(finished.wait(60000));
      QVERIFY2(wall.elapsed() >= 2700, qPrintable(dock.statusText()));  // paced: 54 x 55 ms
      QVERIFY(live.count() >= 2);
      const auto record = finished.first().at(0).value<TimeSeries>();
      QCOMPARE(record.size(), Eigen::Index(54));  // floor(3 / 0.055)
      QVERIFY(record.u().minCoeff() >= -850.0 && record.u().maxCoeff() <= -650.0);
      QVERIFY(record.u().minCoeff() < record.u().maxCoeff());  // both PRBS levels
      QVERIFY(record.y().minCoeff() >= 0.0 && record.y().maxCoeff() <= 750.0);
      // The motor starts from rest and spins up under the command (as on the simulator).
      QVERIFY2(record.y()(0) < 20.0, qPrintable(QString::number(record.y()(0))));
      QVERIFY2(record.y().tail(15).mean() > 50.0,
               qPrintable(QString::number(record.y().tail(15).mean())));
      QCOMPARE(readCsv(finished.first().at(1).toString())->size(), record.size());
      QVERIFY2(panel->countersText().startsWith("samples 54 · dropped 0"),
               qPrintable(panel->countersText()));
      QVERIFY(panel->isConnected());
    }
    // The terminal stays: the Control dock connects to the same board next.
    ControlDock dock;
    dock.setRunFolder(dir.path());
    QVERIFY(dock.setPlant(ControlDock::hardwareKey()));
    HardwarePanel* panel = dock.hardwarePanel();
    panel->setUri(rig.firmataUri);
    panel->connectRig();
    QCOMPARE(settle(panel), HardwarePanel::State::Connected);
    dock.setGains(-1.2, -2.2);
    dock.setSetpoint(250.0);
    dock.setLimit("900");
    dock.setDuration(3.0);
    QSignalSpy finished(&dock, &ControlDock::runFinished);
    QVERIFY2(dock.start(), qPrintable(dock.statusText()));
    QVERIFY(finished.wait(60000));
    QCOMPARE(finished.first().at(0).toInt(), 0);
    const ControlDock::RunRecord& run = dock.runs().front();
    QCOMPARE(run.result.loop.end, LoopEnd::Completed);
    QVERIFY(run.result.y.size() >= 50);
    QVERIFY(run.result.loop.wallSeconds >= 2.5);  // paced
    QVERIFY(run.result.u.maxCoeff() <= 0.0 && run.result.u.minCoeff() >= -900.0);
    // The loop drives the speed up towards 250 rev/min (on the simulator this PI reaches it
    // in about 1.3 s: tests/cli/test_cli_rig_equivalence.cpp has the metrics).
    QVERIFY2(run.result.y.tail(10).mean() > 150.0,
             qPrintable(QString::number(run.result.y.tail(10).mean())));
    QVERIFY(std::isfinite(run.result.metrics.itae));
    QCOMPARE(readCsv(run.recordPath)->size(), run.result.y.size());
    QVERIFY2(dock.statusText().contains("completed"), qPrintable(dock.statusText()));
  }

  // Issue 26, item 2: the docks over the genuine StandardFirmata on the emulated Uno, with the
  // Uno's rig profile. A0 held at 2.5 V comes back as 511 or 512 of 1023 (374.6 or 375.4
  // rev/min) in every sample of a paced PRBS acquisition between 900 and 1000 counts, while the
  // firmware drives D9 at 112-125 of 255 with V1 and V4 on (D2, D5); then the Control dock's PI
  // step (setpoint 500, above A0's 375) winds to its 780-count limit in reverse (V2 and V3, D3
  // and D4), never with V1 or V4, D9's duty never above the limit's 97.1 of 255. After each the
  // valves are closed and D9's PWM is off (once the firmware has read the safe value).
  void theDocksOverTheGenuineFirmware() {
    QTemporaryDir dir;
    test::EmulatedUno uno;
    if (const QString why = uno.start(dir.path()); !why.isEmpty()) AIRMOTOR_SKIP(qPrintable(why));
    QCOMPARE(uno.ask({{"analog", 0}, {"volts", 2.5}})["ok"].toBool(), true);
    const QString uri = "firmata://" + uno.device + "?baud=57600";
    const QString profile = QStringLiteral(AIRMOTOR_SOURCE_DIR "/resources/rigs/arduino-uno.json");
    // D9's duty and the valves D2-D5 of one snapshot of the pins.
    const auto pwm = [](const QJsonObject& pins) {
      const QJsonValue duty = pins["pwm"].toObject()["9"];
      return duty.isDouble() ? duty.toDouble() * 255.0 : 0.0;
    };
    const auto valves = [](const QJsonObject& pins) {
      const QJsonArray level = pins["digital"].toArray();
      return QList<int>{level[2].toInt(), level[3].toInt(), level[4].toInt(), level[5].toInt()};
    };
    const auto pins = [&uno] { return uno.ask({{"pins", true}}); };
    {
      AcquisitionDock dock;
      dock.show();
      dock.setRecordFolder(dir.path());
      dock.setPlant(AcquisitionDock::hardwareSpec());
      HardwarePanel* panel = dock.hardwarePanel();
      panel->setProfileFile(profile);
      panel->setUri(uri);
      panel->connectRig();
      QCOMPARE(settle(panel), HardwarePanel::State::Connected);
      QCOMPARE(panel->profile()->name, std::string("arduino-uno"));
      ExcitationSpec spec = dock.excitationDesigner()->spec();
      spec.kind = SignalKind::Prbs;
      spec.min = 900.0;
      spec.max = 1000.0;
      dock.excitationDesigner()->setSpec(spec);
      dock.setTiming(0.05, 3.0, false);
      QSignalSpy finished(&dock, &AcquisitionDock::recordFinished);
      QVERIFY2(dock.start(), qPrintable(dock.statusText()));
      bool driven = false;
      while (finished.isEmpty() && !finished.wait(100)) {
        const QJsonObject now = pins();
        const double duty = pwm(now);
        // The firmware takes the PWM and then the valves of one command a byte time apart.
        if (duty == 0.0 || valves(now) == QList<int>{0, 0, 0, 0}) continue;
        driven = true;
        QVERIFY2(duty >= 111.5 && duty <= 125.0, qPrintable(QString::number(duty)));
        QCOMPARE(valves(now), (QList<int>{1, 0, 0, 1}));
      }
      QVERIFY(driven);
      const auto record = finished.first().at(0).value<TimeSeries>();
      QCOMPARE(record.size(), Eigen::Index(60));
      for (Eigen::Index k = 0; k < record.size(); ++k)
        QVERIFY2(std::abs(record.y()(k) - 375.0) < 0.5, qPrintable(QString::number(record.y()(k))));
      QCOMPARE(readCsv(finished.first().at(1).toString())->size(), record.size());
      const QJsonObject stopped = uno.pinsOnceStopped();
      QVERIFY2(test::EmulatedUno::stopped(stopped), QJsonDocument(stopped).toJson().constData());
    }
    ControlDock dock;
    dock.setRunFolder(dir.path());
    QVERIFY(dock.setPlant(ControlDock::hardwareKey()));
    HardwarePanel* panel = dock.hardwarePanel();
    panel->setProfileFile(profile);
    panel->setUri(uri);
    panel->connectRig();
    QCOMPARE(settle(panel), HardwarePanel::State::Connected);
    dock.setGains(-0.5, -3.0);
    dock.setSetpoint(500.0);
    dock.setLimit("780");
    dock.setAntiWindup(AntiWindup::Clamp);
    dock.setDuration(3.0);
    QSignalSpy finished(&dock, &ControlDock::runFinished);
    QVERIFY2(dock.start(), qPrintable(dock.statusText()));
    double largest = 0.0;
    bool reversed = false;
    while (finished.isEmpty() && !finished.wait(100)) {
      const QJsonObject now = pins();
      const QList<int> v = valves(now);
      if (v[1] == 1 && v[2] == 1) {
        reversed = true;
        QCOMPARE(v[0] + v[3], 0);  // never both sides of the bridge
        largest = std::max(largest, pwm(now));
      }
    }
    QCOMPARE(finished.first().at(0).toInt(), 0);
    QVERIFY(reversed);
    QVERIFY2(largest >= 96.5 && largest <= 97.6, qPrintable(QString::number(largest)));
    const ControlDock::RunRecord& run = dock.runs().front();
    QCOMPARE(run.result.loop.end, LoopEnd::Completed);
    QCOMPARE(run.result.u.minCoeff(), -780.0);
    QVERIFY(run.result.u.maxCoeff() < 0.0);
    const QJsonObject stopped = uno.pinsOnceStopped();
    QVERIFY2(test::EmulatedUno::stopped(stopped), QJsonDocument(stopped).toJson().constData());
  }

  // Modbus RTU: the Acquisition dock through a serial line to an independent server (pymodbus).
  // Its speed register is fixed (2048 of 0..4096 under virtual-modbus, the default profile for
  // modbus-rtu://: 375 rev/min), and every command written reaches it.
  void acquiresOverModbusRtu() {
    QTemporaryDir dir;
    RtuPeer peer;
    // socat and pymodbus are what scripts/setup.sh installs: without them the test fails (issue
    // 20, item 6: CI must not pass by skipping it).
    const QString why = peer.start();
    QVERIFY2(why.isEmpty(), qPrintable(why + " (scripts/setup.sh installs it)"));
    AcquisitionDock dock;
    QCOMPARE(connectAcquisition(dock, dir.path(), peer.uri), HardwarePanel::State::Connected);
    HardwarePanel* panel = dock.hardwarePanel();
    QVERIFY2(panel->stateText().contains("375"), qPrintable(panel->stateText()));
    studyPrbs(dock);
    dock.setTiming(0.055, 1.0, false);
    QSignalSpy finished(&dock, &AcquisitionDock::recordFinished);
    QVERIFY2(dock.start(), qPrintable(dock.statusText()));
    QVERIFY(finished.wait(60000));
    const auto record = finished.first().at(0).value<TimeSeries>();
    QCOMPARE(record.size(), Eigen::Index(18));
    for (Eigen::Index k = 0; k < record.size(); ++k)
      QCOMPARE(record.y()(k), 375.0);
    QVERIFY2(panel->countersText().startsWith("samples 18 · dropped 0"),
             qPrintable(panel->countersText()));
    // The commands on the server: -850 and -650 as 16-bit two's complement, then the safe 0.
    QByteArray log;
    QElapsedTimer clock;
    clock.start();
    const auto complete = [&log] {
      return log.contains("write hr 0 64686\n") && log.contains("write hr 0 64886\n") &&
             log.endsWith("write hr 0 0\n");
    };
    while (!complete() && clock.elapsed() < 5000) {
      peer.peer.waitForReadyRead(50);
      log += peer.peer.readAllStandardOutput();
    }
    QVERIFY2(log.contains("write hr 0 64686\n"), log.constData());  // -850
    QVERIFY2(log.contains("write hr 0 64886\n"), log.constData());  // -650
    QVERIFY2(log.endsWith("write hr 0 0\n"), log.constData());
  }
};

QTEST_MAIN(TestHardwareDocks)
#include "rig_process.h"
#include "test_hardware_docks.moc"
