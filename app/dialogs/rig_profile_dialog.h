#pragma once

#include <QDialog>
#include <QString>
#include <array>

#include "common/result.h"
#include "io/rig_profile.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace airmotor {

class RigDeviceEditor;
class RigNumberEdit;
class RigScalingEditor;

/// Edits every field of a rig profile (docs/formats.md, "Rig profiles"): kind, name, sample
/// time, the command's and the speed's limits and the safe value, both scalings with a preview
/// in volts and engineering units, the H-bridge valve patterns (check boxes, so a value other
/// than 0 or 1 cannot be typed) and the Modbus registers or the Firmata pins. Every edit is
/// checked with RigProfile::validate(); its sentence, naming the field, is shown next to OK,
/// which stays disabled until the profile is valid. Each field's objectName is its path in the
/// JSON ("input.safe", "modbus.speed.address", "bridge.forward0" for V1, "firmata.valve_pins2").
///
/// "Save as..." writes the profile with writeRigProfile; a built-in profile (a resource) is
/// only ever a template for a copy. "Load..." replaces the fields with a profile file's.
class RigProfileDialog : public QDialog {
  Q_OBJECT

 public:
  explicit RigProfileDialog(QWidget* parent = nullptr);

  /// Shows `profile`. `source` is the file it was read from, empty for a built-in one.
  void setProfile(const RigProfile& profile, const QString& source = {});
  /// The profile as the fields say (valid or not: see message()).
  RigProfile profile() const;
  /// Empty when profile() is valid, else the validation's sentence naming the field.
  QString message() const;
  /// The file the profile came from or was last saved to; empty for a built-in or unsaved one.
  QString source() const { return source_; }

  /// Reads a profile file into the fields; on failure the fields stay and the error (file,
  /// line or field) is returned.
  Status load(const QString& path);
  /// Writes the profile to `path` (atomically); refuses an invalid profile or a resource path.
  Status saveAs(const QString& path);

  /// Refuses (stays open) while the profile is invalid.
  void accept() override;

 private:
  QWidget* makeSignalsPage();
  QWidget* makeValvesPage();
  RigNumberEdit* numberField(const QString& name);
  void revalidate();
  void updatePreviews(const RigProfile& p);
  void loadInteractively();
  void saveInteractively();

  QComboBox* kind_;
  QLineEdit* name_;
  QLineEdit* description_;
  RigNumberEdit* ts_;
  QLineEdit* inName_;
  QLineEdit* inUnit_;
  RigNumberEdit* inMin_;
  RigNumberEdit* inMax_;
  RigNumberEdit* safe_;
  QLineEdit* outName_;
  QLineEdit* outUnit_;
  RigNumberEdit* outMin_;
  RigNumberEdit* outMax_;
  RigScalingEditor* inScaling_;
  RigScalingEditor* outScaling_;
  QLabel* limitsPreview_;
  std::array<std::array<QCheckBox*, 4>, 3> bridge_{};  ///< forward, reverse, stop x V1..V4
  QLabel* bridgePreview_;
  RigDeviceEditor* device_;
  QLabel* message_;
  QPushButton* ok_;
  QString source_;
  bool loading_ = false;
};

}  // namespace airmotor
