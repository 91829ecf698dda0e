#pragma once

#include <QJsonObject>
#include <QString>
#include <QWidget>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "control/closed_loop.h"
#include "control/setpoint_profile.h"
#include "control/tuning.h"
#include "docks/control_loop.h"
#include "docks/control_plant_catalogue.h"
#include "docks/control_relay_panel.h"
#include "docks/control_run_history.h"
#include "docks/control_schedule_panel.h"
#include "docks/control_tuning_panel.h"
#include "io/model_json.h"
#include "plant/plant.h"
#include "plot/step_metrics_table.h"
#include "plot/step_response_plot.h"
#include "signal/coverage.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QSplitter;

namespace airmotor {

class HardwarePanel;
class Model;

/// The Control dock: a PI loop with saturation and anti-windup around the simulated air motor
/// (at a preset) or an identified model run as a plant (the study's ANFIS test bed), the step
/// response drawn live, and the runs kept and overlaid for comparison (with and without
/// anti-windup, the study's Fig. 17-18) with their step metrics in a table. The loop runs on a
/// thread of its own; gains, setpoint and anti-windup changed while it runs reach it through a
/// pending change that the loop applies before its next sample (the GUI never touches the
/// controller); the samples come back through a buffer polled 25 times a second. Every run is
/// also written as it happens to a CSV (t,r,y,u,u_unsat) in the run folder. "Suggest gains"
/// (a ControlTuningPanel) tunes by SIMC or for least ITAE on a worker thread. "Hardware..." runs
/// the loop on a rig behind a backend URI (HardwarePanel): always paced, with the backend's
/// counters shown while it runs; a lost device ends the run (kept, with its message). Issue 25:
/// the setpoint may follow a profile (steps, ramps, a staircase), the gains a gain schedule
/// (ControlSchedulePanel: its regions recorded with the run and marked on the plot), and a
/// relay test (ControlRelayPanel) finds Ku and Pu and gains from them, its oscillation drawn
/// live in the plot.
class ControlDock : public QWidget {
  Q_OBJECT

 public:
  /// Opens a fresh plant, reset with `seed`; called on the GUI and on worker threads.
  using PlantFactory = ControlTuningPanel::PlantFactory;

  /// A change of the running loop's settings, as it was applied: at sample k (time t, s).
  using LiveChange = ControlLiveChange;
  /// A finished run: its settings at the start, every sample with its metrics, the changes made
  /// while it ran, and the file that holds it.
  using RunRecord = ControlRunRecord;

  explicit ControlDock(QWidget* parent = nullptr);
  /// Stops a run and a tuning and waits for them.
  ~ControlDock() override;

  /// Offers an identified model as a plant, with what `data` records of its training record:
  /// the sample time it was identified at (s, > 0: a caller that does not know it supplies one),
  /// the units of its input and output (may be empty), where the record lay (its coverage, as
  /// setModelCoverage) and the actuator of the plant it came from. The model plant takes that
  /// actuator's range and rest value (issue 19: a limit then resolves to the same counts as on
  /// that plant); without one, the input range the model was trained on, at rest at its end
  /// nearest zero. One of the same name is replaced. False, with the reason in statusText(), when
  /// the model cannot run as a plant.
  bool addModel(const QString& name, std::shared_ptr<const Model> model, const ModelData& data);
  /// Where the model plant `name`'s training record lay, so that its runs report the share
  /// spent elsewhere (RunRecord::outsideTrainingShare); false when there is no such model.
  bool setModelCoverage(const QString& name, const TrainingCoverage& coverage);
  /// Loads a model file (JSON or .fis) as a plant named after the file; `tsIfUnknown` (s) is
  /// used when the file does not record its sample time. False with the reason in statusText().
  bool loadModel(const QString& path, double tsIfUnknown);
  /// Offers any plant `open` makes (what a hardware backend will use). False with the reason in
  /// statusText() when it cannot be opened.
  bool addPlant(const QString& name, PlantFactory open, bool simulator = false);
  /// Selects a plant by its spec ("sim:low") or name; false when there is none such.
  bool setPlant(const QString& specOrName);
  QString plant() const;
  int plantCount() const;
  /// The key of the Hardware... choice (setPlant(hardwareKey()) selects it).
  static QString hardwareKey();
  bool isHardware() const;
  HardwarePanel* hardwarePanel() const { return hardware_; }

