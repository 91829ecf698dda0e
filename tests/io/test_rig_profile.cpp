// Hardware rig profiles (io/rig_profile.h) and the ones shipped in resources/rigs.
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>
#include <functional>

#include "io/rig_profile.h"

using namespace airmotor;

namespace {

QByteArray fileContents(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return {};
  return file.readAll();
}

QString shippedPath(const std::string& name) {
  return QStringLiteral(AIRMOTOR_SOURCE_DIR "/resources/rigs/%1.json")
      .arg(QString::fromStdString(name));
}

RigProfile builtin(const std::string& name) {
  Result<RigProfile> p = builtinRigProfile(name);
  if (!p) qFatal("%s", p.message().c_str());
  return *p;
}

bool near(double a, double b) {
  return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(b));
}

// Every field, exactly (doubles compared with ==).
void compare(const RigProfile& a, const RigProfile& b) {
  QCOMPARE(a.kind, b.kind);
  QCOMPARE(a.name, b.name);
  QCOMPARE(a.description, b.description);
  QVERIFY(a.ts == b.ts);
  QCOMPARE(a.input.name, b.input.name);
  QCOMPARE(a.input.unit, b.input.unit);
  QVERIFY(a.input.min == b.input.min && a.input.max == b.input.max);
  QVERIFY(a.safeInput == b.safeInput);
  QCOMPARE(a.output.name, b.output.name);
  QCOMPARE(a.output.unit, b.output.unit);
  QVERIFY(a.output.min == b.output.min && a.output.max == b.output.max);
  for (auto [x, y] :
       {std::pair{&a.inputScaling, &b.inputScaling}, {&a.outputScaling, &b.outputScaling}}) {
    QVERIFY(x->raw == y->raw);
    QVERIFY(x->volts == y->volts);
    QVERIFY(x->units == y->units);
  }
  QVERIFY(a.bridge.forward == b.bridge.forward);
  QVERIFY(a.bridge.reverse == b.bridge.reverse);
  QVERIFY(a.bridge.stop == b.bridge.stop);
  if (a.kind == RigProfile::Kind::Modbus) {
    QCOMPARE(a.modbus.unit, b.modbus.unit);
    QCOMPARE(a.modbus.timeoutMs, b.modbus.timeoutMs);
    QCOMPARE(a.modbus.retries, b.modbus.retries);
    QCOMPARE(a.modbus.watchdogMs, b.modbus.watchdogMs);
    for (auto [x, y] : {std::pair{&a.modbus.speed, &b.modbus.speed},
                        {&a.modbus.command, &b.modbus.command},
                        {&a.modbus.valves, &b.modbus.valves}}) {
      QCOMPARE(x->table, y->table);
      QCOMPARE(x->address, y->address);
      QCOMPARE(x->isSigned, y->isSigned);
    }
  } else {
    QCOMPARE(a.firmata.baud, b.firmata.baud);
    QCOMPARE(a.firmata.speedChannel, b.firmata.speedChannel);
    QCOMPARE(a.firmata.pcvPin, b.firmata.pcvPin);
    QVERIFY(a.firmata.valvePins == b.firmata.valvePins);
    QCOMPARE(a.firmata.pwmMax, b.firmata.pwmMax);
  }
}

// The JSON of `profile` with `from` (which must occur once) replaced by `to`.
QByteArray edited(const RigProfile& profile, const QByteArray& from, const QByteArray& to) {
  QByteArray json = rigProfileToJson(profile);
  const int at = json.indexOf(from);
  if (at < 0 || json.indexOf(from, at + 1) >= 0) qFatal("'%s' must occur once", from.constData());
  return json.replace(at, from.size(), to);
}

}  // namespace

class TestRigProfile : public QObject {
  Q_OBJECT

