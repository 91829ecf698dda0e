#pragma once

#include <memory>
#include <string>
#include <vector>

#include "common/result.h"
#include "plant/air_motor.h"
#include "plant/plant.h"

namespace airmotor {

/// A plant a user can pick: the simulator at one of its shipped presets.
struct PlantPreset {
  std::string spec;         ///< "sim:low" -- what openPlant() and `--plant` take
  std::string label;        ///< "Simulated air motor, low speed"
  std::string description;  ///< the preset's own description (operating region)
  double ts = 0.055;        ///< suggested sample time, s
  double uMin = 0.0;        ///< suggested excitation levels, plant input units
  double uMax = 0.0;
  std::string region;      ///< "low", "medium", "high": the operating region's name
  double speedFrom = 0.0;  ///< the region's speed range, output units (rev/min)
  double speedTo = 0.0;
};

/// The simulator presets shipped in resources/rigs (sim-low, sim-medium, sim-high), in order.
std::vector<PlantPreset> simulatorPresets();

/// The preset named by a plant spec: "sim" (= "sim:low"), "sim:low|medium|high", or
/// "sim:FILE.json" (a preset file, e.g. one edited in the workbench). Fails naming the spec or
/// the file, line and field.
Result<PlantPreset> describePlant(const std::string& spec);

/// The preset file a "sim:FILE.json" spec names, or "" for any other spec: a spec that fails
/// because of it is a bad file (the command line's exit code 1), not a bad option.
std::string simPresetFile(const std::string& spec);

/// The simulator preset a spec names, with all its parameters (for editing).
Result<SimPreset> simulatorPresetOf(const std::string& spec);

/// A fresh plant for the spec, reset with `seed`, at the preset's sample time.
Result<std::unique_ptr<Plant>> openPlant(const std::string& spec, std::uint64_t seed = 1);

}  // namespace airmotor
