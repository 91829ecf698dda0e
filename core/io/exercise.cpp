#include "io/exercise.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>
#include <set>

#include "common/random.h"
#include "io/json_text.h"
#include "plant/air_motor_fields.h"

namespace airmotor {
namespace {

constexpr const char* kExerciseFormat = "airmotor-exercise";

// Reads the fields of one JSON object, remembering the first problem: "FILE: FIELD: what".
class Fields {
 public:
  Fields(const QJsonObject& object, std::string file, std::string prefix)
      : object_(object), file_(std::move(file)), prefix_(std::move(prefix)) {}

  bool has(const char* key) const { return object_.contains(QLatin1String(key)); }
  std::string field(const char* key) const { return prefix_ + key; }

  std::string text(const char* key, bool required = true) {
    const QJsonValue v = object_.value(QLatin1String(key));
    if (v.isUndefined() && !required) return {};
    if (!v.isString() || (required && v.toString().isEmpty()))
      fail(key, "must be a non-empty string");
    return v.toString().toStdString();
  }
  double number(const char* key, double fallback = std::nan("")) {
    const QJsonValue v = object_.value(QLatin1String(key));
    if (v.isUndefined() && std::isfinite(fallback)) return fallback;
    if (!v.isDouble() || !std::isfinite(v.toDouble())) fail(key, "must be a number");
    return v.toDouble();
  }
  double positive(const char* key, double fallback = std::nan("")) {
    const double v = number(key, fallback);
    if (!(v > 0.0)) fail(key, "must be a positive number");
    return v;
  }
  /// [LOW, HIGH] with LOW <= HIGH.
  std::pair<double, double> range(const QJsonValue& v, const std::string& key) {
    const QJsonArray a = v.toArray();
    if (!v.isArray() || a.size() != 2 || !a[0].isDouble() || !a[1].isDouble() ||
        a[0].toDouble() > a[1].toDouble())
      failField(prefix_ + key, "must be [LOW, HIGH], two numbers with LOW <= HIGH");
    return {a[0].toDouble(), a[1].toDouble()};
  }
  void fail(const char* key, const std::string& what) { failField(prefix_ + key, what); }
  void failField(const std::string& field, const std::string& what) {
    if (error_.empty()) error_ = file_ + ": " + field + ": " + what;
  }
  const std::string& error() const { return error_; }
  const QJsonObject& object() const { return object_; }

