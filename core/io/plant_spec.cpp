#include "io/plant_spec.h"

#include "io/sim_preset_json.h"
#include "plant/air_motor.h"

namespace airmotor {
namespace {

constexpr std::string_view kSimPrefix = "sim";

// `file` is the preset file for a preset read from one, else empty.
PlantPreset describe(const SimPreset& preset, const std::string& file = {}) {
  PlantPreset p;
  p.spec = file.empty() ? "sim:" + preset.name : "sim:" + file;
  p.label = file.empty() ? "Simulated air motor, " + preset.name + " speed"
                         : "Simulated air motor, preset '" + preset.name + "' from " + file;
  p.description = preset.description;
  p.ts = preset.ts;
  p.uMin = preset.uMin;
  p.uMax = preset.uMax;
  p.region = preset.name;
  p.speedFrom = preset.speedFrom;
  p.speedTo = preset.speedTo;
  return p;
}

// The preset file a "sim:FILE.json" spec names, or "" for a built-in preset.
std::string presetFileOf(const std::string& spec) {
  const std::string name = spec.size() > 4 ? spec.substr(4) : std::string();
  const bool json = name.size() > 5 && name.compare(name.size() - 5, 5, ".json") == 0;
  return json ? name : std::string();
}

// The preset a spec names: "sim" is "sim:low"; "sim:FILE.json" reads a preset file.
Result<SimPreset> presetOf(const std::string& spec) {
  if (spec.rfind(kSimPrefix, 0) != 0 || (spec.size() > 3 && spec[3] != ':')) {
    return Error{"unknown plant '" + spec +
                 "' (expected sim, sim:low, sim:medium, sim:high or sim:FILE.json)"};
  }
  const std::string name = spec.size() > 4 ? spec.substr(4) : "low";
  if (const std::string file = presetFileOf(spec); !file.empty())
    return readSimPreset(QString::fromStdString(file));
  if (std::optional<SimPreset> preset = simPreset(name)) return *preset;
  std::string known;
  for (const std::string& n : simPresetNames())
    known += (known.empty() ? "" : ", ") + n;
  return Error{"unknown simulator preset '" + name + "' in '" + spec + "' (known: " + known + ")"};
}

}  // namespace

std::vector<PlantPreset> simulatorPresets() {
  std::vector<PlantPreset> presets;
  for (const std::string& name : simPresetNames())
    if (std::optional<SimPreset> p = simPreset(name)) presets.push_back(describe(*p));
  return presets;
}

std::string simPresetFile(const std::string& spec) {
  return spec.rfind(kSimPrefix, 0) == 0 ? presetFileOf(spec) : std::string();
}

Result<SimPreset> simulatorPresetOf(const std::string& spec) {
  return presetOf(spec);
}

Result<PlantPreset> describePlant(const std::string& spec) {
  Result<SimPreset> preset = presetOf(spec);
  if (!preset) return preset.error();
  return describe(*preset, presetFileOf(spec));
}

Result<std::unique_ptr<Plant>> openPlant(const std::string& spec, std::uint64_t seed) {
  Result<SimPreset> preset = presetOf(spec);
  if (!preset) return preset.error();
  Result<AirMotor> motor = AirMotor::create(preset->motor, preset->ts, "sim:" + preset->name);
  if (!motor) return motor.error();
  auto plant = std::make_unique<AirMotor>(std::move(motor).value());
  plant->reset(seed);
  return std::unique_ptr<Plant>(std::move(plant));
}

}  // namespace airmotor
