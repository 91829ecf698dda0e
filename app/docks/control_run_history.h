// The Control dock's kept runs: their records, their step responses overlaid in the plot, their
// step metrics in the table, and the texts that name and report them.
#pragma once

#include <QCoreApplication>
#include <QString>
#include <QStringList>
#include <limits>
#include <optional>
#include <vector>

#include "control/closed_loop.h"
#include "control/gain_schedule.h"
#include "docks/control_loop.h"
#include "plant/plant.h"

namespace airmotor {

class StepMetricsTable;
class StepResponsePlot;

/// A finished run: its settings at the start, every sample with its metrics, the changes made
/// while it ran, and the file that holds it.
struct ControlRunRecord {
  QString name;   ///< the legend's name: "Run 1: Kp -1.5, Ki -8, none"
  QString plant;  ///< the plant's label
  double kp = 0.0, ki = 0.0, setpoint = 0.0, tt = 0.0;
  AntiWindup antiWindup = AntiWindup::None;
  InputRange limits;
  SignalInfo input, output;
  double ts = 0.0;
  /// t, r, y, u, u_unsat, metrics and how the loop ended; under a gain schedule also the
  /// region in force at each sample (an index into `regions`).
  ClosedLoopRun result;
  std::vector<ControlLiveChange> changes;
  /// The gain schedule the run followed (kp and ki above are its gains at the start), and its
  /// regions' names in order; none and empty for fixed gains.
  std::optional<GainSchedule> schedule;
  QStringList regions;
  /// The setpoint profile the run followed (the Control dock's text; setpoint above is its
  /// last value); empty for a step to the setpoint.
  QString profile;
  QString recordPath;
  /// A model plant whose training coverage is known: the share of the run's samples where u
  /// or y lay outside it (signal/coverage.h); NaN otherwise.
  double outsideTrainingShare = std::numeric_limits<double>::quiet_NaN();
};

/// The runs kept for comparison, each drawn in the step-response plot and listed, with its step
/// metrics, in the table (both the dock's; the history only drives them). Its texts keep the
/// Control dock's translation context.
class ControlRunHistory {
  Q_DECLARE_TR_FUNCTIONS(airmotor::ControlDock)

 public:
  /// `plot` and `table` must outlive the history.
  ControlRunHistory(StepResponsePlot* plot, StepMetricsTable* table);

  const std::vector<ControlRunRecord>& runs() const { return runs_; }
  int count() const { return int(runs_.size()); }
  bool empty() const { return runs_.empty(); }
  /// Keeps a run that the plot has just drawn live and lists it in the table; its index.
  int add(ControlRunRecord run);
  /// Keeps a run made earlier (from a project file): drawn in the overlay, listed in the table.
  void addDrawn(ControlRunRecord run);
  /// Forgets every run and empties the plot and the table.
  void clear();

  /// A run's legend name, "Run 1: Kp -1.5, Ki -8, none": its settings as it started and,
  /// where changed while it ran, start→end; under a gain schedule of `regions`, "Run 1:
  /// schedule low/medium/high, clamp".
  static QString runName(int number, const ControlLoopSettings& start,
                         const ControlLoopSettings& end, const QStringList& regions = {});
  /// What the status line says of a finished run with samples: how it ended, its metrics and
  /// file (`counters` follows the file name), after a warning when a model plant was driven
  /// outside its training data.
  static QString endText(const ControlRunRecord& run, const QString& counters);
  /// The closed-loop fit (%, MATLAB compare's) of `reference`'s response against `run`'s over
  /// their common length; NaN when either has no sample or the fit cannot be computed.
  static double closedLoopFit(const ControlRunRecord& reference, const ControlRunRecord& run);

 private:
  void addTableRow(const ControlRunRecord& run);
  static QString schedulePartText(const ControlRunRecord& run);

  StepResponsePlot* plot_;
  StepMetricsTable* table_;
  std::vector<ControlRunRecord> runs_;
};

}  // namespace airmotor
