#pragma once

#include <QDialog>

#include "io/csv.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QPlainTextEdit;

namespace airmotor {

/// Chooses how a CSV file becomes a data set: the time column (or none and a sample time), the
/// input and output columns, and whether an irregular time column is resampled. Opens with the
/// guesses of guessColumns() and shows the head of the file.
class CsvImportDialog : public QDialog {
  Q_OBJECT

 public:
  CsvImportDialog(const QString& path, const CsvHeader& header, QWidget* parent = nullptr);

  /// The choices as reader options.
  CsvReadOptions options() const;
  /// Pre-selects these choices (columns the file lacks are ignored).
  void setOptions(const CsvReadOptions& options);

 private:
  void updateState();

  CsvHeader header_;
  QComboBox* time_;
  QListWidget* inputs_;
  QListWidget* outputs_;
  QDoubleSpinBox* ts_;
  QCheckBox* resample_;
  QLabel* problem_;
  QPlainTextEdit* head_;
};

}  // namespace airmotor
