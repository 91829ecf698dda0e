#include "cli/hardware_options.h"

#include <QString>

#include "io/backend_uri.h"
#include "io/hardware_plant.h"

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
