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

/// The shortest text that reads back as exactly `v`: 293.15, not 293.14999999999998 (issue 23),
/// for a value the user may edit and that must not change when left alone.
inline QString exactNumber(double v) {
  for (int digits = 1; digits < 17; ++digits) {
    const QString text = QString::number(v, 'g', digits);
    if (text.toDouble() == v) return text;
  }
  return QString::number(v, 'g', 17);
}

/// A signal's unit as Qt text.
inline QString unitText(const SignalInfo& s) {
  return QString::fromStdString(s.unit);
}

}  // namespace airmotor
