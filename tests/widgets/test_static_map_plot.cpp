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
};

QTEST_MAIN(TestStaticMapPlot)
#include "test_static_map_plot.moc"
