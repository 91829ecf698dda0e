#include "io/schedule_json.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>

#include "io/json_text.h"

namespace airmotor {

namespace {

constexpr const char* kScheduleFormat = "airmotor-gain-schedule";

QJsonValue optionalNumber(double v) {
  return std::isnan(v) ? QJsonValue(QJsonValue::Undefined) : QJsonValue(v);
}

}  // namespace

Result<ScheduleFile> scheduleFromJson(const QByteArray& json, const std::string& fileName) {
  QJsonParseError parse{};
  const QJsonDocument doc = QJsonDocument::fromJson(json, &parse);
  if (parse.error != QJsonParseError::NoError)
    return Error{fileName + ":" + std::to_string(jsonErrorLine(json, parse.offset)) + ": " +
                 parse.errorString().toStdString()};
  if (!doc.isObject()) return Error{fileName + ": not a JSON object"};
  const QJsonObject root = doc.object();
  const auto bad = [&](const std::string& field, const std::string& what) {
    return Error{fileName + ": " + field + ": " + what};
  };
  if (root.value("format").toString() != QLatin1String(kScheduleFormat))
    return bad("format",
               std::string("must be \"") + kScheduleFormat + "\" (not a gain schedule file)");
  if (root.value("version").toInt() != 1)
    return bad("version", "must be 1 (this build reads version 1)");
  ScheduleFile f;
  const QString variable = root.value("variable").toString("setpoint");
  if (variable == "setpoint")
    f.schedule.variable = ScheduleVariable::Setpoint;
  else if (variable == "measurement")
    f.schedule.variable = ScheduleVariable::Measurement;
  else
    return bad("variable", "must be \"setpoint\" or \"measurement\"");
  const QString blend = root.value("blend").toString("switched");
  if (blend == "switched")
    f.schedule.blend = ScheduleBlend::Switched;
  else if (blend == "interpolated")
    f.schedule.blend = ScheduleBlend::Interpolated;
  else
    return bad("blend", "must be \"switched\" or \"interpolated\"");
  const QJsonValue h = root.value("hysteresis");
  if (!h.isUndefined() && !(h.isDouble() && h.toDouble() >= 0.0))
    return bad("hysteresis", "must be a number >= 0 (output units)");
  f.schedule.hysteresis = h.toDouble(0.0);
  f.plant = root.value("plant").toString().toStdString();
  f.inputUnit = root.value("input_unit").toString().toStdString();
  f.outputUnit = root.value("output_unit").toString().toStdString();
  const QJsonValue ts = root.value("ts");
  if (!ts.isUndefined() && !(ts.isDouble() && ts.toDouble() > 0.0))
    return bad("ts", "must be a positive sample time in s");
  f.ts = ts.toDouble(0.0);
  const QJsonValue list = root.value("points");
  if (!list.isArray() || list.toArray().isEmpty())
    return bad("points", "must be a list of at least one operating point");
  for (qsizetype i = 0; i < list.toArray().size(); ++i) {
    const std::string prefix = "points[" + std::to_string(i) + "].";
    const QJsonValue v = list.toArray()[i];
    if (!v.isObject()) return bad(prefix.substr(0, prefix.size() - 1), "must be an object");
    const QJsonObject o = v.toObject();
    ScheduledPoint p;
    for (const char* key : {"at", "kp", "ki"}) {
      if (!o.value(key).isDouble()) return bad(prefix + key, "must be a number");
    }
    p.at = o.value("at").toDouble();
    p.kp = o.value("kp").toDouble();
    p.ki = o.value("ki").toDouble();
    for (const auto& [key, target] : {std::pair<const char*, double*>{"u_min", &p.uMin},
                                      {"u_max", &p.uMax},
                                      {"up_to", &p.upTo}}) {
      const QJsonValue n = o.value(key);
      if (n.isUndefined() || n.isNull()) continue;
      if (!n.isDouble()) return bad(prefix + key, "must be a number (or left out)");
      *target = n.toDouble();
    }
    p.name = o.value("name").toString().toStdString();
    if (p.name.empty()) p.name = "point " + std::to_string(i + 1);
    f.schedule.points.push_back(p);
    f.tuning.push_back(o.value("tuning").toString().toStdString());
  }
  if (std::string e = f.schedule.validate(); !e.empty()) {
    // validate() names "points[i].field: what"; keep the file in front.
    return Error{fileName + ": " + e};
  }
  return f;
}

Result<ScheduleFile> readScheduleFile(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    return Error{path.toStdString() + ": cannot be read (" + file.errorString().toStdString() +
                 ")"};
  return scheduleFromJson(file.readAll(), path.toStdString());
}

QByteArray scheduleToJson(const ScheduleFile& f) {
  QJsonArray points;
  for (std::size_t i = 0; i < f.schedule.points.size(); ++i) {
    const ScheduledPoint& p = f.schedule.points[i];
    QJsonObject o{
        {"name", QString::fromStdString(p.name)}, {"at", p.at}, {"kp", p.kp}, {"ki", p.ki}};
    for (const auto& [key, value] :
         {std::pair<const char*, double>{"u_min", p.uMin}, {"u_max", p.uMax}, {"up_to", p.upTo}})
      if (!std::isnan(value)) o.insert(key, optionalNumber(value));
    if (i < f.tuning.size() && !f.tuning[i].empty())
      o.insert("tuning", QString::fromStdString(f.tuning[i]));
    points.append(o);
  }
  QJsonObject root{{"format", kScheduleFormat},
                   {"version", 1},
                   {"variable", scheduleVariableName(f.schedule.variable)},
                   {"blend", scheduleBlendName(f.schedule.blend)},
                   {"hysteresis", f.schedule.hysteresis},
                   {"points", points}};
  if (!f.plant.empty()) root.insert("plant", QString::fromStdString(f.plant));
  if (!f.inputUnit.empty()) root.insert("input_unit", QString::fromStdString(f.inputUnit));
  if (!f.outputUnit.empty()) root.insert("output_unit", QString::fromStdString(f.outputUnit));
  if (f.ts > 0.0) root.insert("ts", f.ts);
  return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

}  // namespace airmotor
