// The Control dock's plants: the simulator presets, identified models run as plants, plants a
// caller adds and the rig, each one item of the dock's plant box, with what it was found to be.
#pragma once

#include <QCoreApplication>
#include <QString>
#include <cstdint>
#include <memory>
#include <vector>

#include "common/result.h"
#include "docks/control_tuning_panel.h"
#include "io/model_json.h"
#include "plant/plant.h"
#include "signal/coverage.h"

class QComboBox;

namespace airmotor {

class HardwarePanel;
class Model;

/// One plant on offer: how it is opened and what opening it once showed.
struct ControlPlantEntry {
  QString label;
  QString key;  // the spec ("sim:low") or the model's name
  bool simulator = false;
  bool hardware = false;
  bool model = false;                   // an identified model (addModel)
  std::shared_ptr<const Model> source;  // the model (addModel), and its training record's
  ModelData data;                       // ts, units, coverage (may be empty) and actuator
  ControlTuningPanel::PlantFactory open;
  SignalInfo input, output;
  double rest = 0.0;
  double ts = 0.0;
  QString description;
  double suggestedSetpoint = 0.0;  // NaN: keep the user's
};

/// The plants on offer, one item each of a plant box, in the same order, the item's data being
/// the plant's key. Its texts keep the Control dock's translation context.
class ControlPlantCatalogue {
  Q_DECLARE_TR_FUNCTIONS(airmotor::ControlDock)

 public:
  /// `box` (not owned) must outlive the catalogue and hold no other items.
  explicit ControlPlantCatalogue(QComboBox* box);

  /// The simulator presets, each suggesting the middle of its speed region as the setpoint.
  static std::vector<ControlPlantEntry> simulatorEntries();
  /// An identified model run as a plant ("Model: NAME"), with what `data` records of its
  /// training record (ControlDock::addModel); null `model`s are the caller's to refuse.
  static ControlPlantEntry modelEntry(const QString& name, std::shared_ptr<const Model> model,
                                      const ModelData& data);
  /// The Hardware... choice, as `panel` (not owned) is set up: its plant is made on the GUI
  /// thread and connects on the loop's.
  static ControlPlantEntry hardwareEntry(HardwarePanel* panel);
  /// Any plant `open` makes, under `name` (ControlDock::addPlant).
  static ControlPlantEntry factoryEntry(const QString& name, ControlTuningPanel::PlantFactory open,
                                        bool simulator);
  /// The key of the Hardware... choice.
  static QString hardwareKey();
  /// A plant's sample time, ranges, rest value and description, in one line.
  static QString infoText(const ControlPlantEntry& entry);

  /// What offer() did.
  enum class Offered { Added, Replaced, ReplacedCurrent };
  /// Opens `entry`'s plant once (reset with `seed`) for its signals, rest value and sample time,
  /// and adds it, or puts it in the place of the one of the same key. The box signals no change
  /// when the chosen plant is replaced (ReplacedCurrent): its owner takes it again. The error,
  /// naming the plant, when it cannot be opened.
  Result<Offered> offer(ControlPlantEntry entry, std::uint64_t seed);

  const std::vector<ControlPlantEntry>& entries() const { return entries_; }
  int count() const { return int(entries_.size()); }
  /// The chosen plant; null when there is none.
  const ControlPlantEntry* current() const;
  /// The model plant `name`; null when there is none such.
  const ControlPlantEntry* findModel(const QString& name) const;
  /// Chooses a plant by its key or label; false when there is none such.
  bool select(const QString& keyOrLabel);
  /// Where the model plant `name`'s training record lay; false when there is no such model.
  bool setModelCoverage(const QString& name, const TrainingCoverage& coverage);
  /// Withdraws the model plant `name`; false when there is none such. The box signals a change
  /// only when it was the chosen plant (the next one is chosen).
  bool removeModel(const QString& name);
  /// Withdraws every model plant; the plant chosen before is chosen again, or else the first.
  void removeModels();

 private:
  QComboBox* box_;
  std::vector<ControlPlantEntry> entries_;
};

}  // namespace airmotor
