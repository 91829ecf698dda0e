#pragma once

#include <QObject>
#include <QString>
#include <memory>
#include <mutex>
#include <stop_token>
#include <utility>
#include <vector>

#include "jobs/job.h"
#include "plant/actuator.h"
#include "plant/sample_loop.h"
#include "signal/time_series.h"

namespace airmotor {

class RecordWriter;

/// Runs a sampled loop (plant + input source) on a thread of its own, off the GUI thread, and
/// reports to the GUI at a bounded rate: `updated` at most `updateHz` times a second while it
/// runs, then `finished` once. Every sample is also written to `recordPath` as it arrives (a
/// CSV file, or a data set named `recordName` in a project file: io/record_writer.h), so a
/// crash of the workbench loses at most the last tenth of a second. The record has the columns
/// t, u, y in the plant's units, and the plant's actuator in its metadata (plant/actuator.h).
class LoopJob : public QObject {
  Q_OBJECT

 public:
  explicit LoopJob(QObject* parent = nullptr);
  /// Stops a running loop and waits for its thread.
  ~LoopJob() override;

  /// Starts the loop; fails (message naming the file) when the record file cannot be created or
  /// a loop is already running. The job owns the plant until it finishes. A project file is
  /// opened on the loop's thread (its SQL connection belongs there): a failure to open it ends
  /// the run at once, reported by `finished`.
  /// `metadata` goes into the record (file and recordSoFar) beside "source": what `airmotor
  /// acquire` records too ("signal", "seed", "plant"), so that a lab exercise's grader can tell
  /// the excitation and replay the run (io/lab_checks.h).
  Status start(std::unique_ptr<Plant> plant, InputSource source, SampleLoopOptions options,
               const QString& recordPath, double updateHz = 20.0,
               const std::string& recordName = {},
               std::vector<std::pair<std::string, std::string>> metadata = {});
  /// Asks the loop to stop after the current sample; `finished` follows.
  void stop();
  bool isRunning() const { return job_.isRunning(); }

  /// The samples recorded so far (t, u, y), safe to call at any time from the GUI thread.
  TimeSeries recordSoFar() const;
  Eigen::Index samplesDone() const;
  Eigen::Index samplesTotal() const { return total_; }
  const QString& recordPath() const { return recordPath_; }

 signals:
  /// New samples are available (bounded rate).
  void updated(Eigen::Index done, Eigen::Index total);
  /// The loop ended; `record` holds every sample, `summary` how it ended.
  void finished(const airmotor::TimeSeries& record, const airmotor::SampleLoopSummary& summary);

 private:
  void complete();
  /// A record with "source", the start's metadata and the actuator.
  TimeSeries labelled(const TimeSeries& record) const;

  std::vector<std::pair<std::string, std::string>> metadata_;
  mutable std::mutex mutex_;
  std::vector<LoopSample> samples_;  // guarded by mutex_
  SampleLoopSummary summary_;        // written by the thread before done_ is set
  std::unique_ptr<Plant> plant_;
  std::unique_ptr<RecordWriter> writer_;
  SignalInfo input_, output_;
  double ts_ = 1.0;
  std::string plantName_;
  Actuator actuator_;  // the plant's, recorded with the data (issue 19)
  Eigen::Index total_ = 0;
  QString recordPath_;
  // On a QThread (jobs/job.h): a hardware backend waits for its device in a local event loop on
  // the thread that opened it (the loop's), which needs Qt's event dispatcher there.
  Job job_;
};

}  // namespace airmotor
