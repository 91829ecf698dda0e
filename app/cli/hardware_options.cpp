#include "cli/hardware_options.h"

#include <QString>

#include "cli/model_plant_file.h"
#include "io/backend_uri.h"
#include "io/hardware_plant.h"
#include "io/plant_spec.h"

namespace airmotor::cli {

bool isHardwareUri(const std::string& text) {
  return !backendScheme(text).empty();
}

Result<RigProfile> hardwareProfile(const std::string& uri,
                                   const std::optional<std::string>& rigFile) {
  if (rigFile) {
    Result<RigProfile> profile = readRigProfile(QString::fromStdString(*rigFile));
    if (!profile) return Error{"--rig: " + profile.message()};
    return profile;
  }
  return defaultRigProfile(uri);
}

Result<std::unique_ptr<Plant>> openHardwarePlant(const std::string& uri,
                                                 const RigProfile& profile) {
  Result<std::unique_ptr<Backend>> backend = makeBackend(uri, profile);
  if (!backend) return backend.error();
  Result<std::unique_ptr<HardwarePlant>> plant =
      HardwarePlant::open(std::move(backend).value(), profile);
  if (!plant) return plant.error();
  return std::unique_ptr<Plant>(std::move(plant).value());
}

Result<PlantMaker> plantMaker(const std::string& spec, const std::optional<std::string>& rigFile,
                              double ts, std::uint64_t seed) {
  const auto atTs = [ts](Result<std::unique_ptr<Plant>> p) -> Result<std::unique_ptr<Plant>> {
    if (p && ts > 0.0) {
      if (Status st = (*p)->setTs(ts); !st) return Error{"--ts: " + st.message()};
    }
    return p;
  };
  if (isHardwareUri(spec)) {
    Result<RigProfile> profile = hardwareProfile(spec, rigFile);
    if (!profile) return profile.error();
    return PlantMaker([=, rig = *profile] { return atTs(openHardwarePlant(spec, rig)); });
  }
  if (spec.rfind("sim", 0) == 0) {
    Result<PlantPreset> preset = describePlant(spec);
    if (!preset) return preset.error();
    return PlantMaker([=] { return atTs(openPlant(spec, seed)); });
  }
  return PlantMaker([=] { return openModelPlant(spec, ts); });
}

std::optional<BackendStats> hardwareStats(const Plant& plant) {
  if (const auto* hardware = dynamic_cast<const HardwarePlant*>(&plant))
    return hardware->backend().stats();
  return std::nullopt;
}

std::string runEndText(const SampleLoopSummary& summary, const std::string& signal) {
  std::string text = summary.end == LoopEnd::Cancelled
                         ? (signal.empty() ? std::string("interrupted") : "stopped by " + signal)
                         : summary.message;
  text += " after " + std::to_string(summary.samples) + " samples";
  if (!summary.safeStop.message.empty()) text += "; " + summary.safeStop.message;
  return text;
}

}  // namespace airmotor::cli