  /// Settings (they set the widgets, as a user would; while running, gains, setpoint and
  /// anti-windup go to the loop at its next sample).
  void setGains(double kp, double ki);
  void setSetpoint(double r);
  void setLimit(const QString& text);
  void setAntiWindup(AntiWindup mode, double tt = 0.0);
  void setDuration(double seconds);
  void setPaced(bool paced);
  /// A setpoint profile, in `airmotor control --profile`'s syntax ("steps:0=100,5=300",
  /// "ramp:0=0,4=200", "staircase:190,450,610/8"; a number is a step to it); empty: the step to
  /// the setpoint. A staircase longer than the duration lengthens it to its own length.
  void setProfile(const QString& text);
  /// Folder where runs are written as they happen (default: the user's data folder).
  void setRunFolder(const QString& folder);
  /// A project file to stream runs into instead (each run a control run of the project,
  /// committed every 0.1 s, as docs/formats.md says); empty: CSV files in the run folder.
  void setProjectFile(const QString& path);

  QDoubleSpinBox* kpBox() const { return kp_; }
  QDoubleSpinBox* kiBox() const { return ki_; }
  QDoubleSpinBox* setpointBox() const { return setpoint_; }
  QLineEdit* limitEdit() const { return limit_; }
  QComboBox* antiWindupBox() const { return antiWindup_; }
  QCheckBox* pacedBox() const { return paced_; }
  QLineEdit* profileEdit() const { return profile_; }
  QDoubleSpinBox* durationBox() const { return duration_; }
  ControlSchedulePanel* schedulePanel() const { return schedule_; }
  ControlRelayPanel* relayPanel() const { return relay_; }
  StepMetricsTable* metricsTable() const { return table_; }
  StepResponsePlot* plot() const { return plot_; }
  QString statusText() const;

  /// Starts a run with the current settings from rest -- r from the profile when there is one,
  /// the gains from the gain schedule when it is on (its gains at r(0) to start with) --; false
  /// (reason in statusText()) when a run or a relay test is going, the plant cannot be opened,
  /// the limit, gains, profile or schedule are invalid or the record file cannot be created.
  bool start();
  /// Asks the loop to stop after its current sample; runFinished follows. Never blocks.
  void stop();
  bool isRunning() const { return running_; }
  /// The changes applied to the running loop so far (the live run's; empty between runs).
  std::vector<LiveChange> liveChanges() const;

  int runCount() const { return runs_.count(); }
  const std::vector<RunRecord>& runs() const { return runs_.runs(); }
  void clearRuns();
  /// Withdraws every model plant (addModel, loadModel); the simulator presets and the hardware
  /// stay. Refused (false) while a run goes.
  bool removeModels();
  /// Renames or withdraws the model plant `name` (the Training dock's list changed). A run of
  /// it that goes on keeps its own copy; the dock takes the next plant's settings when it ends.
  /// False when there is no such model plant.
  bool renameModel(const QString& name, const QString& newName);
  bool removeModel(const QString& name);
  /// Adds a run made earlier (from a project file): drawn in the overlay, listed in the table.
  void addRun(RunRecord run);
  /// The settings the next run starts with, as the project file keeps them: kp, ki, setpoint,
  /// limit (as typed), anti_windup, tt, duration, paced, plant (its key: "sim:low", a model's
  /// name), profile (as typed), schedule_on and, when the table holds a valid schedule,
  /// schedule (the schedule file's JSON object).
  QJsonObject settingsJson() const;
  /// Applies settings from settingsJson(); keys that are absent or do not fit are left as they
  /// are (a plant that is not offered, say).
  void applySettingsJson(const QJsonObject& settings);
  /// The metrics table as lines of tab-separated cells, header first.
  QString tableText() const;

  /// Suggests gains for the current plant, setpoint, limit, anti-windup and duration on a worker
  /// thread; suggestionFinished follows. False (reason in statusText()) when one is running or
  /// the settings are invalid.
  bool suggestGains(TuningMethod method) { return tuning_->suggestGains(method); }
  void cancelSuggestion() { tuning_->cancelSuggestion(); }
  bool isSuggesting() const { return tuning_->isSuggesting(); }
  /// The last successful suggestion.
  const std::optional<TuningResult>& suggestion() const { return tuning_->suggestion(); }
  /// Copies the suggested gains into Kp and Ki.
  void applySuggestion() { tuning_->applySuggestion(); }
  ControlTuningPanel* tuningPanel() const { return tuning_; }

  /// The plot and the metrics table leave the dock, for a larger place (the main window's
  /// centre); the dock keeps driving them. Call once.
  QWidget* takeView();

