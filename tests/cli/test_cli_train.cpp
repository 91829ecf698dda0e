#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include "cli/cli_runner.h"
#include "common/random.h"
#include "io/csv.h"
#include "io/model_json.h"
#include "train/fit.h"

using namespace airmotor;
using airmotor::test::Run;
using airmotor::test::runCli;

class TestCliTrain : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    data_ = dir_.filePath("d.csv");
    Run r = airmotor::test::acquireStudyRecord(data_, "60");
    QVERIFY2(r.exitCode == 0, r.err.constData());
  }

  // Issue 4's "done when": the JSON of DESIGN.md section 6 for an LM-trained MLP.
  void mlpWithLevenbergMarquardt() {
    const QString out = dir_.filePath("mlp.json");
    Run r = runCli({"train", "--data", data_, "--model", "mlp", "--algorithm", "lm", "--epochs",
                    "40", "--json", "--out", out});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject json = QJsonDocument::fromJson(r.out).object();
    for (const char* key : {"train_seconds", "epochs", "stop_reason", "osa_mse_train",
                            "osa_mse_test", "mpo_mse_test", "parameters"})
      QVERIFY2(json.contains(key), key);
    // By default kDefaultMlpRestarts starts of 4 regressors, 15 tansig, 1 linear; those kept
    // side by side in one network (members x 15 x 5 + members x 15 + 1).
    QCOMPARE(kDefaultMlpRestarts, 16);
    const int members = int(json["ensemble_members"].toArray().size());
    QVERIFY2(members >= 2 && members <= 16, qPrintable(QString::number(members)));
    QCOMPARE(json["parameters"].toInt(), members * 15 * 5 + members * 15 + 1);
    QCOMPARE(runCli({"train", "--data", data_, "--model", "mlp", "--checks", "test", "--out",
                     dir_.filePath("x.json")})
                 .exitCode,
             2);
    QVERIFY(json["epochs"].toInt() >= 1 && json["epochs"].toInt() <= 40);
    // One network, as before the defaults combined starts: the 91 parameters of the study's.
    Run one = runCli({"train", "--data", data_, "--model", "mlp", "--epochs", "40", "--restarts",
                      "1", "--json", "--out", dir_.filePath("one.json")});
    QVERIFY2(one.exitCode == 0, one.err.constData());
    const QJsonObject single = QJsonDocument::fromJson(one.out).object();
    QCOMPARE(single["parameters"].toInt(), 91);
    QVERIFY(single["ensemble_members"].toArray().isEmpty());
    QCOMPARE(runCli({"train", "--data", data_, "--model", "mlp", "--ensemble", "--no-ensemble",
                     "--out", dir_.filePath("x.json")})
                 .exitCode,
             2);
    QVERIFY(json["osa_mse_test"].toDouble() > 0);
    // Better than predicting the mean speed of the record (rev/min squared).
    Result<TimeSeries> d = readCsv(data_);
    const double variance = (d->y().array() - d->y().mean()).square().mean();
    QVERIFY2(json["osa_mse_test"].toDouble() < 0.2 * variance,
             qPrintable(QString("%1 vs %2").arg(json["osa_mse_test"].toDouble()).arg(variance)));
    Result<std::unique_ptr<Model>> model = readModelJson(out);
    QVERIFY2(model.ok(), model.ok() ? "" : model.message().c_str());
    QCOMPARE((*model)->type(), std::string("narx-mlp"));
  }

  // Issue 22, item 3: `train --y y1,y2` fits a model per output into one file and `validate`
  // reports each output. Two first-order plants, y2 fed by y1, in columns with units (the
  // columns guessed nowhere: given); ARX members recover them, so the joint free run of the
  // test half is exact. A command of one output refuses the file, naming it.
  void severalOutputsTrainAndValidate() {
    const QString data = dir_.filePath("two.csv");
    {
      QFile f(data);
      QVERIFY(f.open(QIODevice::WriteOnly));
      Random random(4);
      double u1 = 0, u2 = 0, y1 = 0.2, y2 = -0.1;
      f.write("t_s,u1_V,u2_V,y1_m,y2_m\n");
      for (int k = 0; k < 400; ++k) {
        f.write(QString("%1,%2,%3,%4,%5\n")
                    .arg(k * 0.1)
                    .arg(u1, 0, 'g', 17)
                    .arg(u2, 0, 'g', 17)
                    .arg(y1, 0, 'g', 17)
                    .arg(y2, 0, 'g', 17)
                    .toUtf8());
        const double n1 = 0.8 * y1 + 0.5 * u1, n2 = 0.6 * y2 - 0.3 * u2 + 0.4 * y1;
        y1 = n1;
        y2 = n2;
        if (k % 7 == 0) u1 = random.uniform(-1, 1);
        if (k % 4 == 0) u2 = random.uniform(-1, 1);
      }
    }
    const QString out = dir_.filePath("two.json");
    Run r = runCli({"train", "--data", data, "--u", "u1_V,u2_V", "--y", "y1_m,y2_m", "--t", "t_s",
                    "--model", "arx", "--ny", "1", "--nu", "1", "--json", "--out", out});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject json = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(json["model"].toString(), QStringLiteral("mimo"));
    const QJsonArray outputs = json["outputs"].toArray();
    QCOMPARE(outputs.size(), 2);
    QCOMPARE(outputs[1].toObject()["name"].toString(), QStringLiteral("y2_m"));
    for (const QJsonValue& o : outputs)
      QVERIFY2(o.toObject()["mpo_mse_test"].toDouble() < 1e-20,
               QJsonDocument(o.toObject()).toJson().constData());

    // validate takes the columns from the model file.
    const QString residuals = dir_.filePath("two_residuals.csv");
    r = runCli({"validate", "--model", out, "--data", data, "--horizons", "1,10,mpo", "--json",
                "--residuals", residuals});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY2(r.err.contains("y1_m, y2_m as outputs"), r.err.constData());
    const QJsonArray validated = QJsonDocument::fromJson(r.out).object()["outputs"].toArray();
    QCOMPARE(validated.size(), 2);
    for (const QJsonValue& o : validated) {
      const QJsonObject mpo = o.toObject()["sets"].toObject()["test"].toObject()["mpo"].toObject();
      QVERIFY(mpo["fit_percent"].toDouble() > 99.9999);
      QCOMPARE(mpo["diverged"].toBool(), false);
      const QJsonObject horizons =
          o.toObject()["sets"].toObject()["test"].toObject()["horizons"].toObject();
      QCOMPARE(horizons.keys(), (QStringList{"1", "10", "mpo"}));
      QCOMPARE(horizons["mpo"].toObject()["mse"].toDouble(), mpo["mse"].toDouble());
    }
    // The residual file: every output's columns, its errors the measured minus the prediction.
    const Result<TimeSeries> written = readCsv(residuals, [] {
      CsvReadOptions o;
      o.inputColumns = {"out_y2_m", "mpo_y2_m"};
      o.outputColumns = {"e_mpo_y2_m"};
      return o;
    }());
    QVERIFY2(written.ok(), written.ok() ? "" : written.message().c_str());
    const Eigen::VectorXd gap =
        written->inputs()[0].values - written->inputs()[1].values - written->y();
    QVERIFY(gap.cwiseAbs().maxCoeff() <= 1e-12);
    // The structure search takes one output, and says how to go on.
    r = runCli({"search", "--data", data, "--u", "u1_V,u2_V", "--y", "y1_m,y2_m", "--t", "t_s",
                "--model", "arx", "--ny", "1..2", "--nu", "1"});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("--y y1_m"), r.err.constData());
    // One output's commands refuse it; nk = 0 is refused with its reason.
    r = runCli({"control", "--plant", out, "--setpoint", "1", "--kp", "1", "--ki", "1",
                "--duration", "1", "--out", dir_.filePath("c.csv")});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("\"mimo\"") && r.err.contains("two.json"), r.err.constData());
    r = runCli({"train", "--data", data, "--u", "u1_V,u2_V", "--y", "y1_m,y2_m", "--t", "t_s",
                "--model", "arx", "--nk", "0", "--out", dir_.filePath("nk0.json")});
    QVERIFY(r.exitCode != 0);
    QVERIFY2(r.err.contains("nk >= 1"), r.err.constData());
    QVERIFY(!QFile::exists(dir_.filePath("nk0.json")));
  }

  // Issue 18: the hold-out (default 0.2 for the networks, 0 for ARX) and what the JSON says of it.
  void theHoldOutDrivesTrainingAndIsReported() {
    const QString out = dir_.filePath("held.json");
    Run r = runCli({"train", "--data", data_, "--model", "mlp", "--hidden", "5", "--epochs", "60",
                    "--restarts", "3", "--json", "--out", out});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QJsonObject json = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(json["holdout"].toDouble(), 0.2);
    QVERIFY(json["holdout_osa_mse"].toDouble() > 0);
    QVERIFY(json["holdout_mpo_mse"].toDouble() >= json["holdout_osa_mse"].toDouble() * 0.5);
    QVERIFY(json["selected_restart"].toInt() >= 0 && json["selected_restart"].toInt() < 3);
    r = runCli({"train", "--data", data_, "--model", "mlp", "--hidden", "5", "--epochs", "20",
                "--holdout", "0", "--json", "--out", out});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    json = QJsonDocument::fromJson(r.out).object();
    QVERIFY(json.contains("holdout_mpo_mse") && json["holdout_mpo_mse"].isNull());
    QCOMPARE(json["holdout"].toDouble(), 0.0);
    r = runCli({"train", "--data", data_, "--model", "arx", "--json", "--out", out});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QCOMPARE(QJsonDocument::fromJson(r.out).object()["holdout"].toDouble(), 0.0);
    for (const char* bad : {"1", "-0.1", "x"}) {
      r = runCli({"train", "--data", data_, "--model", "mlp", "--holdout", bad, "--out", out});
      QCOMPARE(r.exitCode, 2);
      QVERIFY2(r.err.contains("--holdout"), r.err.constData());
    }
  }

  // Issue 18: --algorithm br reports the effective number of parameters; --weight-decay is LM's.
  void bayesianRegularisationAndWeightDecay() {
    const QString out = dir_.filePath("br.json");
    Run r = runCli({"train", "--data", data_, "--model", "mlp", "--hidden", "5", "--algorithm",
                    "br", "--epochs", "50", "--json", "--out", out});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QJsonObject json = QJsonDocument::fromJson(r.out).object();
    const double gamma = json["effective_parameters"].toDouble();
    QVERIFY2(gamma > 0 && gamma < json["parameters"].toDouble(), r.out.constData());
    r = runCli({"train", "--data", data_, "--model", "mlp", "--hidden", "5", "--weight-decay",
                "0.01", "--epochs", "20", "--json", "--out", out});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY(QJsonDocument::fromJson(r.out).object()["effective_parameters"].isNull());
    r = runCli({"train", "--data", data_, "--model", "mlp", "--algorithm", "br", "--lm-strategy",
                "trust-region", "--out", out});
    QCOMPARE(r.exitCode, 2);
    r = runCli({"train", "--data", data_, "--model", "mlp", "--weight-decay", "-1", "--out", out});
    QCOMPARE(r.exitCode, 2);
  }

  // Issue 21, item 2: Levenberg-Marquardt defaults to the trust region (the same model, bit for
  // bit, as asking for it), and trainlm is another model; br and weight decay keep trainlm.
  void theTrustRegionIsTheDefault() {
    const auto train = [this](QStringList extra) {
      const QString out = dir_.filePath("lm.json");
      Run r = runCli(QStringList{"train", "--data", data_, "--model", "mlp", "--hidden", "4",
                                 "--epochs", "15", "--holdout", "0", "--json", "--out", out} +
                     extra);
      return std::pair(r.exitCode,
                       QJsonDocument::fromJson(r.out).object().value("osa_mse_train").toDouble());
    };
    const auto [code, byDefault] = train({});
    QCOMPARE(code, 0);
    QCOMPARE(train({"--lm-strategy", "trust-region"}).second, byDefault);
    QVERIFY(train({"--lm-strategy", "trainlm"}).second != byDefault);
    QCOMPARE(train({"--weight-decay", "0.001"}).first, 0);  // takes trainlm, not refused
  }

  // Issue 18: an ANFIS with more parameters than half the training samples is refused (exit 1,
  // the way out named) unless --force; its ridge is chosen on the hold-out unless given;
  // --progress reports on stderr.
  void anfisRefusesNonsenseAndChoosesItsRidge() {
    const QString out = dir_.filePath("big.json");
    // 3 MFs on 4 regressors: 81 rules, 441 parameters; about 430 training samples.
    Run r = runCli({"train", "--data", data_, "--model", "anfis", "--mfs", "3", "--epochs", "2",
                    "--out", out});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("441 parameters") && r.err.contains("--init subclust") &&
                 r.err.contains("--force"),
             r.err.constData());
    QVERIFY(!QFile::exists(out));
    r = runCli({"train", "--data", data_, "--model", "anfis", "--mfs", "3", "--epochs", "2",
                "--force", "--json", "--out", out});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QCOMPARE(QJsonDocument::fromJson(r.out).object()["parameters"].toInt(), 441);
    r = runCli({"train", "--data", data_, "--model", "anfis", "--epochs", "5", "--progress",
                "--json", "--out", out});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const double ridge = QJsonDocument::fromJson(r.out).object()["ridge"].toDouble();
    QVERIFY2(ridge == 1e-9 || ridge == 1e-7 || ridge == 1e-5 || ridge == 1e-3 || ridge == 1e-1,
             r.out.constData());
    QVERIFY2(r.err.contains("airmotor train: epoch 5/5, training MSE ") &&
                 r.err.contains("held-out MSE"),
             r.err.constData());
    r = runCli({"train", "--data", data_, "--model", "anfis", "--epochs", "5", "--ridge", "1e-6",
                "--json", "--out", out});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QCOMPARE(QJsonDocument::fromJson(r.out).object()["ridge"].toDouble(), 1e-6);
  }

  // ANFIS (issue 6): 2 gbell MFs on each of the 4 regressors, 16 rules: 24 premise and 80
  // consequent parameters; hybrid learning by default; the saved model validates.
  void anfisWithHybridLearning() {
    const QString out = dir_.filePath("anfis.json");
    Run r = runCli({"train", "--data", data_, "--model", "anfis", "--mfs", "2", "--epochs", "30",
                    "--json", "--out", out});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject json = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(json["parameters"].toInt(), 104);
    QCOMPARE(json["model"].toString(), QString("anfis"));
    Result<TimeSeries> d = readCsv(data_);
    const double variance = (d->y().array() - d->y().mean()).square().mean();
    QVERIFY(json["osa_mse_train"].toDouble() < 0.05 * variance);
    r = runCli({"validate", "--model", out, "--data", data_, "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    r = runCli({"train", "--data", data_, "--model", "anfis", "--algorithm", "lm", "--out", out});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("hybrid"), r.err.constData());
    r = runCli({"train", "--data", data_, "--model", "anfis", "--mf", "sigmoid", "--out", out});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("--mf"), r.err.constData());
  }

  // A noise-free linear system is an ARX model: the fit predicts it exactly.
  void arxRecoversALinearSystem() {
    const QString file = dir_.filePath("linear.csv");
    QFile f(file);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("# ts=0.1\nu,y\n");
    double y1 = 0, y2 = 0, u1 = 0;
    Random random(3);
    for (int k = 0; k < 400; ++k) {
      const double u = random.uniform(-1, 1);
      const double y = 1.5 * y1 - 0.7 * y2 + 0.5 * u1;
      f.write(QByteArray::number(u, 'g', 17) + ',' + QByteArray::number(y, 'g', 17) + '\n');
      y2 = y1;
      y1 = y;
      u1 = u;
    }
    f.close();
    Run r = runCli(
        {"train", "--data", file, "--model", "arx", "--json", "--out", dir_.filePath("arx.json")});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject json = QJsonDocument::fromJson(r.out).object();
    QVERIFY2(json["osa_mse_test"].toDouble() < 1e-20, r.out.constData());
    QVERIFY2(json["mpo_mse_test"].toDouble() < 1e-16, r.out.constData());
  }

  void errors_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<int>("code");
    QTest::addColumn<QString>("named");
    QTest::newRow("unknown model") << QStringList{"--model", "svm"} << 2 << "--model";
    QTest::newRow("bad hidden") << QStringList{"--model", "mlp", "--hidden", "ten"} << 2
                                << "--hidden";
    QTest::newRow("bad split") << QStringList{"--model", "mlp", "--split", "1.5"} << 2 << "--split";
    QTest::newRow("missing column")
        << QStringList{"--model", "mlp", "--y", "speed"} << 1 << "speed";
  }
  void errors() {
    QFETCH(QStringList, args);
    QFETCH(int, code);
    QFETCH(QString, named);
    const QString out = dir_.filePath("never.json");
    Run r = runCli(QStringList{"train", "--data", data_} + args + QStringList{"--out", out});
    QCOMPARE(r.exitCode, code);
    QVERIFY2(r.err.contains(named.toUtf8()), r.err.constData());
    QCOMPARE(r.err.count('\n'), 1);
    QVERIFY(!QFile::exists(out));
  }

 private:
  QTemporaryDir dir_;
  QString data_;
};

QTEST_MAIN(TestCliTrain)
#include "test_cli_train.moc"
