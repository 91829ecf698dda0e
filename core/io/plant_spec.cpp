#include "io/plant_spec.h"

#include "plant/air_motor.h"

namespace airmotor {
namespace {

constexpr std::string_view kSimPrefix = "sim";

PlantPreset describe(const SimPreset& preset) {
  PlantPreset p;
  p.spec = "sim:" + preset.name;
  p.label = "Simulated air motor, " + preset.name + " speed";
  p.description = preset.description;
  p.ts = preset.ts;
  p.uMin = preset.uMin;
  p.uMax = preset.uMax;
  p.region = preset.name;
  p.speedFrom = preset.speedFrom;
  p.speedTo = preset.speedTo;
  return p;
}

// The preset a spec names: "sim" is "sim:low".
Result<SimPreset> presetOf(const std::string& spec) {
  if (spec.rfind(kSimPrefix, 0) != 0 || (spec.size() > 3 && spec[3] != ':')) {
    return Error{"unknown plant '" + spec + "' (expected sim, sim:low, sim:medium or sim:high)"};
  }
  const std::string name = spec.size() > 4 ? spec.substr(4) : "low";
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

Result<PlantPreset> describePlant(const std::string& spec) {
  Result<SimPreset> preset = presetOf(spec);
  if (!preset) return preset.error();
  return describe(*preset);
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
