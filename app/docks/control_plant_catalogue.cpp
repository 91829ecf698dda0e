// The Control dock's plants: how each is made and opened, and the plant box that lists them.
#include "docks/control_plant_catalogue.h"

#include <QComboBox>
#include <QSignalBlocker>
#include <cmath>
#include <limits>

#include "docks/display_names.h"
#include "docks/hardware_panel.h"
#include "io/plant_spec.h"
#include "model/model.h"
#include "plant/model_plant.h"
#include "plot/value_text.h"

namespace airmotor {

ControlPlantCatalogue::ControlPlantCatalogue(QComboBox* box) : box_(box) {}

std::vector<ControlPlantEntry> ControlPlantCatalogue::simulatorEntries() {
  std::vector<ControlPlantEntry> entries;
  for (const PlantPreset& p : simulatorPresets()) {
    ControlPlantEntry e;
    e.label = QString::fromStdString(p.label);
    e.key = QString::fromStdString(p.spec);
    e.simulator = true;
    e.open = [spec = p.spec](std::uint64_t seed) { return openPlant(spec, seed); };
    e.description = presetDescriptionText(p.description);
    // The middle of the preset's speed region, to the nearest 10.
    e.suggestedSetpoint = 10.0 * std::round((p.speedFrom + p.speedTo) / 20.0);
    entries.push_back(std::move(e));
  }
  return entries;
}

ControlPlantEntry ControlPlantCatalogue::modelEntry(const QString& name,
                                                    std::shared_ptr<const Model> model,
                                                    const ModelData& data) {
  ModelPlantOptions options = modelPlantOptionsOf(data);
  options.name = "model " + name.toStdString();
  ControlPlantEntry e;
  e.label = tr("Model: %1").arg(name);
  e.key = name;
  e.open = [model, options](std::uint64_t seed) -> Result<std::unique_ptr<Plant>> {
    Result<ModelPlant> p = ModelPlant::create(model->clone(), options);
    if (!p) return p.error();
    auto plant = std::make_unique<ModelPlant>(std::move(p).value());
    plant->reset(seed);
    return std::unique_ptr<Plant>(std::move(plant));
  };
  e.description =
      (data.actuator ? tr("Identified %1 model at Ts %2 s, with the actuator range and rest value "
                          "of the plant its data came from.")
                     : tr("Identified %1 model at Ts %2 s; its data records no actuator, so its "
                          "actuator range is the input range it was trained on."))
          .arg(QString::fromStdString(model->type()))
          .arg(data.ts);
  e.suggestedSetpoint = std::numeric_limits<double>::quiet_NaN();
  e.model = true;
  e.source = model;
  e.data = data;
  return e;
}

ControlPlantEntry ControlPlantCatalogue::hardwareEntry(HardwarePanel* panel) {
  ControlPlantEntry e;
  e.label = tr("Hardware…");
  e.key = hardwareKey();
  e.hardware = true;
  e.open = [panel](std::uint64_t) { return panel->makePlant(); };
  Result<RigProfile> profile = panel->profile();
  if (!profile) profile = builtinRigProfile("virtual-modbus");
  e.description = QString::fromStdString(profile->name);
  e.suggestedSetpoint = std::numeric_limits<double>::quiet_NaN();
  return e;
}

ControlPlantEntry ControlPlantCatalogue::factoryEntry(const QString& name,
                                                      ControlTuningPanel::PlantFactory open,
                                                      bool simulator) {
  ControlPlantEntry e;
  e.label = name;
  e.key = name;
  e.simulator = simulator;
  e.open = std::move(open);
  e.suggestedSetpoint = std::numeric_limits<double>::quiet_NaN();
  return e;
}

QString ControlPlantCatalogue::hardwareKey() {
  return QStringLiteral("hardware:");
}

QString ControlPlantCatalogue::infoText(const ControlPlantEntry& e) {
  return tr("Ts %1 s; u in %2 .. %3 %4 (at rest %5); y in %6 .. %7 %8. %9")
      .arg(e.ts)
      .arg(shortNumber(e.input.min), shortNumber(e.input.max), unitText(e.input),
           shortNumber(e.rest))
      .arg(shortNumber(e.output.min), shortNumber(e.output.max), unitText(e.output), e.description);
}

Result<ControlPlantCatalogue::Offered> ControlPlantCatalogue::offer(ControlPlantEntry entry,
                                                                    std::uint64_t seed) {
  Result<std::unique_ptr<Plant>> plant = entry.open(seed);
  if (!plant)
    return Error{
        tr("%1: %2").arg(entry.label, QString::fromStdString(plant.message())).toStdString()};
  entry.input = (*plant)->input();
  entry.output = (*plant)->output();
  entry.rest = (*plant)->safeInput();
  entry.ts = (*plant)->ts();
  if (const auto* model = dynamic_cast<const ModelPlant*>(plant->get()))
    entry.description += QLatin1Char(' ') + tr("Its input is clipped to the range it was trained "
                                               "on, %1 .. %2, before it enters the model.")
                                                .arg(shortNumber(model->modelInputMin()),
                                                     shortNumber(model->modelInputMax()));
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (entries_[i].key != entry.key) continue;
    entries_[i] = std::move(entry);
    box_->setItemText(int(i), entries_[i].label);
    return int(i) == box_->currentIndex() ? Offered::ReplacedCurrent : Offered::Replaced;
  }
  entries_.push_back(std::move(entry));
  box_->addItem(entries_.back().label, entries_.back().key);
  return Offered::Added;
}

const ControlPlantEntry* ControlPlantCatalogue::current() const {
  const int i = box_->currentIndex();
  return i >= 0 && i < int(entries_.size()) ? &entries_[std::size_t(i)] : nullptr;
}

const ControlPlantEntry* ControlPlantCatalogue::findModel(const QString& name) const {
  for (const ControlPlantEntry& e : entries_)
    if (e.model && e.key == name) return &e;
  return nullptr;
}

bool ControlPlantCatalogue::select(const QString& keyOrLabel) {
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (entries_[i].key == keyOrLabel || entries_[i].label == keyOrLabel) {
      box_->setCurrentIndex(int(i));
      return true;
    }
  }
  return false;
}

bool ControlPlantCatalogue::setModelCoverage(const QString& name,
                                             const TrainingCoverage& coverage) {
  for (ControlPlantEntry& e : entries_) {
    if (!e.model || e.key != name) continue;
    e.data.coverage = coverage;
    return true;
  }
  return false;
}

bool ControlPlantCatalogue::removeModel(const QString& name) {
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (!entries_[i].model || entries_[i].key != name) continue;
    const bool current = box_->currentIndex() == int(i);
    entries_.erase(entries_.begin() + std::ptrdiff_t(i));
    if (current) {
      box_->removeItem(int(i));  // the next plant is selected (plantChanged)
    } else {
      const QSignalBlocker keep(box_);
      box_->removeItem(int(i));
    }
    return true;
  }
  return false;
}

void ControlPlantCatalogue::removeModels() {
  const QString current = box_->currentData().toString();
  for (int i = int(entries_.size()) - 1; i >= 0; --i) {
    if (!entries_[std::size_t(i)].model) continue;
    entries_.erase(entries_.begin() + i);
    box_->removeItem(i);
  }
  const int again = box_->findData(current);
  box_->setCurrentIndex(again >= 0 ? again : 0);
}

}  // namespace airmotor
