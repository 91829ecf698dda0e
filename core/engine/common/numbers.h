#pragma once

#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace airmotor {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// `x` with `digits` significant digits (as printf's %g), for sentences and labels.
inline std::string roundedNumber(double x, int digits) {
  std::ostringstream s;
  s.precision(digits);
  s << x;
  return s.str();
}

/// `x` with 12 significant digits, as messages show a value.
inline std::string messageNumber(double x) {
  return roundedNumber(x, 12);
}

/// `x` with 17 significant digits, so that it reads back as the same double (file headers).
inline std::string exactNumber(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

/// `x` in the shortest form that reads back as the same double (std::to_chars), for metadata
/// that must round-trip without 17-digit noise ("2047", "0.1").
inline std::string shortestNumber(double x) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), x);
  return std::string(buffer.data(), result.ptr);
}

/// The whole of `text` as a finite number (strtod's syntax); false, `value` untouched or
/// partial, for anything else (an option's value, a part of a list).
inline bool parseFiniteNumber(const std::string& text, double& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(value);
}

/// `text` cut at every `by` ("a,,b" gives "a", "", "b"; "" gives one empty part).
inline std::vector<std::string> splitText(const std::string& text, char by) {
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const std::size_t at = text.find(by, start);
    parts.push_back(text.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos) return parts;
    start = at + 1;
  }
}

}  // namespace airmotor
