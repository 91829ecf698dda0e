#pragma once

#include <string>
#include <variant>
#include <vector>

#include "plant/air_motor.h"

namespace airmotor {

/// One editable parameter of the simulated rig, addressed by the key that validate() and the
/// preset files use ("motor.displacement"), pointing into an AirMotorParameters.
struct ParameterField {
  std::string key;
  std::string unit;
  std::string description;
  std::variant<double*, int*> value;

  double get() const;
  /// Sets the value (an int field takes the nearest whole number).
  void set(double v) const;
  bool isInteger() const { return std::holds_alternative<int*>(value); }
};

/// Every parameter of `p`, in the order of AirMotorParameters, as editable fields. The pointers
/// are valid as long as `p` lives.
std::vector<ParameterField> parameterFields(AirMotorParameters& p);

}  // namespace airmotor
