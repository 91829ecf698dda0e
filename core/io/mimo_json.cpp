#include "io/mimo_json.h"
#include "io/atomic_file.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>
#include <memory>
#include <utility>

namespace airmotor {

bool isMimoModelJson(const QByteArray& json) {
  const QJsonDocument doc = QJsonDocument::fromJson(json);
  return doc.isObject() && doc.object().value("type").toString() == QLatin1String("mimo");
}

bool isMimoModelFile(const QString& path) {
  if (path.endsWith(QLatin1String(".fis"), Qt::CaseInsensitive)) return false;
  QFile file(path);
  return file.open(QIODevice::ReadOnly) && isMimoModelJson(file.readAll());
}

QByteArray mimoModelToJson(const MimoModel& model, const std::vector<TrainingSummary>& training,
                           const ModelData* data) {
  QJsonArray members;
  for (int i = 0; i < model.outputCount(); ++i) {
    const TrainingSummary* summary =
        static_cast<std::size_t>(i) < training.size() ? &training[std::size_t(i)] : nullptr;
    members.append(modelJsonObject(model.member(i), summary));
  }
  QJsonObject root{{"format", "airmotor-model"},
                   {"version", 1},
                   {"type", "mimo"},
                   {"inputs", model.inputCount()},
                   {"members", members}};
  if (data) root.insert("data", modelDataJson(*data));  // the whole model's
  return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

std::vector<TrainingSummary> mimoTrainingFromJson(const QByteArray& json) {
  std::vector<TrainingSummary> training;
  if (!isMimoModelJson(json)) return training;
  for (const QJsonValue& member : QJsonDocument::fromJson(json).object().value("members").toArray())
    training.push_back(trainingSummaryFromJson(member.toObject().value("training").toObject()));
  return training;
}

Result<MimoModel> mimoModelFromJson(const QByteArray& json, const std::string& fileName) {
  Result<QJsonObject> parsed = parseModelJsonText(json, fileName);
  if (!parsed) return parsed.error();
  const QJsonObject& root = *parsed;
  const auto fail = [&fileName](const std::string& field, const std::string& what) {
    return Error{fileName + ": '" + field + "' " + what};
  };
  if (root.value("format").toString() != QLatin1String("airmotor-model"))
    return fail("format", "must be \"airmotor-model\"");
  if (root.value("version").toInt(-1) != 1) return fail("version", "must be 1");
  if (root.value("type").toString() != QLatin1String("mimo"))
    return fail("type", "must be \"mimo\"");
  const QJsonValue inputs = root.value("inputs");
  if (!inputs.isDouble() || inputs.toDouble() != std::floor(inputs.toDouble()) ||
      inputs.toDouble() < 1 || inputs.toDouble() > NarxStructure::kMaxInputs)
    return fail("inputs",
                "must be a whole number from 1 to " + std::to_string(NarxStructure::kMaxInputs));
  const QJsonValue list = root.value("members");
  if (!list.isArray() || list.toArray().size() < 2)
    return fail("members", "must be a list of a model per output, at least two");
  std::vector<std::unique_ptr<Model>> members;
  const QJsonArray array = list.toArray();
  for (qsizetype i = 0; i < array.size(); ++i) {
    const std::string field = "members[" + std::to_string(i) + "]";
    if (!array[i].isObject()) return fail(field, "must be a model object");
    Result<std::unique_ptr<Model>> m =
        modelFromJsonObject(array[i].toObject(), fileName + ", " + field);
    if (!m) return m.error();
    members.push_back(std::move(m).value());
  }
  Result<MimoModel> model = MimoModel::create(std::move(members), inputs.toInt());
  if (!model) return Error{fileName + ": " + model.message()};
  return model;
}

Result<MimoModel> readMimoModelJson(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    return Error{path.toStdString() + ": cannot be read: " + file.errorString().toStdString()};
  return mimoModelFromJson(file.readAll(), path.toStdString());
}

Status writeMimoModelJson(const QString& path, const MimoModel& model,
                          const std::vector<TrainingSummary>& training, const ModelData* data) {
  return writeFileAtomically(path, mimoModelToJson(model, training, data));
}

}  // namespace airmotor
