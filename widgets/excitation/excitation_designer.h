#pragma once

#include <QWidget>

#include "signal/excitation_spec.h"
#include "signal/time_series.h"

class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;

namespace airmotor {

class TimeSeriesPlot;

/// Designs an excitation (PRBS, APRBS, step, multisine): a form of the signal's parameters, a
/// live preview plot and "Save as CSV...". Only the parameters of the chosen kind are shown.
/// Invalid parameters are explained under the form and leave the last valid preview in place.
class ExcitationDesigner : public QWidget {
  Q_OBJECT

 public:
  explicit ExcitationDesigner(QWidget* parent = nullptr);

  /// The parameters the form shows / sets them (and regenerates the preview).
  ExcitationSpec spec() const;
  void setSpec(const ExcitationSpec& spec);
  /// Unit of the generated input channel ("counts", "V", ...).
  QString unit() const;
  void setUnit(const QString& unit);

  /// The signal last generated without error (empty before the first one).
  const TimeSeries& signal() const { return signal_; }
  /// The message under the form: an error, or a summary of the signal.
  QString statusText() const;
  TimeSeriesPlot* preview() const { return preview_; }

  /// Writes the current signal as CSV (io/csv.h format); returns the error message or "".
  QString saveCsv(const QString& path) const;

 signals:
  /// A new valid signal is previewed.
  void signalChanged(const airmotor::TimeSeries& signal);

 private:
  void regenerate();
  void updateVisibleRows();
  void applyPreset(int index);
  void saveInteractively();

  QComboBox* preset_;
  QComboBox* kind_;
  QSpinBox* samples_;
  QDoubleSpinBox* ts_;
  QDoubleSpinBox* min_;
  QDoubleSpinBox* max_;
  QDoubleSpinBox* holdMin_;
  QDoubleSpinBox* holdMax_;
  QDoubleSpinBox* stepTime_;
  QSpinBox* register_;
  QSpinBox* clock_;
  QComboBox* levels_;
  QDoubleSpinBox* fMin_;
  QDoubleSpinBox* fMax_;
  QSpinBox* seed_;
  QLineEdit* unit_;
  QFormLayout* form_;
  QLabel* status_;
  QPushButton* save_;
  TimeSeriesPlot* preview_;
  TimeSeries signal_;
  bool updating_ = false;
};

}  // namespace airmotor