 private slots:
  void shippedProfilesLoadAndValidate_data() {
    QTest::addColumn<QString>("name");
    for (const std::string& n : builtinRigProfileNames())
      QTest::newRow(n.c_str()) << QString::fromStdString(n);
  }
  void shippedProfilesLoadAndValidate() {
    QFETCH(QString, name);
    const std::string n = name.toStdString();
    // Built in (from the Qt resource, whatever the working directory) ...
    Result<RigProfile> p = builtinRigProfile(n);
    QVERIFY2(p.ok(), p.ok() ? "" : p.message().c_str());
    QCOMPARE(p->name, n);
    QCOMPARE(p->validate(), std::string());
    QVERIFY(!p->description.empty());
    QVERIFY(p->ts == 0.055);
    // ... it is the file in resources/rigs, byte for byte, and that file is in the form the
    // writer gives (so an edited-and-saved profile diffs cleanly against the shipped one).
    const QByteArray shipped = fileContents(shippedPath(n));
    QVERIFY(!shipped.isEmpty());
    QCOMPARE(fileContents(QStringLiteral(":/rigs/%1.json").arg(name)), shipped);
    QCOMPARE(rigProfileToJson(*p), shipped);
    Result<RigProfile> file = readRigProfile(shippedPath(n));
    QVERIFY2(file.ok(), file.ok() ? "" : file.message().c_str());
    compare(*file, *p);
  }

  void builtinNamesAreChecked() {
    Result<RigProfile> p = builtinRigProfile("turbo");
    QVERIFY(!p.ok());
    QVERIFY2(p.message().find("'turbo'") != std::string::npos, p.message().c_str());
    QVERIFY2(p.message().find("arduino-uno") != std::string::npos, p.message().c_str());
    QCOMPARE(int(builtinRigProfileNames().size()), 4);
    QVERIFY(!builtinRigProfile("sim-low").ok());  // a preset, not a rig profile
  }

  void kindsAndMaps() {
    const RigProfile vm = builtin("virtual-modbus"), vf = builtin("virtual-firmata");
    const RigProfile uno = builtin("arduino-uno"), io = builtin("modbus-io");
    QCOMPARE(vm.kind, RigProfile::Kind::Modbus);
    QCOMPARE(io.kind, RigProfile::Kind::Modbus);
    QCOMPARE(vf.kind, RigProfile::Kind::Firmata);
    QCOMPARE(uno.kind, RigProfile::Kind::Firmata);
    QCOMPARE(std::string(rigKindName(RigProfile::Kind::Modbus)), std::string("modbus"));
    QCOMPARE(std::string(rigKindName(RigProfile::Kind::Firmata)), std::string("firmata"));
    for (const RigProfile* p : {&vm, &vf, &uno, &io}) {
      // The simulator's input and output (AirMotor::input(), output()).
      QCOMPARE(p->input.unit, std::string("counts"));
      QVERIFY(p->input.min == -2048 && p->input.max == 2047 && p->safeInput == 0);
      QCOMPARE(p->output.unit, std::string("rev/min"));
      QVERIFY(p->output.min == 0 && p->output.max == 750);
      QVERIFY((p->bridge.forward == std::array<int, 4>{1, 0, 0, 1}));
      QVERIFY((p->bridge.reverse == std::array<int, 4>{0, 1, 1, 0}));
      QVERIFY((p->bridge.stop == std::array<int, 4>{0, 0, 0, 0}));
    }
    QVERIFY((uno.firmata.valvePins == std::array<int, 4>{2, 3, 4, 5}));
    QCOMPARE(uno.firmata.pcvPin, 9);
    QCOMPARE(uno.firmata.speedChannel, 0);
    QCOMPARE(uno.firmata.pwmMax, 255);
    QCOMPARE(uno.firmata.baud, 57600);
    QCOMPARE(io.modbus.unit, 1);
    QCOMPARE(io.modbus.timeoutMs, 200);
    QCOMPARE(io.modbus.retries, 2);
    QCOMPARE(io.modbus.speed.table, ModbusRegister::Table::Input);
    QCOMPARE(io.modbus.speed.address, 0);
    QCOMPARE(io.modbus.command.table, ModbusRegister::Table::Holding);
    QCOMPARE(io.modbus.command.address, 0);
    QCOMPARE(io.modbus.valves.table, ModbusRegister::Table::Coils);
    QCOMPARE(io.modbus.valves.address, 0);
  }

