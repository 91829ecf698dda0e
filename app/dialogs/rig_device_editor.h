#pragma once

#include <QStackedWidget>
#include <array>

#include "io/rig_profile.h"

class QCheckBox;
class QComboBox;
class QSpinBox;

namespace airmotor {

/// The device part of a rig profile: a page for the "modbus" section (unit, timeout, retries,
/// watchdog, the speed, command and valve registers) and one for the "firmata" section (baud,
/// speed channel, PCV pin, valve pins, pwm_max); the current page is the profile's kind (0:
/// Modbus, 1: Firmata). Each field's objectName is its JSON path ("modbus.speed.address",
/// "firmata.valve_pins2"). The spin boxes' ranges hold every value the profile's validation
/// accepts; beyond them a value cannot be typed.
class RigDeviceEditor : public QStackedWidget {
  Q_OBJECT

 public:
  explicit RigDeviceEditor(QWidget* parent = nullptr);

  /// Shows both sections of `p` (only its kind's is saved).
  void setMaps(const RigProfile& p);
  /// Writes both sections into `p`.
  void apply(RigProfile& p) const;

 private:
  struct RegisterFields {
    QComboBox* table = nullptr;
    QSpinBox* address = nullptr;
    QCheckBox* isSigned = nullptr;
  };

  QWidget* makeModbusPage();
  QWidget* makeFirmataPage();
  QSpinBox* intField(const QString& name, int min, int max, const QString& suffix = {});
  RegisterFields registerFields(const QString& name);

  QSpinBox* mbUnit_;
  QSpinBox* mbTimeout_;
  QSpinBox* mbRetries_;
  QSpinBox* mbWatchdog_;
  RegisterFields mbSpeed_, mbCommand_, mbValves_;
  QSpinBox* fmBaud_;
  QSpinBox* fmChannel_;
  QSpinBox* fmPcvPin_;
  std::array<QSpinBox*, 4> fmValvePins_{};
  QSpinBox* fmPwmMax_;
};

}  // namespace airmotor
