#pragma once

#include <memory>
#include <string>

#include "common/result.h"
#include "plant/plant.h"

namespace airmotor::cli {

/// A model file (model JSON or .fis) run as a plant, as `airmotor control --plant MODEL.json`
/// and `airmotor paper` run it: at the sample time `tsOption` (s) when > 0, else the one its
/// "data" block records, with the units recorded there. Its actuator range and rest value are
/// those of the plant its training record came from (data.actuator, issue 19), so that a limit
/// resolves to the same counts as on that plant; a file that does not record one (older files,
/// .fis, a record without actuator metadata) takes the input range it was trained on, at rest at
/// its end nearest zero (plant/model_plant.h). Either way the model's input is clipped to its
/// training range. Fails naming the file when it cannot be read, does not record its sample time
/// and none is given, or cannot run as a plant.
Result<std::unique_ptr<Plant>> openModelPlant(const std::string& path, double tsOption);

}  // namespace airmotor::cli