 private:
  QJsonObject object_;
  std::string file_, prefix_, error_;
};

ExerciseTask::Kind taskKind(const std::string& name, bool& ok) {
  ok = true;
  for (auto kind :
       {ExerciseTask::Kind::Record, ExerciseTask::Kind::Identify, ExerciseTask::Kind::Validate,
        ExerciseTask::Kind::Control, ExerciseTask::Kind::Answer, ExerciseTask::Kind::Compare})
    if (name == exerciseTaskKindName(kind)) return kind;
  ok = false;
  return ExerciseTask::Kind::Record;
}

SignalKind signalOf(Fields& f, const char* key) {
  const std::string name = f.text(key);
  const std::optional<SignalKind> kind = parseSignalKind(name);
  if (!kind && !name.empty())
    f.fail(key,
           "must be prbs, aprbs, step, multisine or mlprbs, not '" + printableText(name, 40) + "'");
  return kind.value_or(SignalKind::Prbs);
}

}  // namespace

std::string_view exerciseTaskKindName(ExerciseTask::Kind kind) {
  switch (kind) {
    case ExerciseTask::Kind::Record:
      return "record";
    case ExerciseTask::Kind::Identify:
      return "identify";
    case ExerciseTask::Kind::Validate:
      return "validate";
    case ExerciseTask::Kind::Control:
      return "control";
    case ExerciseTask::Kind::Answer:
      return "answer";
    case ExerciseTask::Kind::Compare:
      return "compare";
  }
  return "record";
}

double Exercise::totalPoints() const {
  double total = 0.0;
  for (const ExerciseTask& t : tasks)
    total += t.points;
  return total;
}

Result<Exercise> exerciseFromJson(const QByteArray& json, const std::string& fileName,
                                  bool withSecret) {
  QJsonParseError parse{};
  const QJsonDocument doc = QJsonDocument::fromJson(json, &parse);
  if (parse.error != QJsonParseError::NoError)
    return Error{fileName + ":" + std::to_string(jsonErrorLine(json, parse.offset)) + ": " +
                 parse.errorString().toStdString()};
  if (!doc.isObject()) return Error{fileName + ": not a JSON object"};
  Fields root(doc.object(), fileName, "");
  if (root.object().value("format").toString() != QLatin1String(kExerciseFormat))
    return Error{fileName + ": format: must be \"" + kExerciseFormat + "\" (not an exercise file)"};
  if (root.object().value("version").toInt() != 1)
    return Error{fileName + ": version: must be 1 (this build reads version 1)"};
  Exercise e;
  e.title = root.text("title");
  e.text = root.text("text");
  e.teacherNote = root.text("teacher_note", false);
  e.secret = root.text("secret", withSecret);
  e.ts = root.positive("ts");
  const auto limit = root.range(root.object().value("limit"), "limit");
  e.limitMin = limit.first;
  e.limitMax = limit.second;
  if (!root.error().empty()) return Error{root.error()};

  Fields plant(root.object().value("plant").toObject(), fileName, "plant.");
  if (!root.object().value("plant").isObject())
    return Error{fileName + ": plant: must be an object"};
  e.preset = plant.text("preset");
  if (!e.preset.empty() && !simPreset(e.preset))
    plant.fail("preset", "must be low, medium or high, not '" + printableText(e.preset, 40) + "'");
  SimPreset probe = simPreset("low").value();
  std::set<std::string> keys;
  for (const ParameterField& f : parameterFields(probe.motor))
    keys.insert(f.key);
  const QJsonObject vary = plant.object().value("vary").toObject();
  for (auto it = vary.begin(); it != vary.end(); ++it) {
    const std::string key = it.key().toStdString();
    if (!keys.count(key)) {
      plant.failField("plant.vary." + keyText(it.key()),
                      "no such simulator parameter (docs/plant-model.md lists them)");
      continue;
    }
    e.vary[key] = plant.range(it.value(), "vary." + key);
  }
  if (!plant.error().empty()) return Error{plant.error()};

  Fields test(root.object().value("test").toObject(), fileName, "test.");
  if (!root.object().value("test").isObject()) return Error{fileName + ": test: must be an object"};
  e.test.kind = signalOf(test, "signal");
  e.test.min = test.number("min");
  e.test.max = test.number("max");
  e.test.ts = e.ts;
  e.test.clockPeriod = int(test.positive("clock", 1.0));
  e.testSeconds = test.positive("seconds");
  if (e.test.min >= e.test.max) test.fail("max", "must be above test.min");
  if (!test.error().empty()) return Error{test.error()};

  const QJsonValue list = root.object().value("tasks");
  if (!list.isArray() || list.toArray().isEmpty())
    return Error{fileName + ": tasks: must be a list of at least one task"};
  std::set<std::string> ids;
  for (qsizetype i = 0; i < list.toArray().size(); ++i) {
    const std::string prefix = "tasks[" + std::to_string(i) + "].";
    const QJsonValue v = list.toArray()[i];
    if (!v.isObject())
      return Error{fileName + ": tasks[" + std::to_string(i) + "]: must be an object"};
    Fields f(v.toObject(), fileName, prefix);
    ExerciseTask t;
    t.id = f.text("id");
    if (!t.id.empty() && !ids.insert(t.id).second) f.fail("id", "repeats another task's id");
    t.title = f.text("title");
    t.points = f.positive("points");
    bool known = false;
    const std::string kind = f.text("kind");
    t.kind = taskKind(kind, known);
    if (!known && !kind.empty())
      f.fail("kind", "must be record, identify, validate, control, answer or compare, not '" +
                         printableText(kind, 40) + "'");
    switch (t.kind) {
      case ExerciseTask::Kind::Record:
        t.minSeconds = f.positive("min_seconds");
        t.signal = signalOf(f, "signal");
        t.uMin = f.number("min");
        t.uMax = f.number("max");
        if (t.uMin >= t.uMax) f.fail("max", "must be above min");
        break;
      case ExerciseTask::Kind::Identify:
        t.minFitPercent = f.number("min_fit_percent");
        t.model = f.text("model", false);
        if (f.has("ny")) t.ny = int(f.number("ny"));
        if (f.has("nu")) t.nu = int(f.number("nu"));
        break;
      case ExerciseTask::Kind::Compare: {
        t.setpoint = f.number("setpoint");
        t.minFitPercent = f.number("min_fit_percent");
        const auto range = f.has("limit") ? f.range(f.object().value("limit"), "limit")
                                          : std::pair{e.limitMin, e.limitMax};
        t.compareMin = range.first;
        t.compareMax = range.second;
        break;
      }
      case ExerciseTask::Kind::Answer:
        t.quantity = f.text("quantity");
        if (!t.quantity.empty() && t.quantity != "breakaway" && t.quantity != "steady_speed")
          f.fail("quantity",
                 "must be breakaway or steady_speed, not '" + printableText(t.quantity, 40) + "'");
        t.at = f.number("at");
        if (t.at == 0.0) f.fail("at", "must be a command other than 0 (its sign is the direction)");
        t.step = f.positive("step", 10.0);
        t.threshold = f.positive("threshold", 5.0);
        t.tolerancePercent = f.positive("tolerance_percent", 10.0);
        break;
      case ExerciseTask::Kind::Validate:
        t.minPassed = int(f.number("min_passed", 5.0));
        if (t.minPassed < 1 || t.minPassed > 5 || f.number("min_passed", 5.0) != t.minPassed)
          f.fail("min_passed", "must be a whole number from 1 to 5");
        break;
      case ExerciseTask::Kind::Control:
        t.setpoint = f.number("setpoint");
        t.maxOvershootPercent = f.number("max_overshoot_percent");
        t.maxSettlingSeconds = f.positive("max_settling_seconds");
        t.maxSaturatedSeconds = f.number("max_saturated_seconds");
        t.settlingBandPercent = f.positive("settling_band_percent", 2.0);
        if (t.maxOvershootPercent < 0) f.fail("max_overshoot_percent", "must be >= 0");
        if (t.maxSaturatedSeconds < 0) f.fail("max_saturated_seconds", "must be >= 0");
        break;
    }
    if (!f.error().empty()) return Error{f.error()};
    e.tasks.push_back(std::move(t));
  }
  // The derivation must work for any ID: the ranges' corners are checked by the simulator.
  for (const bool high : {false, true}) {
    SimPreset corner = simPreset(e.preset).value();
    for (ParameterField& f : parameterFields(corner.motor))
      if (auto it = e.vary.find(f.key); it != e.vary.end())
        f.set(high ? it->second.second : it->second.first);
    if (Status s = corner.motor.validate(); !s)
      return Error{fileName + ": plant.vary: the " + (high ? "upper" : "lower") +
                   " ends of the ranges make a plant the simulator refuses: " + s.message()};
  }
  return e;
}

Result<Exercise> readExercise(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    return Error{path.toStdString() + ": cannot be read: " + file.errorString().toStdString()};
  return exerciseFromJson(file.readAll(), path.toStdString());
}

QByteArray exerciseToStudentJson(const Exercise& e) {
  QJsonObject vary;
  for (const auto& [key, range] : e.vary)
    vary.insert(QString::fromStdString(key), QJsonArray{range.first, range.second});
  QJsonArray tasks;
  for (const ExerciseTask& t : e.tasks) {
    QJsonObject o{{"id", QString::fromStdString(t.id)},
                  {"kind", QString::fromUtf8(exerciseTaskKindName(t.kind).data())},
                  {"title", QString::fromStdString(t.title)},
                  {"points", t.points}};
    switch (t.kind) {
      case ExerciseTask::Kind::Record:
        o.insert("min_seconds", t.minSeconds);
        o.insert("signal", QString::fromUtf8(signalKindName(t.signal).data()));
        o.insert("min", t.uMin);
        o.insert("max", t.uMax);
        break;
      case ExerciseTask::Kind::Identify:
        o.insert("min_fit_percent", t.minFitPercent);
        if (!t.model.empty()) o.insert("model", QString::fromStdString(t.model));
        if (t.ny >= 0) o.insert("ny", t.ny);
        if (t.nu >= 0) o.insert("nu", t.nu);
        break;
      case ExerciseTask::Kind::Compare:
        o.insert("setpoint", t.setpoint);
        o.insert("min_fit_percent", t.minFitPercent);
        o.insert("limit", QJsonArray{t.compareMin, t.compareMax});
        break;
      case ExerciseTask::Kind::Answer:
        o.insert("quantity", QString::fromStdString(t.quantity));
        o.insert("at", t.at);
        o.insert("step", t.step);
        o.insert("threshold", t.threshold);
        o.insert("tolerance_percent", t.tolerancePercent);
        break;
      case ExerciseTask::Kind::Validate:
        o.insert("min_passed", t.minPassed);
        break;
      case ExerciseTask::Kind::Control:
        o.insert("setpoint", t.setpoint);
        o.insert("max_overshoot_percent", t.maxOvershootPercent);
        o.insert("max_settling_seconds", t.maxSettlingSeconds);
        o.insert("max_saturated_seconds", t.maxSaturatedSeconds);
        o.insert("settling_band_percent", t.settlingBandPercent);
        break;
    }
    tasks.append(o);
  }
  const QJsonObject root{
      {"format", kExerciseFormat},
      {"version", 1},
      {"title", QString::fromStdString(e.title)},
      {"text", QString::fromStdString(e.text)},
      {"plant", QJsonObject{{"preset", QString::fromStdString(e.preset)}, {"vary", vary}}},
      {"ts", e.ts},
      {"limit", QJsonArray{e.limitMin, e.limitMax}},
      {"test", QJsonObject{{"signal", QString::fromUtf8(signalKindName(e.test.kind).data())},
                           {"min", e.test.min},
                           {"max", e.test.max},
                           {"clock", e.test.clockPeriod},
                           {"seconds", e.testSeconds}}},
      {"tasks", tasks}};
  return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

std::uint64_t studentSeed(const Exercise& exercise, const std::string& studentId,
                          std::string_view purpose) {
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a 64
  const auto mix = [&h](std::string_view s) {
    for (unsigned char c : s) {
      h ^= c;
      h *= 0x100000001b3ULL;
    }
    h ^= 0xff;  // a separator no UTF-8 text holds
    h *= 0x100000001b3ULL;
  };
  mix(exercise.secret);
  mix(studentId);
  mix(purpose);
  h ^= h >> 30;  // SplitMix64's finaliser
  h *= 0xbf58476d1ce4e5b9ULL;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebULL;
  h ^= h >> 31;
  return h;
}

std::uint64_t studentTestSeed(const Exercise& exercise, const std::string& studentId) {
  return studentSeed(exercise, studentId, "test") >> 11;
}

Result<SimPreset> studentPlant(const Exercise& exercise, const std::string& studentId) {
  std::optional<SimPreset> preset = simPreset(exercise.preset);
  if (!preset) return Error{"no simulator preset '" + exercise.preset + "'"};
  Random random(studentSeed(exercise, studentId, "plant"));
  for (const auto& [key, range] : exercise.vary) {  // in key order, one draw each
    const double v = random.uniform(range.first, range.second);
    for (ParameterField& f : parameterFields(preset->motor))
      if (f.key == key) f.set(v);
  }
  if (Status s = preset->motor.validate(); !s) return Error{s.message()};
  preset->name = "exercise-" + studentId;
  preset->ts = exercise.ts;
  return *preset;
}

}  // namespace airmotor
