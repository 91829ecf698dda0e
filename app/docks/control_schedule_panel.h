#pragma once
// The Control dock's "Gain schedule" group (issue 25): the operating points of a gain schedule in
// a table, what it is scheduled on, the schedule file, and the tuning of one on a worker thread.

#include <QGroupBox>
#include <QString>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/result.h"
#include "control/gain_schedule.h"
#include "control/tuning.h"
#include "docks/control_tuning_panel.h"
#include "io/schedule_json.h"
#include "jobs/job.h"
#include "plant/plant.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace airmotor {

/// The "Gain schedule" group, checkable: on, the dock's runs follow the schedule (a
/// GainScheduler in the loop); off, its fixed Kp and Ki. A table of operating points (name, at,
/// Kp, Ki, u min, u max, up to; an empty u min, u max or up to is not set: the run's limit, or
/// halfway to the next point), what the gains are scheduled on (the setpoint or the
/// measurement), switched or interpolated, the hysteresis of a switched one; Load... and Save...
/// read and write the schedule file `airmotor tune-schedule` writes (docs/formats.md); Tune
/// schedule tunes a PI at the simulator's low, medium and high operating points as `airmotor
/// tune-schedule --regions low,medium,high` does (each region's step from the one below, the
/// first from rest), with the owner's plant, limit, anti-windup and seed, on a worker thread
/// that Cancel stops, and fills the table.
class ControlSchedulePanel : public QGroupBox {
  Q_OBJECT

 public:
  using Setup = ControlTuningPanel::Setup;
  using SetupSource = ControlTuningPanel::SetupSource;
  /// The table's columns.
  enum Column { Name, At, Kp, Ki, UMin, UMax, UpTo, ColumnCount };
  /// s of each hold and step of the tuning (`airmotor tune-schedule --duration`'s default).
  static constexpr double kTuningDuration = 8.0;

  /// `source` is asked, on the GUI thread, what to tune for when Tune schedule is pressed.
  explicit ControlSchedulePanel(SetupSource source, QWidget* parent = nullptr);
  /// Stops a tuning and waits for it.
  ~ControlSchedulePanel() override;

  /// Whether runs follow the schedule (the group's check box).
  bool isOn() const { return isChecked(); }
  void setOn(bool on) { setChecked(on); }

  /// The schedule the table and the settings beside it describe, or a sentence naming the row
  /// and column, or the point and field, at fault (GainSchedule::validate()).
  Result<GainSchedule> schedule() const;
  /// The file Save... writes: the schedule, what it was loaded or tuned with (plant, units,
  /// sample time; else the owner's plant's units), each point's tuning text. Fails as
  /// schedule().
  Result<ScheduleFile> file() const;
  /// Fills the table and the settings from `file` (points in order; NaN cells empty).
  void setFile(const ScheduleFile& file);
  /// Removes every point.
  void clear();
  /// Reads a schedule file into the panel; false, with the message (naming the file, and the
  /// line or field) in statusText(), leaving the panel as it was.
  bool loadFile(const QString& path);
  /// Writes the panel's schedule to `path` (atomically); false with the message in statusText().
  bool saveFile(const QString& path);
  /// The owner's plant's input and output: the headers' and the hysteresis's units.
  void setUnits(const SignalInfo& input, const SignalInfo& output);
  /// Whether the owner's plant may be tuned on: not the rig (the tuning runs many unpaced
  /// simulations); Tune schedule is then disabled with `reason` as its tooltip.
  void setTunable(bool tunable, const QString& reason = {});

  /// Tunes a PI at the simulator's low, medium and high operating points (middle of each
  /// preset's speed band, its top the boundary to the next) by `method` for the owner's plant,
  /// limit, anti-windup and seed, holds and steps of kTuningDuration s, on a worker thread;
  /// tuningFinished follows, the table filled when it succeeded. False (reason in statusText()
  /// and refused()) when one is running, no plant is chosen or the limit is invalid.
  bool tuneSchedule(TuningMethod method);
  /// Asks the tuning to stop; tuningFinished(false) follows. Never blocks.
  void cancelTuning();
  bool isTuning() const { return tuning_.isRunning(); }

  QTableWidget* table() const { return table_; }
  QComboBox* variableBox() const { return variable_; }
  QComboBox* blendBox() const { return blend_; }
  QDoubleSpinBox* hysteresisBox() const { return hysteresis_; }
  QString statusText() const;

 signals:
  void tuningFinished(bool succeeded);
  /// tuneSchedule() refused to start, for this reason.
  void refused(const QString& reason);

 private:
  struct Tuned {
    std::vector<ScheduledPoint> points;
    std::vector<std::string> tuning;
  };
  void addRow(const ScheduledPoint& point, const QString& tuning);
  void updateHeaders();
  void finishTuning();
  void loadInteractively();
  void saveInteractively();
  void setStatus(const QString& text, bool error = false);

  SetupSource source_;
  QTableWidget* table_;
  QPushButton* add_;
  QPushButton* remove_;
  QComboBox* variable_;
  QComboBox* blend_;
  QDoubleSpinBox* hysteresis_;
  QPushButton* load_;
  QPushButton* save_;
  QComboBox* method_;
  QPushButton* tune_;
  QLabel* status_;

  SignalInfo input_, output_;
  ScheduleFile meta_;        // plant, units and ts of the file loaded or tuned (no points)
  QString tuneReason_;       // why Tune schedule is disabled, empty when it is not
  QString tunedPlant_;       // the plant being tuned, for the texts
  QString tunedMethod_;      // the method's name, for the texts
  ScheduleFile tuningMeta_;  // of the tuning under way
  std::shared_ptr<Result<Tuned>> outcome_;  ///< posted by the tuning's job
  Job tuning_;  // last: destroyed (stopped and waited for) before what its delivery uses
};

}  // namespace airmotor
