// The Control dock's running loop: a PI loop around one plant on a thread of its own, its
// samples buffered for the GUI and written as they happen to a CSV file or into the project.
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>
#include <memory>
#include <mutex>
#include <optional>
#include <stop_token>
#include <vector>

#include "common/result.h"
#include "control/closed_loop.h"
#include "jobs/job.h"
#include "plant/plant.h"
#include "plot/step_response_plot.h"

namespace airmotor {

class GainScheduler;
class RecordWriter;

/// The controller settings a run starts with and that may change while it runs.
struct ControlLoopSettings {
  double kp = 0.0, ki = 0.0, setpoint = 0.0, tt = 0.0;
  AntiWindup antiWindup = AntiWindup::None;
};

/// A change of the running loop's settings, as it was applied: at sample k (time t, s).
struct ControlLiveChange {
  Eigen::Index k = 0;
  double t = 0.0;
  double kp = 0.0;
  double ki = 0.0;
  double setpoint = 0.0;
  AntiWindup antiWindup = AntiWindup::None;
  double tt = 0.0;
};

/// What a run follows besides its settings: a gain schedule, a setpoint profile.
struct ControlLoopPlan {
  /// The gain schedule's scheduler (ClosedLoopOptions::scheduler), used by the loop's thread
  /// only while it runs; null: fixed gains. Its region in force goes into every sample and
  /// into the record's region column.
  std::shared_ptr<GainScheduler> scheduler;
  /// r follows the options' setpoint function (a profile); a setpoint changed while the loop
  /// runs is then not applied.
  bool profile = false;
};

/// Where a run's samples go: a CSV file, created and open for writing, or a control run in a
/// project file, which the loop's thread opens (a project's SQL connection belongs to the
/// thread that writes it).
struct ControlRunFile {
  QString path;                          ///< the CSV file, or the project file
  std::unique_ptr<RecordWriter> writer;  ///< the CSV file's; null for a project
  TimeSeries layout;  ///< a project's run: channels r, u, u_unsat, y; the settings as metadata
  std::string name;   ///< a project's run: its series name (made unique when taken)
};

/// Creates the record of run `number` in `folder` (made when missing): control-TIME-runN.csv
/// with the columns t,r,y,u,u_unsat in the plant's units (as `airmotor control` writes), the
/// run's settings and limits and the plant's actuator in its metadata. A run under a gain
/// schedule of the regions `regions` (in order) has a region column too (the region in force,
/// 0 for the first) and a `# regions=` line; one under a setpoint profile a `# profile=` line
/// (as `airmotor control --schedule --profile` writes). The error when it cannot be created.
Result<ControlRunFile> openControlRunFile(const QString& folder, int number, const Plant& plant,
                                          const ControlLoopSettings& settings,
                                          const InputRange& limits, const QString& profile = {},
                                          const QStringList& regions = {});

/// A run streamed into the project file `project` as the control run `name`, laid out as
/// `layout` (runStreamLayout, docks/control_run_series.h).
ControlRunFile projectControlRun(const QString& project, TimeSeries layout, std::string name);

/// Runs a PI loop around a plant on a job of its own (jobs/job.h). Gains, setpoint and
/// anti-windup changed while it runs reach it through a pending change that the loop applies
/// before its next sample (the GUI never touches the controller); the samples come back through
/// a buffer reported at most 25 times a second (samplesArrived), and finished follows once the
/// loop's thread is done. Every sample is also written to the run's file (or into the project)
/// as it happens.
class ControlLoop : public QObject {
  Q_OBJECT

 public:
  explicit ControlLoop(QObject* parent = nullptr);
  /// Stops a running loop and waits for its thread (the job does).
  ~ControlLoop() override = default;

  /// Starts the loop: `plant` under a PI controller of `pi`, starting from `settings`, for
  /// `options` (its beforeSample, sink and scheduler are the job's; its setpoint is followed
  /// when `plan` says so) and `plan`, every sample appended to `file` (with the region column
  /// when scheduled: r, y, u, u_unsat, region in a CSV file; r, u, u_unsat, region, y in a
  /// project), which is closed at the end. A project that cannot be opened fails the run before
  /// its first sample, with the plant made safe. `expectedSamples` sizes the buffer. The job
  /// owns the plant and the writer until it finishes. Only while no loop runs.
  void start(std::unique_ptr<Plant> plant, ControlRunFile file, const PiOptions& pi,
             ClosedLoopOptions options, const ControlLoopSettings& settings,
             Eigen::Index expectedSamples, ControlLoopPlan plan = {});
  /// Asks the loop to stop after its current sample; finished follows. Never blocks.
  void stop();
  /// The newest settings, applied before the loop's next sample (a later call replaces them).
  void setPending(const ControlLoopSettings& settings);
  /// The changes applied to the running loop so far (empty between runs).
  std::vector<ControlLiveChange> liveChanges() const;

 signals:
  /// Samples recorded since the last report, and how many the run has recorded in all.
  void samplesArrived(const std::vector<airmotor::StepResponsePlot::Sample>& fresh,
                      Eigen::Index recorded);
  /// The loop ended (completed, stopped or failed; a record file that does not close makes a
  /// completed run failed) and its thread is done: the run and the changes applied while it ran.
  void finished(const airmotor::ClosedLoopRun& run,
                const std::vector<airmotor::ControlLiveChange>& changes);

 private:
  /// Reports the samples recorded since the last report.
  void report();
  void finish();

  // Shared with the loop's thread under mutex_: samples_, pending_, applied_, result_. The rest
  // is the GUI thread's.
  mutable std::mutex mutex_;
  std::vector<StepResponsePlot::Sample> samples_;
  std::optional<ControlLoopSettings> pending_;
  std::vector<ControlLiveChange> applied_;
  std::optional<ClosedLoopRun> result_;
  std::size_t shown_ = 0;  // samples reported by samplesArrived
  // Last: destroyed first, so the loop's thread has ended before the buffers go. A QThread: a
  // hardware backend waits for its device in a local event loop there.
  Job job_{nullptr, 40};  // 25 reports a second, however fast the loop runs
};

}  // namespace airmotor
