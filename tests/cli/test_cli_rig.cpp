// The virtual rig (airmotor-rig) and the CLI's hardware runs against it: acquire --backend and
// control --plant with a modbus-tcp:// URI, on loopback at a free port.
#include <QElapsedTimer>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <map>
#include <memory>

#include "cli/cli_runner.h"
#include "cli/rig_cli_checks.h"
#include "io/backend_uri.h"
#include "io/csv.h"
#include "rig_process.h"
#include "test_skip.h"

using namespace airmotor;
using airmotor::test::Run;
using airmotor::test::runCli;

namespace {

/// airmotor-rig serving Modbus TCP on a free loopback port (tests/rig_process.h).
struct Rig : airmotor::test::RigProcess {
  QString uri;
  QString start(const QStringList& extra = {}) {
    const QString why = RigProcess::start(QStringLiteral(AIRMOTOR_RIG),
                                          QStringList{"--modbus-tcp", "127.0.0.1:0"} + extra);
    uri = modbusUri;
    return why;
  }
};

}  // namespace

class TestCliRig : public QObject {
  Q_OBJECT

 private slots:
  void theRigPrintsItsEndpointAndStopsOnSigterm() {
    Rig rig;
    const QString why = rig.start();
    QVERIFY2(why.isEmpty(), qPrintable(why));
    rig.process.terminate();
    QVERIFY(rig.process.waitForFinished(5000));
    QCOMPARE(rig.process.exitStatus(), QProcess::NormalExit);
    QCOMPARE(rig.process.exitCode(), 0);
  }

  void theRigServesTheFirmataEndpointAndRefusesBadOptions() {
    QProcess p;
    p.start(QStringLiteral(AIRMOTOR_RIG), {"--firmata-pty"});
    QVERIFY(p.waitForStarted(10000));
    QByteArray line;
    for (int i = 0; i < 100 && !line.contains('\n'); ++i) {
      p.waitForReadyRead(100);
      line += p.readAllStandardOutput();
    }
    QVERIFY2(line.startsWith("firmata /dev/"), line.constData());  // tests/cli/test_cli_rig_firmata
    p.terminate();
    QVERIFY(p.waitForFinished(10000));
    QCOMPARE(p.exitCode(), 0);
    p.start(QStringLiteral(AIRMOTOR_RIG), {"--help"});
    QVERIFY(p.waitForFinished(10000));
    QCOMPARE(p.exitCode(), 0);
    QVERIFY(p.readAllStandardOutput().contains("--firmata-pty"));
    p.start(QStringLiteral(AIRMOTOR_RIG), {"--modbus-tcp", "127.0.0.1"});
    QVERIFY(p.waitForFinished(10000));
    QCOMPARE(p.exitCode(), 2);
  }

  // The rig's registers through the backend: the command reads back, and the watchdog puts it
  // to 0 when no command comes for watchdog_ms (500 ms in virtual-modbus).
  void theWatchdogMakesTheRigSafe() {
    Rig rig;
    const QString why = rig.start();
    QVERIFY2(why.isEmpty(), qPrintable(why));
    Result<RigProfile> profile = builtinRigProfile("virtual-modbus");
    QVERIFY(profile.ok());
    RigProfile echo = *profile;
    echo.modbus.speed = {ModbusRegister::Table::Holding, 0, true};
    echo.outputScaling = {{-32768.0, 32767.0}, {-32768.0, 32767.0}, {-32768.0, 32767.0}};
    Result<std::unique_ptr<Backend>> command = makeBackend(rig.uri.toStdString(), *profile);
    Result<std::unique_ptr<Backend>> reader = makeBackend(rig.uri.toStdString(), echo);
    QVERIFY(command.ok() && reader.ok());
    QVERIFY((*command)->open().ok());
    QVERIFY((*reader)->open().ok());
    // The clock starts before the write, so the rig heard it after: its watchdog cannot fire
    // before 500 ms on this clock.
    QElapsedTimer since;
    since.start();
    QVERIFY((*command)->write(-800).ok());
    QCOMPARE(*(*reader)->read(), -800.0);
    // Wait on state, not on the clock (issue 20, item 6): read until the watchdog has put the
    // command to 0. Every read that ended before 500 ms reads the command back; the first 0
    // comes after them, however late a loaded machine is.
    qint64 safeAfterMs = -1;
    QString unexpected;
    const auto safe = [&] {
      const Result<double> v = (*reader)->read();
      const qint64 t = since.elapsed();
      if (v.ok() && std::abs(*v) < 1e-6) {
        safeAfterMs = t;
        return true;
      }
      if (!v.ok() || std::abs(*v + 800.0) > 1e-6)
        unexpected = v.ok() ? QString::number(*v) : QString::fromStdString(v.message());
      return false;
    };
    QTRY_VERIFY_WITH_TIMEOUT(safe() || !unexpected.isEmpty(), 10000);
    QVERIFY2(unexpected.isEmpty(), qPrintable(unexpected));
    QVERIFY2(safeAfterMs >= 500, qPrintable(QString("safe after %1 ms").arg(safeAfterMs)));
    QCOMPARE(*(*reader)->read(), 0.0);  // and stays so
  }

