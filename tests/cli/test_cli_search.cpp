// `airmotor search` (issue 18): every candidate fitted and scored on its free run,
// the least one selected and written, Akaike's criteria beside, the options checked.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <limits>

#include "cli/cli_runner.h"
#include "io/csv.h"
#include "io/model_json.h"
#include "model/arx.h"
#include "model/model.h"
#include "signal/split.h"

using namespace airmotor;
using airmotor::test::Run;
using airmotor::test::runCli;

class TestCliSearch : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    data_ = dir_.filePath("d.csv");
    Run r = airmotor::test::acquireStudyRecord(data_, "60");
    QVERIFY2(r.exitCode == 0, r.err.constData());
  }

  void searchesEveryCandidateAndSelectsTheBestFreeRun_data() {
    QTest::addColumn<QString>("score");
    QTest::addColumn<QString>("key");
    QTest::newRow("default: over the estimation part") << QString() << "estimation_mpo_mse";
    QTest::newRow("--score holdout") << "holdout"
                                     << "holdout_mpo_mse";
  }

  void searchesEveryCandidateAndSelectsTheBestFreeRun() {
    QFETCH(QString, score);
    QFETCH(QString, key);
    const QString out = dir_.filePath("best.json");
    // One network per candidate (the parameter counts below are one network's).
    QStringList args{"search", "--data", data_,   "--model",  "mlp",        "--ny",
                     "1..2",   "--nu",   "1,2",   "--hidden", "3,6",        "--epochs",
                     "30",     "--json", "--out", out,        "--restarts", "1"};
    if (!score.isEmpty()) args << "--score" << score;
    Run r = runCli(args);
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject json = QJsonDocument::fromJson(r.out).object();
    const QJsonArray candidates = json["candidates"].toArray();
    QCOMPARE(candidates.size(), 8);  // 2 ny x 2 nu x 1 nk x 2 hidden
    QCOMPARE(r.err.count('\n'), 8);  // a progress line per candidate
    double least = std::numeric_limits<double>::infinity();
    int leastAt = -1;
    for (int i = 0; i < candidates.size(); ++i) {
      const QJsonObject c = candidates[i].toObject();
      for (const char* name :
           {"ny", "nu", "nk", "hidden", "parameters", "estimation_mpo_mse", "holdout_mpo_mse",
            "holdout_osa_mse", "aic", "fpe", "stable_on_estimation", "linear_part_stable"})
        QVERIFY2(c.contains(name), name);
      // 4-2-... parameter counts: (ny + nu + 1) * hidden + hidden + 1.
      const int r0 = c["ny"].toInt() + c["nu"].toInt(), h = c["hidden"].toInt();
      QCOMPARE(c["parameters"].toInt(), (r0 + 1) * h + h + 1);
      QVERIFY(c["fpe"].toDouble() > 0);
      const bool selectable =
          c["stable_on_estimation"].toBool() && c["linear_part_stable"].toBool();
      if (selectable && c[key].toDouble() < least) {
        least = c[key].toDouble();
        leastAt = i;
      }
    }
    QCOMPARE(json["score"].toString(), score.isEmpty() ? QStringLiteral("estimation") : score);
    QCOMPARE(json["selected"].toInt(), leastAt);
    QVERIFY(json["mpo_mse_test"].toDouble() > 0);
    // The model written is the selected one.
    Result<std::unique_ptr<Model>> model = readModelJson(out);
    QVERIFY2(model.ok(), model.ok() ? "" : model.message().c_str());
    const QJsonObject chosen = candidates[leastAt].toObject();
    QCOMPARE((*model)->structure().ny, chosen["ny"].toInt());
    QCOMPARE((*model)->structure().nu, chosen["nu"].toInt());
    QCOMPARE(int((*model)->parameterCount()), chosen["parameters"].toInt());
    // Its free-run MSE over the estimation part as `validate` computes it on the same split.
    Run v = runCli({"validate", "--model", out, "--data", data_, "--json"});
    QVERIFY2(v.exitCode == 0, v.err.constData());
    const double validated = QJsonDocument::fromJson(v.out)
                                 .object()["sets"]
                                 .toObject()["estimation"]
                                 .toObject()["mpo"]
                                 .toObject()["mse"]
                                 .toDouble();
    QVERIFY2(std::abs(validated - chosen["estimation_mpo_mse"].toDouble()) <= 1e-9 * validated,
             qPrintable(QStringLiteral("%1 vs %2")
                            .arg(validated)
                            .arg(chosen["estimation_mpo_mse"].toDouble())));
  }

  // Akaike's criteria against their definitions, from an ARX fitted here on the same training
  // rows (the first 80 % of the estimation half): V = its one-step MSE there, N the rows after
  // the max lag, p its coefficients; AIC = N ln V + 2 p, FPE = V (N + p) / (N - p).
  void akaikesCriteriaFollowTheirDefinitions() {
    Run r = runCli(
        {"search", "--data", data_, "--model", "arx", "--ny", "1..3", "--nu", "1..2", "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonArray candidates = QJsonDocument::fromJson(r.out).object()["candidates"].toArray();
    QCOMPARE(candidates.size(), 6);
    Result<TimeSeries> record = readCsv(data_);
    QVERIFY(record.ok());
    const TimeSeries estimation = splitByFraction(*record, 0.5)->estimation;
    const TimeSeries train =
        estimation.slice(0, estimation.size() - std::llround(0.2 * estimation.size()));
    for (const QJsonValue& value : candidates) {
      const QJsonObject c = value.toObject();
      const NarxStructure st{c["ny"].toInt(), c["nu"].toInt(), c["nk"].toInt(), 1};
      const ArxModel arx = ArxModel::fit(st, train).value();
      const Eigen::Index lag = st.maxLag();
      const double n = double(train.size() - lag), p = double(arx.parameterCount());
      QCOMPARE(c["parameters"].toDouble(), p);
      const double v =
          (train.y() - arx.predictOsa(train)).tail(train.size() - lag).squaredNorm() / n;
      const double aic = n * std::log(v) + 2.0 * p, fpe = v * (n + p) / (n - p);
      QVERIFY2(
          std::abs(aic - c["aic"].toDouble()) < 1e-9 * std::abs(aic),
          qPrintable(QString("AIC %1, by its definition %2").arg(c["aic"].toDouble()).arg(aic)));
      QVERIFY2(
          std::abs(fpe - c["fpe"].toDouble()) < 1e-9 * fpe,
          qPrintable(QString("FPE %1, by its definition %2").arg(c["fpe"].toDouble()).arg(fpe)));
    }
  }

  void badOptionsAreUsageErrors_data() {
    QTest::addColumn<QStringList>("extra");
    QTest::addColumn<QString>("said");
    QTest::newRow("backwards range") << QStringList{"--ny", "3..1"} << "--ny";
    QTest::newRow("not a list") << QStringList{"--nu", "1,x"} << "--nu";
    QTest::newRow("no hold-out") << QStringList{"--holdout", "0"} << "--holdout";
    QTest::newRow("unknown model") << QStringList{"--model", "rnn"} << "--model";
  }
  void badOptionsAreUsageErrors() {
    QFETCH(QStringList, extra);
    QFETCH(QString, said);
    QStringList args{"search", "--data", data_};
    if (!extra.contains("--model"))
      args << "--model"
           << "arx";
    Run r = runCli(args + extra);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(said.toUtf8()), r.err.constData());
  }

 private:
  QTemporaryDir dir_;
  QString data_;
};

QTEST_GUILESS_MAIN(TestCliSearch)
#include "test_cli_search.moc"
