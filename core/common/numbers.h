#pragma once

#include <limits>
#include <sstream>
#include <string>

namespace airmotor {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// `x` with 12 significant digits, as messages show a value.
inline std::string messageNumber(double x) {
  std::ostringstream s;
  s.precision(12);
  s << x;
  return s.str();
}

/// `x` with 17 significant digits, so that it reads back as the same double (file headers).
inline std::string exactNumber(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

}  // namespace airmotor