  // Issue 26, item 4: a client written on libmodbus (tests/io/libmodbus_peer.cpp), not our
  // backend, sees the rig as docs/hardware.md describes it: the command in holding register 0 as
  // 16-bit two's complement, the speed's A/D code in input register 0 moving once the motor is
  // driven, exception 2 beyond the map, and the watchdog putting the command and the valves to
  // their safe values 500 ms after the last command.
  void anIndependentClientSeesTheRigsRegisters() {
    if (QByteArray(AIRMOTOR_LIBMODBUS_PEER).isEmpty())
      AIRMOTOR_SKIP("libmodbus-dev is not installed (scripts/setup.sh installs it)");
    Rig rig;
    const QString why = rig.start();
    QVERIFY2(why.isEmpty(), qPrintable(why));
    QProcess client;
    client.start(AIRMOTOR_LIBMODBUS_PEER, {"client", QString::number(rig.port)});
    QVERIFY(client.waitForStarted(10000));
    QByteArray script = "read ir 0 1\nwrite hr 0 64736\nread hr 0 1\n";  // -800 counts
    for (int i = 0; i < 15; ++i)
      script += "sleep 100\nwrite hr 0 64736\n";  // 1.5 s driven, the watchdog fed
    script += "read ir 0 1\nread ir 100 1\nread hr 0 1\nsleep 800\nread hr 0 1\nread co 0 4\n";
    client.write(script);
    client.closeWriteChannel();
    QVERIFY(client.waitForFinished(20000));
    QCOMPARE(client.exitCode(), 0);
    const QList<QByteArray> lines = client.readAllStandardOutput().trimmed().split('\n');
    QCOMPARE(lines.size(), 3 + 30 + 6);
    const auto value = [](const QByteArray& line) { return line.split(' ').last().toInt(); };
    QVERIFY2(lines[0].startsWith("ir 0 "), lines[0].constData());
    const int atRest = value(lines[0]);
    QCOMPARE(lines[1], QByteArray("ok"));
    QCOMPARE(lines[2], QByteArray("hr 0 64736"));
    for (int i = 3; i < 33; ++i)
      QCOMPARE(lines[i], QByteArray("ok"));
    QVERIFY2(lines[33].startsWith("ir 0 "), lines[33].constData());
    const int driven = value(lines[33]);
    // 750 rev/min = 4096 codes: -800 counts turns the motor at well over 20 rev/min.
    QVERIFY2(driven - atRest > 110, qPrintable(QString("%1 -> %2").arg(atRest).arg(driven)));
    QCOMPARE(lines[34], QByteArray("error Illegal data address"));
    QCOMPARE(lines[35], QByteArray("hr 0 64736"));
    QCOMPARE(lines[36], QByteArray("ok"));
    QCOMPARE(lines[37], QByteArray("hr 0 0"));        // the watchdog's safe command
    QCOMPARE(lines[38], QByteArray("co 0 0 0 0 0"));  // and the bridge stopped
    const QByteArray stopped = rig.stop();
    QVERIFY2(stopped.contains("1 watchdog trips"), stopped.constData());
  }

