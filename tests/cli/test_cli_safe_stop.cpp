// The safe stop of a loop on a rig (issue 17): whatever ends an `airmotor control` or `acquire`
// run -- a signal, a dropped connection with the device still alive, a device that stops
// answering, a write the device refuses -- the last command the device received is the safe
// value, written after the fault, and the error line says so. The device's side is read through
// a logging proxy (tests/modbus_proxy.h) between the CLI and the virtual rig, not from the CLI.
#include <QDirIterator>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <csignal>

#include "cli/cli_runner.h"
#include "io/csv.h"
#include "modbus_proxy.h"
#include "rig_process.h"

using namespace airmotor;
using airmotor::test::ModbusProxy;

namespace {

constexpr int kCommandRegister = 0;  // resources/rigs/virtual-modbus.json: holding register 0
const QByteArray kWritten = "the actuator was set to its safe value 0 counts";

/// The virtual rig with the proxy in front of it.
struct Bench {
  airmotor::test::RigProcess rig;
  ModbusProxy proxy;
  QString start() {
    if (QString why = rig.start(QStringLiteral(AIRMOTOR_RIG)); !why.isEmpty()) return why;
    return proxy.start(rig.port);
  }
};

QStringList controlArgs(const QString& uri, const QString& out) {
  return {"control", "--plant", uri,      "--kp",       "-0.5", "--ki",  "-3", "--setpoint",
          "150",     "--limit", "-900:0", "--duration", "30",   "--out", out};
}

QStringList acquireArgs(const QString& uri, const QString& out) {
  return {"acquire", "--backend", uri,          "--signal", "prbs",  "--min", "-850",
          "--max",   "-650",      "--duration", "30",       "--out", out};
}

/// Waits until the device has been driven (a command other than the safe value reached it).
bool driven(const ModbusProxy& proxy) {
  const std::optional<ModbusProxy::Write> w = proxy.lastRegisterWrite(kCommandRegister);
  return w && w->values.front() != 0;
}

/// How many commands other than the safe value have reached the device: one a sample.
int drivingCommands(const ModbusProxy& proxy) {
  int n = 0;
  for (const ModbusProxy::Write& w : proxy.writes())
    n += !w.coils && w.address == kCommandRegister && !w.values.empty() && w.values.front() != 0;
  return n;
}

/// Samples into the run before a fault is injected, so that a record exists to be kept.
constexpr int kSamplesBeforeFault = 5;

}  // namespace

class TestCliSafeStop : public QObject {
  Q_OBJECT

 private:
  /// checkSafeStop for `airmotor control` on the bench (its samples in pi.csv.partial).
  void checkControlSafeStop(const std::function<void(QProcess&)>& inject,
                            const QByteArrayList& said) {
    QTemporaryDir dir;
    const QString out = dir.filePath("pi.csv");
    checkSafeStop(*bench_, controlArgs(bench_->proxy.uri(), out), inject, said, out + ".partial");
    QVERIFY(!QFile::exists(out));  // a run cut short is not a result
  }

  /// Runs `args` against the bench, drives the fault `inject` once the device is driven, and
  /// checks that the CLI exits 1 within 10 s with each of `said` in its error line and that the
  /// last command the device received is the safe value 0, received after the fault.
  void checkSafeStop(Bench& bench, const QStringList& args,
                     const std::function<void(QProcess&)>& inject, const QByteArrayList& said,
                     const QString& partial) {
    QProcess cli;
    cli.start(QStringLiteral(AIRMOTOR_CLI), args);
    QVERIFY(cli.waitForStarted(10000));
    // A few samples into the run, counted on the device's side (issue 20, item 6: not a sleep),
    // and the device driven at that moment.
    QTRY_VERIFY_WITH_TIMEOUT(drivingCommands(bench.proxy) >= kSamplesBeforeFault, 15000);
    QVERIFY(driven(bench.proxy));
    const qint64 faultAt = bench.proxy.elapsedMs();
    inject(cli);
    QVERIFY(cli.waitForFinished(10000));
    const QByteArray err = cli.readAllStandardError();
    QCOMPARE(cli.exitStatus(), QProcess::NormalExit);
    QVERIFY2(cli.exitCode() == 1, err.constData());
    for (const QByteArray& words : said)
      QVERIFY2(err.contains(words), err.constData());
    const std::optional<ModbusProxy::Write> last = bench.proxy.lastRegisterWrite(kCommandRegister);
    QVERIFY(last.has_value());
    QCOMPARE(last->values.front(), 0);
    QVERIFY2(
        last->atMs >= faultAt,
        qPrintable(
            QStringLiteral("safe value at %1 ms, fault at %2 ms").arg(last->atMs).arg(faultAt)));
    qInfo("%s: the safe value reached the device %lld ms after the fault", said[0].constData(),
          last->atMs - faultAt);
    // What was recorded before the fault is on disk, as the message says.
    QVERIFY2(err.contains(partial.toUtf8()), err.constData());
    Result<TimeSeries> d = readCsv(partial);
    QVERIFY2(d.ok(), d.ok() ? "" : d.message().c_str());
    QVERIFY(d->size() > 0);
  }

 private slots:
  // A fresh rig and proxy for every test.
  void init() {
    bench_ = std::make_unique<Bench>();
    const QString why = bench_->start();
    QVERIFY2(why.isEmpty(), qPrintable(why));
  }
  void cleanup() { bench_.reset(); }

