#pragma once
// The actuator a record was made with (issue 19): its range and rest value belong to the plant
// the data came from and travel with the data, in the record's metadata, and with every model
// identified from it (io/model_json.h), so that a limit such as "33%" resolves to the same counts
// on the plant and on a model of it.

#include <map>
#include <optional>
#include <string>

#include "common/result.h"
#include "plant/plant.h"
#include "signal/time_series.h"

namespace airmotor {

/// An actuator's range and rest value, in the plant's input units (DAC counts for the
/// simulator): what Plant::input().min, input().max and safeInput() say.
struct Actuator {
  double min = 0.0;
  double max = 0.0;
  double rest = 0.0;

  bool operator==(const Actuator&) const = default;
};

/// What is wrong with `a`, naming its fields as `prefix` + "min", "max", "rest" (the metadata's
/// "actuator.", a model file's "data.actuator."): "actuator.min 5 must lie below actuator.max
/// 1", "actuator.rest 3000 lies outside [-2048, 2047]"; empty when every value is finite,
/// min < max and min <= rest <= max. `field` gets the name of the field at fault.
std::string actuatorProblem(const Actuator& a, const std::string& prefix,
                            std::string* field = nullptr);

/// The metadata keys of a record's actuator.
inline constexpr const char* kActuatorMinKey = "actuator.min";
inline constexpr const char* kActuatorMaxKey = "actuator.max";
inline constexpr const char* kActuatorRestKey = "actuator.rest";

/// The actuator of `plant`: its input().min, input().max and safeInput().
Actuator actuatorOf(const Plant& plant);

/// `record` with the actuator's three metadata keys set, the numbers in the shortest form that
/// reads back as the same double.
TimeSeries withActuator(const TimeSeries& record, const Actuator& actuator);
/// The same with the actuator of `plant`: what every record made from a plant carries.
TimeSeries withActuatorOf(const TimeSeries& record, const Plant& plant);

/// The actuator that `metadata` records; nullopt when it holds none of the three keys. Fails
/// when one or two of them are missing, when a value is not a finite number, or when the three do
/// not make an actuator (min < max, min <= rest <= max: "actuator.rest 3000 lies outside [-2048,
/// 2047]"); the message names the key, which also goes to `faultyKey` when given (for a reader
/// that reports the key's line).
Result<std::optional<Actuator>> readActuator(const std::map<std::string, std::string>& metadata,
                                             std::string* faultyKey = nullptr);
/// The actuator `record` carries; nullopt when it has none, or when its keys are malformed (the
/// file readers refuse those already: io/csv.h, io/mat_file.h).
std::optional<Actuator> actuatorOf(const TimeSeries& record);

}  // namespace airmotor
