#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "common/result.h"
#include "io/backend.h"
#include "io/rig_profile.h"
#include "plant/plant.h"
#include "plant/sample_loop.h"

namespace airmotor::cli {

/// True when a --plant/--backend value is a hardware URI ("modbus-tcp://...").
bool isHardwareUri(const std::string& text);

/// The rig profile for a hardware run: --rig FILE, or the virtual rig's profile for the URI's
/// scheme (virtual-modbus for modbus-tcp and modbus-rtu).
Result<RigProfile> hardwareProfile(const std::string& uri,
                                   const std::optional<std::string>& rigFile);

/// The rig at `uri` as a Plant for the real-time runner (io/hardware_plant.h): connected, the
/// actuator at its safe value, the first reading taken. Fails naming the URI.
Result<std::unique_ptr<Plant>> openHardwarePlant(const std::string& uri, const RigProfile& profile);

/// Makes a fresh plant each call (a tuner's every experiment, a comparison's second plant).
using PlantMaker = std::function<Result<std::unique_ptr<Plant>>()>;

/// What opens the plant `spec` names -- a rig's URI (with `rigFile`, or its scheme's profile),
/// sim[:PRESET] seeded with `seed`, or a model file (cli/model_plant_file.h) -- at the sample
/// time `ts` when > 0. Fails with the rig profile's or the preset's message.
Result<PlantMaker> plantMaker(const std::string& spec, const std::optional<std::string>& rigFile,
                              double ts, std::uint64_t seed);

/// The backend's counters of a plant opened by openHardwarePlant (nullopt for another plant).
std::optional<BackendStats> hardwareStats(const Plant& plant);

/// How a run that did not complete ended, in one clause for the command's error line: "stopped
/// by SIGTERM after 52 samples" (`signal`: the name of the signal that stopped it, if one did)
/// or "<the loop's message> after 52 samples", followed by what the safe stop did when there was
/// an actuator to stop ("; the actuator was set to its safe value 0 counts").
std::string runEndText(const SampleLoopSummary& summary, const std::string& signal);

}  // namespace airmotor::cli
