#include "plant/actuator.h"

#include <charconv>
#include <cmath>
#include <utility>

#include "common/numbers.h"

namespace airmotor {

std::string actuatorProblem(const Actuator& a, const std::string& prefix, std::string* field) {
  const auto at = [&](const char* name, const std::string& what) {
    if (field) *field = prefix + name;
    return prefix + name + what;
  };
  for (auto [name, value] : {std::pair{"min", a.min}, {"max", a.max}, {"rest", a.rest}}) {
    if (!std::isfinite(value)) return at(name, " must be a finite number");
  }
  if (!(a.min < a.max))
    return at("min", " " + shortestNumber(a.min) + " must lie below " + prefix + "max " +
                         shortestNumber(a.max));
  if (a.rest < a.min || a.rest > a.max)
    return at("rest", " " + shortestNumber(a.rest) + " lies outside [" + shortestNumber(a.min) +
                          ", " + shortestNumber(a.max) + "]");
  return {};
}

Actuator actuatorOf(const Plant& plant) {
  const SignalInfo in = plant.input();
  return {in.min, in.max, plant.safeInput()};
}

TimeSeries withActuator(const TimeSeries& record, const Actuator& actuator) {
  return record.withMetadata(kActuatorMinKey, shortestNumber(actuator.min))
      .withMetadata(kActuatorMaxKey, shortestNumber(actuator.max))
      .withMetadata(kActuatorRestKey, shortestNumber(actuator.rest));
}

TimeSeries withActuatorOf(const TimeSeries& record, const Plant& plant) {
  return withActuator(record, actuatorOf(plant));
}

Result<std::optional<Actuator>> readActuator(const std::map<std::string, std::string>& metadata,
                                             std::string* faultyKey) {
  const auto fail = [faultyKey](const char* key, const std::string& what) {
    if (faultyKey) *faultyKey = key;
    return Error{std::string("metadata '") + key + "'" + what};
  };
  Actuator a;
  int found = 0;
  const char* missing = nullptr;
  for (auto [key, target] : {std::pair{kActuatorMinKey, &a.min},
                             {kActuatorMaxKey, &a.max},
                             {kActuatorRestKey, &a.rest}}) {
    const auto it = metadata.find(key);
    if (it == metadata.end()) {
      if (!missing) missing = key;
      continue;
    }
    ++found;
    const std::string& text = it->second;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, *target);
    if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(*target))
      return fail(key, ": '" + text +
                           "' is not a finite number (the actuator's value in the input's unit)");
  }
  if (found == 0) return std::optional<Actuator>();
  if (missing)
    return fail(missing, std::string(" is missing: ") + kActuatorMinKey + ", " + kActuatorMaxKey +
                             " and " + kActuatorRestKey + " go together");
  if (std::string what = actuatorProblem(a, "actuator.", faultyKey); !what.empty())
    return Error{"metadata: " + what};
  return std::optional<Actuator>(a);
}

std::optional<Actuator> actuatorOf(const TimeSeries& record) {
  Result<std::optional<Actuator>> a = readActuator(record.metadata());
  return a ? *a : std::nullopt;
}

}  // namespace airmotor
