#include "jobs/job.h"

#include <utility>

#if defined(__linux__)
#include <sys/resource.h>
#include <unistd.h>
#endif

namespace airmotor {
namespace {

// Lowers the calling thread's scheduling priority for good (raising it again needs a
// privilege): on Linux its nice value, which the threads it creates inherit; elsewhere Qt's.
void lowerThisThread() {
#if defined(__linux__)
  (void)setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 10);
#else
  QThread::currentThread()->setPriority(QThread::LowPriority);
#endif
}

}  // namespace

Job::Job(QObject* parent, int intervalMs) : QObject(parent) {
  timer_.setInterval(intervalMs);
  connect(&timer_, &QTimer::timeout, this, [this] {
    if (deliver()) emit progressed();
  });
}

Job::~Job() {
  if (thread_) {
    requestStop();
    thread_->wait();
  }
}

bool Job::start(Work work) {
  if (running_) return false;
  if (thread_) thread_->wait();  // a finished thread whose end is being reported
  stop_ = std::stop_source();
  {
    std::lock_guard lock(mutex_);
    pending_.clear();
    notified_ = false;
    result_.reset();
  }
  thread_.reset(QThread::create([this, work = std::move(work), stop = stop_.get_token(),
                                 background = priority_ == Priority::Background] {
    if (background) lowerThisThread();
    Status status = work(stop);
    std::lock_guard lock(mutex_);
    result_ = std::move(status);
  }));
  // Emitted on the worker's thread as it ends; complete() runs on this object's thread. An end
  // that stopAndWait() already reported stays queued: the generation tells it from this run's.
  const quint64 generation = ++generation_;
  connect(
      thread_.get(), &QThread::finished, this,
      [this, generation] {
        if (generation == generation_) complete();
      },
      Qt::QueuedConnection);
  running_ = true;
  timer_.start();
  thread_->start();
  return true;
}

void Job::requestStop() {
  stop_.request_stop();
}

void Job::stopAndWait() {
  if (!running_) return;
  requestStop();
  complete();
}

void Job::post(std::function<void()> deliver) {
  std::lock_guard lock(mutex_);
  pending_.push_back(std::move(deliver));
}

void Job::notify() {
  std::lock_guard lock(mutex_);
  notified_ = true;
}

bool Job::deliver() {
  std::vector<std::function<void()>> batch;
  bool notified = false;
  {
    std::lock_guard lock(mutex_);
    batch.swap(pending_);
    std::swap(notified, notified_);
  }
  for (const std::function<void()>& f : batch)
    f();
  return notified || !batch.empty();
}

void Job::complete() {
  if (!running_) return;
  timer_.stop();
  thread_->wait();
  if (deliver()) emit progressed();
  Status status;
  {
    std::lock_guard lock(mutex_);
    status = result_.value_or(Status{});
    result_.reset();
  }
  running_ = false;
  if (status)
    emit finished();
  else
    emit failed(QString::fromStdString(status.message()));
}

}  // namespace airmotor
