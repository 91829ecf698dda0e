#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <csignal>

#include "cli/cli_runner.h"
#include "io/csv.h"
#include "io/project_store.h"
#include "plant/actuator.h"
#include "support/damage.h"

using namespace airmotor;
using airmotor::test::Run;
using airmotor::test::runCli;

class TestCliAcquire : public QObject {
  Q_OBJECT

 private slots:
  // Issue 17, item 2: a project is recorded into under its lock. A second acquisition into it
  // while the first records is refused, naming the program and the process; a holder killed
  // with SIGKILL leaves a stale lock that the next one takes over.
  void aProjectIsRecordedIntoUnderItsLock() {
    QTemporaryDir dir;
    const QString project = dir.filePath("lab.airmotor");
    const QStringList record = {"acquire", "--plant", "sim:low", "--signal", "prbs",
                                "--ts",    "0.055",   "--out",   project};
    QProcess first;
    first.start(QStringLiteral(AIRMOTOR_CLI),
                record + QStringList{"--duration", "60", "--realtime"});
    QVERIFY(first.waitForStarted());
    QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(project + ".lock") && QFile::exists(project), 10000);
    Run second = runCli(record + QStringList{"--duration", "1"});
    QCOMPARE(second.exitCode, 1);
    QVERIFY2(second.err.contains("lab.airmotor is in use by") &&
                 second.err.contains(QString("process %1").arg(first.processId()).toUtf8()),
             second.err.constData());
    ::kill(pid_t(first.processId()), SIGKILL);  // no chance to release it
    QVERIFY(first.waitForFinished(10000));
    QVERIFY(QFile::exists(project + ".lock"));
    Run third = runCli(record + QStringList{"--duration", "1"});
    QVERIFY2(third.exitCode == 0, third.err.constData());
    QVERIFY(!QFile::exists(project + ".lock"));  // released at the end
    // It says where the record went (the project and the data set), and leaves the project one
    // file, out of WAL mode (tests/io: TestProjectStore::recorderCommitsAsItGoes).
    QVERIFY2(third.out.contains(QString(" to %1 (data set 'prbs on sim:low").arg(project).toUtf8()),
             third.out.constData());
    QVERIFY(!QFile::exists(project + "-wal"));
  }

  // Issue 17, item 2: `airmotor salvage` saves what a damaged project still holds as a new one
  // (the reader's truth test: TestProjectStore::aDamagedProjectIsSalvaged), and refuses to
  // overwrite a file or to read one that is no project.
  void salvageKeepsWhatADamagedProjectHolds() {
    QTemporaryDir dir;
    const QString project = dir.filePath("lab.airmotor"), saved = dir.filePath("saved.airmotor");
    for (const char* seconds : {"3", "2"})
      QCOMPARE(runCli({"acquire", "--plant", "sim:low", "--signal", "prbs", "--ts", "0.055",
                       "--duration", seconds, "--out", project})
                   .exitCode,
               0);
    // The documents table's page destroyed.
    QVERIFY(airmotor::test::destroyTablePages(project, QStringLiteral("documents")));
    QVERIFY(!airmotor::readProject(project).ok());
    Run r = runCli({"salvage", "--project", project, "--out", saved, "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject json = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(json["data_sets"].toInt(), 2);
    QVERIFY(!json["problems"].toArray().isEmpty());
    for (const QJsonValue& p : json["problems"].toArray())
      QVERIFY2(p.toString().startsWith(project + ": "), qPrintable(p.toString()));
    Result<airmotor::ProjectContents> back = airmotor::readProject(saved);
    QVERIFY2(back.ok(), back.ok() ? "" : back.message().c_str());
    QCOMPARE(back->dataSets.size(), std::size_t(2));
    QCOMPARE(back->dataSets[0].data.size(), Eigen::Index(54));  // 3 s at 0.055 s
    // Nothing is overwritten; a file that is no project fails.
    QCOMPARE(runCli({"salvage", "--project", project, "--out", saved}).exitCode, 2);
    QFile text(dir.filePath("notes.airmotor"));
    QVERIFY(text.open(QIODevice::WriteOnly) && text.write("not a database\n") > 0);
    text.close();
    Run none =
        runCli({"salvage", "--project", text.fileName(), "--out", dir.filePath("x.airmotor")});
    QCOMPARE(none.exitCode, 1);
    QVERIFY2(none.err.contains("notes.airmotor") && none.err.count('\n') == 1,
             none.err.constData());
  }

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
    // Issue 19: the record carries the plant's actuator (the D/A's counts, at rest at 0), so
    // that a model of it runs with the same limits as the simulator.
    QCOMPARE(d->metadata().at("actuator.min"), std::string("-2048"));
    QCOMPARE(d->metadata().at("actuator.max"), std::string("2047"));
    QCOMPARE(d->metadata().at("actuator.rest"), std::string("0"));
    QVERIFY(actuatorOf(*d) == (Actuator{-2048.0, 2047.0, 0.0}));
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

  // --out PROJECT.airmotor: the same record as the CSV, as a complete data set of the project,
  // added to what the project holds.
  void intoAProject() {
    QTemporaryDir dir;
    const QString csv = dir.filePath("d.csv"), project = dir.filePath("lab.airmotor");
    const QStringList common = {"acquire", "--plant", "sim:low",    "--signal", "prbs",
                                "--ts",    "0.055",   "--duration", "20",       "--seed",
                                "4",       "--json",  "--out"};
    Run a = runCli(common + QStringList{csv});
    QVERIFY2(a.exitCode == 0, a.err.constData());
    Run b = runCli(common + QStringList{project});
    QVERIFY2(b.exitCode == 0, b.err.constData());
    QCOMPARE(QJsonDocument::fromJson(b.out).object()["dataset"].toString(),
             QStringLiteral("prbs on sim:low"));
    Run c = runCli(common + QStringList{project, "--name", "second"});
    QVERIFY2(c.exitCode == 0, c.err.constData());
    Run d = runCli(common + QStringList{project});
    QCOMPARE(QJsonDocument::fromJson(d.out).object()["dataset"].toString(),
             QStringLiteral("prbs on sim:low (2)"));

    Result<TimeSeries> fromCsv = readCsv(csv);
    QVERIFY(fromCsv.ok());
    Result<ProjectContents> p = readProject(project);
    QVERIFY2(p.ok(), p.ok() ? "" : p.message().c_str());
    QCOMPARE(p->dataSets.size(), std::size_t(3));
    QCOMPARE(p->dataSets[1].name, std::string("second"));
    const ProjectSeries& s = p->dataSets[0];
    QVERIFY(s.complete);
    QCOMPARE(s.data.size(), fromCsv->size());
    QCOMPARE(s.data.ts(), 0.055);
    QCOMPARE(s.data.u(), fromCsv->u());  // the CSV's shortest round-trip text is exact
    QCOMPARE(s.data.y(), fromCsv->y());
    QCOMPARE(s.data.outputs()[0].unit, std::string("rev/min"));
    QCOMPARE(s.data.metadata().at("plant"), std::string("sim:low"));
    QVERIFY(actuatorOf(s.data) == (Actuator{-2048.0, 2047.0, 0.0}));  // issue 19
  }

  // kill -9 in the middle of a paced acquisition into a project: every row committed before
  // the kill is there, the loss is within the 0.1 s flush interval (plus scheduling slack), and
  // the record is marked interrupted.
  void killedMidRecordLosesAtMostTheLastTenthOfASecond() {
    QTemporaryDir dir;
    const QString project = dir.filePath("lab.airmotor");
    const double ts = 0.01;
    QProcess p;
    p.start(QStringLiteral(AIRMOTOR_CLI),
            {"acquire", "--plant", "sim:low", "--signal", "prbs", "--ts", "0.01", "--duration",
             "60", "--realtime", "--out", project});
    QVERIFY(p.waitForStarted());
    // Watch the rows arrive; note when the first ones were seen.
    QElapsedTimer clock;
    clock.start();
    long long firstRows = 0, lastSeen = 0;
    qint64 firstAt = 0;
    while (clock.elapsed() < 20000) {
      Result<ProjectContents> sofar = readProject(project);
      const long long rows =
          sofar && !sofar->dataSets.empty() ? (long long)sofar->dataSets[0].data.size() : 0;
      if (rows > 0 && firstRows == 0) {
        firstRows = rows;
        firstAt = clock.elapsed();
      }
      lastSeen = rows;
      if (firstRows > 0 && clock.elapsed() - firstAt > 1500) break;
      QTest::qWait(50);  // the pace of a poll on the project's rows, not a wait for a result
    }
    QVERIFY2(firstRows > 0, "no rows reached the project within 20 s");
    const qint64 killedAt = clock.elapsed();
    p.kill();  // SIGKILL: no handler, no close
    QVERIFY(p.waitForFinished(5000));
    QCOMPARE(p.exitStatus(), QProcess::CrashExit);

    Result<std::vector<std::string>> interrupted = interruptedRecords(project);
    QVERIFY2(interrupted.ok(), interrupted.ok() ? "" : interrupted.message().c_str());
    QCOMPARE(*interrupted, std::vector<std::string>{"prbs on sim:low"});
    Result<ProjectContents> after = readProject(project);
    QVERIFY(after.ok());
    const long long kept = after->dataSets[0].data.size();
    QVERIFY2(kept >= lastSeen, qPrintable(QString("%1 < %2").arg(kept).arg(lastSeen)));
    // Produced by the kill: at least the rows first seen plus one per ts since (the first
    // sighting lags production, so this underestimates). Allowed loss: 0.1 s + 0.15 s slack.
    const double produced = double(firstRows) + double(killedAt - firstAt) / 1000.0 / ts;
    QVERIFY2(produced - double(kept) <= (0.1 + 0.15) / ts,
             qPrintable(QString("produced about %1, kept %2").arg(produced).arg(kept)));
    // The samples kept are the run's first ones, in order.
    QCOMPARE(after->dataSets[0].data.ts(), ts);
    QVERIFY(keepInterruptedRecord(project, "prbs on sim:low").ok());
    QVERIFY(interruptedRecords(project)->empty());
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
