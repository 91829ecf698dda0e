#pragma once
// The workbench's one background-job type (issue 20, item 1): work off the GUI thread, with a
// stop token, its progress delivered to the GUI thread at a bounded rate, and an end reported
// once. Every long operation of the workbench runs on it: training, the sampled loops
// (jobs/loop_job.h), validation, file reading and writing (startTask below).

#include <QObject>
#include <QString>
#include <QThread>
#include <QTimer>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <stop_token>
#include <type_traits>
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
  /// How the work's thread competes for the cores. Background (computation: training,
  /// validation, sweeps) runs at a lower scheduling priority than the GUI thread, as do the
  /// threads it starts (Linux: nice +10 for the thread, which its threads inherit), so that
  /// the window stays responsive on shared cores. Normal for sampled loops (acquisition,
  /// control), whose samples are due on time, and for file work.
  enum class Priority { Normal, Background };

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
  /// The next start()'s priority (Normal until set).
  void setPriority(Priority priority) { priority_ = priority; }
  Priority priority() const { return priority_; }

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
  Priority priority_ = Priority::Normal;
  quint64 generation_ = 0;  ///< which start() the thread's end belongs to
};

/// The one-shot form (reading or writing a file, checking a device): runs `compute()` on the
/// job's thread, then `done(value)` on the GUI thread as the job ends (from `finished`, so the
/// job is free again and `done` may start it anew); false when the job is running. `compute`
/// gets no stop token: a file half written is worse than a wait, so the destructor and
/// stopAndWait() wait for it, and stopAndWait() still delivers its value.
template <class Compute, class Done>
bool startTask(Job& job, Compute compute, Done done) {
  using Value = std::invoke_result_t<Compute&>;
  if (job.isRunning()) return false;
  auto value = std::make_shared<std::optional<Value>>();
  QObject::connect(
      &job, &Job::finished, &job, [value, done] { done(std::move(**value)); },
      Qt::SingleShotConnection);
  return job.start([value, compute = std::move(compute)](std::stop_token) {
    value->emplace(compute());
    return Status{};
  });
}

}  // namespace airmotor
