// `airmotor export --data FILE --mat OUT.mat` and .mat files wherever a command reads data
// (DESIGN.md sections 5 and 6, issue 9): a CSV exported to .mat gives the same model and the
// same validation as the CSV itself.
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include "cli/cli_runner.h"
#include "test_skip.h"

using airmotor::test::Run;
using airmotor::test::runCli;

namespace {

QByteArray contents(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// A model file without its training time, the one thing two trainings may not share.
QByteArray withoutSeconds(const QByteArray& model) {
  QByteArray out;
  for (const QByteArray& line : model.split('\n'))
    if (!line.contains("\"seconds\"")) out += line + '\n';
  return out;
}

}  // namespace

class TestCliMat : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    csv_ = dir_.filePath("d.csv");
    Run r = runCli({"acquire", "--plant", "sim:low", "--signal", "aprbs", "--ts", "0.05",
                    "--duration", "40", "--seed", "9", "--out", csv_});
    QVERIFY2(r.exitCode == 0, r.err.constData());
  }

  void exportsWithJson() {
    const QString mat = dir_.filePath("d.mat");
    Run r = runCli({"export", "--data", csv_, "--mat", mat, "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject json = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(json["out"].toString(), mat);
    QCOMPARE(json["version"].toString(), QStringLiteral("5"));
    QCOMPARE(json["samples"].toInt(), 800);
    QCOMPARE(json["ts"].toDouble(), 0.05);
    QCOMPARE(json["inputs"].toArray(), QJsonArray({"u"}));
    QCOMPARE(json["outputs"].toArray(), QJsonArray({"y"}));
    QVERIFY(contents(mat).startsWith("MATLAB 5.0 MAT-file"));
  }

  // train and validate on the .mat equal train and validate on the CSV, to the byte.
  void sameResultsAsTheCsv_data() {
    QTest::addColumn<QString>("version");
    QTest::newRow("v5") << "5";
    QTest::newRow("v7.3") << "7.3";
  }
  void sameResultsAsTheCsv() {
    QFETCH(QString, version);
    const QString mat = dir_.filePath("same" + version + ".mat");
    Run r = runCli({"export", "--data", csv_, "--mat", mat, "--mat-version", version});
    if (version == "7.3" && r.exitCode == 1 && r.err.contains("HDF5"))
      AIRMOTOR_SKIP("this matio has no HDF5 (MAT v7.3); Debian's libmatio-dev has");
    QVERIFY2(r.exitCode == 0, r.err.constData());

    const QString fromCsv = dir_.filePath("csv" + version + ".json");
    const QString fromMat = dir_.filePath("mat" + version + ".json");
    for (const auto& [data, model] : {std::pair{csv_, fromCsv}, std::pair{mat, fromMat}}) {
      r = runCli(
          {"train", "--data", data, "--model", "arx", "--ny", "2", "--nu", "2", "--out", model});
      QVERIFY2(r.exitCode == 0, r.err.constData());
    }
    QVERIFY(contents(fromCsv).contains("\"input_unit\": \"counts\""));  // units and metadata too
    QCOMPARE(withoutSeconds(contents(fromMat)), withoutSeconds(contents(fromCsv)));

    const Run onCsv = runCli({"validate", "--model", fromCsv, "--data", csv_, "--json"});
    const Run onMat = runCli({"validate", "--model", fromCsv, "--data", mat, "--json"});
    QVERIFY2(onCsv.exitCode == 0, onCsv.err.constData());
    QVERIFY2(onMat.exitCode == 0, onMat.err.constData());
    QVERIFY(!onCsv.out.isEmpty());
    QCOMPARE(onMat.out, onCsv.out);
  }

  // A .mat file is read with the column options, and exported again.
  void matToMatWithColumns() {
    const QString mat = dir_.filePath("d.mat");
    const QString again = dir_.filePath("again.mat");
    Run r = runCli({"export", "--data", mat, "--u", "y", "--y", "u", "--mat", again, "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject json = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(json["inputs"].toArray(), QJsonArray({"y"}));
    QCOMPARE(json["outputs"].toArray(), QJsonArray({"u"}));
  }

  void errors_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<int>("exitCode");
    QTest::addColumn<QString>("message");  // the start of stderr's one line
    const QString out = "out.mat";
    QTest::newRow("no --mat") << QStringList{"--data", "d.csv"} << 2 << "airmotor export: --mat";
    QTest::newRow("bad version") << QStringList{"--data", "d.csv",         "--mat",
                                                out,      "--mat-version", "6"}
                                 << 2 << "airmotor export: --mat-version: expected 5 or 7.3";
    QTest::newRow("not .mat") << QStringList{"--data", "d.csv", "--mat", "out.csv"} << 2
                              << "airmotor export: --mat: the file name must end in .mat";
    QTest::newRow("unknown option")
        << QStringList{"--data", "d.csv", "--mat", out, "--fis", "x.fis"} << 2
        << "airmotor export: ";
    QTest::newRow("bad column") << QStringList{"--data", "d.csv", "--u", "nope", "--mat", out} << 1
                                << "airmotor export: DIR/d.csv:";
    QTest::newRow("missing file") << QStringList{"--data", "none.mat", "--mat", out} << 1
                                  << "airmotor export: DIR/none.mat: cannot open";
    QTest::newRow("missing mat variable")
        << QStringList{"--data", "d.mat", "--u", "cmd", "--mat", out} << 1
        << "airmotor export: DIR/d.mat: no variable 'cmd' (it has: t, u, y, ts, units, metadata)";
  }
  void errors() {
    QFETCH(QStringList, args);
    QFETCH(int, exitCode);
    QFETCH(QString, message);
    if (!QFile::exists(dir_.filePath("d.mat")))
      QVERIFY(runCli({"export", "--data", csv_, "--mat", dir_.filePath("d.mat")}).exitCode == 0);
    QStringList full{"export"};
    for (const QString& a : args)
      full << (a.endsWith(".csv") || a.endsWith(".mat") ? dir_.filePath(a) : a);
    const Run r = runCli(full);
    QCOMPARE(r.exitCode, exitCode);
    const QString err = QString::fromUtf8(r.err);
    QVERIFY2(err.startsWith(QString(message).replace("DIR", dir_.path())), qPrintable(err));
    QCOMPARE(err.count('\n'), 1);
    QVERIFY(r.out.isEmpty());
    QVERIFY(!QFile::exists(dir_.filePath("out.mat")));  // nothing written on failure
  }

 private:
  QTemporaryDir dir_;
  QString csv_;
};

QTEST_GUILESS_MAIN(TestCliMat)
#include "test_cli_mat.moc"
