// The Validation dock validates trained models off the GUI thread and fills the overlays, the
// metrics table and the five correlation plots (issue 5).
#include <qcustomplot.h>
#include <QJsonObject>
#include <QListWidget>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableWidget>
#include <QtTest>
#include <cmath>

#include "docks/training_dock.h"
#include "docks/validation_dock.h"
#include "model/arx.h"
#include "plot/validation_plots.h"
#include "simulator_record.h"
#include "train/fit.h"
#include "workbench/main_window.h"

using namespace airmotor;
using airmotor::test::simulatorRecord;

namespace {

std::shared_ptr<const Model> fit(const TimeSeries& estimation, ModelKind kind) {
  FitOptions o;
  o.model = kind;
  o.hidden = {6};
  o.epochs = 15;
  o.structure.inputs = 1;
  return std::shared_ptr<const Model>(std::move(fitModel(estimation, nullptr, o)->model));
}

}  // namespace

class TestValidationDock : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void validatesTwoModelsAndFillsEveryView() {
    const TimeSeries data = simulatorRecord(800);
    const TimeSeries estimation = data.slice(0, 400);
    ValidationDock dock;
    dock.resize(900, 900);
    dock.show();
    QVERIFY(!dock.validate());  // no data yet: refused with a reason
    QVERIFY(dock.statusText().contains("data"));
    dock.setData(data, "sim.csv");
    QVERIFY(!dock.validate());  // no model yet
    dock.addModel("mlp", fit(estimation, ModelKind::Mlp));
    dock.addModel("arx", fit(estimation, ModelKind::Arx));
    QCOMPARE(dock.modelCount(), 2);
    QSignalSpy done(&dock, &ValidationDock::validationFinished);
    QVERIFY(dock.validate());
    QVERIFY(dock.isRunning() || done.count() == 1);
    QVERIFY(done.count() == 1 || done.wait(30000));
    QCOMPARE(done.takeFirst().at(0).toBool(), true);

    // Table 2 style: a row per model, part and prediction, every metric a number.
    QTableWidget* table = dock.table();
    QCOMPARE(table->rowCount(), 8);
    for (int r = 0; r < table->rowCount(); ++r) {
      for (int c = 3; c < table->columnCount() - 1; ++c) {
        bool ok = false;
        table->item(r, c)->text().toDouble(&ok);
        QVERIFY2(ok, qPrintable(table->item(r, c)->text()));
      }
      QVERIFY(table->item(r, table->columnCount() - 1)->text().endsWith("of 5"));
    }
    // Sorting by MSE (column 7) orders the rows by value.
    table->sortItems(7, Qt::AscendingOrder);
    for (int r = 1; r < table->rowCount(); ++r)
      QVERIFY(table->item(r - 1, 7)->text().toDouble() <= table->item(r, 7)->text().toDouble());
    const QString csv = dock.tableText(',');
    QCOMPARE(csv.count('\n'), 9);
    QVERIFY(csv.startsWith("Model,Part,Prediction,ITAE,IAE,ISE,SSE,MSE"));
    QCOMPARE(dock.tableText('\t').split('\n')[1].count('\t'), table->columnCount() - 1);

