#pragma once

#include <QByteArray>
#include <QJsonObject>
#include <QString>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/result.h"
#include "model/model.h"
#include "plant/actuator.h"
#include "plant/model_plant.h"
#include "signal/coverage.h"
#include "train/training.h"

namespace airmotor {

// Model files (DESIGN.md section 5; docs/formats.md):
//   {"format": "airmotor-model", "version": 1, "type": "narx-mlp" | "elman" | "arx" | "anfis",
//    "structure": {"ny", "nu", "nk", "inputs"}, "network": {...type-specific...},
//    "normalisation": {"inputs": [{"x_min", "x_max", "y_min", "y_max"}], "outputs": [...]},
//    "parameters": [...], "training": {"stop_reason", "epochs", "seconds", ...}}
// Numbers are written shortest-round-trip, so a reloaded model predicts bit for bit the same.

/// Where a model's data came from, kept under "data" in the model JSON so that the model can be
/// run as a plant later (`airmotor control --plant MODEL.json`): the sample time it was
/// identified at, the plant spec of the record ("sim:low"; empty when unknown) and the units.
struct ModelData {
  double ts = 0.0;  ///< s; 0 = unknown
  std::string plant;
  std::string inputUnit;
  std::string outputUnit;
  /// Where the training record's inputs and output lay (issue 19); empty when not recorded.
  TrainingCoverage coverage;
  /// The actuator of the plant the record came from (issue 19), in the input's unit: a model run
  /// as a plant takes its range and rest value, so that a limit means the same counts on the
  /// model as on that plant. nullopt when the record did not carry one.
  std::optional<Actuator> actuator;
  /// The record's column names and units (issue 22: validate, control and export default to
  /// them and warn when the data differ); empty when not recorded (older model files).
  std::vector<std::string> inputColumns;
  std::vector<std::string> inputUnits;
  std::vector<std::string> outputColumns;
  std::vector<std::string> outputUnits;
  /// How the estimation part was cut from its file: the share `--split` took (NaN when a
  /// separate test file was given, or unknown), and the held-out share of it (0 = none).
  double split = std::numeric_limits<double>::quiet_NaN();
  double holdout = 0.0;
  /// One piece of the estimation part the model was trained on (issue 22).
  struct RecordPiece {
    std::string name;       ///< the record's name: its file on the command line
    long long first = 0;    ///< its first sample in that record
    long long samples = 0;  ///< its samples
  };
  /// When the data were several records: the pieces of them the estimation part took, in order
  /// (`data.records` in the file; a split cuts the records laid end to end, so `split` is a share
  /// of all their samples). Empty for a single record, as in older files.
  std::vector<RecordPiece> records;
};
/// The data block of a record: its ts (0 when outside the 1e-6 .. 1e6 s a model file keeps),
/// metadata "plant", the units of u and y, its coverage and the actuator its metadata records
/// (plant/actuator.h; none when absent or malformed).
ModelData modelDataOf(const TimeSeries& record);
/// The same of several records (issue 22): the first record's sample time, plant, units and
/// columns, the coverage of all their samples, and `records` listing them when there are more
/// than one, or with `listRecords` always (an estimation part that is one piece of several
/// records: the command line's several files, a data set group). On one record and without
/// `listRecords` exactly modelDataOf(record).
ModelData modelDataOf(const RecordSet& records, bool listRecords = false);

/// How `record` differs from the data a model was trained on (issue 22): one sentence each for
/// a sample time that differs by more than 0.1 %, input or output columns of other names (in
/// order) and units that differ where both are known; `what` names the record in them ("val.csv").
/// Empty when nothing differs or the model's file does not say (older files).
std::vector<std::string> dataMismatches(const ModelData& model, const TimeSeries& record,
                                        const std::string& what);

/// A model plant's options from what a model's data recorded: its ts, the units, and the
/// actuator of the plant the data came from when known (issue 19: a limit then means the same
/// counts as on that plant; without one ModelPlant takes the training input range).
ModelPlantOptions modelPlantOptionsOf(const ModelData& data);

/// The model as JSON; `training` (may be null) is summarised under "training", `data` (may be
/// null) under "data".
QByteArray modelToJson(const Model& model, const TrainingSummary* training = nullptr,
                       const ModelData* data = nullptr);
/// The same as a JSON object (a model of several outputs holds one per output, io/mimo_json.h).
QJsonObject modelJsonObject(const Model& model, const TrainingSummary* training = nullptr,
                            const ModelData* data = nullptr);
/// The "data" block modelToJson writes.
QJsonObject modelDataJson(const ModelData& data);
/// The "training" block modelToJson writes, read back (no history: the file has none); an absent
/// or unknown field keeps TrainingSummary's default.
TrainingSummary trainingSummaryFromJson(const QJsonObject& training);
/// Parses a model; errors name `fileName` and the field (or the line for JSON syntax).
Result<std::unique_ptr<Model>> modelFromJson(const QByteArray& json, const std::string& fileName);
/// The JSON text of a model file as its root object; a syntax error names `fileName` and line.
Result<QJsonObject> parseModelJsonText(const QByteArray& json, const std::string& fileName);
/// modelFromJson on the parsed root object; errors name `fileName` and the field.
Result<std::unique_ptr<Model>> modelFromJsonObject(const QJsonObject& root,
                                                   const std::string& fileName);

Result<std::unique_ptr<Model>> readModelJson(const QString& path);
/// A model file of either kind: a .fis file (ANFIS, io/fis.h) by its suffix, else model JSON.
Result<std::unique_ptr<Model>> readModelFile(const QString& path);
/// Writes atomically (temporary file, then rename).
Status writeModelJson(const QString& path, const Model& model, const TrainingSummary& training = {},
                      const ModelData* data = nullptr);
/// The "data" block of a model file (all empty/0 for a .fis file or a JSON without one).
/// Fails naming the file and field when the block is malformed (an actuator whose values are
/// not finite numbers, with min >= max or rest outside [min, max]: 'data.actuator.rest' ...).
Result<ModelData> readModelData(const QString& path);
/// The same from model JSON text; errors name `fileName`.
Result<ModelData> modelDataFromJson(const QByteArray& json, const std::string& fileName);

}  // namespace airmotor
