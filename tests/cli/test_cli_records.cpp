// Several records on the command line (issue 22, item 2): --data and --validation repeated, as a
// folder, a quoted pattern or the words the shell expands one into; every file read with the
// columns guessed on the first (here named with units, t_s, u_V, y_rpm, and no column option
// given); refusals that name the file and the column; and the truth of the issue: ARX on two runs
// of a known difference equation recovers it, the runs joined into one file do not.
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <cstdio>

#include "cli/cli_runner.h"
#include "common/random.h"

using airmotor::Random;
using airmotor::test::Run;
using airmotor::test::runCli;

namespace {

// A noise-free run of y(k) = 1.2 y(k-1) - 0.5 y(k-2) + 0.7 u(k-1) + 0.3 u(k-2) + 0.25 from
// y(0) = y(1) = y0 on random steps in [lo, hi): its rows "u,y".
std::vector<QByteArray> runRows(int n, std::uint64_t seed, double y0, double lo, double hi) {
  Random random(seed);
  const auto size = static_cast<std::size_t>(n);
  std::vector<double> u(size), y(size, y0);
  for (std::size_t k = 0; k < u.size(); ++k)
    u[k] = k % 4 == 0 ? random.uniform(lo, hi) : u[k - 1];
  for (std::size_t k = 2; k < y.size(); ++k)
    y[k] = 1.2 * y[k - 1] - 0.5 * y[k - 2] + 0.7 * u[k - 1] + 0.3 * u[k - 2] + 0.25;
  std::vector<QByteArray> rows;
  char line[96];
  for (std::size_t k = 0; k < u.size(); ++k) {
    std::snprintf(line, sizeof line, "%.17g,%.17g", u[k], y[k]);
    rows.emplace_back(line);
  }
  return rows;
}

// CSV text: the lines `preamble`, the header `header` (t, u, y columns), then the rows with the
// time k ts before each.
QByteArray csvOf(const std::vector<QByteArray>& rows, const char* header = "t_s,u_V,y_rpm",
                 double ts = 0.1, const char* preamble = "") {
  QByteArray text = QByteArray(preamble) + header + "\n";
  for (std::size_t k = 0; k < rows.size(); ++k)
    text += QByteArray::number(double(k) * ts, 'g', 10) + ',' + rows[k] + '\n';
  return text;
}

QByteArray runCsv(int n, std::uint64_t seed, double y0, double lo, double hi,
                  const char* header = "t_s,u_V,y_rpm", double ts = 0.1,
                  const char* preamble = "") {
  return csvOf(runRows(n, seed, y0, lo, hi), header, ts, preamble);
}

bool write(const QString& path, const QByteArray& text) {
  QFile f(path);
  return f.open(QIODevice::WriteOnly) && f.write(text) == text.size();
}

QJsonObject json(const Run& r) {
  return QJsonDocument::fromJson(r.out).object();
}

}  // namespace

