// Editing the simulated rig's parameters and using them as a plant.
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include "dialogs/plant_parameters_dialog.h"
#include "docks/acquisition_dock.h"
#include "io/sim_preset_json.h"

using namespace airmotor;

namespace {

int rowOf(QTableWidget* table, const QString& key) {
  for (int r = 0; r < table->rowCount(); ++r)
    if (table->item(r, 0)->text() == key) return r;
  return -1;
}

}  // namespace

class TestPlantParameters : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void editsSaveAsAPresetThatBecomesAPlant() {
    QTemporaryDir dir;
    PlantParametersDialog dialog(*simPreset("low"));
    QTableWidget* table = dialog.table();
    QCOMPARE(table->rowCount(), 40);
    const int load = rowOf(table, "motor.loadTorque");
    QVERIFY(load >= 0);
    QCOMPARE(table->item(load, 2)->text(), QString("N m"));
    // Every value as the shortest text that reads back exactly (issue 23: 293.15, not
    // 293.14999999999998), so that saving untouched values changes none of them.
    for (int r = 0; r < table->rowCount(); ++r) {
      const QString text = table->item(r, 1)->text();
      QVERIFY2(text.size() <= 12 || text.contains('e'), qPrintable(text));
    }
    QCOMPARE(table->item(rowOf(table, "supply.temperature"), 1)->text(),
             QString::number(simPreset("low")->motor.supply.temperature));
    table->item(load, 1)->setText("3.5");
    const QString path = dir.filePath("loaded.json");
    QCOMPARE(dialog.saveTo(path), QString());
    Result<SimPreset> saved = readSimPreset(path);
    QVERIFY(saved.ok());
    QCOMPARE(saved->motor.motor.loadTorque, 3.5);
    QCOMPARE(saved->motor.motor.inertia, simPreset("low")->motor.motor.inertia);

    AcquisitionDock dock;
    QVERIFY(dock.addPlant("sim:" + path));
    QCOMPARE(dock.plant(), "sim:" + path);
    QVERIFY(!dock.addPlant("sim:/nonexistent/none.json"));
    QVERIFY(dock.statusText().contains("/nonexistent/none.json"));
  }

  void invalidValuesAreNamedAndNotSaved_data() {
    QTest::addColumn<QString>("key");
    QTest::addColumn<QString>("value");
    QTest::newRow("not a number") << "motor.inertia"
                                  << "heavy";
    QTest::newRow("out of range") << "motor.inertia"
                                  << "-0.1";
    QTest::newRow("whole number field") << "sensor.adcBits"
                                        << "40";
  }
  void invalidValuesAreNamedAndNotSaved() {
    QFETCH(QString, key);
    QFETCH(QString, value);
    QTemporaryDir dir;
    PlantParametersDialog dialog(*simPreset("low"));
    dialog.table()->item(rowOf(dialog.table(), key), 1)->setText(value);
    const QString error = dialog.saveTo(dir.filePath("bad.json"));
    QVERIFY2(error.contains(key), qPrintable(error));
    QVERIFY(!QFile::exists(dir.filePath("bad.json")));
  }
};

QTEST_MAIN(TestPlantParameters)
#include "test_plant_parameters.moc"
