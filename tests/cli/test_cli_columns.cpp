// Column guessing and --resample on the command line (issue 22, item 1): without --u/--y/--t a
// command takes the columns the import dialog would, says so on stderr, and refuses, naming the
// file, the candidates and the option, when the header does not tell; --resample linear|zoh puts
// an irregular time column onto a regular grid (checked against closed-form values), and the
// error without it names the file, the line and the flag.
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <vector>

#include "cli/cli_runner.h"
#include "common/random.h"
#include "io/mat_file.h"

using airmotor::Random;
using airmotor::test::Run;
using airmotor::test::runCli;

namespace {

const QString kData = QStringLiteral(AIRMOTOR_SHARED_DATA);

bool write(const QString& path, const QByteArray& text) {
  QFile f(path);
  return f.open(QIODevice::WriteOnly) && f.write(text) == text.size();
}

// The median of the steps of t, as docs/formats.md defines it (the mean of the two middle ones
// for an even count).
double medianStep(const std::vector<double>& t) {
  std::vector<double> d;
  for (std::size_t k = 0; k + 1 < t.size(); ++k)
    d.push_back(t[k + 1] - t[k]);
  std::sort(d.begin(), d.end());
  const std::size_t m = d.size() / 2;
  return d.size() % 2 ? d[m] : 0.5 * (d[m - 1] + d[m]);
}

}  // namespace

