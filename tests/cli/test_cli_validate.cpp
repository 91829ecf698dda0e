// `airmotor validate` (DESIGN.md section 6): the JSON's every key for both parts and both
// predictions, the residuals file, the metrics recomputed independently from that file, and the
// verdicts of issue 18, item 2: a diverged free run and an unstable ARX model are flagged.
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <map>
#include <vector>

#include "cli/cli_runner.h"
#include "common/random.h"
#include "io/csv.h"

using airmotor::Random;
using airmotor::test::Run;
using airmotor::test::runCli;

class TestCliValidate : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    data_ = dir_.filePath("d.csv");
    model_ = dir_.filePath("m.json");
    Run r = runCli({"acquire", "--plant", "sim:low", "--signal", "aprbs", "--ts", "0.05",
                    "--duration", "60", "--seed", "4", "--out", data_});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    r = runCli({"train", "--data", data_, "--model", "mlp", "--epochs", "30", "--out", model_});
    QVERIFY2(r.exitCode == 0, r.err.constData());
  }

  // An ensemble leaves out a start whose free run of its training data is over 10x the best
  // start's. On this record the start of seed 6, checked on the hold-out as one network is, fits
  // its training data worse than the mean speed does (a free-run fit below 0 % on the
  // estimation part), yet its held-out free run is fine: 8 starts (seeds 1-8) checked on the
  // hold-out leave it out, and the defaults (kDefaultMlpRestarts starts checked on the whole
  // estimation part) fit the estimation part's free run as the good starts do.
  void theDefaultEnsembleLeavesOutAStartThatFailedOnItsTrainingData() {
    const auto fitPercent = [this](const QString& model) {
      const Run v = runCli({"validate", "--model", model, "--data", data_, "--json"});
      return QJsonDocument::fromJson(v.out)
          .object()["sets"]
          .toObject()["estimation"]
          .toObject()["mpo"]
          .toObject()["fit_percent"]
          .toDouble();
    };
    const QString six = dir_.filePath("six.json");
    Run r = runCli({"train", "--data", data_, "--model", "mlp", "--epochs", "30", "--restarts", "1",
                    "--seed", "6", "--out", six});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY2(fitPercent(six) < 0.0, qPrintable(QString::number(fitPercent(six))));
    r = runCli({"train", "--data", data_, "--model", "mlp", "--epochs", "30", "--restarts", "8",
                "--checks", "holdout", "--json", "--out", dir_.filePath("eight.json")});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonArray members =
        QJsonDocument::fromJson(r.out).object()["ensemble_members"].toArray();
    QVERIFY(members.size() >= 2 && members.size() < 8);
    QVERIFY(!members.contains(5));  // seed 1 + 5
    const double eight = fitPercent(dir_.filePath("eight.json"));
    QVERIFY2(eight > 80.0, qPrintable(QString::number(eight)));
    QVERIFY2(fitPercent(model_) > 80.0, qPrintable(QString::number(fitPercent(model_))));
  }

  void jsonHasEveryMetricAndTest() {
    const QString residuals = dir_.filePath("r.csv");
    Run r = runCli({"validate", "--model", model_, "--data", data_, "--lags", "15", "--json",
                    "--residuals", residuals});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject root = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(root.keys(), QStringList({"sets"}));  // no poles: an MLP has none
    const QJsonObject sets = root["sets"].toObject();
    QCOMPARE(sets.keys(), QStringList({"estimation", "test"}));
    for (const QString set : {"estimation", "test"}) {
      for (const QString kind : {"osa", "mpo"}) {
        const QJsonObject m = sets[set].toObject()[kind].toObject();
        QCOMPARE(m["diverged"], QJsonValue(false));
        QVERIFY(!m.contains("verdict"));
        for (const char* key : {"n", "itae", "iae", "ise", "sse", "mse", "rmse", "ndei",
                                "fit_percent", "r2", "max_abs_error"})
          QVERIFY2(m[key].isDouble(), qPrintable(set + " " + kind + " " + key));
        const double n = m["n"].toDouble();
        QCOMPARE(n, 600.0 - 2.0);  // 60 s at 0.05 s, halved, minus the 2 initial conditions
        QVERIFY(std::abs(m["mse"].toDouble() - m["sse"].toDouble() / n) <=
                1e-12 * m["mse"].toDouble());
        const QJsonObject tests = m["tests"].toObject();
        QCOMPARE(tests.keys(), QStringList({"ee", "eeu", "u2e", "u2e2", "ue"}));
        for (const QString& t : tests.keys()) {
          const QJsonObject test = tests[t].toObject();
          const QJsonArray lags = test["lags"].toArray();
          QCOMPARE(lags.size(), t == "eeu" ? 16 : 31);
          QCOMPARE(lags.first().toInt(), t == "eeu" ? 0 : -15);
          QCOMPARE(test["values"].toArray().size(), lags.size());
          QVERIFY(std::abs(test["band"].toDouble() - 1.96 / std::sqrt(n)) < 1e-12);
          QVERIFY(test["pass"].isBool());
          for (const QJsonValue lag : test["outside"].toArray()) {
            const int i = lag.toInt() - lags.first().toInt();
            QVERIFY(std::abs(test["values"].toArray()[i].toDouble()) > test["band"].toDouble());
          }
          // The verdict from the values (docs/validation.md): lags outside (ee: tau > 0 only)
          // within allowed_outside, none beyond the limit.
          int count = 0;
          bool beyond = false;
          for (int i = 0; i < lags.size(); ++i) {
            if (t == "ee" && lags[i].toInt() <= 0) continue;
            const double v = std::abs(test["values"].toArray()[i].toDouble());
            count += v > test["band"].toDouble();
            beyond = beyond || v > test["limit"].toDouble();
          }
          QCOMPARE(test["pass"].toBool(), count <= test["allowed_outside"].toInt() && !beyond);
        }
      }
    }
    // The residuals file, read back independently: MSE, IAE and fit % of the test part's OSA.
    QFile f(residuals);
    QVERIFY(f.open(QIODevice::ReadOnly));
    // The first eight columns as before issue 22, then scored and the record's channels.
    QCOMPARE(f.readLine().trimmed(), QByteArray("t,set,u,y,osa,mpo,e_osa,e_mpo,scored,in_u,out_y"));
    std::vector<double> y, e;
    int rows = 0;
    while (!f.atEnd()) {
      const QList<QByteArray> c = f.readLine().trimmed().split(',');
      QCOMPARE(c.size(), 11);
      ++rows;
      if (c[1] != "test") continue;
      QCOMPARE(c[6].toDouble(), c[3].toDouble() - c[4].toDouble());
      y.push_back(c[3].toDouble());
      e.push_back(c[6].toDouble());
    }
    QCOMPARE(rows, 1200);
    y.erase(y.begin(), y.begin() + 2);  // the initial conditions are not scored
    e.erase(e.begin(), e.begin() + 2);
    double sse = 0, iae = 0, mean = 0, spread = 0;
    for (std::size_t k = 0; k < e.size(); ++k) {
      sse += e[k] * e[k];
      iae += std::abs(e[k]) * 0.05;
      mean += y[k] / double(y.size());
    }
    for (double v : y)
      spread += (v - mean) * (v - mean);
    const QJsonObject osa = sets["test"].toObject()["osa"].toObject();
    QVERIFY(std::abs(osa["mse"].toDouble() - sse / double(e.size())) <= 1e-9 * sse);
    QVERIFY(std::abs(osa["iae"].toDouble() - iae) <= 1e-9 * iae);
    const double fit = 100.0 * (1.0 - std::sqrt(sse) / std::sqrt(spread));
    QVERIFY(std::abs(osa["fit_percent"].toDouble() - fit) <= 1e-9 * std::abs(fit));
  }

  // Issue 18, item 2: y(k) = 1.2 y(k-1) + b u(k-1) + c (normalised units) has the pole 1.2; its
  // free run leaves the estimation output's range widened by one span, and says so.
  // --horizons: each horizon's report under "horizons" by name; horizon 1 is the OSA report
  // and "mpo" the free run's (to rounding: computed one step at a time), the horizons between
  // them in between; a bad list is a usage error naming the option and the item.
  void horizonsBetweenOneStepAndTheFreeRun() {
    Run r =
        runCli({"validate", "--model", model_, "--data", data_, "--horizons", "1,5,mpo", "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject sets = QJsonDocument::fromJson(r.out).object()["sets"].toObject();
    for (const QString set : {"estimation", "test"}) {
      const QJsonObject s = sets[set].toObject();
      const QJsonObject h = s["horizons"].toObject();
      QCOMPARE(h.keys(), QStringList({"1", "5", "mpo"}));
      const auto rmse = [](const QJsonObject& m) { return m["rmse"].toDouble(); };
      const auto close = [](double a, double b) {
        return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b));
      };
      QVERIFY(close(rmse(h["1"].toObject()), rmse(s["osa"].toObject())));
      QVERIFY(close(rmse(h["mpo"].toObject()), rmse(s["mpo"].toObject())));
      QCOMPARE(h["5"].toObject()["n"], s["osa"].toObject()["n"]);
      QVERIFY(h["5"].toObject()["tests"].toObject().contains("ee"));
    }
    Run text = runCli({"validate", "--model", model_, "--data", data_, "--horizons", "3"});
    QVERIFY2(text.exitCode == 0, text.err.constData());
    QVERIFY2(text.out.contains("test       3-step n="), text.out.constData());
    Run bad = runCli({"validate", "--model", model_, "--data", data_, "--horizons", "1,0"});
    QCOMPARE(bad.exitCode, 2);
    QVERIFY2(bad.err.contains("--horizons") && bad.err.contains("'0'"), bad.err.constData());
  }

  void unstableArxIsFlagged() {
    const QString stable = arxWithPole(1.2, "unstable.json", nullptr);
    QVERIFY(!stable.isEmpty());
    Run r = runCli({"validate", "--model", stable, "--data", data_, "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject root = QJsonDocument::fromJson(r.out).object();
    const QJsonArray poles = root["poles"].toArray();
    QCOMPARE(poles.size(), 1);
    QVERIFY(std::abs(poles[0].toObject()["re"].toDouble() - 1.2) <= 1e-12);
    QCOMPARE(poles[0].toObject()["im"].toDouble(), 0.0);
    QCOMPARE(root["stable"], QJsonValue(false));
    QVERIFY(root["stability"].toString().contains("unstable"));
    const QJsonObject sets = root["sets"].toObject();
    for (const QString set : {"estimation", "test"}) {
      const QJsonObject osa = sets[set].toObject()["osa"].toObject();
      QCOMPARE(osa["diverged"], QJsonValue(false));
      const QJsonObject mpo = sets[set].toObject()["mpo"].toObject();
      QCOMPARE(mpo["diverged"], QJsonValue(true));
      QVERIFY2(mpo["verdict"].toString().contains("leaves"), qPrintable(mpo["verdict"].toString()));
      // The existing keys stay: the numbers are there, and every test fails with the reason.
      for (const char* key : {"n", "mse", "rmse", "fit_percent", "max_abs_error"})
        QVERIFY2(mpo[key].isDouble(), key);
      const QJsonObject tests = mpo["tests"].toObject();
      QCOMPARE(tests.keys(), QStringList({"ee", "eeu", "u2e", "u2e2", "ue"}));
      for (const QString& t : tests.keys()) {
        QCOMPARE(tests[t].toObject()["pass"], QJsonValue(false));
        QVERIFY(tests[t].toObject()["reason"].toString().contains("diverged"));
        QVERIFY(!tests[t].toObject()["values"].toArray().isEmpty());
      }
    }
    r = runCli({"validate", "--model", stable, "--data", data_});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY2(r.out.contains("DIVERGED: The free-run prediction leaves"), r.out.constData());
    QVERIFY2(r.out.contains("poles of A(q): 1.2: UNSTABLE"), r.out.constData());
  }

  void nonFiniteFreeRunIsFlagged() {
    const QString model = arxWithPole(1000.0, "overflow.json", nullptr);
    QVERIFY(!model.isEmpty());
    Run r = runCli({"validate", "--model", model, "--data", data_, "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject mpo = QJsonDocument::fromJson(r.out)
                                .object()["sets"]
                                .toObject()["test"]
                                .toObject()["mpo"]
                                .toObject();
    QVERIFY(mpo["error"].toString().contains("not finite"));
    QCOMPARE(mpo["diverged"], QJsonValue(true));
    QVERIFY(!mpo["verdict"].toString().isEmpty());
    const QJsonObject tests = mpo["tests"].toObject();
    QCOMPARE(tests.size(), 5);
    for (const QString& t : tests.keys()) {
      QCOMPARE(tests[t].toObject()["pass"], QJsonValue(false));
      QVERIFY(tests[t].toObject()["reason"].toString().contains("diverged"));
    }
  }

  void stableArxIsNotFlagged() {
    double pole = 0;
    const QString model = arxWithPole(std::nan(""), "stable.json", &pole);
    QVERIFY(!model.isEmpty());
    QVERIFY(std::abs(pole) < 1.0);
    Run r = runCli({"validate", "--model", model, "--data", data_, "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject root = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(root["stable"], QJsonValue(true));
    QVERIFY(!root.contains("stability"));
    QCOMPARE(root["poles"].toArray().size(), 1);
    // ny = 1: the pole is a_1 itself.
    QVERIFY(std::abs(root["poles"].toArray()[0].toObject()["re"].toDouble() - pole) <= 1e-12);
    for (const QString set : {"estimation", "test"})
      for (const QString kind : {"osa", "mpo"}) {
        const QJsonObject m = root["sets"].toObject()[set].toObject()[kind].toObject();
        QCOMPARE(m["diverged"], QJsonValue(false));
        for (const QJsonValue t : m["tests"].toObject())
          QVERIFY(!t.toObject().contains("reason"));
      }
    r = runCli({"validate", "--model", model, "--data", data_});
    QVERIFY(r.out.contains(": stable (every |pole| < 1)"));
    QVERIFY(!r.out.contains("DIVERGED"));
  }

  // Issue 19: a free run on data outside the model's training data says so. A test record held
  // at an input far outside the training record's range is outside on every sample (share 1);
  // a model file without data.coverage has no share.
  void freeRunOutsideTheTrainingDataIsMeasured() {
    const airmotor::TimeSeries train = airmotor::readCsv(data_).value();
    const double lo = train.u().minCoeff(), hi = train.u().maxCoeff();
    const QString far = dir_.filePath("far.csv");
    {
      QFile f(far);
      QVERIFY(f.open(QIODevice::WriteOnly));
      QByteArray text = "t,u,y\n";
      for (int k = 0; k < 200; ++k)
        text += QByteArray::number(0.05 * k, 'g', 17) + "," +
                QByteArray::number(hi + 10 * (hi - lo), 'g', 17) + ",0\n";
      f.write(text);
    }
    Run r = runCli({"validate", "--model", model_, "--data", data_, "--validation", far, "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject sets = QJsonDocument::fromJson(r.out).object()["sets"].toObject();
    const auto share = [&sets](const char* set) {
      return sets[set].toObject()["mpo"].toObject()["outside_training_share"];
    };
    QCOMPARE(share("test").toDouble(), 1.0);
    QVERIFY(share("estimation").toDouble() >= 0.0 && share("estimation").toDouble() < 0.5);
    Run text = runCli({"validate", "--model", model_, "--data", data_, "--validation", far});
    QVERIFY2(text.out.contains("100 % of the test part"), text.out.constData());

    // Without the data block: no share.
    QFile in(model_);
    QVERIFY(in.open(QIODevice::ReadOnly));
    QJsonObject json = QJsonDocument::fromJson(in.readAll()).object();
    json.remove("data");
    const QString bare = dir_.filePath("bare.json");
    QFile out(bare);
    QVERIFY(out.open(QIODevice::WriteOnly));
    out.write(QJsonDocument(json).toJson());
    out.close();
    r = runCli({"validate", "--model", bare, "--data", data_, "--validation", far, "--json", "--ts",
                "0.05"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY(!QJsonDocument::fromJson(r.out)
                 .object()["sets"]
                 .toObject()["test"]
                 .toObject()["mpo"]
                 .toObject()
                 .contains("outside_training_share"));
  }

  // Issue 22, item 5: the residuals file of a two-input ARX model whose parameters the test sets
  // (identity normalisation), so that the one-step prediction is computed here independently:
  // y^(k) = a1 y(k-1) + a2 y(k-2) + b11 u1(k-1) + b12 u1(k-2) + b21 u2(k-1) + b22 u2(k-2) + c.
  // The scored rows are exactly those from maxLag (+ --skip) on, as many as the reported n; every
  // input and the output are written; and the tests against the second input (tests_by_input)
  // are phi_u2'e' recomputed from the file.
  void residualsMarkScoredRowsAndEveryChannel_data() {
    QTest::addColumn<int>("skip");
    QTest::newRow("no skip") << 0;
    QTest::newRow("skip 3") << 3;
  }
  void residualsMarkScoredRowsAndEveryChannel() {
    QFETCH(int, skip);
    const QString data = dir_.filePath("two_inputs.csv");
    {
      QFile f(data);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write("t,u1,u2,y\n");
      Random random(22);
      double y1 = 0, y2 = 0, u1p = 0, u2p = 0;
      for (int k = 0; k < 400; ++k) {
        const double u1 = random.uniform(-1, 1), u2 = random.uniform(-1, 1);
        const double y = 0.6 * y1 - 0.2 * y2 + 0.5 * std::tanh(u1p) + 0.3 * u2p * u2p +
                         random.uniform(-0.05, 0.05);
        f.write(QByteArray::number(0.1 * k, 'g', 17) + "," + QByteArray::number(u1, 'g', 17) + "," +
                QByteArray::number(u2, 'g', 17) + "," + QByteArray::number(y, 'g', 17) + "\n");
        y2 = y1;
        y1 = y;
        u1p = u1;
        u2p = u2;
      }
    }
    const QString model = dir_.filePath("two_inputs.json");
    Run r = runCli({"train", "--data", data, "--u", "u1,u2", "--model", "arx", "--ny", "2", "--nu",
                    "2", "--out", model});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const double p[] = {0.5, -0.25, 0.4, 0.1, -0.3, 0.2, 0.05};  // a1 a2 b11 b12 b21 b22 c
    {
      QFile f(model);
      QVERIFY(f.open(QIODevice::ReadOnly));
      QJsonObject m = QJsonDocument::fromJson(f.readAll()).object();
      f.close();
      const QJsonObject identity{{"x_min", -1}, {"x_max", 1}, {"y_min", -1}, {"y_max", 1}};
      m["normalisation"] = QJsonObject{{"inputs", QJsonArray{identity, identity}},
                                       {"outputs", QJsonArray{identity}}};
      QJsonArray parameters;
      for (double v : p)
        parameters.append(v);
      QCOMPARE(m["parameters"].toArray().size(), parameters.size());
      m["parameters"] = parameters;
      QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
      f.write(QJsonDocument(m).toJson());
    }
    const QString residuals = dir_.filePath("two_inputs_residuals.csv");
    r = runCli({"validate", "--model", model, "--data", data, "--u", "u1,u2", "--skip",
                QString::number(skip), "--residuals", residuals, "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject sets = QJsonDocument::fromJson(r.out).object()["sets"].toObject();

    QFile f(residuals);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readLine().trimmed(),
             QByteArray("t,set,u,y,osa,mpo,e_osa,e_mpo,scored,in_u1,in_u2,out_y"));
    struct Row {
      double t, u, y, osa, eOsa, u1, u2, yOut;
      bool scored;
    };
    std::map<QString, std::vector<Row>> bySet;
    while (!f.atEnd()) {
      const QList<QByteArray> c = f.readLine().trimmed().split(',');
      QCOMPARE(c.size(), 12);
      QVERIFY(c[8] == "1" || c[8] == "0");
      bySet[QString(c[1])].push_back({c[0].toDouble(), c[2].toDouble(), c[3].toDouble(),
                                      c[4].toDouble(), c[6].toDouble(), c[9].toDouble(),
                                      c[10].toDouble(), c[11].toDouble(), c[8] == "1"});
    }
    QCOMPARE(bySet.size(), std::size_t{2});
    const int from = 2 + skip;  // maxLag = max(ny, nk + nu - 1) = 2
    for (const auto& [set, rows] : bySet) {
      QCOMPARE(rows.size(), std::size_t{200});
      int scored = 0;
      for (std::size_t k = 0; k < rows.size(); ++k) {
        const Row& w = rows[k];
        QCOMPARE(w.scored, int(k) >= from);
        scored += w.scored;
        QCOMPARE(w.u, w.u1);  // u is the first input
        QCOMPARE(w.y, w.yOut);
        if (k < 2) continue;
        const Row &p1 = rows[k - 1], &p2 = rows[k - 2];
        const double yhat = p[0] * p1.y + p[1] * p2.y + p[2] * p1.u1 + p[3] * p2.u1 + p[4] * p1.u2 +
                            p[5] * p2.u2 + p[6];
        QVERIFY2(std::abs(w.osa - yhat) <= 1e-12, qPrintable(QString::number(w.osa - yhat)));
        QVERIFY(std::abs(w.eOsa - (w.y - yhat)) <= 1e-12);
      }
      const QJsonObject osa = sets[set].toObject()["osa"].toObject();
      QCOMPARE(osa["n"].toDouble(), double(scored));

      // tests_by_input: u1's are "tests"; u2's ue is phi_u2'e' of the scored rows.
      const QJsonArray byInput = osa["tests_by_input"].toArray();
      QCOMPARE(byInput.size(), 2);
      QCOMPARE(byInput[0].toObject()["input"].toString(), QString("u1"));
      QCOMPARE(byInput[1].toObject()["input"].toString(), QString("u2"));
      QCOMPARE(byInput[0].toObject()["tests"].toObject(), osa["tests"].toObject());
      const QJsonObject ue = byInput[1].toObject()["tests"].toObject()["ue"].toObject();
      std::vector<double> e, u;
      for (const Row& w : rows)
        if (w.scored) {
          e.push_back(w.eOsa);
          u.push_back(w.u2);
        }
      const auto centred = [](std::vector<double> v) {
        double mean = 0;
        for (double x : v)
          mean += x / double(v.size());
        for (double& x : v)
          x -= mean;
        return v;
      };
      e = centred(e);
      u = centred(u);
      double see = 0, suu = 0;
      for (std::size_t k = 0; k < e.size(); ++k) {
        see += e[k] * e[k];
        suu += u[k] * u[k];
      }
      const QJsonArray lags = ue["lags"].toArray(), values = ue["values"].toArray();
      QCOMPARE(lags.size(), 41);
      for (int i = 0; i < lags.size(); ++i) {
        const int tau = lags[i].toInt();
        double sum = 0;
        for (int k = 0; k < int(e.size()); ++k)
          if (k + tau >= 0 && k + tau < int(e.size()))
            sum += u[std::size_t(k)] * e[std::size_t(k + tau)];
        QVERIFY2(std::abs(values[i].toDouble() - sum / std::sqrt(see * suu)) <= 1e-9,
                 qPrintable(QString("lag %1").arg(tau)));
      }
      // Against u2 the values differ from those against u1: it is another test.
      QVERIFY(byInput[1].toObject()["tests"].toObject()["ue"] != osa["tests"].toObject()["ue"]);
    }
  }

  // Issue 22, item 4: validate takes the columns, sample time and split the model file records,
  // refuses data without its columns (naming the file, the column and the model), and warns
  // where the data's sample time or columns differ.
  void theModelsDataAreTheDefaults() {
    const airmotor::TimeSeries record = airmotor::readCsv(data_).value();
    const auto write = [this, &record](const QString& name, const QByteArray& head, bool withTime,
                                       double ts) {
      const QString path = dir_.filePath(name);
      QFile f(path);
      if (!f.open(QIODevice::WriteOnly)) return QString();
      QByteArray text = head;
      for (Eigen::Index k = 0; k < record.size(); ++k)
        text += (withTime ? QByteArray::number(ts * double(k), 'g', 17) + "," : QByteArray()) +
                QByteArray::number(record.u()[k], 'g', 17) + "," +
                QByteArray::number(record.y()[k], 'g', 17) + "\n";
      f.write(text);
      return path;
    };
    const QString named = write("named.csv", "time_s,valve,speed\n", true, 0.05);
    const QString model = dir_.filePath("named.json");
    Run r = runCli({"train", "--data", named, "--u", "valve", "--y", "speed", "--t", "time_s",
                    "--model", "arx", "--split", "0.6", "--out", model});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QFile modelFile(model);
    QVERIFY(modelFile.open(QIODevice::ReadOnly));
    const QJsonObject block =
        QJsonDocument::fromJson(modelFile.readAll()).object()["data"].toObject();
    QCOMPARE(block["input_columns"].toArray(), QJsonArray({"valve"}));
    QCOMPARE(block["split"].toDouble(), 0.6);

    // No column options: the model's; its split too (the estimation part is 60 % of the rows).
    r = runCli({"validate", "--model", model, "--data", named, "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY2(r.err.contains("using valve as input, speed as output") &&
                 r.err.contains("the columns of " + model.toUtf8()),
             r.err.constData());
    QVERIFY2(!r.err.contains("warning"), r.err.constData());
    const int estimationRows = QJsonDocument::fromJson(r.out)
                                   .object()["sets"]
                                   .toObject()["estimation"]
                                   .toObject()["osa"]
                                   .toObject()["n"]
                                   .toInt();
    QCOMPARE(estimationRows, int(std::floor(0.6 * double(record.size()))) - 2);  // lags 2

    // Without a time column or a '# ts=' line, the model's sample time.
    const QString bare = write("bare.csv", "valve,speed\n", false, 0.0);
    r = runCli({"validate", "--model", model, "--data", bare, "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY2(!r.err.contains("warning"), r.err.constData());

    // Another sample time: validated, with a warning.
    const QString slow = write("slow.csv", "time_s,valve,speed\n", true, 0.1);
    r = runCli({"validate", "--model", model, "--data", slow, "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY2(r.err.contains("warning: " + slow.toUtf8() +
                            " is sampled every 0.1 s, the model's data every 0.05 s"),
             r.err.constData());

    // The model's input missing: refused, naming the file, the column and the model.
    const QString renamed = write("renamed.csv", "time_s,valve_V,speed\n", true, 0.05);
    r = runCli({"validate", "--model", model, "--data", renamed, "--json"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(renamed.toUtf8() + ": has no column 'valve', an input of the data " +
                            model.toUtf8() + " was trained on"),
             r.err.constData());
    QVERIFY(r.out.isEmpty());
    // ... unless another is given, which is then compared with the model's.
    r = runCli({"validate", "--model", model, "--data", renamed, "--u", "valve_V", "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY2(r.err.contains("input columns are valve_V, the model's valve"), r.err.constData());
  }

  void humanReadableSummary() {
    Run r = runCli({"validate", "--model", model_, "--data", data_});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY(r.out.contains("estimation OSA"));
    QVERIFY(r.out.contains("test       MPO"));
    QVERIFY(r.out.contains("tests: ee "));
  }

  void errorsNameTheCulprit() {
    Run r = runCli({"validate", "--model", dir_.filePath("missing.json"), "--data", data_});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("missing.json"), r.err.constData());
    r = runCli({"validate", "--model", model_, "--data", data_, "--lags", "-3"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("--lags"), r.err.constData());
    r = runCli({"validate", "--model", model_});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("--data"), r.err.constData());
    // A record with two inputs does not fit a one-input model: named, and nothing asserts.
    const QString two = dir_.filePath("two.csv");
    QFile f(two);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("# ts=0.05\nu,u2,y\n");
    Random random(1);
    for (int k = 0; k < 200; ++k)
      f.write(QByteArray::number(random.uniform(-1, 1)) + ",1," +
              QByteArray::number(random.uniform(0, 100)) + "\n");
    f.close();
    r = runCli({"validate", "--model", model_, "--data", two, "--u", "u,u2"});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("input"), r.err.constData());
    // Too short for the lags.
    r = runCli({"validate", "--model", model_, "--data", two, "--u", "u", "--lags", "150"});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("samples"), r.err.constData());
  }

 private:
  // An ARX(1, 1) trained on the record and saved as `name`, with a_1 (the pole) replaced by
  // `pole` unless that is NaN; `fitted` receives the a_1 the file holds. Empty on failure.
  QString arxWithPole(double pole, const QString& name, double* fitted) {
    const QString path = dir_.filePath(name);
    Run r = runCli(
        {"train", "--data", data_, "--model", "arx", "--ny", "1", "--nu", "1", "--out", path});
    if (r.exitCode != 0) return {};
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    QJsonObject model = QJsonDocument::fromJson(f.readAll()).object();
    f.close();
    QJsonArray parameters = model["parameters"].toArray();
    if (!std::isnan(pole)) parameters[0] = pole;
    if (fitted) *fitted = parameters[0].toDouble();
    model["parameters"] = parameters;
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate)) return {};
    f.write(QJsonDocument(model).toJson());
    return path;
  }

  QTemporaryDir dir_;
  QString data_;
  QString model_;
};

QTEST_GUILESS_MAIN(TestCliValidate)
#include "test_cli_validate.moc"