  void acquiresFromTheRigInRealTime() {
    Rig rig;
    const QString why = rig.start();
    QVERIFY2(why.isEmpty(), qPrintable(why));
    QTemporaryDir dir;
    const QString out = dir.filePath("rig.csv");
    QElapsedTimer clock;
    clock.start();
    Run r = runCli(airmotor::test::rigAcquireArgs(rig.uri, out, "5"));
    const double wall = clock.elapsed() / 1000.0;
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject json = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(json["samples"].toInt(), 90);
    QCOMPARE(json["plant"].toString(), rig.uri);
    const QJsonObject backend = json["backend"].toObject();
    // A timeout that a retry cured is allowed (a loaded machine); the run itself completed.
    QVERIFY(backend["timeouts"].toInt() <= backend["retries"].toInt());
    qInfo(
        "acquire 90 samples: wall %.2f s, overruns %d, max lateness %.2f ms, max request "
        "latency %.3f ms",
        wall, json["overruns"].toInt(), json["max_latency"].toDouble() * 1e3,
        backend["max_request_latency"].toDouble() * 1e3);
    // Paced: 89 sample times pass between the first sample and the last.
    QVERIFY2(wall >= 4.85, qPrintable(QString::number(wall)));

    Result<TimeSeries> d = readCsv(out);
    QVERIFY2(d.ok(), d.ok() ? "" : d.message().c_str());
    QCOMPARE(d->size(), Eigen::Index(90));
    QCOMPARE(d->ts(), 0.055);
    QCOMPARE(d->inputs().front().unit, std::string("counts"));
    QCOMPARE(d->outputs().front().unit, std::string("rev/min"));
    QCOMPARE(d->metadata().at("plant"), rig.uri.toStdString());
    QVERIFY(d->u().minCoeff() >= -850.0 && d->u().maxCoeff() <= -650.0);
    QVERIFY(d->y().minCoeff() >= 0.0);
    QVERIFY(d->y().maxCoeff() <= 750.0);
    // The motor starts from rest and spins up under the command.
    QVERIFY2(d->y()(0) < 20.0, qPrintable(QString::number(d->y()(0))));
    QVERIFY2(d->y().tail(30).mean() > 50.0, qPrintable(QString::number(d->y().tail(30).mean())));
  }

  void aRigThatDiesEndsTheRunWithEverySampleOnDisk() {
    Rig rig;
    const QString why = rig.start();
    QVERIFY2(why.isEmpty(), qPrintable(why));
    airmotor::test::checkAKilledRigKeepsEverySample(rig, rig.uri);
  }

  void controlsTheRig() {
    Rig rig;
    const QString why = rig.start();
    QVERIFY2(why.isEmpty(), qPrintable(why));
    QTemporaryDir dir;
    const QString out = dir.filePath("pi.csv");
    Run r = runCli({"control", "--plant", rig.uri, "--kp", "-0.5", "--ki", "-3", "--setpoint",
                    "150", "--limit", "-900:0", "--duration", "5", "--json", "--out", out});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject json = QJsonDocument::fromJson(r.out).object();
    QVERIFY2(json.contains("iae") && json.contains("overshoot_percent"), r.out.constData());
    QVERIFY(json.contains("jitter_p99"));  // paced: realtime is implied for a rig
    QCOMPARE(json["plant"].toString(), rig.uri);
    qInfo("control on the rig: %s", r.out.trimmed().constData());
    Result<TimeSeries> d = readCsv(out);
    QVERIFY2(d.ok(), d.ok() ? "" : d.message().c_str());
    QVERIFY(d->size() >= 90);
    QVERIFY(d->u().minCoeff() >= -900.0 && d->u().maxCoeff() <= 0.0);
    QVERIFY(!QFile::exists(out + ".partial"));
  }

  // Issue 25: the relay test runs on a rig, paced, on the connection the loop then uses; with
  // the bias and the holds given it needs no static map. The rig serves the simulated motor, so
  // its Ku is the simulator's within the spread its noise and clock give.
  void relayTunesTheRig() {
    Rig rig;
    const QString why = rig.start();
    QVERIFY2(why.isEmpty(), qPrintable(why));
    QTemporaryDir dir;
    std::map<QString, QJsonObject> relay;
    for (const QString& plant : {QStringLiteral("sim"), rig.uri}) {
      QElapsedTimer wall;
      wall.start();
      Run r = runCli({"control",
                      "--plant",
                      plant,
                      "--auto-tune",
                      "relay",
                      "--relay-bias",
                      "-780",
                      "--relay-settle",
                      "1.5",
                      "--relay-amplitude",
                      "204.7",
                      "--relay-max",
                      "8",
                      "--setpoint",
                      "300",
                      "--limit=-2047:0",
                      "--anti-windup",
                      "clamp",
                      "--duration",
                      "2",
                      "--json",
                      "--out",
                      dir.filePath("relay.csv")});
      QVERIFY2(r.exitCode == 0, r.err.constData());
      const QJsonObject o = QJsonDocument::fromJson(r.out).object();
      relay[plant] = o["relay"].toObject();
      const double plantTime = relay[plant]["simulated_seconds"].toDouble();
      if (plant == rig.uri) QVERIFY2(wall.elapsed() >= 1000.0 * plantTime, "paced");
      QVERIFY(o["kp"].toDouble() < 0.0 && o["ki"].toDouble() < 0.0);
      qInfo("relay on %s: Ku %.3f, Pu %.3f s, %.1f s of plant time", qPrintable(plant),
            relay[plant]["ultimate_gain"].toDouble(), relay[plant]["ultimate_period"].toDouble(),
            plantTime);
    }
    const double ratio =
        relay[rig.uri]["ultimate_gain"].toDouble() / relay["sim"]["ultimate_gain"].toDouble();
    // The rig's noise meets its own clock differently in every run, and 8 s of relay is short:
    // its Ku has come out 1.02x-1.37x the simulator's; a scaling or pacing fault would be off by
    // far more than 2x.
    QVERIFY2(ratio > 0.5 && ratio < 2.0, qPrintable(QString::number(ratio)));
  }

