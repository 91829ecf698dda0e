#include "io/rig_profile.h"
#include "io/atomic_file.h"

#include "io/json_text.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <set>

namespace airmotor {
namespace {

constexpr const char* kRigFormat = "airmotor-rig";
constexpr int kRigVersion = 1;
constexpr int kMaxAddress = 65535;
constexpr int kMaxFirmataPin = 127;
constexpr int kMaxFirmataChannel = 15;
constexpr int kMaxFirmataValue = 0x3FFF;  // 14 bits: an analog message's value

// y on the line through (a0, b0) and (a1, b1); exact at both points when b0 = 0.
double mapLinear(double x, const std::array<double, 2>& a, const std::array<double, 2>& b) {
  return b[0] + (b[1] - b[0]) * ((x - a[0]) / (a[1] - a[0]));
}

const char* tableName(ModbusRegister::Table table) {
  switch (table) {
    case ModbusRegister::Table::Input:
      return "input";
    case ModbusRegister::Table::Holding:
      return "holding";
    case ModbusRegister::Table::Coils:
      return "coils";
  }
  return "holding";
}

std::optional<ModbusRegister::Table> tableFromName(const QString& name) {
  for (ModbusRegister::Table t : {ModbusRegister::Table::Input, ModbusRegister::Table::Holding,
                                  ModbusRegister::Table::Coils}) {
    if (name == QLatin1String(tableName(t))) return t;
  }
  return std::nullopt;
}

bool finite(std::initializer_list<double> values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

std::string checkRegister(const ModbusRegister& reg, const std::string& path,
                          std::initializer_list<ModbusRegister::Table> tables, int span) {
  if (std::find(tables.begin(), tables.end(), reg.table) == tables.end()) {
    std::string names;
    for (ModbusRegister::Table t : tables)
      names += std::string(names.empty() ? "" : " or ") + "\"" + tableName(t) + "\"";
    return path + ".table must be " + names;
  }
  const int last = kMaxAddress - (span - 1);
  if (reg.address < 0 || reg.address > last) {
    std::string e = path + ".address must be 0.." + std::to_string(last);
    if (span > 1) e += " (" + std::to_string(span) + " from it)";
    return e;
  }
  return {};
}

std::string checkBridge(const std::array<int, 4>& valves, const std::string& path) {
  for (int v : valves) {
    if (v != 0 && v != 1) return path + " must be 4 values, each 0 or 1";
  }
  return {};
}

// --- JSON -----------------------------------------------------------------------------------

QJsonArray toArray(const std::array<double, 2>& a) {
  return QJsonArray{a[0], a[1]};
}

QJsonArray toArray(const std::array<int, 4>& a) {
  return QJsonArray{a[0], a[1], a[2], a[3]};
}

QJsonObject toJson(const LinearScaling& s) {
  return QJsonObject{
      {"raw", toArray(s.raw)}, {"volts", toArray(s.volts)}, {"units", toArray(s.units)}};
}

QJsonObject toJson(const ModbusRegister& r) {
  return QJsonObject{{"table", tableName(r.table)}, {"address", r.address}, {"signed", r.isSigned}};
}

std::string join(const std::string& prefix, const char* key) {
  return prefix.empty() ? std::string(key) : prefix + "." + key;
}

// Reads fields, keeping the first failure ("FILE: 'path' what"); later reads are no-ops.
class ProfileReader {
 public:
  explicit ProfileReader(std::string file) : file_(std::move(file)) {}

  const std::optional<Error>& error() const { return error_; }

  void fail(const std::string& path, const std::string& what) {
    if (!error_) error_ = Error{file_ + ": '" + path + "' " + what};
  }

  /// Fails for a key of `o` not in `keys`.
  void onlyKeys(const QJsonObject& o, const std::string& prefix,
                std::initializer_list<const char*> keys) {
    for (auto it = o.begin(); it != o.end(); ++it) {
      const bool known = std::any_of(keys.begin(), keys.end(),
                                     [&](const char* k) { return it.key() == QLatin1String(k); });
      if (!known)
        fail(join(prefix, keyText(it.key()).c_str()),
             "is not a field of a rig profile (docs/formats.md)");
    }
  }

  QJsonValue value(const QJsonObject& o, const char* key, const std::string& path) {
    if (!o.contains(QLatin1String(key))) {
      fail(path, "is missing");
      return {};
    }
    return o.value(QLatin1String(key));
  }

  QJsonObject object(const QJsonObject& o, const char* key, const std::string& prefix,
                     std::initializer_list<const char*> keys) {
    const std::string path = join(prefix, key);
    const QJsonValue v = value(o, key, path);
    if (error_) return {};
    if (!v.isObject()) {
      fail(path, "must be an object");
      return {};
    }
    onlyKeys(v.toObject(), path, keys);
    return v.toObject();
  }

  double number(const QJsonObject& o, const char* key, const std::string& prefix) {
    const std::string path = join(prefix, key);
    const QJsonValue v = value(o, key, path);
    if (error_) return 0.0;
    if (!v.isDouble()) fail(path, "must be a number");
    return v.toDouble();
  }

  int whole(const QJsonObject& o, const char* key, const std::string& prefix) {
    const std::string path = join(prefix, key);
    const QJsonValue v = value(o, key, path);
    if (error_) return 0;
    return wholeValue(v, path);
  }

  int wholeValue(const QJsonValue& v, const std::string& path) {
    const double d = v.toDouble(0.5);
    if (!v.isDouble() || d != std::floor(d) || std::abs(d) > 2147483647.0) {
      fail(path, "must be a whole number");
      return 0;
    }
    return static_cast<int>(d);
  }

  bool boolean(const QJsonObject& o, const char* key, const std::string& prefix) {
    const std::string path = join(prefix, key);
    const QJsonValue v = value(o, key, path);
    if (error_) return false;
    if (!v.isBool()) fail(path, "must be true or false");
    return v.toBool();
  }

  std::string string(const QJsonObject& o, const char* key, const std::string& prefix) {
    const std::string path = join(prefix, key);
    const QJsonValue v = value(o, key, path);
    if (error_) return {};
    if (!v.isString()) fail(path, "must be a string");
    return v.toString().toStdString();
  }

  std::array<double, 2> pair(const QJsonObject& o, const char* key, const std::string& prefix) {
    const std::string path = join(prefix, key);
    const QJsonValue v = value(o, key, path);
    if (error_) return {};
    const QJsonArray a = v.toArray();
    if (!v.isArray() || a.size() != 2 || !a[0].isDouble() || !a[1].isDouble()) {
      fail(path, "must be an array of two numbers");
      return {};
    }
    return {a[0].toDouble(), a[1].toDouble()};
  }

  std::array<int, 4> four(const QJsonObject& o, const char* key, const std::string& prefix) {
    const std::string path = join(prefix, key);
    const QJsonValue v = value(o, key, path);
    if (error_) return {};
    const QJsonArray a = v.toArray();
    if (!v.isArray() || a.size() != 4) {
      fail(path, "must be an array of 4 whole numbers");
      return {};
    }
    std::array<int, 4> out{};
    for (int i = 0; i < 4; ++i)
      out[i] = wholeValue(a[i], path + "[" + std::to_string(i) + "]");
    return out;
  }

  LinearScaling scaling(const QJsonObject& o, const char* key, const std::string& prefix) {
    const std::string path = join(prefix, key);
    const QJsonObject s = object(o, key, prefix, {"raw", "volts", "units"});
    LinearScaling out;
    out.raw = pair(s, "raw", path);
    out.volts = pair(s, "volts", path);
    out.units = pair(s, "units", path);
    return out;
  }

  ModbusRegister reg(const QJsonObject& o, const char* key, const std::string& prefix) {
    const std::string path = join(prefix, key);
    const QJsonObject r = object(o, key, prefix, {"table", "address", "signed"});
    ModbusRegister out;
    const std::string table = string(r, "table", path);
    if (std::optional<ModbusRegister::Table> t = tableFromName(QString::fromStdString(table)))
      out.table = *t;
    else
      fail(path + ".table", "must be \"input\", \"holding\" or \"coils\"");
    out.address = whole(r, "address", path);
    out.isSigned = boolean(r, "signed", path);
    return out;
  }

 private:
  std::string file_;
  std::optional<Error> error_;
};

}  // namespace

// --- LinearScaling --------------------------------------------------------------------------

double LinearScaling::rawToVolts(double r) const {
  return mapLinear(r, raw, volts);
}

double LinearScaling::voltsToUnits(double v) const {
  return mapLinear(v, volts, units);
}

double LinearScaling::unitsToVolts(double u) const {
  return mapLinear(u, units, volts);
}

double LinearScaling::voltsToRaw(double v) const {
  return mapLinear(v, volts, raw);
}

std::string LinearScaling::validate() const {
  for (auto [name, points] : {std::pair{"raw", &raw}, {"volts", &volts}, {"units", &units}}) {
    if (!finite({(*points)[0], (*points)[1]}))
      return std::string(name) + ": the two points must be finite numbers";
    if ((*points)[0] == (*points)[1]) return std::string(name) + ": the two points must differ";
  }
  return {};
}

// --- RigProfile -----------------------------------------------------------------------------

std::string RigProfile::validate() const {
  if (name.empty()) return "name must not be empty";
  // From 1 ms (issue 17): Firmata reports on a whole number of ms, and a Modbus request takes
  // about a millisecond on loopback; up to the air motor's own longest sample time.
  if (!(ts >= 0.001 && ts <= 60.0)) return "ts must be 0.001 to 60 (seconds)";

  if (input.name.empty()) return "input.name must not be empty";
  if (!finite({input.min, input.max}) || !(input.min < input.max))
    return "input.min must be below input.max";
  if (!(safeInput >= input.min && safeInput <= input.max))
    return "input.safe must lie within input.min .. input.max";
  if (output.name.empty()) return "output.name must not be empty";
  if (!finite({output.min, output.max}) || !(output.min < output.max))
    return "output.min must be below output.max";
  if (std::string e = inputScaling.validate(); !e.empty()) return "scaling.input." + e;
  if (std::string e = outputScaling.validate(); !e.empty()) return "scaling.output." + e;

  for (auto [path, valves] : {std::pair{"bridge.forward", &bridge.forward},
                              {"bridge.reverse", &bridge.reverse},
                              {"bridge.stop", &bridge.stop}}) {
    if (std::string e = checkBridge(*valves, path); !e.empty()) return e;
  }
  if (bridge.forward == bridge.reverse) return "bridge.forward and bridge.reverse must differ";
  // Else a zero command (and the safe value) would leave the motor driven.
  if (bridge.stop == bridge.forward || bridge.stop == bridge.reverse)
    return "bridge.stop must differ from bridge.forward and bridge.reverse";

  using Table = ModbusRegister::Table;
  switch (kind) {
    case Kind::Modbus: {
      const ModbusMap& m = modbus;
      if (m.unit < 0 || m.unit > 255) return "modbus.unit must be 0..255";
      if (m.timeoutMs <= 0 || m.timeoutMs > 60000) return "modbus.timeout_ms must be 1..60000";
      if (m.retries < 0 || m.retries > 100) return "modbus.retries must be 0..100";
      if (std::string e = checkRegister(m.speed, "modbus.speed", {Table::Input, Table::Holding}, 1);
          !e.empty())
        return e;
      if (std::string e = checkRegister(m.command, "modbus.command", {Table::Holding}, 1);
          !e.empty())
        return e;
      if (std::string e = checkRegister(m.valves, "modbus.valves", {Table::Coils}, 4); !e.empty())
        return e;
      if (m.watchdogMs < 0 || m.watchdogMs > 60000)
        return "modbus.watchdog_ms must be 0 (none) to 60000";
      break;
    }
    case Kind::Firmata: {
      const FirmataMap& f = firmata;
      if (f.baud <= 0 || f.baud > 10000000) return "firmata.baud must be 1..10000000";
      if (f.speedChannel < 0 || f.speedChannel > kMaxFirmataChannel)
        return "firmata.speed_channel must be 0.." + std::to_string(kMaxFirmataChannel);
      if (f.pcvPin < 0 || f.pcvPin > kMaxFirmataPin)
        return "firmata.pcv_pin must be 0.." + std::to_string(kMaxFirmataPin);
      const std::set<int> pins(f.valvePins.begin(), f.valvePins.end());
      if (pins.size() != 4 || *pins.begin() < 0 || *pins.rbegin() > kMaxFirmataPin)
        return "firmata.valve_pins must be 4 distinct pins 0.." + std::to_string(kMaxFirmataPin);
      if (pins.count(f.pcvPin)) return "firmata.pcv_pin must not be one of firmata.valve_pins";
      if (f.pwmMax < 1 || f.pwmMax > kMaxFirmataValue)
        return "firmata.pwm_max must be 1.." + std::to_string(kMaxFirmataValue);
      break;
    }
  }
  return {};
}

const char* rigKindName(RigProfile::Kind kind) {
  switch (kind) {
    case RigProfile::Kind::Modbus:
      return "modbus";
    case RigProfile::Kind::Firmata:
      return "firmata";
  }
  return "modbus";
}

QByteArray rigProfileToJson(const RigProfile& p) {
  QJsonObject root{{"format", kRigFormat},
                   {"version", kRigVersion},
                   {"kind", rigKindName(p.kind)},
                   {"name", QString::fromStdString(p.name)},
                   {"description", QString::fromStdString(p.description)},
                   {"ts", p.ts},
                   {"input", QJsonObject{{"name", QString::fromStdString(p.input.name)},
                                         {"unit", QString::fromStdString(p.input.unit)},
                                         {"min", p.input.min},
                                         {"max", p.input.max},
                                         {"safe", p.safeInput}}},
                   {"output", QJsonObject{{"name", QString::fromStdString(p.output.name)},
                                          {"unit", QString::fromStdString(p.output.unit)},
                                          {"min", p.output.min},
                                          {"max", p.output.max}}},
                   {"scaling", QJsonObject{{"input", toJson(p.inputScaling)},
                                           {"output", toJson(p.outputScaling)}}},
                   {"bridge", QJsonObject{{"forward", toArray(p.bridge.forward)},
                                          {"reverse", toArray(p.bridge.reverse)},
                                          {"stop", toArray(p.bridge.stop)}}}};
  // Only the section of the profile's kind is written (and read).
  if (p.kind == RigProfile::Kind::Modbus) {
    root.insert("modbus", QJsonObject{{"unit", p.modbus.unit},
                                      {"timeout_ms", p.modbus.timeoutMs},
                                      {"retries", p.modbus.retries},
                                      {"speed", toJson(p.modbus.speed)},
                                      {"command", toJson(p.modbus.command)},
                                      {"valves", toJson(p.modbus.valves)},
                                      {"watchdog_ms", p.modbus.watchdogMs}});
  } else {
    root.insert("firmata", QJsonObject{{"baud", p.firmata.baud},
                                       {"speed_channel", p.firmata.speedChannel},
                                       {"pcv_pin", p.firmata.pcvPin},
                                       {"valve_pins", toArray(p.firmata.valvePins)},
                                       {"pwm_max", p.firmata.pwmMax}});
  }
  return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

Result<RigProfile> rigProfileFromJson(const QByteArray& json, const std::string& fileName) {
  QJsonParseError parseError;
  const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
  if (parseError.error != QJsonParseError::NoError) {
    return Error{fileName + ":" + std::to_string(jsonErrorLine(json, parseError.offset)) + ": " +
                 parseError.errorString().toStdString()};
  }
  if (!doc.isObject()) return Error{fileName + ": expected a JSON object"};
  const QJsonObject root = doc.object();
  if (root.value("format").toString() != QLatin1String(kRigFormat))
    return Error{fileName + ": 'format' must be \"airmotor-rig\""};
  if (root.value("version").toDouble(-1) != kRigVersion)
    return Error{fileName + ": 'version' must be 1"};
  const QString kind = root.value("kind").toString();
  if (kind == QLatin1String("simulator")) {
    return Error{fileName +
                 ": a simulator preset (kind \"simulator\"), not a hardware rig profile; give it "
                 "as --plant sim:" +
                 fileName};
  }
  RigProfile p;
  if (kind == QLatin1String("modbus"))
    p.kind = RigProfile::Kind::Modbus;
  else if (kind == QLatin1String("firmata"))
    p.kind = RigProfile::Kind::Firmata;
  else
    return Error{fileName + ": 'kind' must be \"modbus\" or \"firmata\""};
  const bool isModbus = p.kind == RigProfile::Kind::Modbus;
  const char* other = isModbus ? "firmata" : "modbus";
  if (root.contains(QLatin1String(other))) {
    return Error{fileName + ": '" + other + "' does not belong in a " + kind.toStdString() +
                 " profile"};
  }

  ProfileReader r(fileName);
  r.onlyKeys(root, "",
             {"format", "version", "kind", "name", "description", "ts", "input", "output",
              "scaling", "bridge", isModbus ? "modbus" : "firmata"});
  p.name = r.string(root, "name", "");
  if (root.contains(QLatin1String("description")))
    p.description = r.string(root, "description", "");
  p.ts = r.number(root, "ts", "");

  const QJsonObject input = r.object(root, "input", "", {"name", "unit", "min", "max", "safe"});
  p.input.name = r.string(input, "name", "input");
  p.input.unit = r.string(input, "unit", "input");
  p.input.min = r.number(input, "min", "input");
  p.input.max = r.number(input, "max", "input");
  p.safeInput = r.number(input, "safe", "input");
  const QJsonObject output = r.object(root, "output", "", {"name", "unit", "min", "max"});
  p.output.name = r.string(output, "name", "output");
  p.output.unit = r.string(output, "unit", "output");
  p.output.min = r.number(output, "min", "output");
  p.output.max = r.number(output, "max", "output");

  const QJsonObject scaling = r.object(root, "scaling", "", {"input", "output"});
  p.inputScaling = r.scaling(scaling, "input", "scaling");
  p.outputScaling = r.scaling(scaling, "output", "scaling");

  const QJsonObject bridge = r.object(root, "bridge", "", {"forward", "reverse", "stop"});
  p.bridge.forward = r.four(bridge, "forward", "bridge");
  p.bridge.reverse = r.four(bridge, "reverse", "bridge");
  p.bridge.stop = r.four(bridge, "stop", "bridge");

  if (isModbus) {
    const QJsonObject m =
        r.object(root, "modbus", "",
                 {"unit", "timeout_ms", "retries", "speed", "command", "valves", "watchdog_ms"});
    p.modbus.unit = r.whole(m, "unit", "modbus");
    p.modbus.timeoutMs = r.whole(m, "timeout_ms", "modbus");
    p.modbus.retries = r.whole(m, "retries", "modbus");
    p.modbus.speed = r.reg(m, "speed", "modbus");
    p.modbus.command = r.reg(m, "command", "modbus");
    p.modbus.valves = r.reg(m, "valves", "modbus");
    p.modbus.watchdogMs = r.whole(m, "watchdog_ms", "modbus");
  } else {
    const QJsonObject f = r.object(root, "firmata", "",
                                   {"baud", "speed_channel", "pcv_pin", "valve_pins", "pwm_max"});
    p.firmata.baud = r.whole(f, "baud", "firmata");
    p.firmata.speedChannel = r.whole(f, "speed_channel", "firmata");
    p.firmata.pcvPin = r.whole(f, "pcv_pin", "firmata");
    p.firmata.valvePins = r.four(f, "valve_pins", "firmata");
    p.firmata.pwmMax = r.whole(f, "pwm_max", "firmata");
  }
  if (r.error()) return *r.error();
  if (std::string e = p.validate(); !e.empty()) return Error{fileName + ": " + e};
  return p;
}

Result<RigProfile> readRigProfile(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    return Error{path.toStdString() + ": cannot be read: " + file.errorString().toStdString()};
  return rigProfileFromJson(file.readAll(), path.toStdString());
}

Status writeRigProfile(const QString& path, const RigProfile& profile) {
  return writeFileAtomically(path, rigProfileToJson(profile));
}

std::vector<std::string> builtinRigProfileNames() {
  return {"virtual-modbus", "virtual-firmata", "arduino-uno", "modbus-io"};
}

Result<RigProfile> builtinRigProfile(const std::string& name) {
  const std::vector<std::string> names = builtinRigProfileNames();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    std::string known;
    for (const std::string& n : names)
      known += (known.empty() ? "" : ", ") + n;
    return Error{"no built-in rig profile '" + name + "' (known: " + known + ")"};
  }
  // resources/rigs/NAME.json, compiled in by qt_add_resources (core/io/CMakeLists.txt).
  const QString path = QStringLiteral(":/rigs/%1.json").arg(QString::fromStdString(name));
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    return Error{path.toStdString() + ": the built-in rig profile is missing from the build"};
  return rigProfileFromJson(file.readAll(), path.toStdString());
}

}  // namespace airmotor
