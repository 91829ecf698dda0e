#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <map>

#include "cli/cli_runner.h"
#include "io/csv.h"

using namespace airmotor;
using airmotor::test::Run;
using airmotor::test::runCli;

namespace {

TimeSeries readInput(const QString& path) {
  CsvReadOptions options;
  options.outputColumns.clear();
  Result<TimeSeries> s = readCsv(path, options);
  if (!s) qFatal("%s", s.message().c_str());
  return *s;
}

}  // namespace

class TestCliExcite : public QObject {
  Q_OBJECT

 private slots:
  // The top-level help is made from the command table that dispatches (issue 20): every command
  // it lists answers --help with its own usage, and an unlisted name is unknown.
  void everyCommandInTheHelpHasItsUsage() {
    Run r = runCli({"--help"});
    QCOMPARE(r.exitCode, 0);
    const QString help = QString::fromUtf8(r.out);
    const QString commands = help.section(QStringLiteral("Commands:\n"), 1).section("\n\n", 0, 0);
    QStringList names;
    for (const QString& line : commands.split('\n'))
      if (line.startsWith(QStringLiteral("  ")) && line.size() > 2 && line[2] != ' ')
        names << line.mid(2).section(' ', 0, 0);
    QCOMPARE(names, (QStringList{"excite", "acquire", "train", "search", "validate", "control",
                                 "tune-schedule", "export", "paper", "salvage", "lab"}));
    for (const QString& name : names) {
      Run h = runCli({name, "--help"});
      QVERIFY2(h.exitCode == 0, qPrintable(name));
      QVERIFY2(h.out.startsWith(("usage: airmotor " + name).toUtf8()), qPrintable(name));
    }
    QCOMPARE(runCli({"bogus"}).exitCode, 2);
  }

