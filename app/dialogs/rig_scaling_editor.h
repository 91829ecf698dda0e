#pragma once

#include <QLineEdit>
#include <QString>
#include <QWidget>
#include <array>

#include "io/rig_profile.h"

class QLabel;

namespace airmotor {

/// A field for one real number of a rig profile. It shows the shortest text that reads back
/// exactly (so a profile loaded into the editor comes back unchanged) and reads "." or the
/// locale's decimal separator; text that is not a number reads as NaN, which the profile's
/// validation then names.
class RigNumberEdit : public QLineEdit {
  Q_OBJECT

 public:
  explicit RigNumberEdit(QWidget* parent = nullptr);
  double value() const;
  void setValue(double v);
};

/// Edits one LinearScaling (rig_profile.h): two points on each of the raw, volts and
/// engineering-unit scales, with a preview of the map ("raw 0..1023 -> 0..5 V -> 0..750
/// rev/min"). The fields are named PREFIX.raw0, PREFIX.volts1, ... (objectName), PREFIX being
/// the profile's path ("scaling.output").
class RigScalingEditor : public QWidget {
  Q_OBJECT

 public:
  /// `rawWhat` says what the raw values are ("A/D code", "PWM value").
  RigScalingEditor(const QString& prefix, const QString& rawWhat, QWidget* parent = nullptr);

  LinearScaling scaling() const;
  void setScaling(const LinearScaling& s);
  /// The engineering unit shown on the units row and in the preview.
  void setUnit(const QString& unit);
  /// The preview line as shown.
  QString previewText() const;

 signals:
  void edited();

 private:
  void updatePreview();

  std::array<RigNumberEdit*, 6> fields_{};  ///< raw0, raw1, volts0, volts1, units0, units1
  QLabel* unitLabel_;
  QLabel* preview_;
  QString unit_;
};

}  // namespace airmotor