class TestCliColumns : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QVERIFY(dir_.isValid()); }

  // The columns each data set's PROVENANCE.txt documents as input, output and time, picked
  // without a column option; the notice is one line on stderr, stdout only the JSON.
  void sharedDataSetsPickTheDocumentedColumns_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("input");
    QTest::addColumn<QString>("output");
    QTest::addColumn<QString>("time");
    QTest::addColumn<int>("samples");
    QTest::addColumn<double>("ts");
    const auto row = [](const char* file, const char* u, const char* y, int n, double ts) {
      QTest::newRow(file) << kData + "/" + file << u << y << "t_s" << n << ts;
    };
    row("cascaded-tanks/estimation.csv", "u_V", "y_V", 1024, 4.0);
    row("cascaded-tanks/test.csv", "u_V", "y_V", 1024, 4.0);
    row("coupled-electric-drives/prbs_record1.csv", "u", "z_pulley_speed", 500, 0.02);
    row("coupled-electric-drives/prbs_record2.csv", "u", "z_pulley_speed", 500, 0.02);
    row("coupled-electric-drives/prbs_record3.csv", "u", "z_pulley_speed", 500, 0.02);
    row("coupled-electric-drives/unif_record1_low_amplitude.csv", "u11", "z11_pulley_speed", 500,
        0.02);
    row("coupled-electric-drives/unif_record2_high_amplitude.csv", "u12", "z12_pulley_speed", 500,
        0.02);
    // fs = 10^7 / 2^14 Hz; the file's t_s is printed to 5 decimals (test_csv's silverbox).
    row("silverbox/SNLS80mV.csv", "V1_input_V", "V2_output_V", 131072, 16384.0 / 1e7);
  }
  void sharedDataSetsPickTheDocumentedColumns() {
    QFETCH(QString, file);
    QFETCH(QString, input);
    QFETCH(QString, output);
    QFETCH(QString, time);
    QFETCH(int, samples);
    QFETCH(double, ts);
    const QString mat = dir_.filePath("guessed.mat");
    Run r = runCli({"export", "--data", file, "--mat", mat, "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject json = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(json["inputs"].toArray(), QJsonArray({input}));
    QCOMPARE(json["outputs"].toArray(), QJsonArray({output}));
    QCOMPARE(json["samples"].toInt(), samples);
    QVERIFY2(std::abs(json["ts"].toDouble() - ts) <= 1e-7 * ts,
             qPrintable(QString::number(json["ts"].toDouble(), 'g', 17)));
    QCOMPARE(QString(r.err), file + ": using " + input + " as input, " + output + " as output, " +
                                 time + " as time\n");
  }

  // Headers that do not say which column is which are refused with exit 2, nothing written, and
  // one line naming the file, every candidate and the options to give.
  void undocumentedHeadersAreRefused_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QStringList>("candidates");
    const QStringList cylinder{"laser_V",     "pressure_V",   "force_V",
                               "position_mm", "pressure_bar", "force_N"};
    const QStringList mackeyGlass{"x_t_minus_18", "x_t_minus_12", "x_t_minus_6", "x_t",
                                  "x_t_plus_6"};
    for (const char* f : {"O-ring257_1bar.csv", "O-ring257_7bar.csv"})
      QTest::newRow(f) << kData + "/pneumatic-cylinder-friction/" + f << cylinder;
    for (const char* f : {"train.csv", "check.csv"})
      QTest::newRow(f) << kData + "/jang-mackey-glass/" + f << mackeyGlass;
  }
  void undocumentedHeadersAreRefused() {
    QFETCH(QString, file);
    QFETCH(QStringList, candidates);
    const QString out = dir_.filePath("refused.json");
    Run r = runCli({"train", "--data", file, "--model", "arx", "--out", out});
    QCOMPARE(r.exitCode, 2);
    QCOMPARE(r.err.count('\n'), 1);
    QVERIFY2(r.err.startsWith("airmotor train: " + file.toUtf8() + ": "), r.err.constData());
    QVERIFY2(r.err.contains("could be any of " + candidates.join(", ").toUtf8()),
             r.err.constData());
    QVERIFY2(r.err.contains("--u COL") && r.err.contains("--y COL"), r.err.constData());
    QVERIFY(!QFile::exists(out));
  }

  // Mackey-Glass with its documented columns given (PROVENANCE.txt: x(t-18) .. x(t) -> x(t+6))
  // reads as a static map's table: no guess, so no notice.
  void givenColumnsAreTakenAsGiven() {
    Run r = runCli({"export", "--data", kData + "/jang-mackey-glass/train.csv", "--u",
                    "x_t_minus_18,x_t_minus_12,x_t_minus_6,x_t", "--y", "x_t_plus_6", "--ts", "1",
                    "--mat", dir_.filePath("mg.mat"), "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QCOMPARE(r.err, QByteArray());
    const QJsonObject json = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(json["inputs"].toArray().size(), 4);
    QCOMPARE(json["outputs"].toArray(), QJsonArray({"x_t_plus_6"}));
    QCOMPARE(json["samples"].toInt(), 500);
  }

  // Two candidates for one role: that role alone is named, with its option; giving it lets the
  // other roles be guessed, and the notice says what was used.
  void ambiguousRoleListsItsCandidates() {
    const QString path = dir_.filePath("two_outputs.csv");
    QVERIFY(write(path, "k,t_s,u_V,y_V,y_filtered_V\n0,0,1,2,3\n1,0.5,1,2,3\n2,1,1,2,3\n"));
    const QString mat = dir_.filePath("two_outputs.mat");
    Run r = runCli({"export", "--data", path, "--mat", mat});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(path.toUtf8() + ": cannot tell which columns to take: the output "
                                            "could be any of y_V, y_filtered_V (give --y COL)"),
             r.err.constData());
    QVERIFY2(!r.err.contains("the input"), r.err.constData());
    QVERIFY(!QFile::exists(mat));
    r = runCli({"export", "--data", path, "--y", "y_filtered_V", "--mat", mat, "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QCOMPARE(QString(r.err), path + ": using u_V as input, y_filtered_V as output, t_s as time\n");
    QCOMPARE(QJsonDocument::fromJson(r.out).object()["ts"].toDouble(), 0.5);

    // Two time columns by prefix: --t is asked for.
    QVERIFY(write(path, "t_s,time_ms,u,y\n0,0,1,2\n1,1000,1,2\n"));
    r = runCli({"export", "--data", path, "--mat", mat});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("the time column could be any of t_s, time_ms (give --t COL)"),
             r.err.constData());
    // Two inputs by prefix: --u, which takes both.
    QVERIFY(write(path, "t,u1,u2,y\n0,0,1,2\n1,1,1,2\n"));
    r = runCli({"export", "--data", path, "--mat", mat});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("the input could be any of u1, u2 (give --u COL[,COL...])"),
             r.err.constData());
    r = runCli({"export", "--data", path, "--u", "u1,u2", "--mat", mat, "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QCOMPARE(r.err, QByteArray());  // y and t are the literal defaults: nothing was guessed
    QCOMPARE(QJsonDocument::fromJson(r.out).object()["inputs"].toArray(), QJsonArray({"u1", "u2"}));
  }

  // A name given without its unit suffix takes the one column that is the name and a unit
  // (--y y1 for y1_rpm), and the notice says so; two such columns are refused with both named;
  // a column the header has under that very name is taken as it is.
  void namesWithoutTheirUnitSuffix() {
    const QString path = dir_.filePath("units.csv");
    QVERIFY(write(path, "t_s,u_V,y1_rpm,y2_bar,y2x_V\n0,1,2,3,4\n0.5,1,2,3,4\n1,1,2,3,4\n"));
    const QString mat = dir_.filePath("units.mat");
    Run r = runCli(
        {"export", "--data", path, "--u", "u", "--y", "y1,y2", "--t", "t", "--mat", mat, "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QCOMPARE(QString(r.err),
             path + ": using u_V as input, y1_rpm, y2_bar as outputs, t_s as time\n");
    const QJsonObject json = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(json["inputs"].toArray(), QJsonArray({"u_V"}));
    QCOMPARE(json["outputs"].toArray(), QJsonArray({"y1_rpm", "y2_bar"}));
    QCOMPARE(json["ts"].toDouble(), 0.5);

    QVERIFY(write(path, "t,u,y_V,y_rpm\n0,1,2,3\n1,1,2,3\n"));
    r = runCli({"export", "--data", path, "--y", "y", "--mat", mat});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(
        r.err.contains(path.toUtf8() + ": --y y could be any of y_V, y_rpm (give the whole name)"),
        r.err.constData());
    // Not a unit: y_filtered is no stand-in for y.
    QVERIFY(write(path, "t,u,y_filtered\n0,1,2\n1,1,2\n"));
    r = runCli({"export", "--data", path, "--y", "y", "--mat", mat});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("column 'y'"), r.err.constData());
  }

  // Backward compatible: where the file has u, y and t they are taken, whatever else it has,
  // and nothing is said.
  void literalDefaultsWin() {
    const QString path = dir_.filePath("both.csv");
    QVERIFY(write(path, "t,u_V,u,y,y_V\n0,9,1,2,9\n0.5,9,3,4,9\n1,9,5,6,9\n"));
    Run r = runCli({"export", "--data", path, "--mat", dir_.filePath("both.mat"), "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QCOMPARE(r.err, QByteArray());
    const QJsonObject json = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(json["inputs"].toArray(), QJsonArray({"u"}));
    QCOMPARE(json["outputs"].toArray(), QJsonArray({"y"}));
    QCOMPARE(json["ts"].toDouble(), 0.5);
  }

  // train and validate with --json: stdout is exactly the JSON object, the notice on stderr.
  void jsonStaysAloneOnStdout() {
    const QString est = kData + "/cascaded-tanks/estimation.csv";
    const QString val = kData + "/cascaded-tanks/test.csv";
    const QString model = dir_.filePath("tanks.json");
    Run r = runCli(
        {"train", "--data", est, "--validation", val, "--model", "arx", "--out", model, "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(r.out, &error);
    QVERIFY2(error.error == QJsonParseError::NoError && doc.isObject(), r.out.constData());
    QCOMPARE(r.out.count('\n'), 1);
    // One notice for both files: --validation is read with the columns chosen on --data.
    QCOMPARE(QString(r.err), est + ": using u_V as input, y_V as output, t_s as time\n");
    r = runCli({"validate", "--model", model, "--data", est, "--validation", val, "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY(QJsonDocument::fromJson(r.out).object()["sets"].isObject());
    QVERIFY(r.err.startsWith(est.toUtf8() + ": using u_V as input"));
  }

  // A .mat file's variables are guessed like a CSV header's columns.
  void matVariablesAreGuessed() {
    Eigen::VectorXd u(50), y(50);
    for (Eigen::Index k = 0; k < 50; ++k) {
      u[k] = std::sin(0.1 * double(k));
      y[k] = std::cos(0.1 * double(k));
    }
    auto series = airmotor::TimeSeries::create(0.25, {{"u_V", "V", u}}, {{"y_V", "V", y}});
    QVERIFY(series.ok());
    const QString in = dir_.filePath("vars.mat");
    QVERIFY(airmotor::writeMat(in, *series).ok());
    Run r = runCli({"export", "--data", in, "--mat", dir_.filePath("vars_out.mat"), "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject json = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(json["inputs"].toArray(), QJsonArray({"u_V"}));
    QCOMPARE(json["outputs"].toArray(), QJsonArray({"y_V"}));
    QCOMPARE(json["ts"].toDouble(), 0.25);
    QCOMPARE(QString(r.err), in + ": using u_V as input, y_V as output, t as time\n");
  }

  // A jittered clock: t_k = 0.1 k + a jitter of up to +-6 % of the step, u a ramp 2 + 3 t, y a
  // step from 0 to 1 between the samples at rows 24 and 25. Refused without --resample, the
  // error naming the file, the worst step's line and both flags; with --resample linear the ramp
  // is exact and the step a linear blend; with zoh both hold the last sample at or before each
  // grid time.
  void resamplingAJitteredRecord_data() {
    QTest::addColumn<QString>("rule");
    QTest::addColumn<double>("ts");  // 0: the median step
    QTest::newRow("linear") << "linear" << 0.0;
    QTest::newRow("zoh") << "zoh" << 0.0;
    QTest::newRow("linear --ts") << "linear" << 0.25;
    QTest::newRow("zoh --ts") << "zoh" << 0.25;
  }
  void resamplingAJitteredRecord() {
    QFETCH(QString, rule);
    QFETCH(double, ts);
    Random random(7);
    std::vector<double> t;
    QByteArray text = "t,u,y\n";
    for (int k = 0; k < 60; ++k) {
      t.push_back(0.1 * k + (k == 0 ? 0.0 : random.uniform(-0.006, 0.006)));
      text += QByteArray::number(t.back(), 'g', 17) + "," +
              QByteArray::number(2.0 + 3.0 * t.back(), 'g', 17) + "," + (k >= 25 ? "1" : "0") +
              "\n";
    }
    const QString path = dir_.filePath("jitter.csv");
    QVERIFY(write(path, text));

    // The refusal: the worst step (furthest from the median, the first of equals) ends on row
    // k + 1, which is line k + 3 (the header is line 1).
    const double median = medianStep(t);
    std::size_t worst = 0;
    for (std::size_t k = 1; k + 1 < t.size(); ++k)
      if (std::abs(t[k + 1] - t[k] - median) > std::abs(t[worst + 1] - t[worst] - median))
        worst = k;
    const QString mat = dir_.filePath("jitter_" + QString(QTest::currentDataTag()) + ".mat");
    Run r = runCli({"export", "--data", path, "--mat", mat});
    QCOMPARE(r.exitCode, 1);
    const QByteArray where = path.toUtf8() + ":" + QByteArray::number(int(worst) + 3) + ": ";
    QVERIFY2(r.err.startsWith("airmotor export: " + where), r.err.constData());
    QVERIFY2(r.err.contains("irregular time steps"), r.err.constData());
    QVERIFY2(r.err.contains("--resample linear") && r.err.contains("--resample zoh"),
             r.err.constData());
    QVERIFY2(!r.err.contains("CsvReadOptions"), r.err.constData());
    QVERIFY(!QFile::exists(mat));

    QStringList args{"export", "--data", path, "--mat", mat, "--resample", rule};
    if (ts > 0) args << "--ts" << QString::number(ts);
    r = runCli(args);
    QVERIFY2(r.exitCode == 0, r.err.constData());
    airmotor::CsvReadOptions read;
    airmotor::Result<airmotor::TimeSeries> grid = airmotor::readMat(mat, read);
    QVERIFY2(grid.ok(), grid.ok() ? "" : grid.message().c_str());
    const double step = ts > 0 ? ts : median;
    QVERIFY(std::abs(grid->ts() - step) <= 1e-12);
    QCOMPARE(grid->t0(), 0.0);
    QCOMPARE(grid->size(), Eigen::Index(std::floor((t.back() - t.front()) / step)) + 1);
    const double tRise = t[25], tLast0 = t[24];
    for (Eigen::Index k = 0; k < grid->size(); ++k) {
      const double tg = double(k) * step;
      // The last sample at or before the grid time.
      std::size_t j = 0;
      while (j + 1 < t.size() && t[j + 1] <= tg)
        ++j;
      double u = 0, y = 0;
      if (rule == "zoh") {
        u = 2.0 + 3.0 * t[j];
        y = t[j] >= tRise ? 1.0 : 0.0;
      } else {
        u = 2.0 + 3.0 * tg;
        y = tg <= tLast0 ? 0.0 : tg >= tRise ? 1.0 : (tg - tLast0) / (tRise - tLast0);
      }
      QVERIFY2(std::abs(grid->u()[k] - u) <= 1e-12,
               qPrintable(QString("u at %1: %2, expected %3").arg(tg).arg(grid->u()[k]).arg(u)));
      QVERIFY2(std::abs(grid->y()[k] - y) <= 1e-12,
               qPrintable(QString("y at %1: %2, expected %3").arg(tg).arg(grid->y()[k]).arg(y)));
    }
  }

  // --resample takes linear or zoh; every command that reads data lists it.
  void resampleOptionIsChecked() {
    Run r = runCli({"export", "--data", dir_.filePath("jitter.csv"), "--mat",
                    dir_.filePath("x.mat"), "--resample", "cubic"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("--resample: expected linear or zoh, got 'cubic'"), r.err.constData());
    for (const char* command : {"train", "validate", "search", "export"}) {
      r = runCli({command, "--help"});
      QCOMPARE(r.exitCode, 0);
      QVERIFY2(r.out.contains("--resample"), command);
    }
  }

 private:
  QTemporaryDir dir_;
};

QTEST_GUILESS_MAIN(TestCliColumns)
#include "test_cli_columns.moc"
