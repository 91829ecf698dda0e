// Simulator preset files (io/sim_preset_json.h) and plant specs (io/plant_spec.h).
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include "io/plant_spec.h"
#include "io/sim_preset_json.h"
#include "plant/air_motor_fields.h"

using namespace airmotor;

namespace {

void compare(SimPreset a, SimPreset b) {
  QCOMPARE(a.name, b.name);
  QCOMPARE(a.description, b.description);
  QCOMPARE(a.ts, b.ts);
  QCOMPARE(a.uMin, b.uMin);
  QCOMPARE(a.uMax, b.uMax);
  QCOMPARE(a.speedFrom, b.speedFrom);
  QCOMPARE(a.speedTo, b.speedTo);
  const std::vector<ParameterField> fa = parameterFields(a.motor), fb = parameterFields(b.motor);
  for (std::size_t i = 0; i < fa.size(); ++i)
    QVERIFY2(fa[i].get() == fb[i].get(), fa[i].key.c_str());  // exact
}

QByteArray withParameter(const char* key, const char* value) {
  QByteArray json = simPresetToJson(*simPreset("low"));
  const QByteArray k = QByteArray("\"") + key + "\": ";
  const int at = json.indexOf(k);
  const int end = json.indexOf('\n', at);
  const bool comma = json[end - 1] == ',';
  return json.left(at) + k + value + (comma ? "," : "") + json.mid(end);
}

}  // namespace

class TestSimPresetJson : public QObject {
  Q_OBJECT

 private slots:
  // The files shipped in resources/rigs are the built-in presets, to the last bit.
  void shippedFilesAreTheBuiltInPresets_data() {
    QTest::addColumn<QString>("name");
    for (const std::string& n : simPresetNames())
      QTest::newRow(n.c_str()) << QString::fromStdString(n);
  }
  void shippedFilesAreTheBuiltInPresets() {
    QFETCH(QString, name);
    const QString path =
        QStringLiteral(AIRMOTOR_SOURCE_DIR "/resources/rigs/sim-%1.json").arg(name);
    Result<SimPreset> file = readSimPreset(path);
    QVERIFY2(file.ok(), file.ok() ? "" : file.message().c_str());
    compare(*file, *simPreset(name.toStdString()));
  }

  void roundTripIsExact() {
    SimPreset p = *simPreset("medium");
    p.motor.motor.inertia = 0.1 / 3.0;
    p.motor.sensor.adcBits = 10;
    Result<SimPreset> back = simPresetFromJson(simPresetToJson(p), "x.json");
    QVERIFY(back.ok());
    compare(*back, p);
  }

  void badFilesNameTheFileAndField_data() {
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>("expected");
    QTest::newRow("syntax") << QByteArray("{\n\"format\": \"airmotor-rig\",\n\"version\" 1\n}")
                            << "rig.json:3:";
    QTest::newRow("format") << QByteArray("{\"format\": \"other\"}") << "'format'";
    QTest::newRow("unknown parameter")
        << withParameter("motor.inertia", "0.03, \"motor.turbo\": 1") << "'parameters.motor.turbo'";
    QTest::newRow("wrong type") << withParameter("motor.inertia", "\"heavy\"")
                                << "'parameters.motor.inertia' must be a number";
    QTest::newRow("out of range") << withParameter("motor.inertia", "-1") << "motor.inertia";
    QTest::newRow("fraction for bits") << withParameter("sensor.adcBits", "10.5")
                                       << "'parameters.sensor.adcBits' must be a whole number";
    // A damaged key's control characters are escaped: the message stays one line (found by
    // tests/fuzz).
    QTest::newRow("newline in a key")
        << withParameter("motor.inertia", "0.03, \"motor.tur\\nbo\": 1")
        << "'parameters.motor.tur\\nbo' is not a parameter";
  }
  void badFilesNameTheFileAndField() {
    QFETCH(QByteArray, json);
    QFETCH(QString, expected);
    Result<SimPreset> p = simPresetFromJson(json, "rig.json");
    QVERIFY(!p.ok());
    const QString message = QString::fromStdString(p.message());
    QVERIFY2(message.startsWith("rig.json:"), qPrintable(message));
    QVERIFY2(message.contains(expected), qPrintable(message));
    QVERIFY2(!message.contains(QLatin1Char('\n')), qPrintable(message));
  }

  void anEditedPresetFileIsAPlant() {
    QTemporaryDir dir;
    SimPreset p = *simPreset("low");
    p.name = "heavy load";
    p.motor.motor.loadTorque = 2.0;
    const QString path = dir.filePath("heavy.json");
    QVERIFY(writeSimPreset(path, p).ok());
    const std::string spec = "sim:" + path.toStdString();
    Result<PlantPreset> described = describePlant(spec);
    QVERIFY2(described.ok(), described.ok() ? "" : described.message().c_str());
    QCOMPARE(described->spec, spec);
    QVERIFY(described->label.find("heavy load") != std::string::npos);
    Result<std::unique_ptr<Plant>> plant = openPlant(spec);
    QVERIFY(plant.ok());
    QCOMPARE((*plant)->input().unit, std::string("counts"));
    Result<std::unique_ptr<Plant>> missing = openPlant("sim:/nonexistent/x.json");
    QVERIFY(!missing.ok());
    QVERIFY(missing.message().find("/nonexistent/x.json") != std::string::npos);
  }

  void unknownSpecsAreRefused() {
    QVERIFY(!describePlant("sim:turbo").ok());
    QVERIFY(!describePlant("firmata:///dev/ttyACM0").ok());
    QVERIFY(describePlant("sim").ok());
    QCOMPARE(describePlant("sim")->spec, std::string("sim:low"));
    QCOMPARE(int(simulatorPresets().size()), 3);
  }
};

QTEST_APPLESS_MAIN(TestSimPresetJson)
#include "test_sim_preset_json.moc"