  void aSignalStopsControlWithTheSafeValue_data() {
    QTest::addColumn<int>("signal");
    QTest::addColumn<QByteArray>("name");
    QTest::newRow("Ctrl-C") << int(SIGINT) << QByteArray("SIGINT");
    QTest::newRow("kill") << int(SIGTERM) << QByteArray("SIGTERM");
    QTest::newRow("hang-up") << int(SIGHUP) << QByteArray("SIGHUP");
  }
  void aSignalStopsControlWithTheSafeValue() {
    QFETCH(int, signal);
    QFETCH(QByteArray, name);
    checkControlSafeStop([signal](QProcess& cli) { ::kill(pid_t(cli.processId()), signal); },
                         {"stopped by " + name + " after ", kWritten});
  }

  void aSignalStopsAnAcquisitionWithTheSafeValue() {
    Bench& bench = *bench_;
    QTemporaryDir dir;
    const QString out = dir.filePath("rec.csv");
    checkSafeStop(
        bench, acquireArgs(bench.proxy.uri(), out),
        [](QProcess& cli) { ::kill(pid_t(cli.processId()), SIGTERM); },
        {"stopped by SIGTERM after ", kWritten}, out);
  }

  // The connection drops while the device stays alive and driven: the run ends, and the safe
  // value goes to the device over a second connection (before, it stayed at its last command
  // until the rig's own watchdog).
  void aDroppedConnectionIsMadeAgainForTheSafeValue() {
    Bench& bench = *bench_;
    checkControlSafeStop([&bench](QProcess&) { bench.proxy.dropClients(); },
                         {"the connection was closed", kWritten + " after connecting to " +
                                                           bench.proxy.uri().toUtf8() + " again"});
    QCOMPARE(bench.proxy.connections(), 2);
    QCOMPARE(bench.proxy.lastRegisterWrite(kCommandRegister)->connection, 2);
  }

  // The device stops answering but still hears: the run ends on the timeout and the safe value
  // reaches it, though unconfirmed, as the message says.
  void aDeviceThatStopsAnsweringGetsTheSafeValue() {
    Bench& bench = *bench_;
    checkControlSafeStop(
        [&bench](QProcess&) { bench.proxy.stallReplies(); },
        {"no reply within 200 ms", "the device did not confirm the safe value 0 counts"});
    QCOMPARE(bench.proxy.connections(), 1);
  }

  // The device refuses a command (an exception reply): the write fails, the loop ends, and the
  // safe value is written.
  void aRefusedCommandEndsTheRunSafe() {
    Bench& bench = *bench_;
    checkControlSafeStop([&bench](QProcess&) { bench.proxy.failNextWriteOf(kCommandRegister); },
                         {"exception 4 (server device failure)", kWritten});
  }

  // The workbench recording from the rig gets SIGTERM (a shutdown): it stops the run, writes the
  // safe value and quits with 128 + 15, the record so far on disk.
  void aSignalStopsTheWorkbenchsRunWithTheSafeValue() {
    Bench& bench = *bench_;
    QTemporaryDir home;
    QProcess workbench;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("QT_QPA_PLATFORM", "offscreen");
    env.insert("HOME", home.path());  // its settings and records stay in the test's folder
    env.insert("XDG_CONFIG_HOME", home.filePath("config"));
    env.insert("XDG_DATA_HOME", home.filePath("data"));
    workbench.setProcessEnvironment(env);
    workbench.start(QStringLiteral(AIRMOTOR_WORKBENCH),
                    {"--acquire", "--backend", bench.proxy.uri()});
    QVERIFY(workbench.waitForStarted(10000));
    QTRY_VERIFY_WITH_TIMEOUT(drivingCommands(bench.proxy) >= kSamplesBeforeFault, 20000);
    QVERIFY(driven(bench.proxy));
    const qint64 faultAt = bench.proxy.elapsedMs();
    ::kill(pid_t(workbench.processId()), SIGTERM);
    QVERIFY(workbench.waitForFinished(10000));
    const QByteArray err = workbench.readAllStandardError();
    QCOMPARE(workbench.exitStatus(), QProcess::NormalExit);
    QVERIFY2(workbench.exitCode() == 128 + SIGTERM, err.constData());
    QVERIFY2(err.contains("SIGTERM: stopping every run"), err.constData());
    const std::optional<ModbusProxy::Write> last = bench.proxy.lastRegisterWrite(kCommandRegister);
    QVERIFY(last.has_value());
    QCOMPARE(last->values.front(), 0);
    QVERIFY(last->atMs >= faultAt);
    qInfo("workbench: the safe value reached the device %lld ms after SIGTERM",
          last->atMs - faultAt);
    // The record so far is in the user's record folder.
    QStringList records;
    QDirIterator it(home.path(), {"*.csv"}, QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext())
      records << it.next();
    QCOMPARE(records.size(), 1);
    Result<TimeSeries> d = readCsv(records.front());
    QVERIFY2(d.ok(), d.ok() ? "" : d.message().c_str());
    QVERIFY(d->size() > 0);
  }

 private:
  std::unique_ptr<Bench> bench_;
};

QTEST_GUILESS_MAIN(TestCliSafeStop)
#include "test_cli_safe_stop.moc"