  /// Closed-loop validation (issue 19): runs the last run's controller -- gains, anti-windup,
  /// setpoint, duration and its limits in counts -- on the simulator preset `spec` ("sim:low";
  /// empty: the one chosen beside the button) as fast as it computes, from rest, overlays it, and
  /// gives the closed-loop fit of the last run's response against it (compareFinished). The
  /// dock's settings and plant come back afterwards. False, with the reason in statusText(),
  /// while a run goes, without a run, or when the plant cannot be chosen.
  bool compareWithPlant(const QString& spec = {});
  /// The last comparison's closed-loop fit, % (MATLAB compare's); NaN before the first.
  double lastClosedLoopFit() const { return lastFit_; }

 signals:
  /// A run started, or a relay test (whose oscillation is the plot's live run): its index in
  /// the plot's runs.
  void runStarted(int index);
  /// A run ended (completed, stopped or failed): its index in runs(), or -1 when it recorded
  /// no sample (the reason is in statusText()).
  void runFinished(int index);
  void suggestionFinished(bool succeeded);
  /// A comparison ended: the closed-loop fit %, NaN when its run failed.
  void compareFinished(double fitPercent);

 private:
  using Settings = ControlLoopSettings;
  // A comparison under way: the run it refers to and the settings to restore.
  struct Comparison {
    int reference = -1;
    QString plant, limit, profile;
    Settings settings;
    bool paced = false;
    double duration = 0.0;
    bool scheduleOn = false;
    bool replacedSchedule = false;         // the reference run's schedule took the table's place
    std::optional<ScheduleFile> schedule;  // the table's before, when it held a valid one
  };

  bool offer(ControlPlantEntry entry);
  void plantChanged();
  void updateLimitPreview();
  Result<InputRange> currentLimits() const;
  Settings currentSettings() const;
  void settingsEdited();
  void samplesArrived(const std::vector<StepResponsePlot::Sample>& fresh, Eigen::Index recorded);
  void finishRun(const ClosedLoopRun& run, const std::vector<LiveChange>& changes);
  ControlTuningPanel::Setup tuningSetup() const;
  void setRunning(bool running);
  void loadModelInteractively();
  void offerHardware();
  void comparisonEnded(int index);
  void restoreSettings(const Comparison& c);
  Result<SetpointProfile> currentProfile() const;
  void profileEdited();
  void updateStartable();
  void relayStarted(double uMin, double uMax, double duration);
  void relayFinished(bool succeeded, const QString& name);

  QString runFolder_;
  QString projectFile_;

  QComboBox* plant_;
  QPushButton* load_;
  QDoubleSpinBox* kp_;
  QDoubleSpinBox* ki_;
  QDoubleSpinBox* setpoint_;
  QLineEdit* limit_;
  QLabel* limitPreview_;
  QComboBox* antiWindup_;
  QDoubleSpinBox* tt_;
  QDoubleSpinBox* duration_;
  QCheckBox* paced_;
  QLineEdit* profile_;
  QSpinBox* seed_;
  QPushButton* start_;
  QPushButton* stop_;
  QProgressBar* progress_;
  QLabel* status_;
  HardwarePanel* hardware_;
  ControlTuningPanel* tuning_;
  ControlSchedulePanel* schedule_;
  ControlRelayPanel* relay_;
  StepMetricsTable* table_;
  QPushButton* clear_;
  QPushButton* compare_;
  QComboBox* comparePlant_;
  StepResponsePlot* plot_;
  QSplitter* view_;

  ControlPlantCatalogue plants_;  // the items of plant_
  ControlRunHistory runs_;        // drawn in plot_, listed in table_
  ControlLoop loop_;              // the running loop
  bool running_ = false;
  bool plantPending_ = false;  // the plant changed during a run (plantChanged)
  bool liveScheduled_ =
      false;                  // the running loop follows a gain schedule (its gains are not edited)
  bool liveProfile_ = false;  // the running loop's r follows a profile
  // The user (or setSetpoint) chose the setpoint: a change of plant keeps it (issue 23) unless
  // it lies outside the new plant's range; until then a preset's suggestion is taken.
  bool setpointChosen_ = false;
  bool suggesting_ = false;  // plantChanged() is setting the suggestion
  std::optional<Comparison> comparison_;
  TrainingCoverage liveCoverage_;  // the running model plant's, when known
  double lastFit_ = std::numeric_limits<double>::quiet_NaN();
  RunRecord live_;
  Settings startSettings_;
  Eigen::Index plannedSamples_ = 0;
};

}  // namespace airmotor
