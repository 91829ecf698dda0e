#pragma once
// The workbench's one background-job type (issue 20, item 1): work off the GUI thread, with a
// stop token, its progress delivered to the GUI thread at a bounded rate, and an end reported
// once. The Training and ANFIS docks and the sampled loops (jobs/loop_job.h) run on it.

#include <QObject>
#include <QString>
#include <QThread>
#include <QTimer>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <stop_token>
#include <vector>

#include "common/result.h"

namespace airmotor {

/// Runs `work` on a QThread of its own -- always a QThread, not a std::thread: a hardware
/// backend waits for its device in a local event loop on the thread that opened it, which needs
/// Qt's event dispatcher there. What the work posts runs on the GUI thread (the job's thread) in
/// the order posted, in batches at most every `intervalMs`, each batch followed by `progressed`.
/// When the work returns, whatever it posted has run, then `finished` (it returned ok) or
/// `failed` (its message) is emitted, once. The destructor requests a stop and waits: a dock
/// that holds its job as its last member never has a worker outlive it.
class Job : public QObject {
  Q_OBJECT

 public:
  using Work = std::function<Status(std::stop_token)>;

  explicit Job(QObject* parent = nullptr, int intervalMs = 50);
  ~Job() override;

  /// Starts `work`; false when a job is running.
  bool start(Work work);
  /// Asks the work to stop (its stop token); `finished` or `failed` follows when it returns.
  void requestStop();
  /// Asks the work to stop, waits for it, and reports its end now: what it posted runs, then
  /// `finished` or `failed`, before this returns (a dialog closing on its running job).
  void stopAndWait();
  /// Whether a job was started and has not reported its end yet.
  bool isRunning() const { return running_; }
  /// From the worker, any number of times: `deliver` runs on the GUI thread at the next batch.
  void post(std::function<void()> deliver);
  /// From the worker: progress that needs no delivery (the GUI reads a shared buffer itself);
  /// the next batch emits `progressed` even if nothing was posted.
  void notify();
  /// The longest wait between batches, ms (before start()).
  void setInterval(int ms) { timer_.setInterval(ms); }

 signals:
  void progressed();
  void finished();
  void failed(const QString& message);

 private:
  /// Runs the pending deliveries; whether there were any (or a notify()).
  bool deliver();
  void complete();

  std::mutex mutex_;
  std::vector<std::function<void()>> pending_;  // guarded by mutex_
  bool notified_ = false;                       // guarded by mutex_
  std::optional<Status> result_;                // guarded by mutex_
  std::unique_ptr<QThread> thread_;
  std::stop_source stop_;
  QTimer timer_;
  bool running_ = false;
  quint64 generation_ = 0;  ///< which start() the thread's end belongs to
};

}  // namespace airmotor
