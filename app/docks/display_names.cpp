#include "docks/display_names.h"

#include <QCoreApplication>

namespace airmotor {
namespace {

// The built-in presets' descriptions as core/engine/plant/air_motor.cpp writes them, for lupdate; a
// description that differs (edited there, or read from a preset file) is shown as it is.
[[maybe_unused]] const char* const kPresetDescriptions[] = {
    QT_TRANSLATE_NOOP("airmotor::DisplayNames",
                      "Low-speed region of the study, 0-380 rev/min in reverse: PRBS between -850 "
                      "and -650 counts, just above breakaway, where stick-slip and hysteresis make "
                      "the plant most nonlinear."),
    QT_TRANSLATE_NOOP("airmotor::DisplayNames",
                      "Medium-speed region, about 380-520 rev/min in reverse: -1100..-850 counts; "
                      "the motor runs clear of static friction and the speed starts to saturate."),
    QT_TRANSLATE_NOOP("airmotor::DisplayNames",
                      "High-speed region, about 520 rev/min up to the free speed (about 670 "
                      "rev/min) in reverse: -2047..-1100 counts; the flow through the exhaust "
                      "limits the speed."),
};

}  // namespace

QString presetDescriptionText(const std::string& description) {
  return QCoreApplication::translate("airmotor::DisplayNames", description.c_str());
}

QString antiWindupText(AntiWindup mode) {
  switch (mode) {
    case AntiWindup::None:
      return QCoreApplication::translate("airmotor::DisplayNames", "none");
    case AntiWindup::Clamp:
      return QCoreApplication::translate("airmotor::DisplayNames", "clamp");
    case AntiWindup::BackCalculation:
      return QCoreApplication::translate("airmotor::DisplayNames", "back-calculation");
  }
  return QString::fromLatin1(antiWindupName(mode));
}

}  // namespace airmotor
