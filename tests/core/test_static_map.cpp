// The static map sweep (core/engine/plant/static_map.h) on a plant with a known steady state.
#include <QtTest>

#include "plant/static_map.h"
#include "test_plants.h"

using namespace airmotor;
using airmotor::test::FirstOrderPlant;

class TestStaticMap : public QObject {
  Q_OBJECT

 private slots:
  // y(k+1) = 0.9 y(k) + 0.5 u(k) settles at y = 5 u; the plant limits u to [-1, 2].
  void measuresTheSteadyStateOfEachLevel() {
    FirstOrderPlant plant;
    StaticMapOptions options;
    options.from = -2;
    options.to = 3;
    options.levels = 11;
    options.settle = 2.0;  // 200 samples: 0.9^200 < 1e-9
    options.average = 0.5;
    Result<std::vector<StaticMapPoint>> map = sweepStaticMap(plant, options);
    QVERIFY(map.ok());
    QCOMPARE(int(map->size()), 21);  // 11 up, 10 down
    for (const StaticMapPoint& p : *map) {
      QVERIFY2(std::abs(p.y - 5.0 * std::clamp(p.u, -1.0, 2.0)) < 1e-6,
               qPrintable(QString("u %1 y %2").arg(p.u).arg(p.y)));
      QVERIFY(p.yStd < 1e-6);
    }
    QVERIFY((*map)[10].rising);
    QCOMPARE((*map)[10].u, 3.0);
    QVERIFY(!(*map)[11].rising);
    QCOMPARE((*map)[20].u, -2.0);
    QCOMPARE(plant.safeCalls, 1);
  }

  void aStoppedSweepReturnsOnlyCompleteLevels() {
    FirstOrderPlant plant;
    std::stop_source stop;
    stop.request_stop();
    Result<std::vector<StaticMapPoint>> map =
        sweepStaticMap(plant, StaticMapOptions{}, {}, stop.get_token());
    QVERIFY(map.ok());
    QVERIFY(map->empty());
    QCOMPARE(plant.safeCalls, 1);
  }

  void rejectsBadOptions_data() {
    QTest::addColumn<int>("levels");
    QTest::addColumn<double>("average");
    QTest::addColumn<QString>("named");
    QTest::newRow("one level") << 1 << 1.0 << "levels";
    QTest::newRow("no averaging") << 5 << 0.0 << "average";
  }
  void rejectsBadOptions() {
    QFETCH(int, levels);
    QFETCH(double, average);
    QFETCH(QString, named);
    FirstOrderPlant plant;
    StaticMapOptions options;
    options.levels = levels;
    options.average = average;
    Result<std::vector<StaticMapPoint>> map = sweepStaticMap(plant, options);
    QVERIFY(!map.ok());
    QVERIFY(QString::fromStdString(map.message()).startsWith(named));
  }
};

QTEST_APPLESS_MAIN(TestStaticMap)
#include "test_static_map.moc"
