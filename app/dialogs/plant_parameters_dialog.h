#pragma once

#include <QDialog>

#include "plant/air_motor.h"

class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QTableWidget;

namespace airmotor {

/// Edits every parameter of a simulator preset in a table (value, unit, what it is) and saves
/// the result as a preset file (JSON, resources/rigs format), which then becomes a plant of its
/// own ("sim:FILE.json"). Invalid values are reported by name and nothing is saved.
class PlantParametersDialog : public QDialog {
  Q_OBJECT

 public:
  explicit PlantParametersDialog(const SimPreset& preset, QWidget* parent = nullptr);

  /// The preset as edited; fails naming the first invalid parameter.
  Result<SimPreset> edited() const;
  /// Saves the edited preset to `path` (atomically); returns the error message or "".
  QString saveTo(const QString& path);
  /// The file last saved, or empty.
  const QString& savedPath() const { return savedPath_; }
  QTableWidget* table() const { return table_; }

 private:
  void load(const SimPreset& preset);
  void saveInteractively();
  void openInteractively();

  SimPreset base_;
  QLineEdit* name_;
  QDoubleSpinBox* ts_;
  QDoubleSpinBox* uMin_;
  QDoubleSpinBox* uMax_;
  QTableWidget* table_;
  QLabel* problem_;
  QString savedPath_;
};

}  // namespace airmotor
