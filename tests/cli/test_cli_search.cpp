// `airmotor search` (issue 18): every candidate fitted and scored on its free run,
// the least one selected and written, or the mean of the best (--combine), Akaike's criteria
// beside, the options checked.
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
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
    // One network per candidate (the parameter counts below are one network's), the selected
    // one written alone.
    QStringList args{"search", "--data", data_,        "--model", "mlp",       "--ny", "1..2",
                     "--nu",   "1,2",    "--hidden",   "3,6",     "--epochs",  "30",   "--json",
                     "--out",  out,      "--restarts", "1",       "--combine", "1"};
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
    QVERIFY(json["combined"].isNull());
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

  // The default for an MLP: the mean of the 5 best-scored candidates, written as one model of
  // their widest lags. Each member is trained again by `airmotor train` with the same options
  // (the same fit); the written model's one-step prediction is the mean of theirs, and its free
  // run over the estimation part is what the JSON says.
  void combinesTheBestCandidates() {
    const QString out = dir_.filePath("mean.json");
    const QStringList common{"--data",   data_, "--model",    "mlp",
                             "--epochs", "30",  "--restarts", "1"};
    Run r = runCli(QStringList{"search", "--ny", "1..3", "--nu", "1,2", "--hidden", "3", "--json",
                               "--out", out} +
                   common);
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject json = QJsonDocument::fromJson(r.out).object();
    const QJsonArray candidates = json["candidates"].toArray();
    QCOMPARE(candidates.size(), 6);
    std::vector<std::pair<double, int>> ranked;  // the selectable ones by score
    for (int i = 0; i < candidates.size(); ++i) {
      const QJsonObject c = candidates[i].toObject();
      if (c["stable_on_estimation"].toBool() && c["linear_part_stable"].toBool())
        ranked.push_back({c["estimation_mpo_mse"].toDouble(), i});
    }
    std::sort(ranked.begin(), ranked.end());
    QVERIFY2(ranked.size() >= 2, "too few selectable candidates to combine");
    const QJsonObject combined = json["combined"].toObject();
    const QJsonArray members = combined["members"].toArray();
    QVERIFY2(!members.isEmpty(), r.out.constData());
    // The best five within 10x the least score (kEnsembleScoreScreen; on this record the
    // first of the rest is at 50x); their mean is selectable here, so none is dropped.
    int within = 0;
    for (const auto& [score, index] : ranked)
      within += score <= 10.0 * ranked.front().first ? 1 : 0;
    QVERIFY(within >= 2);
    QCOMPARE(members.size(), std::min(5, within));
    QCOMPARE(json["selected"].toInt(), ranked.front().second);
    int ny = 0, oldest = 0, nk = 1000;
    for (int k = 0; k < members.size(); ++k) {
      QCOMPARE(members[k].toInt(), ranked[std::size_t(k)].second);
      const QJsonObject c = candidates[members[k].toInt()].toObject();
      ny = std::max(ny, c["ny"].toInt());
      nk = std::min(nk, c["nk"].toInt());
      oldest = std::max(oldest, c["nk"].toInt() + c["nu"].toInt());
    }
    Result<std::unique_ptr<Model>> model = readModelJson(out);
    QVERIFY2(model.ok(), model.ok() ? "" : model.message().c_str());
    QCOMPARE((*model)->structure().ny, ny);
    QCOMPARE((*model)->structure().nk, nk);
    QCOMPARE((*model)->structure().nu, oldest - nk);
    QCOMPARE(combined["ny"].toInt(), ny);
    QCOMPARE(int((*model)->parameterCount()), combined["parameters"].toInt());
    // The members, trained alone, and every model's one-step predictions of the estimation part.
    const auto predictions = [this](const QString& file, const char* column) {
      const QString residuals = dir_.filePath("r.csv");
      Run v = runCli(
          {"validate", "--model", file, "--data", data_, "--residuals", residuals, "--json"});
      std::vector<double> values;
      if (v.exitCode != 0) return std::make_pair(values, v.out);
      QFile f(residuals);
      if (!f.open(QIODevice::ReadOnly)) return std::make_pair(values, v.out);
      const QList<QByteArray> header = f.readLine().trimmed().split(',');
      const qsizetype set = header.indexOf("set"), value = header.indexOf(column);
      while (!f.atEnd()) {
        const QList<QByteArray> cells = f.readLine().trimmed().split(',');
        if (set >= 0 && value >= 0 && cells.size() > value && cells[set] == "estimation")
          values.push_back(cells[value].toDouble());
      }
      return std::make_pair(values, v.out);
    };
    const auto [mean, validated] = predictions(out, "osa");
    QVERIFY(!mean.empty());
    std::vector<double> expected(mean.size(), 0.0);
    for (const QJsonValue& index : members) {
      const QJsonObject c = candidates[index.toInt()].toObject();
      const QString file = dir_.filePath("member.json");
      Run t = runCli(QStringList{"train", "--ny", QString::number(c["ny"].toInt()), "--nu",
                                 QString::number(c["nu"].toInt()), "--hidden",
                                 QString::number(c["hidden"].toInt()), "--out", file} +
                     common);
      QVERIFY2(t.exitCode == 0, t.err.constData());
      const std::vector<double> own = predictions(file, "osa").first;
      QCOMPARE(own.size(), mean.size());
      for (std::size_t k = 0; k < own.size(); ++k)
        expected[k] += own[k] / double(members.size());
    }
    double worst = 0.0;
    for (std::size_t k = std::size_t((*model)->structure().maxLag()); k < mean.size(); ++k)
      worst = std::max(worst, std::abs(mean[k] - expected[k]));
    QVERIFY2(worst <= 1e-6, qPrintable(QStringLiteral("largest difference %1").arg(worst)));
    const double freeRun = QJsonDocument::fromJson(validated)
                               .object()["sets"]
                               .toObject()["estimation"]
                               .toObject()["mpo"]
                               .toObject()["mse"]
                               .toDouble();
    const double reported = combined["estimation_mpo_mse"].toDouble();
    QVERIFY2(std::abs(freeRun - reported) <= 1e-9 * freeRun,
             qPrintable(QStringLiteral("%1 vs %2").arg(freeRun).arg(reported)));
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
    QTest::newRow("combine none") << QStringList{"--model", "mlp", "--combine", "0"} << "--combine";
    QTest::newRow("combine arx") << QStringList{"--combine", "3"} << "combine";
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
