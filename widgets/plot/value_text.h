#pragma once
// How the control views word a number and a signal's unit.

#include <QString>
#include <cmath>

#include "plant/plant.h"

namespace airmotor {

/// `v` to 4 significant digits, or "—" where it is not finite (a time never reached).
inline QString shortNumber(double v) {
  return std::isfinite(v) ? QString::number(v, 'g', 4) : QStringLiteral("—");
}

/// A signal's unit as Qt text.
inline QString unitText(const SignalInfo& s) {
  return QString::fromStdString(s.unit);
}

}  // namespace airmotor
