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
#include <memory>
#include <tuple>
#include <utility>
#include <vector>

#include "docks/training_dock.h"
#include "docks/validation_dock.h"
#include "docks/validation_static_map.h"
#include "model/arx.h"
#include "plant/static_map.h"
#include "plot/static_map_plot.h"
#include "plot/validation_plots.h"
#include "signal/split.h"
#include "simulator_record.h"
#include "train/fit.h"
#include "validate/validation.h"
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

// y(k) = a y(k-1) + b u(k-1) + c in the normalised units of `estimation`: a model whose static
// map is known in closed form.
std::shared_ptr<const ArxModel> firstOrderArx(const TimeSeries& estimation, double a, double b,
                                              double c) {
  Eigen::VectorXd theta(3);
  theta << a, b, c;
  return std::make_shared<ArxModel>(
      ArxModel::fromParts({1, 1, 1, 1}, Normalisation::fit(estimation), theta).value());
}

// The legend entries of a plot, in order.
QStringList legendNames(const QCustomPlot& plot) {
  QStringList names;
  for (int i = 0; i < plot.legend->itemCount(); ++i)
    names << static_cast<QCPPlottableLegendItem*>(plot.legend->item(i))->plottable()->name();
  return names;
}

bool samePoints(const std::vector<StaticMapPoint>& a, const std::vector<StaticMapPoint>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].u != b[i].u || a[i].y != b[i].y || a[i].yStd != b[i].yStd ||
        a[i].rising != b[i].rising)
      return false;
  return true;
}

// The verdict cell validateModel's result gives for one prediction (docs/validation.md section
// 3): a diverged run's badge, or how many of the five tests ran and passed.
QString expectedVerdict(const PredictionValidation& p) {
  if (p.diverged) return "diverged";
  if (!p.ok()) return "not computed";
  int passed = 0;
  for (const CorrelationTest& t : p.tests.tests)
    passed += t.pass && t.notApplicable.empty();
  return QString("%1 of 5").arg(passed);
}

