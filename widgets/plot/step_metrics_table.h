#pragma once
// The step metrics of PI runs side by side, one row a run, for the step-response view.

#include <QColor>
#include <QString>
#include <QTableWidget>

#include "control/closed_loop.h"
#include "control/step_metrics.h"
#include "plant/plant.h"

namespace airmotor {

/// One row of a StepMetricsTable: a run's settings as it started (and ended, where they were
/// changed while it ran), its step metrics and how it ended. Plain data; the caller words it.
struct StepMetricsRow {
  QString name;         ///< the first cell ("Run 1")
  QColor colour;        ///< the first cell's swatch: the run's colour in the plot
  QString toolTip;      ///< the first cell's tooltip
  QString plant;        ///< the plant's label
  double kp = 0.0;      ///< Kp as the run started
  double kpEnd = 0.0;   ///< and as it ended; a different value is shown as "start→end"
  double ki = 0.0;      ///< Ki as the run started
  double kiEnd = 0.0;   ///< and as it ended
  QString antiWindup;   ///< the anti-windup mode's text ("none", "none→clamp")
  InputRange limits;    ///< the limit stage's range, input units
  double setpoint = 0;  ///< output units
  StepMetrics metrics;  ///< in the units given to setUnits()
  QString end;          ///< how the run ended ("completed")
  QString endToolTip;   ///< why, when it did not complete
};

/// A read-only table of step metrics, one row a run: run, plant, Kp, Ki, anti-windup, limits,
/// setpoint, overshoot, rise, settling and peak time, steady-state error, IAE, ISE, ITAE,
/// max |u|, time saturated and how the run ended. The headers name the plant's units (set by
/// setUnits()); a number cell holds its exact value in Qt::UserRole and shows it to 5
/// significant digits ("—" for NaN, a time never reached), with its unit as tooltip.
class StepMetricsTable : public QTableWidget {
  Q_OBJECT

 public:
  explicit StepMetricsTable(QWidget* parent = nullptr);

  /// The units of the plant's input and output, for the headers and the cells' tooltips of the
  /// rows added from now on (an empty unit reads "u's unit" / "y's unit" in the headers).
  void setUnits(const SignalInfo& input, const SignalInfo& output);
  /// Appends a row and scrolls to it.
  void addRun(const StepMetricsRow& row);
  /// Removes every row; the headers stay.
  void clearRuns();
  /// The table as lines of tab-separated cells, header first, each line ended by '\n'.
  QString text() const;
  /// The Warning cell of a run, translated: it never reached 10 % of the step, or it oscillates
  /// (StepMetrics::oscillationAmplitude, in `unit`); empty when there is nothing to warn of.
  static QString warningText(const StepMetrics& metrics, const QString& unit);

 private:
  SignalInfo input_;
  SignalInfo output_;
};

}  // namespace airmotor