  // Hand-computed points on each shipped scaling.
  void scalings() {
    // Virtual rig, the simulator's chain: 12-bit A/D over the F2V's 0..5 V (4096 codes for 5 V,
    // code c = c * 750/4096 rev/min as AirMotor measures), 5 V = 1250 Hz / 100 pulses = 750.
    const RigProfile vm = builtin("virtual-modbus");
    const LinearScaling& y = vm.outputScaling;
    QCOMPARE(y.rawToVolts(0), 0.0);
    QCOMPARE(y.rawToUnits(0), 0.0);
    QCOMPARE(y.rawToVolts(4096), 5.0);
    QCOMPARE(y.voltsToUnits(5.0), 750.0);
    QCOMPARE(y.rawToUnits(4096), 750.0);
    QCOMPARE(y.rawToUnits(2048), 375.0);
    QVERIFY(near(y.rawToVolts(4095), 4.998779296875));
    QVERIFY(near(y.rawToUnits(4095), 4095.0 * 750.0 / 4096.0));  // 749.81689453125
    QCOMPARE(y.unitsToVolts(750.0), 5.0);
    QCOMPARE(y.unitsToRaw(375.0), 2048.0);
    QVERIFY(near(y.unitsToRaw(750.0 / 4096.0), 1.0));
    // Command: 2048 counts = 10 V (AirMotorParameters::Dac, 12 bits, 10 V full scale).
    const LinearScaling& u = vm.inputScaling;
    QCOMPARE(u.unitsToVolts(2048), 10.0);
    QCOMPARE(u.unitsToRaw(850), 850.0);
    QCOMPARE(u.unitsToVolts(1024), 5.0);
    QCOMPARE(u.voltsToRaw(10.0), 2048.0);
    QCOMPARE(u.rawToUnits(2047), 2047.0);
    QCOMPARE(builtin("virtual-firmata").outputScaling.rawToUnits(4096), 750.0);

    // Modbus I/O module: millivolts both ways.
    const RigProfile io = builtin("modbus-io");
    QCOMPARE(io.outputScaling.rawToVolts(5000), 5.0);
    QCOMPARE(io.outputScaling.voltsToUnits(5.0), 375.0);
    QCOMPARE(io.outputScaling.rawToUnits(5000), 375.0);
    QCOMPARE(io.outputScaling.rawToUnits(10000), 750.0);
    QCOMPARE(io.outputScaling.unitsToRaw(375.0), 5000.0);
    QCOMPARE(io.outputScaling.rawToUnits(0), 0.0);
    QCOMPARE(io.inputScaling.unitsToVolts(2048), 10.0);
    QCOMPARE(io.inputScaling.unitsToRaw(2048), 10000.0);
    QCOMPARE(io.inputScaling.unitsToRaw(1024), 5000.0);
    QVERIFY(near(io.inputScaling.unitsToRaw(850), 850.0 * 10000.0 / 2048.0));  // 4150.390625 mV
    QCOMPARE(io.inputScaling.rawToUnits(5000), 1024.0);

    // Arduino Uno: 10-bit A/D, 0..1023 for 0..5 V; PWM 0..255 for 0..10 V.
    const RigProfile uno = builtin("arduino-uno");
    QCOMPARE(uno.outputScaling.rawToVolts(1023), 5.0);
    QCOMPARE(uno.outputScaling.rawToUnits(1023), 750.0);
    QCOMPARE(uno.outputScaling.rawToUnits(0), 0.0);
    QVERIFY(near(uno.outputScaling.rawToUnits(512), 512.0 * 750.0 / 1023.0));
    QCOMPARE(uno.inputScaling.unitsToRaw(2048), 255.0);
    QCOMPARE(uno.inputScaling.unitsToVolts(2048), 10.0);
    QVERIFY(near(uno.inputScaling.unitsToRaw(850), 850.0 * 255.0 / 2048.0));  // 105.83...
    QCOMPARE(uno.inputScaling.rawToVolts(255), 10.0);
  }