// Issue 20, item 6: every number of the metrics table against validateModel computed here on the
// dock's split (the first `fraction` of `data` for estimation) at maxLag `lags`. The table prints
// 5 significant digits ('g', 5), so a cell may differ from the value by half a unit of its 5th
// digit: 5e-5 relative. Rows are matched by model, part and prediction, so the table may be
// sorted. Empty when all agree, else the first difference.
QString tableDiffersFromValidateModel(
    const QTableWidget& table, const TimeSeries& data, double fraction, int lags,
    const std::vector<std::pair<QString, std::shared_ptr<const Model>>>& models) {
  using Metric = double (*)(const ErrorMetrics&);
  const std::pair<QString, Metric> metrics[] = {
      {"ITAE", [](const ErrorMetrics& m) { return m.itae; }},
      {"IAE", [](const ErrorMetrics& m) { return m.iae; }},
      {"ISE", [](const ErrorMetrics& m) { return m.ise; }},
      {"SSE", [](const ErrorMetrics& m) { return m.sse; }},
      {"MSE", [](const ErrorMetrics& m) { return m.mse; }},
      {"RMSE", [](const ErrorMetrics& m) { return m.rmse; }},
      {"NDEI", [](const ErrorMetrics& m) { return m.ndei; }},
      {"Fit %", [](const ErrorMetrics& m) { return m.fitPercent; }},
      {"R²", [](const ErrorMetrics& m) { return m.r2; }},
      {"max |e|", [](const ErrorMetrics& m) { return m.maxAbsError; }},
  };
  QStringList headers;
  for (int c = 0; c < table.columnCount(); ++c)
    headers << table.horizontalHeaderItem(c)->text();
  QStringList expectedHeaders{"Model", "Part", "Prediction"};
  for (const auto& [name, metric] : metrics)
    expectedHeaders << name;
  expectedHeaders << "Tests passed";
  if (headers != expectedHeaders) return "columns: " + headers.join(", ");

  const DataSplit split = splitByFraction(data, fraction).value();
  ValidationOptions options;
  options.correlation.maxLag = lags;
  int rowsChecked = 0;
  for (const auto& [name, model] : models) {
    const ModelValidation v = validateModel(*model, split.estimation, split.test, options).value();
    const std::tuple<QString, QString, const PredictionValidation*> predictions[] = {
        {"estimation", "OSA", &v.estimation.osa},
        {"estimation", "MPO", &v.estimation.mpo},
        {"test", "OSA", &v.test.osa},
        {"test", "MPO", &v.test.mpo}};
    for (const auto& [part, kind, p] : predictions) {
      const QString where = QString("%1 %2 %3").arg(name, part, kind);
      int row = -1;
      for (int r = 0; r < table.rowCount(); ++r)
        if (table.item(r, 0)->text() == name && table.item(r, 1)->text() == part &&
            table.item(r, 2)->text() == kind) {
          if (row >= 0) return where + ": two rows";
          row = r;
        }
      if (row < 0) return where + ": no row";
      for (int m = 0; m < int(std::size(metrics)); ++m) {
        const QString text = table.item(row, 3 + m)->text();
        const double expected = p->ok() ? metrics[m].second(p->metrics) : std::nan("");
        if (!std::isfinite(expected)) {
          if (text != "—") return QString("%1 %2: %3, expected —").arg(where, headers[3 + m], text);
          continue;
        }
        bool ok = false;
        const double shown = text.toDouble(&ok);
        if (!ok || std::abs(shown - expected) > 5e-5 * std::abs(expected))
          return QString("%1 %2: %3, validateModel %4")
              .arg(where, headers[3 + m], text, QString::number(expected, 'g', 17));
      }
      const QString verdict = table.item(row, table.columnCount() - 1)->text();
      if (verdict != expectedVerdict(*p))
        return QString("%1 verdict: %2, expected %3").arg(where, verdict, expectedVerdict(*p));
      ++rowsChecked;
    }
  }
  if (rowsChecked != table.rowCount())
    return QString("%1 rows, %2 expected").arg(table.rowCount()).arg(rowsChecked);
  return {};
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
    const std::shared_ptr<const Model> mlp = fit(estimation, ModelKind::Mlp);
    const std::shared_ptr<const Model> arx = fit(estimation, ModelKind::Arx);
    dock.addModel("mlp", mlp);
    dock.addModel("arx", arx);
    QCOMPARE(dock.modelCount(), 2);
    QSignalSpy done(&dock, &ValidationDock::validationFinished);
    QVERIFY(dock.validate());
    QVERIFY(dock.isRunning() || done.count() == 1);
    QVERIFY(done.count() == 1 || done.wait(30000));
    QCOMPARE(done.takeFirst().at(0).toBool(), true);

    // Table 2 style: a row per model, part and prediction, every metric a number, each the one
    // validateModel gives on the dock's default split (half) and lags (20), and the verdict its
    // count of passed tests.
    QTableWidget* table = dock.table();
    QCOMPARE(table->rowCount(), 8);
    for (int r = 0; r < table->rowCount(); ++r) {
      for (int c = 3; c < table->columnCount() - 1; ++c) {
        bool ok = false;
        table->item(r, c)->text().toDouble(&ok);
        QVERIFY2(ok, qPrintable(table->item(r, c)->text()));
      }
    }
    const QString differs =
        tableDiffersFromValidateModel(*table, data, 0.5, 20, {{"mlp", mlp}, {"arx", arx}});
    QVERIFY2(differs.isEmpty(), qPrintable(differs));
    // One time axis for both prediction plots (issue 23).
    dock.osaPlot()->customPlot()->xAxis->setRange(3.0, 7.5);
    QCOMPARE(dock.mpoPlot()->customPlot()->xAxis->range().lower, 3.0);
    QCOMPARE(dock.mpoPlot()->customPlot()->xAxis->range().upper, 7.5);
    dock.mpoPlot()->customPlot()->xAxis->setRange(1.0, 2.0);
    QCOMPARE(dock.osaPlot()->customPlot()->xAxis->range().upper, 2.0);
    // The legends carry each model's test fit (issue 23), as validateModel gives it.
    {
      ValidationOptions o;
      const Result<DataSplit> parts = splitByFraction(data, 0.5);
      const Result<ModelValidation> v = validateModel(*arx, parts->estimation, parts->test, o);
      QVERIFY(v.ok());
      const QStringList legend = legendNames(*dock.mpoPlot()->customPlot());
      const QString expected =
          QStringLiteral("arx MPO, test fit %1 %").arg(v->test.mpo.metrics.fitPercent, 0, 'f', 1);
      QVERIFY2(legend.contains(expected), qPrintable(legend.join(" | ") + " / " + expected));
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
    // Five correlation plots: 41 stems at L = 20 (21 for the one-sided e(eu) test), and the
    // badge of validateModel's test: the first model's residuals in the dock's order (estimation
    // OSA, test OSA, estimation MPO, test MPO).
    const DataSplit split = splitByFraction(data, 0.5).value();
    const ModelValidation v = validateModel(*mlp, split.estimation, split.test).value();
    const PredictionValidation* residuals[] = {&v.estimation.osa, &v.test.osa, &v.estimation.mpo,
                                               &v.test.mpo};
    for (int residual = 0; residual < 4; ++residual) {
      dock.showCorrelations(0, residual);
      for (int i = 0; i < 5; ++i) {
        CorrelationPlot* p = dock.correlationPlot(i);
        QCOMPARE(p->stemCount(), i == 4 ? 21 : 41);
        const CorrelationTest& t = residuals[residual]->tests.tests[std::size_t(i)];
        const QString expected = !t.failedBecause.empty()   ? "FAIL"
                                 : !t.notApplicable.empty() ? "n/a"
                                 : t.pass                   ? "PASS"
                                                            : "FAIL";
        QCOMPARE(p->verdict(), expected);
        QVERIFY(!p->customPlot()->xAxis->label().isEmpty());
      }
    }

    // Horizons: per model, the test and the estimation part; one step ahead is the OSA fit,
    // the free run (the last point) the MPO fit, 10 samples ahead validateModel's at 10.
    HorizonPlot* horizons = dock.horizonPlot();
    QCOMPARE(horizons->curveCount(), 4);
    QVERIFY(!horizons->customPlot()->xAxis->label().isEmpty());
    QVERIFY(!horizons->customPlot()->yAxis->label().isEmpty());
    ValidationOptions ten;
    ten.horizons = {10};
    const ModelValidation v10 = validateModel(*mlp, split.estimation, split.test, ten).value();
    const auto near = [](double a, double b) {
      return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b));
    };
    for (const auto& [curve, set, set10] :
         {std::tuple{0, &v.test, &v10.test}, std::tuple{1, &v.estimation, &v10.estimation}}) {
      const std::vector<std::pair<double, double>> points = horizons->points(curve);
      QCOMPARE(points.size(), std::size_t(8));  // 1, 2, 5, 10, 20, 50, 100 and the free run
      QCOMPARE(points.front().first, 1.0);
      QVERIFY(near(points.front().second, set->osa.metrics.fitPercent));
      QVERIFY(near(points.back().second, set->mpo.metrics.fitPercent));
      QCOMPARE(points[3].first, 10.0);
      QVERIFY(near(points[3].second, set10->horizons[0].prediction.metrics.fitPercent));
    }
    QVERIFY(dock.showTab("horizons"));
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
    const std::shared_ptr<const Model> good = fit(estimation, ModelKind::Arx);
    const auto runaway = std::make_shared<const ArxModel>(*unstable);
    dock.addModel("good", good);
    dock.addModel("runaway", runaway);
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
    // The diverged rows keep the numbers of the run (validation.h), like the others.
    const QString differs = tableDiffersFromValidateModel(*table, data, 0.5, 20,
                                                          {{"good", good}, {"runaway", runaway}});
    QVERIFY2(differs.isEmpty(), qPrintable(differs));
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

  // Issue 19, item 2: the model's static map beside the plant's, on the Static map tab. An ARX
  // model's map is known in closed form; the plant's is the simulator's own sweep.
  void staticMapOfAModelBesideThePlant() {
    const TimeSeries data = simulatorRecord(800).withMetadata("plant", "sim:low");
    const TimeSeries estimation = data.slice(0, 400);
    const std::shared_ptr<const ArxModel> arx = firstOrderArx(estimation, 0.5, 0.4, 0.1);
    const Eigen::VectorXd abc = arx->engineeringCoefficients();  // in counts and rev/min
    const double a = abc[0], b = abc[1], c = abc[2];
    ValidationDock dock;
    dock.resize(900, 900);
    dock.show();
    dock.setData(data, "sim.csv");
    dock.addModel("arx", arx);
    ValidationStaticMap* map = dock.staticMap();
    QVERIFY(!map->isRunning() && !map->comparison());  // lazily: not before the tab is shown
    QSignalSpy finished(map, &ValidationStaticMap::mapFinished);
    QVERIFY(dock.showTab("static-map"));
    QVERIFY(map->isRunning());
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
    QCOMPARE(finished.first().at(0).toBool(), true);
    QVERIFY(!map->isRunning());
    const StaticMapComparison& m = *map->comparison();
    QCOMPARE(map->shownModel(), QString("arx"));
    QVERIFY(!m.cancelled);

    // Over the training input range (the PRBS's two levels), 21 levels up and 20 down.
    QCOMPARE(m.sweep.from, estimation.u().minCoeff());
    QCOMPARE(m.sweep.to, estimation.u().maxCoeff());
    QCOMPARE(m.sweep.levels, 21);
    QCOMPARE(m.model.size(), std::size_t(41));
    // The model's steady state (b u + c) / (1 - a), to 1e-6 relative at every level.
    for (const StaticMapPoint& p : m.model) {
      const double expected = (b * p.u + c) / (1.0 - a);
      QVERIFY(std::abs(expected) > 1.0);
      QVERIFY2(std::abs(p.y - expected) <= 1e-6 * std::abs(expected),
               qPrintable(QString("u %1: %2, expected %3").arg(p.u).arg(p.y).arg(expected)));
    }
    // The plant's: a fresh simulator of the same preset and seed swept with the same options.
    QCOMPARE(m.plant.spec, std::string("sim:low"));
    std::unique_ptr<Plant> plant = std::move(openPlant("sim:low", m.seed)).value();
    QVERIFY(plant->setTs(data.ts()).ok());
    const std::vector<StaticMapPoint> direct = sweepStaticMap(*plant, m.sweep).value();
    QVERIFY(samePoints(m.plantPoints, direct));

    // Both in the plot, against u, with their legend entries and the axes' units.
    StaticMapPlot* plot = map->plot();
    QCOMPARE(plot->sweepCount(), 2);
    QCPGraph* plantRising = plot->sweepGraph(1, true);
    QCOMPARE(plantRising->data()->size(), 21);
    for (int i = 0; i < 21; ++i) {
      QVERIFY(plantRising->data()->at(i)->key == direct[std::size_t(i)].u);
      QVERIFY(plantRising->data()->at(i)->value == direct[std::size_t(i)].y);
    }
    QCOMPARE(plot->sweepGraph(0, false)->data()->size(), 20);
    const QStringList legend = legendNames(*plot->customPlot());
    QVERIFY2(legend.contains("model arx") && legend.contains("plant sim:low"),
             qPrintable(legend.join(", ")));
    QCOMPARE(plot->customPlot()->xAxis->label(), QString("Constant input u (counts)"));
    QCOMPARE(plot->customPlot()->yAxis->label(), QString("Steady output y (rev/min)"));
    QVERIFY(map->plantText().contains("sim:low"));

    // The largest |model - plant| over the levels, in the output's unit, under the plot.
    double largest = 0.0;
    for (std::size_t i = 0; i < direct.size(); ++i)
      largest = std::max(largest, std::abs(m.model[i].y - direct[i].y));
    QCOMPARE(m.largestDifference()->size, largest);
    const QString difference = map->differenceText();
    QVERIFY2(difference.contains(QString::number(largest, 'g', 4) + " rev/min"),
             qPrintable(difference));

    // A renamed model keeps its map (no new sweep); the legend takes the new name.
    QVERIFY(dock.renameModel("arx", "first order"));
    QVERIFY(!map->isRunning());
    QVERIFY(legendNames(*plot->customPlot()).contains("model first order"));
    QCOMPARE(finished.count(), 1);
  }

  // Issue 19, item 2: without a simulator plant, the model's map alone and a label saying why.
  void staticMapWithoutAPlant_data() {
    QTest::addColumn<QString>("key");
    QTest::addColumn<QString>("value");
    QTest::addColumn<QString>("why");
    QTest::newRow("a CSV from elsewhere") << ""
                                          << ""
                                          << "does not say which plant";
    QTest::newRow("a model plant's run") << "plant"
                                         << "model:arx"
                                         << "'model:arx', which is no";
    QTest::newRow("a rig's record") << "plant"
                                    << "modbus-tcp://rig:502"
                                    << "no simulator preset";
  }
  void staticMapWithoutAPlant() {
    QFETCH(QString, key);
    QFETCH(QString, value);
    QFETCH(QString, why);
    TimeSeries data = simulatorRecord(800);
    if (!key.isEmpty()) data = data.withMetadata(key.toStdString(), value.toStdString());
    ValidationDock dock;
    dock.resize(900, 900);
    dock.show();
    dock.setData(data, "elsewhere.csv");
    dock.addModel("arx", firstOrderArx(data.slice(0, 400), 0.5, 0.4, 0.1));
    ValidationStaticMap* map = dock.staticMap();
    QSignalSpy finished(map, &ValidationStaticMap::mapFinished);
    QVERIFY(dock.showTab("static-map"));
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
    QCOMPARE(finished.first().at(0).toBool(), true);
    QVERIFY(map->comparison()->plantPoints.empty());
    QCOMPARE(map->plot()->sweepCount(), 1);
    QVERIFY(legendNames(*map->plot()->customPlot()).contains("model arx"));
    QVERIFY2(map->plantText().startsWith("No plant map") && map->plantText().contains(why),
             qPrintable(map->plantText()));
    QVERIFY(map->differenceText().isEmpty());
  }

  // A stop request ends the sweeps with the levels done: here at the first progress report, so
  // the plant is not swept at all.
  void staticMapSweepsStopOnRequest() {
    const TimeSeries data = simulatorRecord(800).withMetadata("plant", "sim:low");
    const std::shared_ptr<const ArxModel> arx = firstOrderArx(data.slice(0, 400), 0.5, 0.4, 0.1);
    std::stop_source stop;
    double reported = -1.0;
    const auto progress = [&](double fraction) {
      reported = fraction;
      stop.request_stop();
    };
    const StaticMapComparison c =
        compareStaticMaps(*arx, data, {}, progress, stop.get_token()).value();
    QVERIFY(c.cancelled);
    QVERIFY(reported >= 0.0 && reported <= 0.5);  // the model's half
    QVERIFY(c.model.size() <= 41);
    QVERIFY(c.plantPoints.empty());
    QVERIFY(!c.largestDifference());
    // Already stopped: nothing is swept.
    const StaticMapComparison none =
        compareStaticMaps(*arx, data, {}, {}, stop.get_token()).value();
    QVERIFY(none.cancelled && none.model.empty());
    // Without channels, a sentence.
    QVERIFY(!compareStaticMaps(*arx, TimeSeries()).ok());
  }

  // The Acquisition dock's records name their plant as their source.
  void staticMapFindsThePlantInTheSource() {
    const TimeSeries data = simulatorRecord(400).withMetadata("source", "sim:low");
    QCOMPARE(recordedPlantOf(data).spec, std::string("sim:low"));
    QVERIFY(recordedPlantOf(data.withMetadata("source", "airmotor acquire")).spec.empty());
    QVERIFY(recordedPlantOf(data.withMetadata("plant", "model:arx")).spec.empty());
  }

  // The sweeps wait for the tab, and a change of model or data cancels the one running: only
  // the map of the model chosen last arrives.
  void staticMapIsSweptLazilyAndCancelledOnChange() {
    const TimeSeries data = simulatorRecord(800).withMetadata("plant", "sim:low");
    const TimeSeries estimation = data.slice(0, 400);
    auto dock = std::make_unique<ValidationDock>();
    dock->resize(900, 900);
    dock->show();
    dock->setData(data, "sim.csv");
    dock->addModel("first", firstOrderArx(estimation, 0.5, 0.4, 0.1));
    dock->addModel("second", firstOrderArx(estimation, 0.2, 0.6, -0.1));
    ValidationStaticMap* map = dock->staticMap();
    QVERIFY(!map->isRunning());  // the Predictions tab is shown
    QSignalSpy finished(map, &ValidationStaticMap::mapFinished);
    QVERIFY(dock->showTab("static-map"));
    QVERIFY(map->isRunning());
    QCOMPARE(map->selectedModel(), QString("first"));
    // Choosing another model in the list: the first's sweep is dropped for the second's.
    dock->findChild<QListWidget*>()->setCurrentRow(1);
    QCOMPARE(map->selectedModel(), QString("second"));
    QVERIFY(map->isRunning());
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
    QCOMPARE(map->shownModel(), QString("second"));
    // A new data set while another tab is shown: nothing runs until the map's tab is shown.
    QVERIFY(dock->showTab("metrics"));
    dock->setData(data.withMetadata("seed", "2"), "again.csv");
    QVERIFY(!map->isRunning());
    QVERIFY(dock->showTab("static-map"));
    QVERIFY(map->isRunning());
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 2, 60000);
    QCOMPARE(map->shownModel(), QString("second"));
    // Shown again with nothing changed: no new sweep.
    QVERIFY(dock->showTab("metrics"));
    QVERIFY(dock->showTab("static-map"));
    QVERIFY(!map->isRunning());
    // Destroyed while sweeping: the destructor cancels the sweep and waits for it.
    dock->addModel("second", firstOrderArx(estimation, 0.3, 0.6, -0.1));  // replaced: swept anew
    QVERIFY(map->isRunning());
    dock.reset();
    QCOMPARE(finished.count(), 2);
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
