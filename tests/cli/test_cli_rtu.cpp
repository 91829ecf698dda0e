// `airmotor acquire --backend modbus-rtu://...` (issue 8) against an independent Modbus RTU
// server, Debian's pymodbus (tests/io/modbus_peer_server.py --rtu), on one end of a socat
// pseudo-terminal pair at 19200 baud; the CLI opens the other end. The server's speed register
// is fixed (input register 0 = 2048: 375 rev/min under virtual-modbus, the default profile for
// modbus-rtu://) and it logs every write, so the test sees the CSV and every command that
// reached the line, the safe value last. Skips when socat or pymodbus is missing (fails instead
// under scripts/test.sh, which installs them: tests/test_skip.h).
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include "cli/cli_runner.h"
#include "cli/rig_cli_checks.h"
#include "io/csv.h"
#include "io/rig_profile.h"
#include "rtu_peer.h"
#include "test_skip.h"

using namespace airmotor;
using airmotor::test::RtuPeer;
using airmotor::test::Run;
using airmotor::test::runCli;

class TestCliRtu : public QObject {
  Q_OBJECT

 private slots:
  void acquiresOverModbusRtu_data() {
    QTest::addColumn<QString>("rig");      // --rig FILE, empty for the default (virtual-modbus)
    QTest::addColumn<double>("speed");     // input register 0 = 2048 through the profile
    QTest::addColumn<QByteArray>("low");   // holding register 0 for u = -850
    QTest::addColumn<QByteArray>("high");  // and for u = -650
    QTest::addColumn<bool>("coils");       // an unsigned command: the sign goes to the coils
    // Signed counts (16-bit two's complement), 4096 codes = 750 rev/min; no coils.
    QTest::newRow("virtual-modbus")
        << QString() << 375.0 << QByteArray("64686") << QByteArray("64886") << false;
    // mV: |u| 850 counts = 4150.4 mV, 650 = 3173.8 mV; 2048 mV = 153.6 rev/min; V2 + V3.
    QTest::newRow("modbus-io") << QStringLiteral(AIRMOTOR_SOURCE_DIR
                                                 "/resources/rigs/modbus-io.json")
                               << 153.6 << QByteArray("4150") << QByteArray("3174") << true;
  }
  void acquiresOverModbusRtu() {
    QFETCH(QString, rig);
    QFETCH(double, speed);
    QFETCH(QByteArray, low);
    QFETCH(QByteArray, high);
    QFETCH(bool, coils);
    RtuPeer peer;
    const QString why = peer.start();
    if (!why.isEmpty()) AIRMOTOR_SKIP(why);
    QTemporaryDir dir;
    const QString out = dir.filePath("rtu.csv");
    // 1 s at 55 ms: 18 samples, paced (a rig is always paced).
    QStringList args = airmotor::test::rigAcquireArgs(peer.uri, out, "1");
    if (!rig.isEmpty()) args << "--rig" << rig;
    Run r = runCli(args);
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject json = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(json["samples"].toInt(), 18);
    QCOMPARE(json["plant"].toString(), peer.uri);
    const QJsonObject backend = json["backend"].toObject();
    QVERIFY(backend["timeouts"].toInt() <= backend["retries"].toInt());
    QCOMPARE(backend["malformed"].toInt(), 0);
    qInfo("RTU acquire: max request latency %.1f ms, timeouts %d, retries %d",
          backend["max_request_latency"].toDouble() * 1e3, backend["timeouts"].toInt(),
          backend["retries"].toInt());

    Result<TimeSeries> d = readCsv(out);
    QVERIFY2(d.ok(), d.ok() ? "" : d.message().c_str());
    QCOMPARE(d->size(), Eigen::Index(18));
    QCOMPARE(d->ts(), 0.055);
    QCOMPARE(d->metadata().at("plant"), peer.uri.toStdString());
    QCOMPARE(d->outputs().front().unit, std::string("rev/min"));
    bool sawLow = false, sawHigh = false;
    for (Eigen::Index k = 0; k < d->size(); ++k) {
      QCOMPARE(d->y()(k), speed);
      const double u = d->u()(k);
      QVERIFY2(u == -850.0 || u == -650.0, qPrintable(QString::number(u)));
      sawLow = sawLow || u == -850.0;
      sawHigh = sawHigh || u == -650.0;
    }

    // On the server: each level of the command in holding register 0, the reverse pattern on
    // coils 0..3 when the command is unsigned (u < 0: V2 + V3), and last the safe value: 0
    // (and the stop pattern), nothing after it.
    const QByteArray safeLast = coils ? "write co 0 0 0 0 0\n" : "write hr 0 0\n";
    const QByteArray log =
        peer.log(5000, [&](const QByteArray& l) { return l.endsWith(safeLast); });
    const QByteArray lowLine = "write hr 0 " + low + "\n", highLine = "write hr 0 " + high + "\n";
    if (sawLow) QVERIFY2(log.contains(lowLine), log.constData());
    if (sawHigh) QVERIFY2(log.contains(highLine), log.constData());
    QCOMPARE(log.contains("write co 0 0 1 1 0\n"), coils);
    const qsizetype lastCommand = std::max(log.lastIndexOf(lowLine), log.lastIndexOf(highLine));
    QVERIFY2(lastCommand >= 0, log.constData());
    const QByteArray tail = log.mid(log.indexOf('\n', lastCommand) + 1);
    QVERIFY2(tail.contains("write hr 0 0\n"), log.constData());
    for (const QByteArray& line : tail.split('\n')) {
      if (line.isEmpty()) continue;
      QVERIFY2(line == "write hr 0 0" || line == "write co 0 0 0 0 0",
               qPrintable("after the last command: " + line + "\n" + log));
    }
    QVERIFY2(log.endsWith(safeLast), log.constData());
  }

  // A unit nobody answers on the line: every request times out after its retries; the CLI
  // exits 1 naming the URI, and writes no samples it did not read.
  void aUnitNobodyAnswersFails() {
    RtuPeer peer;
    const QString why = peer.start();
    if (!why.isEmpty()) AIRMOTOR_SKIP(why);
    QTemporaryDir dir;
    const QString out = dir.filePath("none.csv");
    QString uri = peer.uri;
    uri.replace("unit=1", "unit=7");
    Run r = runCli(airmotor::test::rigAcquireArgs(uri, out, "1"));
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains(uri.toUtf8()), r.err.constData());
    QVERIFY2(r.err.contains("no reply within 200 ms (3 attempts)"), r.err.constData());
    if (QFile::exists(out)) {
      Result<TimeSeries> d = readCsv(out);
      QVERIFY(!d.ok() || d->size() == 0);
    }
  }
};

QTEST_GUILESS_MAIN(TestCliRtu)
#include "test_cli_rtu.moc"