  // Offsets and falling lines too: the inverse maps undo the forward ones.
  void scalingsAreLinearAndInvertible() {
    LinearScaling s;
    s.raw = {4000.0, 20000.0};  // 4..20 mA as a module's counts
    s.volts = {1.0, 5.0};
    s.units = {100.0, -50.0};
    QCOMPARE(s.rawToVolts(4000), 1.0);
    QCOMPARE(s.rawToVolts(12000), 3.0);
    QCOMPARE(s.voltsToUnits(1.0), 100.0);
    QCOMPARE(s.voltsToUnits(3.0), 25.0);
    QCOMPARE(s.rawToUnits(12000), 25.0);
    QCOMPARE(s.unitsToRaw(25.0), 12000.0);
    QCOMPARE(s.rawToVolts(0), 0.0);  // extrapolated
    for (double r : {4000.0, 4321.5, 17777.0, 20000.0, -1.0})
      QVERIFY(near(s.unitsToRaw(s.rawToUnits(r)), r));
    QCOMPARE(s.validate(), std::string());
  }

  void roundTripIsExact_data() {
    QTest::addColumn<QString>("name");
    for (const std::string& n : builtinRigProfileNames())
      QTest::newRow(n.c_str()) << QString::fromStdString(n);
  }
  void roundTripIsExact() {
    QFETCH(QString, name);
    RigProfile p = builtin(name.toStdString());
    // Numbers that need all 17 digits, and text that needs escaping.
    p.ts = 0.1 / 3.0;
    p.description = "a \"quoted\" line\nand a second one, 10 \xC2\xB5s";
    p.input.min = -2048.5;
    p.safeInput = 1e-300;
    p.outputScaling.raw = {0.1, 4095.7};
    p.outputScaling.units = {-1.0 / 7.0, 750.0 + 1.0 / 3.0};
    p.inputScaling.volts = {0.0, 10.0 / 3.0};
    p.bridge.stop = {1, 0, 1, 0};
    p.modbus.unit = 17;
    p.modbus.speed = {ModbusRegister::Table::Holding, 12, true};
    p.modbus.valves.address = 65532;
    p.firmata.valvePins = {10, 11, 12, 13};
    p.firmata.pwmMax = 1023;
    QCOMPARE(p.validate(), std::string());
    const QByteArray json = rigProfileToJson(p);
    Result<RigProfile> back = rigProfileFromJson(json, "x.json");
    QVERIFY2(back.ok(), back.ok() ? "" : back.message().c_str());
    compare(*back, p);
    QCOMPARE(rigProfileToJson(*back), json);

    // Through a file, written atomically (no temporary left behind).
    QTemporaryDir dir;
    const QString path = dir.filePath("rig.json");
    QVERIFY(writeRigProfile(path, p).ok());
    Result<RigProfile> read = readRigProfile(path);
    QVERIFY2(read.ok(), read.ok() ? "" : read.message().c_str());
    compare(*read, p);
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{"rig.json"});
    QVERIFY(!writeRigProfile(dir.filePath("no/such/dir/rig.json"), p).ok());
    Result<RigProfile> missing = readRigProfile(dir.filePath("absent.json"));
    QVERIFY(!missing.ok());
    QVERIFY(missing.message().find("absent.json") != std::string::npos);
  }

  // Only the section of the profile's kind is in the file.
  void onlyTheKindsSectionIsWritten() {
    const QByteArray modbus = rigProfileToJson(builtin("modbus-io"));
    QVERIFY(modbus.contains("\"modbus\""));
    QVERIFY(!modbus.contains("\"firmata\""));
    const QByteArray firmata = rigProfileToJson(builtin("arduino-uno"));
    QVERIFY(firmata.contains("\"firmata\""));
    QVERIFY(!firmata.contains("\"modbus\""));
  }

  void validationNamesTheField_data() {
    QTest::addColumn<QString>("base");
    QTest::addColumn<int>("change");
    QTest::addColumn<QString>("expected");
    // Each row breaks one field of a shipped profile (the lambdas below, by index).
    const char* m = "modbus-io";
    const char* f = "arduino-uno";
    int i = 0;
    QTest::newRow("name") << m << i++ << "name must not be empty";
    QTest::newRow("ts zero") << m << i++ << "ts must be 0.001 to 60 (seconds)";
    QTest::newRow("ts nan") << f << i++ << "ts must be 0.001 to 60 (seconds)";
    // Issue 17: a sample time too short for any rig (a fuzzed 1e-9 s asked for 1e9 samples a
    // second), or too long.
    QTest::newRow("ts 1e-9") << m << i++ << "ts must be 0.001 to 60 (seconds)";
    QTest::newRow("ts 61") << f << i++ << "ts must be 0.001 to 60 (seconds)";
    QTest::newRow("input order") << m << i++ << "input.min must be below input.max";
    QTest::newRow("input equal") << f << i++ << "input.min must be below input.max";
    QTest::newRow("safe above") << m << i++ << "input.safe must lie within input.min .. input.max";
    QTest::newRow("safe below") << f << i++ << "input.safe must lie within input.min .. input.max";
    QTest::newRow("output order") << m << i++ << "output.min must be below output.max";
    QTest::newRow("output raw") << m << i++ << "scaling.output.raw: the two points must differ";
    QTest::newRow("output volts") << f << i++ << "scaling.output.volts: the two points must differ";
    QTest::newRow("input units") << m << i++ << "scaling.input.units: the two points must differ";
    QTest::newRow("input raw inf")
        << f << i++ << "scaling.input.raw: the two points must be finite";
    QTest::newRow("bridge value") << m << i++ << "bridge.reverse must be 4 values, each 0 or 1";
    QTest::newRow("bridge same") << f << i++ << "bridge.forward and bridge.reverse must differ";
    QTest::newRow("bridge stop drives") << m << i++
                                        << "bridge.stop must differ from bridge.forward and "
                                           "bridge.reverse";
    QTest::newRow("unit") << m << i++ << "modbus.unit must be 0..255";
    QTest::newRow("timeout") << m << i++ << "modbus.timeout_ms must be 1..60000";
    QTest::newRow("timeout long") << m << i++ << "modbus.timeout_ms must be 1..60000";
    QTest::newRow("retries") << m << i++ << "modbus.retries must be 0..100";
    QTest::newRow("retries many") << m << i++ << "modbus.retries must be 0..100";
    QTest::newRow("speed address") << m << i++ << "modbus.speed.address must be 0..65535";
    QTest::newRow("speed negative") << m << i++ << "modbus.speed.address must be 0..65535";
    QTest::newRow("command address") << m << i++ << "modbus.command.address must be 0..65535";
    QTest::newRow("valves address") << m << i++ << "modbus.valves.address must be 0..65532";
    QTest::newRow("speed table") << m << i++
                                 << "modbus.speed.table must be \"input\" or \"holding\"";
    QTest::newRow("command table") << m << i++ << "modbus.command.table must be \"holding\"";
    QTest::newRow("valves table") << m << i++ << "modbus.valves.table must be \"coils\"";
    QTest::newRow("watchdog") << m << i++ << "modbus.watchdog_ms must be 0 (none) to 60000";
    QTest::newRow("watchdog long") << m << i++ << "modbus.watchdog_ms must be 0 (none) to 60000";
    QTest::newRow("baud") << f << i++ << "firmata.baud must be 1..10000000";
    QTest::newRow("channel") << f << i++ << "firmata.speed_channel must be 0..15";
    QTest::newRow("pcv pin") << f << i++ << "firmata.pcv_pin must be 0..127";
    QTest::newRow("valve pins same")
        << f << i++ << "firmata.valve_pins must be 4 distinct pins 0..127";
    QTest::newRow("valve pin big")
        << f << i++ << "firmata.valve_pins must be 4 distinct pins 0..127";
    QTest::newRow("pcv on valve") << f << i++
                                  << "firmata.pcv_pin must not be one of firmata.valve_pins";
    QTest::newRow("pwm max") << f << i++ << "firmata.pwm_max must be 1..16383";
  }
  void validationNamesTheField() {
    QFETCH(QString, base);
    QFETCH(int, change);
    QFETCH(QString, expected);
    const std::vector<std::function<void(RigProfile&)>> changes = {
        [](RigProfile& p) { p.name.clear(); },
        [](RigProfile& p) { p.ts = 0.0; },
        [](RigProfile& p) { p.ts = std::nan(""); },
        [](RigProfile& p) { p.ts = 1e-9; },
        [](RigProfile& p) { p.ts = 61.0; },
        [](RigProfile& p) { std::swap(p.input.min, p.input.max); },
        [](RigProfile& p) { p.input.min = p.input.max; },
        [](RigProfile& p) { p.safeInput = 2048; },
        [](RigProfile& p) { p.safeInput = -2049; },
        [](RigProfile& p) { p.output.max = -1; },
        [](RigProfile& p) {
          p.outputScaling.raw = {5.0, 5.0};
        },
        [](RigProfile& p) {
          p.outputScaling.volts = {0.0, 0.0};
        },
        [](RigProfile& p) { p.inputScaling.units[1] = p.inputScaling.units[0]; },
        [](RigProfile& p) { p.inputScaling.raw[1] = HUGE_VAL; },
        [](RigProfile& p) { p.bridge.reverse[2] = 2; },
        [](RigProfile& p) { p.bridge.reverse = p.bridge.forward; },
        [](RigProfile& p) { p.bridge.stop = p.bridge.reverse; },  // u = 0 would drive it
        [](RigProfile& p) { p.modbus.unit = 256; },
        [](RigProfile& p) { p.modbus.timeoutMs = 0; },
        [](RigProfile& p) { p.modbus.timeoutMs = 60001; },
        [](RigProfile& p) { p.modbus.retries = -1; },
        [](RigProfile& p) { p.modbus.retries = 2000000000; },
        [](RigProfile& p) { p.modbus.speed.address = 65536; },
        [](RigProfile& p) { p.modbus.speed.address = -1; },
        [](RigProfile& p) { p.modbus.command.address = 70000; },
        [](RigProfile& p) { p.modbus.valves.address = 65533; },
        [](RigProfile& p) { p.modbus.speed.table = ModbusRegister::Table::Coils; },
        [](RigProfile& p) { p.modbus.command.table = ModbusRegister::Table::Input; },
        [](RigProfile& p) { p.modbus.valves.table = ModbusRegister::Table::Holding; },
        [](RigProfile& p) { p.modbus.watchdogMs = -5; },
        [](RigProfile& p) { p.modbus.watchdogMs = 60001; },
        [](RigProfile& p) { p.firmata.baud = 0; },
        [](RigProfile& p) { p.firmata.speedChannel = 16; },
        [](RigProfile& p) { p.firmata.pcvPin = 128; },
        [](RigProfile& p) {
          p.firmata.valvePins = {2, 3, 3, 5};
        },
        [](RigProfile& p) {
          p.firmata.valvePins = {2, 3, 4, 128};
        },
        [](RigProfile& p) { p.firmata.pcvPin = 4; },
        [](RigProfile& p) { p.firmata.pwmMax = 0; },
    };
    QCOMPARE(int(changes.size()), 38);
    RigProfile p = builtin(base.toStdString());
    changes.at(change)(p);
    const QString message = QString::fromStdString(p.validate());
    QVERIFY2(message.startsWith(expected), qPrintable(message));

    // The same through a file: "FILE: sentence". Non-finite numbers cannot be written as JSON.
    if (!std::isfinite(p.ts) || !std::isfinite(p.inputScaling.raw[1])) return;
    Result<RigProfile> read = rigProfileFromJson(rigProfileToJson(p), "bad.json");
    QVERIFY(!read.ok());
    QVERIFY2(read.message() == "bad.json: " + message.toStdString(), read.message().c_str());
  }

  // The other kind's section is not checked: a Modbus profile needs no valid Firmata pins.
  void onlyTheKindsMapIsValidated() {
    RigProfile p = builtin("modbus-io");
    p.firmata.valvePins = {1, 1, 1, 1};
    QCOMPARE(p.validate(), std::string());
    RigProfile q = builtin("arduino-uno");
    q.modbus.speed.address = -3;
    QCOMPARE(q.validate(), std::string());
  }

  void badFilesNameTheFileAndField_data() {
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>("expected");
    const RigProfile io = builtin("modbus-io");
    const RigProfile uno = builtin("arduino-uno");
    QTest::newRow("syntax, line 3")
        << QByteArray("{\n\"format\": \"airmotor-rig\",\n\"version\" 1\n}") << "rig.json:3: ";
    QTest::newRow("syntax, last line")
        << edited(io, "\"version\": 1\n}", "\"version\": 1,\n}")
        << QString("rig.json:%1: ").arg(rigProfileToJson(io).count('\n'));
    QTest::newRow("not an object") << QByteArray("[1, 2]") << "rig.json: expected a JSON object";
    QTest::newRow("format") << edited(io, "\"airmotor-rig\"", "\"airmotor-model\"")
                            << "rig.json: 'format' must be \"airmotor-rig\"";
    QTest::newRow("no format") << edited(io, "\"format\": \"airmotor-rig\",", "")
                               << "rig.json: 'format' must be \"airmotor-rig\"";
    QTest::newRow("version") << edited(io, "\"version\": 1", "\"version\": 2")
                             << "rig.json: 'version' must be 1";
    QTest::newRow("version text") << edited(io, "\"version\": 1", "\"version\": \"1\"")
                                  << "rig.json: 'version' must be 1";
    QTest::newRow("kind") << edited(io, "\"kind\": \"modbus\"", "\"kind\": \"opc-ua\"")
                          << "rig.json: 'kind' must be \"modbus\" or \"firmata\"";
    QTest::newRow("no kind") << edited(io, "\"kind\": \"modbus\",", "")
                             << "rig.json: 'kind' must be \"modbus\" or \"firmata\"";
    QTest::newRow("wrong section") << edited(io, "\"kind\": \"modbus\"", "\"kind\": \"firmata\"")
                                   << "rig.json: 'modbus' does not belong in a firmata profile";
    QTest::newRow("missing field")
        << edited(io, "\"timeout_ms\": 200,", "") << "rig.json: 'modbus.timeout_ms' is missing";
    QTest::newRow("misspelt field") << edited(io, "\"timeout_ms\"", "\"timout_ms\"")
                                    << "rig.json: 'modbus.timout_ms' is not a field";
    QTest::newRow("unknown top") << edited(io, "\"ts\":", "\"tz\": 1, \"ts\":")
                                 << "rig.json: 'tz' is not a field";
    QTest::newRow("text for number")
        << edited(io, "\"ts\": 0.055", "\"ts\": \"55 ms\"") << "rig.json: 'ts' must be a number";
    QTest::newRow("fraction") << edited(io, "\"retries\": 2", "\"retries\": 2.5")
                              << "rig.json: 'modbus.retries' must be a whole number";
    QTest::newRow("huge") << edited(io, "\"retries\": 2", "\"retries\": 1e12")
                          << "rig.json: 'modbus.retries' must be a whole number";
    QTest::newRow("table") << edited(io, "\"table\": \"holding\"", "\"table\": \"discrete\"")
                           << "rig.json: 'modbus.command.table' must be \"input\", \"holding\"";
    QTest::newRow("signed") << edited(io, "\"signed\": false,\n            \"table\": \"holding\"",
                                      "\"signed\": 0,\n            \"table\": \"holding\"")
                            << "rig.json: 'modbus.command.signed' must be true or false";
    {
      QJsonObject root = QJsonDocument::fromJson(rigProfileToJson(io)).object();
      QJsonObject modbus = root.value("modbus").toObject();
      modbus.insert("valves", 3);
      root.insert("modbus", modbus);
      QTest::newRow("valves not an object")
          << QJsonDocument(root).toJson() << "rig.json: 'modbus.valves' must be an object";
    }
    QTest::newRow("scaling pair")
        << edited(uno, "\"raw\": [\n                0,\n                1023\n            ]",
                  "\"raw\": [0]")
        << "rig.json: 'scaling.output.raw' must be an array of two numbers";
    QTest::newRow("valve pins") << edited(uno, "\"valve_pins\": [", "\"valve_pins\": [1,")
                                << "rig.json: 'firmata.valve_pins' must be an array of 4";
    QTest::newRow("valve pin text")
        << edited(uno, "\"valve_pins\": [\n            2", "\"valve_pins\": [\n            \"D2\"")
        << "rig.json: 'firmata.valve_pins[0]' must be a whole number";
    QTest::newRow("bad value") << edited(io,
                                         "\"address\": 0,\n            \"signed\": false,\n "
                                         "           \"table\": \"input\"",
                                         "\"address\": 65536,\n            \"signed\": false,\n "
                                         "           \"table\": \"input\"")
                               << "rig.json: modbus.speed.address must be 0..65535";
    QTest::newRow("safe outside") << edited(io, "\"safe\": 0", "\"safe\": 5000")
                                  << "rig.json: input.safe must lie within input.min .. input.max";
    QTest::newRow("name text") << edited(io, "\"name\": \"modbus-io\"", "\"name\": 7")
                               << "rig.json: 'name' must be a string";
    // A damaged key's control characters are escaped: the message stays one line (found by
    // tests/fuzz).
    QTest::newRow("newline in a key")
        << edited(io, "\"name\": \"modbus-io\"", "\"na\\nme\": \"modbus-io\"")
        << "rig.json: 'na\\nme' is not a field of a rig profile";
  }
  void badFilesNameTheFileAndField() {
    QFETCH(QByteArray, json);
    QFETCH(QString, expected);
    Result<RigProfile> p = rigProfileFromJson(json, "rig.json");
    QVERIFY(!p.ok());
    const QString message = QString::fromStdString(p.message());
    QVERIFY2(message.startsWith(expected), qPrintable(message));
    QVERIFY2(!message.contains(QLatin1Char('\n')), qPrintable(message));
  }

  void descriptionIsOptional() {
    Result<RigProfile> p = rigProfileFromJson(
        edited(builtin("modbus-io"), "\"description\":", "\"x\": 0, \"y\":"), "rig.json");
    QVERIFY(!p.ok());  // an unknown key is refused ...
    QByteArray json = rigProfileToJson(builtin("modbus-io"));
    const int at = json.indexOf("\"description\"");
    json.remove(at, json.indexOf('\n', at) - at + 1);
    Result<RigProfile> q = rigProfileFromJson(json, "rig.json");
    QVERIFY2(q.ok(), q.ok() ? "" : q.message().c_str());  // ... a missing description is not
    QCOMPARE(q->description, std::string());
  }

  // A simulator preset is an "airmotor-rig" file too; it is pointed to --plant sim:FILE.
  void aSimulatorPresetIsRefusedWithAHint() {
    const QString path = QStringLiteral(AIRMOTOR_SOURCE_DIR "/resources/rigs/sim-low.json");
    Result<RigProfile> p = readRigProfile(path);
    QVERIFY(!p.ok());
    const std::string& m = p.message();
    QVERIFY2(m.rfind(path.toStdString() + ": ", 0) == 0, m.c_str());
    QVERIFY2(m.find("simulator preset") != std::string::npos, m.c_str());
    QVERIFY2(m.find("--plant sim:" + path.toStdString()) != std::string::npos, m.c_str());
  }
};

QTEST_APPLESS_MAIN(TestRigProfile)
#include "test_rig_profile.moc"