  void helpListsExcite() {
    Run r = runCli({"--help"});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.out.contains("excite"));
    Run e = runCli({"excite", "--help"});
    QCOMPARE(e.exitCode, 0);
    QVERIFY(e.out.contains("--signal prbs|mlprbs|aprbs|step|multisine"));
  }

  // The study's PRBS: -850 / -650 DAC counts at 55 ms; one full period of a 10-bit register.
  void studyPrbsWithJson() {
    QTemporaryDir dir;
    const QString out = dir.filePath("prbs.csv");
    Run r =
        runCli({"excite", "--signal", "prbs", "--samples", "1023", "--ts", "0.055", "--min", "-850",
                "--max", "-650", "--register", "10", "--seed", "7", "--json", "--out", out});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.err.isEmpty());
    QJsonParseError error;
    const QJsonObject json = QJsonDocument::fromJson(r.out, &error).object();
    QCOMPARE(error.error, QJsonParseError::NoError);
    QCOMPARE(json["signal"].toString(), QStringLiteral("prbs"));
    QCOMPARE(json["samples"].toInt(), 1023);
    QCOMPARE(json["ts"].toDouble(), 0.055);
    QCOMPARE(json["register_length"].toInt(), 10);
    QCOMPARE(json["period_samples"].toInt(), 1023);
    QCOMPARE(json["out"].toString(), out);
    const TimeSeries s = readInput(out);
    QCOMPARE(s.size(), Eigen::Index(1023));
    QCOMPARE(s.ts(), 0.055);
    int highs = 0;
    for (Eigen::Index k = 0; k < s.size(); ++k) {
      QVERIFY(s.u()[k] == -850.0 || s.u()[k] == -650.0);
      highs += s.u()[k] == -650.0;
    }
    QCOMPARE(highs, 512);  // a maximum-length sequence has 2^(n-1) ones per period
  }

  // Issue 19: the multi-level PRBS from the command line: 5 levels over GF(5), register 4,
  // period 5^4 - 1 = 624 symbols; over one period each non-zero level 125 times, the lowest 124.
  void multilevelPrbsWithJson() {
    QTemporaryDir dir;
    const QString out = dir.filePath("ml.csv");
    Run r = runCli({"excite", "--signal", "mlprbs", "--levels", "5", "--samples", "624", "--min",
                    "-850", "--max", "-650", "--register", "4", "--json", "--out", out});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject json = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(json["signal"].toString(), QStringLiteral("mlprbs"));
    QCOMPARE(json["register_length"].toInt(), 4);
    QCOMPARE(json["period_samples"].toInt(), 624);
    const TimeSeries s = readInput(out);
    std::map<double, int> count;
    for (Eigen::Index k = 0; k < s.size(); ++k)
      ++count[s.u()[k]];
    QCOMPARE(count, (std::map<double, int>{
                        {-850, 124}, {-800, 125}, {-750, 125}, {-700, 125}, {-650, 125}}));
    Run bad = runCli({"excite", "--signal", "mlprbs", "--levels", "4", "--out", out});
    QCOMPARE(bad.exitCode, 2);
    QVERIFY2(bad.err.contains("--levels"), bad.err.constData());
  }

  void sameSeedSameFile() {
    QTemporaryDir dir;
    QStringList args{"excite", "--signal",   "aprbs", "--samples", "500", "--ts",
                     "0.55",   "--min",      "-5",    "--max",     "5",   "--hold-min",
                     "1",      "--hold-max", "5",     "--seed",    "42",  "--out"};
    QCOMPARE(runCli(args + QStringList{dir.filePath("a.csv")}).exitCode, 0);
    QCOMPARE(runCli(args + QStringList{dir.filePath("b.csv")}).exitCode, 0);
    QVERIFY(readInput(dir.filePath("a.csv")).u() == readInput(dir.filePath("b.csv")).u());
    const TimeSeries s = readInput(dir.filePath("a.csv"));
    QVERIFY(s.u().minCoeff() >= -5 && s.u().maxCoeff() <= 5);
  }

  void usageErrorsExitTwoAndNameTheOption_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("named");
    QTest::newRow("unknown option") << QStringList{"--signal", "prbs", "--bogus", "1"} << "--bogus";
    QTest::newRow("bad number") << QStringList{"--signal", "prbs", "--samples", "abc"}
                                << "--samples";
    QTest::newRow("negative samples")
        << QStringList{"--signal", "prbs", "--samples", "-3"} << "--samples";
    QTest::newRow("bad signal") << QStringList{"--signal", "chirp"} << "--signal";
    QTest::newRow("no signal") << QStringList{} << "--signal";
    QTest::newRow("missing value") << QStringList{"--signal", "prbs", "--ts"} << "--ts";
    QTest::newRow("zero ts") << QStringList{"--signal", "aprbs", "--ts", "0"} << "--ts";
    QTest::newRow("register too long")
        << QStringList{"--signal", "prbs", "--register", "40"} << "--register";
    QTest::newRow("band above the record's harmonics")
        << QStringList{"--signal", "multisine", "--samples", "100", "--fmin", "30"} << "--fmin";
    QTest::newRow("levels reversed")
        << QStringList{"--signal", "aprbs", "--min", "5", "--max", "1"} << "--min";
    QTest::newRow("holds reversed")
        << QStringList{"--signal", "aprbs", "--hold-min", "5", "--hold-max", "1"} << "--hold-min";
    QTest::newRow("no out") << QStringList{"--signal", "prbs"} << "--out";
    QTest::newRow("stray argument") << QStringList{"--signal", "prbs", "extra"} << "extra";
  }
  void usageErrorsExitTwoAndNameTheOption() {
    QFETCH(QStringList, args);
    QFETCH(QString, named);
    QTemporaryDir dir;
    const QString out = dir.filePath("x.csv");
    QStringList full = QStringList{"excite"} + args;
    if (named != "--out") full << "--out" << out;
    Run r = runCli(full);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(named.toUtf8()), r.err.constData());
    QCOMPARE(r.err.count('\n'), 1);
    QVERIFY(r.out.isEmpty());
    QVERIFY(!QFile::exists(out));
  }

  void unknownCommandIsAUsageError() {
    Run r = runCli({"frobnicate"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.err.contains("frobnicate"));
  }

  void unwritableOutputIsAFailure() {
    Run r = runCli({"excite", "--signal", "step", "--out", "/nonexistent-dir/x.csv"});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("/nonexistent-dir/x.csv"), r.err.constData());
  }
};

QTEST_MAIN(TestCliExcite)
#include "test_cli_excite.moc"
