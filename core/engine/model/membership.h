#pragma once
// The membership functions of a fuzzy input (MATLAB's gbellmf, gaussmf, trimf, trapmf): their
// values, their gradients in their parameters, and the constraints that keep them valid. The
// TSK model built on them is model/anfis.h.

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace airmotor {

enum class MembershipKind {
  GBell,      ///< 1 / (1 + |(x - c) / a|^(2b)): params {a, b, c} (MATLAB gbellmf)
  Gauss,      ///< exp(-(x - c)^2 / (2 sigma^2)): params {sigma, c} (gaussmf)
  Triangle,   ///< feet a, peak b, foot c, a <= b <= c (trimf)
  Trapezoid,  ///< feet a, d, shoulders b, c, a <= b <= c <= d (trapmf)
};

/// "gbellmf", "gaussmf", "trimf", "trapmf" (MATLAB's names, as in .fis files).
const char* membershipKindName(MembershipKind kind);
std::optional<MembershipKind> parseMembershipKind(std::string_view name);

/// One membership function. Parameters in MATLAB's order for its kind.
struct Membership {
  MembershipKind kind = MembershipKind::GBell;
  std::array<double, 4> p{1.0, 2.0, 0.0, 0.0};

  /// Number of parameters: 3, 2, 3, 4.
  int parameterCount() const;
  double value(double x) const;
  /// d value / d p_i for i < parameterCount() into d (the kinks of triangles and trapezoids
  /// take the derivative of the right-hand piece).
  void gradient(double x, double* d) const;
  /// Keeps the function valid: widths and slopes at least minWidth (gbell a, b; gauss sigma),
  /// feet and shoulders in order (triangle, trapezoid).
  void constrain(double minWidth);
  /// Empty when valid (finite, positive widths and slopes, ordered feet), else why not.
  std::string validate() const;
};

}  // namespace airmotor