  // Issue 19: one actuator, one meaning of a limit: `--limit 33%` is the same counts on the rig
  // as on the simulator (and, with the record's actuator, on a model of it: test_cli_control),
  // and the run's file carries the rig's actuator.
  void theSameLimitOnTheRigAsOnTheSimulator() {
    Rig rig;
    const QString why = rig.start();
    QVERIFY2(why.isEmpty(), qPrintable(why));
    QTemporaryDir dir;
    std::map<QString, QJsonObject> json;
    for (const QString& plant : {rig.uri, QStringLiteral("sim:low")}) {
      const QString out = dir.filePath(plant == rig.uri ? "rig.csv" : "sim.csv");
      Run r = runCli({"control", "--plant", plant, "--kp", "-0.5", "--ki", "-3", "--setpoint",
                      "150", "--limit", "33%", "--duration", "1", "--json", "--out", out});
      QVERIFY2(r.exitCode == 0, r.err.constData());
      json[plant] = QJsonDocument::fromJson(r.out).object();
      Result<TimeSeries> d = readCsv(out);
      QVERIFY2(d.ok(), d.ok() ? "" : d.message().c_str());
      QCOMPARE(QString::fromStdString(d->metadata().at("actuator.min")), QStringLiteral("-2048"));
      QCOMPARE(QString::fromStdString(d->metadata().at("actuator.max")), QStringLiteral("2047"));
    }
    for (const char* key : {"u_min", "u_max"})
      QCOMPARE(json[rig.uri][key].toDouble(), json["sim:low"][key].toDouble());
  }

  void hardwareOptionsAreChecked() {
    Run both = runCli({"acquire", "--backend", "modbus-tcp://127.0.0.1:1", "--plant", "sim",
                       "--signal", "prbs", "--duration", "1", "--out", "x.csv"});
    QCOMPARE(both.exitCode, 2);
    Run levels = runCli({"acquire", "--backend", "modbus-tcp://127.0.0.1:1", "--signal", "prbs",
                         "--duration", "1", "--out", "x.csv"});
    QCOMPARE(levels.exitCode, 2);
    QVERIFY2(levels.err.contains("--min"), levels.err.constData());
    Run firmata = runCli({"acquire", "--backend", "firmata:///dev/ttyACM0", "--signal", "prbs",
                          "--min", "0", "--max", "1", "--duration", "1", "--out", "x.csv"});
    QVERIFY(firmata.exitCode != 0);
    Run tune = runCli({"control", "--plant", "modbus-tcp://127.0.0.1:1", "--auto-tune", "simc",
                       "--setpoint", "150", "--duration", "5", "--out", "y.csv"});
    QCOMPARE(tune.exitCode, 2);
    QTemporaryDir dir;
    Run refused =
        runCli({"control", "--plant", "modbus-tcp://127.0.0.1:1", "--kp", "-0.5", "--ki", "-3",
                "--setpoint", "150", "--duration", "1", "--out", dir.filePath("y.csv")});
    QCOMPARE(refused.exitCode, 1);
    QVERIFY2(refused.err.contains("modbus-tcp://127.0.0.1:1: connection refused"),
             refused.err.constData());
  }
};

QTEST_GUILESS_MAIN(TestCliRig)
#include "test_cli_rig.moc"
