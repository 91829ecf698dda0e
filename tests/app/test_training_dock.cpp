// The Training dock trains off the GUI thread and shows every epoch (issue 4).
#include <qcustomplot.h>
#include <QDoubleSpinBox>
#include <QListWidget>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include "docks/training_dock.h"
#include "io/csv.h"
#include "io/model_json.h"
#include "model/narx_mlp.h"
#include "plot/training_plot.h"
#include "simulator_record.h"
#include "train/fit.h"
#include "workbench/main_window.h"

using namespace airmotor;
using airmotor::test::simulatorRecord;

class TestTrainingDock : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void trainsAModelWithOnePointPerEpoch() {
    MainWindow window;
    window.show();
    window.showDataSet(simulatorRecord(), "sim.csv");
    TrainingDock* dock = window.trainingDock();
    FitOptions o;
    o.hidden = {5};
    o.epochs = 15;
    dock->setOptions(o);
    QSignalSpy added(dock, &TrainingDock::modelAdded);
    QSignalSpy finished(dock, &TrainingDock::trainingFinished);
    QVERIFY2(dock->train(), qPrintable(dock->statusText()));
    QVERIFY(dock->isTraining());
    QVERIFY(finished.wait(60000));
    QCOMPARE(finished.first().first().toBool(), true);
    QCOMPARE(added.count(), 1);
    QCOMPARE(int(dock->models().size()), 1);
    const TrainingDock::TrainedModel& m = dock->models().front();
    QCOMPARE(m.model->type(), std::string("narx-mlp"));
    QCOMPARE(m.model->parameterCount(), Eigen::Index(4 * 5 + 5 + 5 + 1));
    QVERIFY(m.testMse > 0);
    // One point per reported epoch: epoch 0 (the initial weights) to the last.
    QCOMPARE(dock->plot()->trainGraph()->data()->size(), int(m.summary.history.size()));
    QCOMPARE(m.summary.history.back().epoch, m.summary.epochs);
    QCOMPARE(dock->plot()->trainGraph()->data()->at(0)->key, 0.0);
    QVERIFY(m.summary.epochs >= 1 && m.summary.epochs <= 15);
    QCOMPARE(dock->findChild<QListWidget*>()->count(), 1);
    QTemporaryDir dir;
    QCOMPARE(dock->saveModel(0, dir.filePath("m.json")), QString());
    QVERIFY(readModelJson(dir.filePath("m.json")).ok());
  }

  // Issue 18 from the dock: the linear bypass and the ensemble of the restarts train what the
  // engine trains with the same options on the same parts (the same bits), a mean of the
  // members' networks side by side, and both settings go into the project's settings and back.
  void trainsAnEnsembleOfBypassNetworks() {
    MainWindow window;
    window.showDataSet(simulatorRecord(), "sim.csv");
    TrainingDock* dock = window.trainingDock();
    FitOptions o = dock->options();
    o.hidden = {4};
    o.epochs = 10;
    o.restarts = 3;
    o.linear = true;
    o.ensemble = true;
    dock->setOptions(o);
    const QJsonObject settings = dock->settingsJson();
    QCOMPARE(settings["linear"].toBool(), true);
    QCOMPARE(settings["ensemble"].toBool(), true);
    QSignalSpy finished(dock, &TrainingDock::trainingFinished);
    QVERIFY2(dock->train(), qPrintable(dock->statusText()));
    QVERIFY(finished.wait(60000));
    QCOMPARE(int(dock->models().size()), 1);
    const Model& trained = *dock->models().front().model;

    const RecordSplit parts = dock->dataParts().value();
    const Result<FitResult> engine = fitModel(parts.estimation, nullptr, dock->options());
    QVERIFY(engine.ok());
    QVERIFY(!engine->members.empty());
    QCOMPARE(trained.parameters(), engine->model->parameters());
    const auto& network = static_cast<const NarxMlp&>(trained).mlp();
    QCOMPARE(network.hiddenSizes(), std::vector<int>{4 * int(engine->members.size())});
    QVERIFY(network.hasBypass());

    MainWindow other;
    other.trainingDock()->applySettingsJson(settings);
    QCOMPARE(other.trainingDock()->settingsJson(), settings);
    QVERIFY(other.trainingDock()->options().ensemble && other.trainingDock()->options().linear);
  }

  // As `airmotor train`: a NARX MLP has kDefaultMlpRestarts starts, the other kinds one; the
  // restarts box holds each kind's own value when the model kind is switched.
  void keepsEachModelKindsRestarts() {
    TrainingDock dock;
    QComboBox* kind = nullptr;
    for (QComboBox* box : dock.findChildren<QComboBox*>())
      if (box->itemText(box->findData(int(ModelKind::Arx))) == "Linear ARX") kind = box;
    QVERIFY(kind);
    QCOMPARE(dock.options().restarts, kDefaultMlpRestarts);
    kind->setCurrentIndex(kind->findData(int(ModelKind::Elman)));
    QCOMPARE(dock.options().model, ModelKind::Elman);
    QCOMPARE(dock.options().restarts, 1);
    FitOptions o = dock.options();
    o.restarts = 3;
    dock.setOptions(o);
    kind->setCurrentIndex(kind->findData(int(ModelKind::Mlp)));
    QCOMPARE(dock.options().restarts, kDefaultMlpRestarts);
    kind->setCurrentIndex(kind->findData(int(ModelKind::Elman)));
    QCOMPARE(dock.options().restarts, 3);
    // setModelKind (the workbench's --train-model) is the Model box's choice.
    dock.setModelKind(ModelKind::Mlp);
    QCOMPARE(dock.options().restarts, kDefaultMlpRestarts);
    dock.setModelKind(ModelKind::Elman);
    QCOMPARE(dock.options().model, ModelKind::Elman);
    QCOMPARE(dock.options().restarts, 3);
  }

  // ANFIS from the dock: hybrid learning on a grid of 2 gbell MFs per regressor (16 rules on the
  // 4 default regressors), one plot point per epoch, the model in the list and in the JSON.
  void trainsAnAnfis() {
    TrainingDock dock;
    dock.setData(simulatorRecord(), "sim.csv");
    FitOptions o;
    o.model = ModelKind::Anfis;
    o.mfs = 2;
    o.epochs = 20;
    dock.setOptions(o);
    QCOMPARE(dock.options().algorithm, Algorithm::Hybrid);
    QSignalSpy finished(&dock, &TrainingDock::trainingFinished);
    QVERIFY2(dock.train(), qPrintable(dock.statusText()));
    QVERIFY(finished.wait(60000));
    QCOMPARE(finished.first().first().toBool(), true);
    QCOMPARE(int(dock.models().size()), 1);
    const TrainingDock::TrainedModel& m = dock.models().front();
    QCOMPARE(m.model->type(), std::string("anfis"));
    QCOMPARE(m.model->parameterCount(), Eigen::Index(24 + 80));
    QCOMPARE(dock.plot()->trainGraph()->data()->size(), int(m.summary.history.size()));
    QCOMPARE(m.summary.epochs, 20);
    // Its error is in the output's unit squared, not normalised (issue 23).
    QCOMPARE(dock.plot()->trainGraph()->valueAxis()->label(), QStringLiteral("MSE ((rev/min)²)"));
    QTemporaryDir dir;
    QCOMPARE(dock.saveModel(0, dir.filePath("a.json")), QString());
    QVERIFY(readModelJson(dir.filePath("a.json")).ok());
  }

  // The held-out part of the estimation data is the validation set (issue 18): its MSE is drawn
  // every epoch and the run may end on validation checks with the best-validation weights.
  void theHeldOutPartDrawsTheValidationCurve() {
    TrainingDock dock;
    dock.setData(simulatorRecord(), "sim.csv");
    FitOptions o;
    o.hidden = {15};
    o.epochs = 200;
    dock.setOptions(o);
    dock.setHoldout(0.2);
    QSignalSpy finished(&dock, &TrainingDock::trainingFinished);
    QVERIFY(dock.train());
    QVERIFY(finished.wait(60000));
    QCOMPARE(int(dock.models().size()), 1);
    const TrainingSummary& s = dock.models().front().summary;
    QCOMPARE(dock.plot()->validationGraph()->data()->size(), int(s.history.size()));
    QVERIFY(s.history.front().validationMse >= 0);
    if (s.reason == StopReason::ValidationChecks) QVERIFY(s.bestEpoch < s.epochs);
  }

  // Issue 18: training and the choice among restarts never see the test part. With the test
  // half of the record poisoned (outputs of +-1e6: a data set holds no NaN), the dock trains the
  // same model, to the bit, as on the clean record.
  void theTestPartIsNeverSeenByTraining() {
    const TimeSeries clean = simulatorRecord();
    Eigen::VectorXd y = clean.y();
    for (Eigen::Index k = y.size() / 2; k < y.size(); ++k)
      y[k] = k % 2 ? 1e6 : -1e6;
    const TimeSeries poisoned =
        TimeSeries::create(clean.ts(), {{"u", "counts", clean.u()}}, {{"y", "rev/min", y}}).value();
    FitOptions o;
    o.hidden = {6};
    o.epochs = 40;
    o.restarts = 2;
    o.holdout = 0.2;
    std::vector<Eigen::VectorXd> weights;
    for (const TimeSeries* data : {&clean, &poisoned}) {
      TrainingDock dock;
      dock.setData(*data, "sim.csv");
      dock.setSplit(0.5);
      dock.setOptions(o);
      QCOMPARE(dock.holdout(), 0.2);
      QSignalSpy finished(&dock, &TrainingDock::trainingFinished);
      QVERIFY(dock.train());
      QVERIFY(finished.wait(60000));
      QCOMPARE(finished.front().front().toBool(), true);
      weights.push_back(dock.models().front().model->parameters());
      QVERIFY(weights.back().allFinite());
    }
    QCOMPARE(weights[0], weights[1]);
  }

  void cancelStopsWithinAnEpoch() {
    TrainingDock dock;
    dock.setData(simulatorRecord(), "sim.csv");
    FitOptions o;
    o.hidden = {15};
    o.epochs = 100000;
    dock.setOptions(o);
    QSignalSpy finished(&dock, &TrainingDock::trainingFinished);
    QVERIFY(dock.train());
    // Cancel once training demonstrably runs (issue 20, item 6: not after a sleep): epoch 0 and
    // at least one trained epoch are on the plot.
    QTRY_VERIFY_WITH_TIMEOUT(dock.plot()->trainGraph()->data()->size() >= 2, 30000);
    QVERIFY(dock.isTraining());
    dock.cancel();
    QVERIFY(finished.wait(10000));
    QVERIFY(!dock.isTraining());
    QVERIFY2(dock.statusText().contains("cancelled"), qPrintable(dock.statusText()));
    // The weights so far are kept as a model that says it was cancelled, and the plot shows
    // every epoch it ran.
    QCOMPARE(finished.first().first().toBool(), true);
    QCOMPARE(int(dock.models().size()), 1);
    const TrainingSummary& s = dock.models().front().summary;
    QCOMPARE(s.reason, StopReason::Cancelled);
    // ... and says so in its name (issue 23): "narx-mlp sim.csv #1 (cancelled after epoch 7)".
    QCOMPARE(dock.models().front().name,
             QStringLiteral("narx-mlp sim.csv #1 (cancelled after epoch %1)").arg(s.epochs));
    QCOMPARE(dock.plot()->trainGraph()->data()->size(), int(s.history.size()));
  }

  // A separate test file, as `airmotor train --validation`: the whole record estimates, and the
  // test MSE is that of the file. Checked against an ARX fitted here by least squares on the
  // whole record and its own one-step-ahead error on the file.
  void testsOnASeparateFile() {
    QTemporaryDir dir;
    const TimeSeries record = simulatorRecord(600);
    const TimeSeries other = simulatorRecord(300);
    const QString path = dir.filePath("test.csv");
    QVERIFY(writeCsv(path, other).ok());
    TrainingDock dock;
    dock.setData(record, "sim.csv");
    FitOptions o;
    o.model = ModelKind::Arx;
    dock.setOptions(o);
    QVERIFY2(dock.setTestFile(path), qPrintable(dock.statusText()));
    QCOMPARE(dock.testFile(), path);
    QVERIFY(!dock.findChild<QDoubleSpinBox*>()->isEnabled());  // the share has no say
    QSignalSpy finished(&dock, &TrainingDock::trainingFinished);
    QVERIFY(dock.train());
    QVERIFY(finished.wait(30000));
    QCOMPARE(int(dock.models().size()), 1);
    const TrainingDock::TrainedModel& m = dock.models().front();

    FitOptions reference = dock.options();
    reference.structure.inputs = 1;
    Result<FitResult> arx = fitModel(record, nullptr, reference);
    QVERIFY(arx.ok());
    QCOMPARE(m.model->parameters(), arx->model->parameters());
    const Eigen::VectorXd osa = arx->model->predictOsa(other);
    const Eigen::Index lag = arx->model->structure().maxLag();
    const double mse =
        (other.y().tail(other.size() - lag) - osa.tail(other.size() - lag)).squaredNorm() /
        double(other.size() - lag);
    QVERIFY2(std::abs(m.testMse - mse) <= 1e-12 * mse,
             qPrintable(QString("%1 vs %2").arg(m.testMse).arg(mse)));

    // A file at another sample time is refused, naming it; clearing goes back to the split.
    const QString slow = dir.filePath("slow.csv");
    QVERIFY(writeCsv(slow, TimeSeries::create(0.1, {{"u", "counts", other.u()}},
                                              {{"y", "rev/min", other.y()}})
                               .value())
                .ok());
    QVERIFY(!dock.setTestFile(slow));
    QVERIFY2(dock.statusText().startsWith(slow), qPrintable(dock.statusText()));
    QCOMPARE(dock.testFile(), path);
    dock.clearTestFile();
    QVERIFY(dock.testFile().isEmpty());
    QVERIFY(dock.findChild<QDoubleSpinBox*>()->isEnabled());
  }
};

QTEST_MAIN(TestTrainingDock)
#include "test_training_dock.moc"