class TestCliRecords : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QVERIFY(QDir(dir_.path()).mkdir("runs"));
    run1_ = dir_.filePath("runs/run1.csv");
    run2_ = dir_.filePath("runs/run2.csv");
    QVERIFY(write(run1_, runCsv(200, 1, 0.0, -1.0, 1.0)));
    QVERIFY(write(run2_, runCsv(100, 2, 9.0, 2.0, 3.0)));
    QVERIFY(write(dir_.filePath("runs/notes.txt"), "not a data file\n"));
    val_ = dir_.filePath("val.csv");
    QVERIFY(write(val_, runCsv(120, 3, 4.0, 0.0, 2.0)));
    // The two runs joined into one file, as a concatenation would: the join is wrong.
    std::vector<QByteArray> rows = runRows(200, 1, 0.0, -1.0, 1.0);
    for (const QByteArray& row : runRows(100, 2, 9.0, 2.0, 3.0))
      rows.push_back(row);
    joined_ = dir_.filePath("joined.csv");
    QVERIFY(write(joined_, csvOf(rows)));
  }
  // Truth (b) on the command line: fitted as two records, ARX holds the equation (its one-step
  // error is rounding); the joined file's rows across the join spoil it.
  void arxOnTwoRunsRecoversTheEquation() {
    const QString out = dir_.filePath("two.json");
    Run r = runCli({"train", "--data", run1_, "--data", run2_, "--validation", val_, "--model",
                    "arx", "--json", "--out", out});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    // The columns are guessed once, on the first file, and said so.
    QCOMPARE(r.err.count("using u_V as input, y_rpm as output, t_s as time"), 1);
    QVERIFY(r.err.contains("run1.csv"));
    const QJsonObject two = json(r);
    QVERIFY2(two["osa_mse_train"].toDouble() < 1e-18, r.out.constData());
    QVERIFY2(two["mpo_mse_test"].toDouble() < 1e-16, r.out.constData());
    const QJsonArray estimation = two["records"].toObject()["estimation"].toArray();
    QCOMPARE(estimation.size(), 2);
    QCOMPARE(estimation[0].toObject()["name"].toString(), run1_);
    QCOMPARE(estimation[1].toObject()["samples"].toDouble(), 100.0);
    QCOMPARE(two["records"].toObject()["test"].toArray()[0].toObject()["name"].toString(), val_);
    // The model file lists the records it was trained on.
    QFile model(out);
    QVERIFY(model.open(QIODevice::ReadOnly));
    const QJsonArray listed =
        QJsonDocument::fromJson(model.readAll()).object()["data"].toObject()["records"].toArray();
    QCOMPARE(listed.size(), 2);
    QCOMPARE(listed[1].toObject()["name"].toString(), run2_);

    r = runCli({"train", "--data", joined_, "--validation", val_, "--model", "arx", "--json",
                "--out", dir_.filePath("joined.json")});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY2(json(r)["osa_mse_train"].toDouble() > 1e-4, r.out.constData());
    QVERIFY(!json(r).contains("records"));  // one record: the output as it always was
  }

  // --split cuts the records end to end (here inside run1: 150 of 300 samples); validate takes
  // the model's columns and split, no option but the files; horizon 1 is OSA and mpo the free
  // run, per set pooled, with each record's own figures.
  void validateOnRecordsWithTheModelsColumns() {
    const QString model = dir_.filePath("split.json");
    Run r = runCli({"train", "--data", run1_, run2_, "--model", "arx", "--json", "--out", model});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject parts = json(r)["records"].toObject();
    QCOMPARE(parts["estimation"].toArray().size(), 1);
    QCOMPARE(parts["estimation"].toArray()[0].toObject()["samples"].toDouble(), 150.0);
    QCOMPARE(parts["test"].toArray().size(), 2);
    QCOMPARE(parts["test"].toArray()[0].toObject()["first"].toDouble(), 150.0);

    r = runCli({"validate", "--model", model, "--data", val_, "--horizons", "1,10,mpo", "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY(!json(r)["sets"].toObject()["test"].toObject().contains("records"));

    const QString residuals = dir_.filePath("residuals.csv");
    r = runCli({"validate", "--model", model, "--data", run1_, "--data", run2_, "--horizons",
                "1,10,mpo", "--json", "--residuals", residuals});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject test = json(r)["sets"].toObject()["test"].toObject();
    const QJsonArray records = test["records"].toArray();
    QCOMPARE(records.size(), 2);
    QCOMPARE(records[1].toObject()["name"].toString(), run2_);
    // Pooled: n is the records' scored samples (2 initial conditions each).
    const double n = test["mpo"].toObject()["n"].toDouble();
    QCOMPARE(n, (50.0 - 2.0) + (100.0 - 2.0));
    QCOMPARE(records[0].toObject()["mpo"].toObject()["n"].toDouble() +
                 records[1].toObject()["mpo"].toObject()["n"].toDouble(),
             n);
    const QJsonObject horizons = test["horizons"].toObject();
    for (const char* key : {"mse", "n"}) {
      QCOMPARE(horizons["1"].toObject()[key].toDouble(), test["osa"].toObject()[key].toDouble());
      QCOMPARE(horizons["mpo"].toObject()[key].toDouble(), test["mpo"].toObject()[key].toDouble());
    }
    QFile file(residuals);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QByteArray header = file.readLine();
    QVERIFY2(header.trimmed().endsWith(",record"), header.constData());
    QCOMPARE(file.readAll().count((run2_ + "\n").toUtf8()), 100);
  }

  // A folder, a quoted pattern, the shell's expansion of one and repeated options are the same
  // records in the same order.
  void foldersPatternsAndRepeatsAreTheSameRecords() {
    const QString runs = dir_.filePath("runs");
    const QList<QStringList> forms{{"--data", run1_, "--data", run2_},
                                   {"--data", run1_, run2_},
                                   {"--data", runs},
                                   {"--data", runs + "/run*.csv"}};
    QJsonObject first;
    for (const QStringList& form : forms) {
      Run r = runCli(
          QStringList{"train", "--model", "arx", "--json", "--out", dir_.filePath("f.json")} +
          form);
      QVERIFY2(r.exitCode == 0, qPrintable(form.join(' ') + ": " + r.err));
      QJsonObject o = json(r);
      o.remove("train_seconds");
      if (first.isEmpty())
        first = o;
      else
        QCOMPARE(o, first);
    }
    for (const QString& empty : {runs + "/nothing*.csv", dir_.filePath("nowhere/*.csv")}) {
      Run r =
          runCli({"train", "--model", "arx", "--data", empty, "--out", dir_.filePath("f.json")});
      QCOMPARE(r.exitCode, 2);
      QVERIFY2(r.err.contains(empty.toUtf8()), r.err.constData());
    }
  }

  // Refusals name the file and the column (or the sample times); nothing is written.
  void refusesRecordsThatDoNotMatch_data() {
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<QStringList>("words");
    QTest::newRow("other column name")
        << runCsv(50, 4, 0.0, 0.0, 1.0, "t_s,u_mV,y_rpm") << QStringList{"odd.csv", "'u_V'"};
    QTest::newRow("sample time 2x") << runCsv(50, 4, 0.0, 0.0, 1.0, "t_s,u_V,y_rpm", 0.2)
                                    << QStringList{"odd.csv", "0.2 s", "0.1 s"};
    QTest::newRow("unit") << runCsv(50, 4, 0.0, 0.0, 1.0, "t_s,u_V,y_rpm", 0.1, "# unit.u_V=mV\n")
                          << QStringList{"odd.csv", "'u_V'", "mV"};
  }
  void refusesRecordsThatDoNotMatch() {
    QFETCH(QByteArray, text);
    QFETCH(QStringList, words);
    const QString odd = dir_.filePath("odd.csv");
    QVERIFY(write(odd, text));
    const QString out = dir_.filePath("refused.json");
    for (const char* option : {"--data", "--validation"}) {
      QStringList args{"train", "--model", "arx", "--data", run1_, option, odd, "--out", out};
      if (QString(option) == "--validation")
        args.insert(4, run2_);  // two --data files, then the odd one
      Run r = runCli(args);
      QCOMPARE(r.exitCode, 1);
      for (const QString& word : words)
        QVERIFY2(r.err.contains(word.toUtf8()), qPrintable(word + " in: " + r.err));
      QVERIFY(!QFile::exists(out));
    }
  }

  // The structure search on two records: every candidate on the records, the best holds the
  // equation.
  void searchesOverSeveralRecords() {
    Run r = runCli({"search", "--data", run1_, "--data", run2_, "--validation", val_, "--model",
                    "arx", "--ny", "1..2", "--nu", "1..2", "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject o = json(r);
    const QJsonObject best = o["candidates"].toArray()[o["selected"].toInt()].toObject();
    QCOMPARE(best["ny"].toInt(), 2);
    QCOMPARE(best["nu"].toInt(), 2);
    QVERIFY2(o["mpo_mse_test"].toDouble() < 1e-16, r.out.constData());
    QCOMPARE(o["records"].toObject()["estimation"].toArray().size(), 2);
  }

 private:
  QTemporaryDir dir_;
  QString run1_, run2_, val_, joined_;
};

QTEST_GUILESS_MAIN(TestCliRecords)
#include "test_cli_records.moc"