    // Overlays: measured + one line per model over the whole record.
    for (OverlayPlot* plot : {dock.osaPlot(), dock.mpoPlot()}) {
      QCOMPARE(plot->lineCount(), 3);
      for (int line = 0; line < 3; ++line)
        QCOMPARE(plot->pointCount(line), 800);
      QVERIFY(!plot->customPlot()->yAxis->label().isEmpty());
      QVERIFY(plot->customPlot()->legend->visible());
    }
    // Five correlation plots: 41 stems at L = 20 (21 for the one-sided e(eu) test), a badge.
    for (int residual = 0; residual < 4; ++residual) {
      dock.showCorrelations(0, residual);
      for (int i = 0; i < 5; ++i) {
        CorrelationPlot* p = dock.correlationPlot(i);
        QCOMPARE(p->stemCount(), i == 4 ? 21 : 41);
        QVERIFY(p->verdict() == "PASS" || p->verdict() == "FAIL" || p->verdict() == "n/a");
        QVERIFY(!p->customPlot()->xAxis->label().isEmpty());
      }
    }
  }

  // Issue 18, item 2: a free run that diverged gets a red badge in the table, and it and an
  // unstable ARX model are named in the red warning; a good model is not.
  void divergedFreeRunIsFlaggedInRed() {
    const TimeSeries data = simulatorRecord(800);
    const TimeSeries estimation = data.slice(0, 400);
    Eigen::VectorXd theta(3);
    theta << 1.2, 0.5, 0.0;  // y(k) = 1.2 y(k-1) + ...: the pole 1.2
    auto unstable = ArxModel::fromParts({1, 1, 1, 1}, Normalisation::fit(estimation), theta);
    QVERIFY(unstable.ok());
    ValidationDock dock;
    dock.resize(900, 900);
    dock.show();
    dock.setData(data, "sim.csv");
    dock.addModel("good", fit(estimation, ModelKind::Arx));
    dock.addModel("runaway", std::make_shared<ArxModel>(*unstable));
    QSignalSpy done(&dock, &ValidationDock::validationFinished);
    QVERIFY(dock.validate());
    QVERIFY(done.count() == 1 || done.wait(30000));
    QCOMPARE(done.takeFirst().at(0).toBool(), true);  // diverging is a result, not a failure

    QTableWidget* table = dock.table();
    QCOMPARE(table->rowCount(), 8);
    const int verdict = table->columnCount() - 1;
    int badges = 0;
    for (int r = 0; r < table->rowCount(); ++r) {
      const QTableWidgetItem* cell = table->item(r, verdict);
      const bool runaway = table->item(r, 0)->text() == "runaway";
      const bool mpo = table->item(r, 2)->text() == "MPO";
      if (runaway && mpo) {
        QCOMPARE(cell->text(), QString("diverged"));
        QCOMPARE(cell->background().color(), QColor(176, 24, 24));
        QVERIFY(cell->toolTip().contains("leaves"));
        ++badges;
      } else {
        QVERIFY2(cell->text().endsWith("of 5"), qPrintable(cell->text()));
        QVERIFY(cell->background().style() == Qt::NoBrush);
      }
    }
    QCOMPARE(badges, 2);
    const QStringList warnings = dock.warnings();
    QCOMPARE(warnings.size(), 3);  // two diverged free runs, one unstable model
    QVERIFY(dock.warningShown());
    for (const QString& w : warnings) {
      QVERIFY2(w.startsWith("runaway"), qPrintable(w));
      QVERIFY(!w.contains("good"));
    }
    QVERIFY(warnings[0].contains("DIVERGED") && warnings[0].contains("estimation"));
    QVERIFY(warnings[1].contains("DIVERGED") && warnings[1].contains("test"));
    QVERIFY(warnings[2].contains("UNSTABLE") && warnings[2].contains("1.2"));
    // The free run's correlation plots: every badge FAIL, the reason as tooltip.
    dock.showCorrelations(1, 3);
    for (int i = 0; i < 5; ++i) {
      QCOMPARE(dock.correlationPlot(i)->verdict(), QString("FAIL"));
      QVERIFY(dock.correlationPlot(i)->toolTip().contains("diverged"));
    }
    // The JSON the project keeps says it as `airmotor validate --json` does.
    const QJsonObject json = dock.validationJson(1);
    QCOMPARE(json["stable"].toBool(true), false);
    QCOMPARE(json["sets"].toObject()["test"].toObject()["mpo"].toObject()["diverged"].toBool(),
             true);
    QCOMPARE(dock.validationJson(0)["stable"].toBool(false), true);

    // Without the runaway, nothing to warn of: the label goes.
    QVERIFY(dock.removeModel("runaway"));
    QVERIFY(dock.validate());
    QVERIFY(done.wait(30000));
    QVERIFY(dock.warnings().isEmpty());
    QVERIFY(!dock.warningShown());
  }

  void trainedModelsJoinTheDockInTheWindow() {
    MainWindow window;
    window.show();
    const TimeSeries data = simulatorRecord(600);
    window.showDataSet(data, "sim.csv");
    TrainingDock* training = window.trainingDock();
    FitOptions o = training->options();
    o.epochs = 5;
    o.hidden = {4};
    training->setOptions(o);
    QSignalSpy trained(training, &TrainingDock::trainingFinished);
    QVERIFY(training->train());
    QVERIFY(trained.wait(30000));
    ValidationDock* validation = window.validationDock();
    QCOMPARE(validation->modelCount(), 1);
    QSignalSpy done(validation, &ValidationDock::validationFinished);
    QVERIFY(validation->validate());
    QVERIFY(done.wait(30000));
    QCOMPARE(validation->table()->rowCount(), 4);
  }
};

QTEST_MAIN(TestValidationDock)
#include "test_validation_dock.moc"
