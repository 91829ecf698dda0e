#include <qcustomplot.h>
#include <QImage>
#include <QTemporaryDir>
#include <QtTest>

#include "plot/static_map_plot.h"

using namespace airmotor;

class TestStaticMapPlot : public QObject {
  Q_OBJECT

 private slots:
  void separatesTheRisingAndFallingSweeps() {
    std::vector<StaticMapPoint> points;
    for (int i = 0; i <= 4; ++i)
      points.push_back({-200.0 * i, 50.0 * i, 0.0, true});
    for (int i = 3; i >= 0; --i)
      points.push_back({-200.0 * i, 60.0 * i, 0.0, false});
    StaticMapPlot plot;
    plot.setMap(points, "Command |u| (counts)", "Steady speed (rev/min)",
                {{"low", 0, 380}, {"medium", 380, 1500}});
    QCOMPARE(plot.risingGraph()->data()->size(), 5);
    QCOMPARE(plot.fallingGraph()->data()->size(), 4);
    QCOMPARE(plot.risingGraph()->data()->at(4)->key, 800.0);  // plotted against |u|
    QCOMPARE(plot.fallingGraph()->data()->at(3)->value, 180.0);
    QCOMPARE(plot.customPlot()->xAxis->label(), QString("Command |u| (counts)"));
    QCOMPARE(plot.customPlot()->yAxis->label(), QString("Steady speed (rev/min)"));
    QVERIFY(plot.customPlot()->legend->visible());
    // The medium band starts above the data's top (200 + 5 %), so only the low one is drawn.
    QCOMPARE(plot.customPlot()->itemCount(), 2);
    QTemporaryDir dir;
    QVERIFY(plot.exportTo(dir.filePath("map.png"), 400, 300).ok());
    QCOMPARE(QImage(dir.filePath("map.png")).size(), QSize(400, 300));
  }

  // Issue 19, item 2: a model's map beside the plant's, each with its legend entry, the line
  // style telling the rising sweep from the falling one.
  void showsLabelledSweepsSideBySide() {
    auto sweep = [](double gain) {
      std::vector<StaticMapPoint> points;
      for (int i = 0; i <= 4; ++i)
        points.push_back({-850.0 + 50.0 * i, gain * i, 0.0, true});
      for (int i = 3; i >= 0; --i)
        points.push_back({-850.0 + 50.0 * i, gain * i + 10.0, 0.0, false});
      return points;
    };
    StaticMapPlot plot;
    plot.setSweeps({{"model arx", sweep(100.0)}, {"plant sim:low", sweep(120.0)}},
                   "Constant input u (counts)", "Steady output y (rev/min)");
    QCOMPARE(plot.sweepCount(), 2);
    QCPGraph* modelRising = plot.sweepGraph(0, true);
    QCPGraph* plantFalling = plot.sweepGraph(1, false);
    QCOMPARE(modelRising->data()->size(), 5);
    QCOMPARE(plantFalling->data()->size(), 4);
    QCOMPARE(modelRising->data()->at(0)->key, -850.0);  // against the signed input
    QCOMPARE(plantFalling->data()->at(3)->value, 370.0);
    QVERIFY(plot.sweepGraph(2, true) == nullptr);
    // One colour per sweep; solid rising, dashed falling.
    QVERIFY(modelRising->pen().color() != plot.sweepGraph(1, true)->pen().color());
    QCOMPARE(plot.sweepGraph(0, false)->pen().color(), modelRising->pen().color());
    QCOMPARE(modelRising->pen().style(), Qt::SolidLine);
    QCOMPARE(plantFalling->pen().style(), Qt::DashLine);
    // The legend: the two sweeps, then the key to the line styles.
    QCPLegend* legend = plot.customPlot()->legend;
    QStringList names;
    for (int i = 0; i < legend->itemCount(); ++i)
      names << static_cast<QCPPlottableLegendItem*>(legend->item(i))->plottable()->name();
    QCOMPARE(names, QStringList({"model arx", "plant sim:low", "Command increasing",
                                 "Command decreasing"}));
    // Above the axes (hiding no data), the sweeps in one row and the key in the next.
    QCOMPARE(plot.customPlot()->plotLayout()->element(0, 0), legend);
    QCOMPARE(legend->wrap(), 2);
    QCOMPARE(plot.customPlot()->xAxis->label(), QString("Constant input u (counts)"));
    QCOMPARE(plot.customPlot()->yAxis->label(), QString("Steady output y (rev/min)"));
    // The axes fit the points (-850..-650, 0..490) with a margin, not from zero.
    QVERIFY(plot.customPlot()->xAxis->range().upper < 0.0);
    QVERIFY(plot.customPlot()->xAxis->range().contains(-850.0));
    QVERIFY(plot.customPlot()->yAxis->range().contains(490.0));

    // Back to one sweep against |u|.
    plot.setMap(sweep(1.0), "Command |u| (counts)", "Steady speed (rev/min)");
    QCOMPARE(plot.sweepCount(), 1);
    QCOMPARE(plot.risingGraph()->data()->at(0)->key, 650.0);
    QCOMPARE(plot.customPlot()->legend->itemCount(), 2);
    QCOMPARE(plot.customPlot()->plotLayout()->rowCount(), 1);  // the legend back inside the axes
    QCOMPARE(plot.customPlot()->axisRect()->insetLayout()->elementCount(), 1);
    plot.setSweeps({}, "u", "y");
    QCOMPARE(plot.sweepCount(), 0);
    QVERIFY(plot.risingGraph() == nullptr);
  }
};

QTEST_MAIN(TestStaticMapPlot)
#include "test_static_map_plot.moc"
