#include "io/sim_preset_json.h"
#include "io/atomic_file.h"

#include "io/json_text.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>
#include <set>

#include "common/numbers.h"
#include "plant/air_motor_fields.h"
#include "plant/plant.h"

namespace airmotor {
namespace {

constexpr const char* kPresetFormat = "airmotor-rig";
constexpr int kPresetVersion = 1;

}  // namespace

QByteArray simPresetToJson(const SimPreset& preset) {
  SimPreset copy = preset;
  QJsonObject parameters;
  for (const ParameterField& f : parameterFields(copy.motor)) {
    if (f.isInteger())
      parameters.insert(QString::fromStdString(f.key), static_cast<int>(f.get()));
    else
      parameters.insert(QString::fromStdString(f.key), f.get());
  }
  const QJsonObject root{
      {"format", kPresetFormat},
      {"version", kPresetVersion},
      {"kind", "simulator"},
      {"name", QString::fromStdString(preset.name)},
      {"description", QString::fromStdString(preset.description)},
      {"ts", preset.ts},
      {"excitation", QJsonObject{{"min", preset.uMin}, {"max", preset.uMax}}},
      {"speed_region", QJsonObject{{"from", preset.speedFrom}, {"to", preset.speedTo}}},
      {"parameters", parameters}};
  return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

Result<SimPreset> simPresetFromJson(const QByteArray& json, const std::string& fileName) {
  const auto fail = [&fileName](const std::string& what) { return Error{fileName + ": " + what}; };
  QJsonParseError parseError;
  const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
  if (parseError.error != QJsonParseError::NoError) {
    return Error{fileName + ":" + std::to_string(jsonErrorLine(json, parseError.offset)) + ": " +
                 parseError.errorString().toStdString()};
  }
  if (!doc.isObject()) return fail("expected a JSON object");
  const QJsonObject root = doc.object();
  if (root.value("format").toString() != QLatin1String(kPresetFormat))
    return fail("'format' must be \"airmotor-rig\"");
  if (root.value("version").toInt(-1) != kPresetVersion) return fail("'version' must be 1");
  if (root.value("kind").toString() != QLatin1String("simulator"))
    return fail("'kind' must be \"simulator\" (hardware rig profiles are read elsewhere)");

  SimPreset preset;
  const auto number = [&](const QJsonObject& o, const char* key, const std::string& path,
                          double& target) -> Status {
    if (!o.contains(key)) return fail("'" + path + "' is missing");
    if (!o.value(key).isDouble()) return fail("'" + path + "' must be a number");
    target = o.value(key).toDouble();
    return {};
  };
  preset.name = root.value("name").toString().toStdString();
  preset.description = root.value("description").toString().toStdString();
  if (preset.name.empty()) return fail("'name' must be a non-empty string");
  const QJsonObject excitation = root.value("excitation").toObject();
  const QJsonObject region = root.value("speed_region").toObject();
  for (Status st : {number(root, "ts", "ts", preset.ts),
                    number(excitation, "min", "excitation.min", preset.uMin),
                    number(excitation, "max", "excitation.max", preset.uMax),
                    number(region, "from", "speed_region.from", preset.speedFrom),
                    number(region, "to", "speed_region.to", preset.speedTo)}) {
    if (!st) return Error{st.message()};
  }
  // The air motor's own range (AirMotor::setTs), checked here to name the field.
  if (!(preset.ts >= kMinPlantTs && preset.ts <= 60.0))
    return fail("'ts' must be a sample time from " + messageNumber(kMinPlantTs) + " to 60 s, is " +
                messageNumber(preset.ts));

  const QJsonObject parameters = root.value("parameters").toObject();
  std::set<std::string> known;
  for (const ParameterField& f : parameterFields(preset.motor)) {
    known.insert(f.key);
    const QString key = QString::fromStdString(f.key);
    if (!parameters.contains(key)) continue;
    const QJsonValue v = parameters.value(key);
    if (!v.isDouble()) return fail("'parameters." + f.key + "' must be a number");
    if (f.isInteger() && v.toDouble() != std::floor(v.toDouble()))
      return fail("'parameters." + f.key + "' must be a whole number");
    f.set(v.toDouble());
  }
  for (auto it = parameters.begin(); it != parameters.end(); ++it) {
    if (!known.count(it.key().toStdString()))
      return fail("'parameters." + keyText(it.key()) +
                  "' is not a parameter of the "
                  "simulator (see docs/plant-model.md)");
  }
  if (Status st = preset.motor.validate(); !st) return fail("parameters: " + st.message());
  return preset;
}

Result<SimPreset> readSimPreset(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    return Error{path.toStdString() + ": cannot be read: " + file.errorString().toStdString()};
  return simPresetFromJson(file.readAll(), path.toStdString());
}

Status writeSimPreset(const QString& path, const SimPreset& preset) {
  return writeFileAtomically(path, simPresetToJson(preset));
}

}  // namespace airmotor
