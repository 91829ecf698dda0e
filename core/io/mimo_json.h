#pragma once
// Model files of several outputs (issue 22, item 3; docs/formats.md): {"format":
// "airmotor-model", "version": 1, "type": "mimo", "inputs": m, "members": [one model file's
// object per output, each with its own "training"], "data": the whole model's data block}.

#include <QByteArray>
#include <QString>
#include <string>
#include <vector>

#include "common/result.h"
#include "io/model_json.h"
#include "model/mimo.h"
#include "train/training.h"

namespace airmotor {

/// Whether model JSON text is a model of several outputs ("type": "mimo"); false for anything
/// else, malformed text included (modelFromJson then says what is wrong).
bool isMimoModelJson(const QByteArray& json);
/// Whether the file at `path` is one (false when it cannot be read: the reader says so).
bool isMimoModelFile(const QString& path);

/// The model as JSON; `training` (empty, or one per output) summarises each member's fit.
QByteArray mimoModelToJson(const MimoModel& model, const std::vector<TrainingSummary>& training,
                           const ModelData* data = nullptr);
/// Each member's "training" block (trainingSummaryFromJson), one per member; empty for text that
/// is not a model of several outputs.
std::vector<TrainingSummary> mimoTrainingFromJson(const QByteArray& json);
/// Parses one; errors name `fileName` and the field ('members[1].parameters' ...).
Result<MimoModel> mimoModelFromJson(const QByteArray& json, const std::string& fileName);
Result<MimoModel> readMimoModelJson(const QString& path);
/// Writes atomically (temporary file, then rename).
Status writeMimoModelJson(const QString& path, const MimoModel& model,
                          const std::vector<TrainingSummary>& training,
                          const ModelData* data = nullptr);

}  // namespace airmotor
