#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "cli/cli_runner.h"
#include "io/csv.h"

using namespace airmotor;
using airmotor::test::Run;
using airmotor::test::runCli;

class TestCliAcquire : public QObject {
  Q_OBJECT

 private slots:
  // Issue 3's "done when": the study's low-speed PRBS on sim:low for 60 s.
  void theStudysLowSpeedExperiment() {
    QTemporaryDir dir;
    const QString out = dir.filePath("d.csv");
    Run r = runCli({"acquire", "--plant", "sim:low", "--signal", "prbs", "--min", "-850", "--max",
                    "-650", "--ts", "0.055", "--duration", "60", "--json", "--out", out});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject json = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(json["samples"].toInt(), 1090);
    QCOMPARE(json["dropped"].toInt(), 0);
    QCOMPARE(json["overruns"].toInt(), 0);
    QCOMPARE(json["out"].toString(), out);
    QVERIFY(json.contains("duration"));
    Result<TimeSeries> d = readCsv(out);
    QVERIFY2(d.ok(), d.ok() ? "" : d.message().c_str());
    QCOMPARE(d->size(), Eigen::Index(1090));
    QCOMPARE(d->ts(), 0.055);
    QCOMPARE(d->inputs().front().unit, std::string("counts"));
    QCOMPARE(d->outputs().front().unit, std::string("rev/min"));
    QVERIFY(d->metadata().count("source"));
    QVERIFY(d->y().minCoeff() >= 0.0);
    QVERIFY2(d->y().maxCoeff() <= 380.0 * 1.15, qPrintable(QString::number(d->y().maxCoeff())));
  }

  // Superposition fails: the same PRBS sequence (same seed) at half the amplitude around the same
  // mean command gives, for a linear plant, exactly half the speed deviation and the same mean
  // speed. The air motor's responses differ from that (slope of the fit well off 0.5).
  void theLowSpeedRegionIsNonlinear_data() {
    QTest::addColumn<QString>("clock");
    QTest::addColumn<double>("minSlopeError");
    QTest::newRow("bit every sample (the study's PRBS)") << "1" << 0.05;
    QTest::newRow("bit every 20 samples") << "20" << 0.15;
  }
  void theLowSpeedRegionIsNonlinear() {
    QFETCH(QString, clock);
    QFETCH(double, minSlopeError);
    QTemporaryDir dir;
    const auto record = [&](const char* min, const char* max, const QString& name) {
      const QString out = dir.filePath(name);
      Run r =
          runCli({"acquire", "--plant", "sim:low", "--signal", "prbs", "--clock", clock, "--min",
                  min, "--max", max, "--ts", "0.055", "--duration", "60", "--out", out});
      if (r.exitCode != 0) qFatal("%s", r.err.constData());
      // Deviations from the mean after the first 10 s (start-up from rest).
      Eigen::VectorXd y = readCsv(out)->y().tail(1090 - 182);
      return Eigen::VectorXd(y.array() - y.mean());
    };
    const Eigen::VectorXd full = record("-850", "-650", "full.csv");
    const Eigen::VectorXd half = record("-800", "-700", "half.csv");
    const double slope = full.dot(half) / full.dot(full);
    QVERIFY2(
        std::abs(slope - 0.5) > minSlopeError * 0.5,
        qPrintable(QString("half-amplitude response / full-amplitude response = %1").arg(slope)));
  }

  void playsAnInputFile() {
    QTemporaryDir dir;
    const QString input = dir.filePath("u.csv");
    QCOMPARE(runCli({"excite", "--signal", "step", "--samples", "100", "--ts", "0.1", "--min", "0",
                     "--max", "1200", "--out", input})
                 .exitCode,
             0);
    const QString out = dir.filePath("d.csv");
    Run r = runCli({"acquire", "--plant", "sim", "--input", input, "--ts", "0.1", "--duration",
                    "10", "--out", out});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    Result<TimeSeries> d = readCsv(out);
    QCOMPARE(d->size(), Eigen::Index(100));
    QCOMPARE(d->u()[99], 1200.0);
    QVERIFY(d->y()[99] > 0.0);  // forward at 1200 counts: it turns
  }

  void errors_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<int>("code");
    QTest::addColumn<QString>("named");
    QTest::newRow("unknown preset")
        << QStringList{"--plant", "sim:turbo", "--signal", "prbs", "--duration", "1"} << 2
        << "sim:turbo";
    QTest::newRow("no duration") << QStringList{"--plant", "sim", "--signal", "prbs"} << 2
                                 << "--duration";
    QTest::newRow("signal and input")
        << QStringList{"--plant", "sim", "--signal", "prbs", "--input", "x.csv", "--duration", "1"}
        << 2 << "--input";
    QTest::newRow("bad level") << QStringList{"--plant", "sim", "--signal",   "prbs",
                                              "--min",   "x",   "--duration", "1"}
                               << 2 << "--min";
    QTest::newRow("missing input file")
        << QStringList{"--plant", "sim", "--input", "/nonexistent/u.csv", "--duration", "1"} << 1
        << "/nonexistent/u.csv";
  }
  void errors() {
    QFETCH(QStringList, args);
    QFETCH(int, code);
    QFETCH(QString, named);
    QTemporaryDir dir;
    const QString out = dir.filePath("d.csv");
    Run r = runCli(QStringList{"acquire"} + args + QStringList{"--out", out});
    QCOMPARE(r.exitCode, code);
    QVERIFY2(r.err.contains(named.toUtf8()), r.err.constData());
    QCOMPARE(r.err.count('\n'), 1);
    QVERIFY(!QFile::exists(out));
  }
};

QTEST_MAIN(TestCliAcquire)
#include "test_cli_acquire.moc"
