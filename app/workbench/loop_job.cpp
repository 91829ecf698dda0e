#include "workbench/loop_job.h"

#include "io/record_writer.h"

namespace airmotor {

LoopJob::LoopJob(QObject* parent) : QObject(parent) {
  qRegisterMetaType<TimeSeries>();
  qRegisterMetaType<SampleLoopSummary>();
  connect(&timer_, &QTimer::timeout, this, &LoopJob::poll);
}

LoopJob::~LoopJob() {
  if (thread_) {
    stop_.request_stop();
    thread_->wait();
  }
}

Status LoopJob::start(std::unique_ptr<Plant> plant, InputSource source, SampleLoopOptions options,
                      const QString& recordPath, double updateHz, const std::string& recordName) {
  if (running_) return Error{"a run is already in progress"};
  if (thread_) thread_->wait();
  input_ = plant->input();
  output_ = plant->output();
  ts_ = plant->ts();
  plantName_ = plant->name();
  actuator_ = actuatorOf(*plant);
  Result<TimeSeries> layout = loopRecord(ts_, input_, output_);
  if (!layout) return layout.error();
  const TimeSeries recordLayout =
      withActuator(layout->withMetadata("source", plantName_), actuator_);
  writer_.reset();
  const bool project = isProjectPath(recordPath);
  if (!project) {
    Result<std::unique_ptr<RecordWriter>> writer = openRecordWriter(recordPath, recordLayout, {});
    if (!writer) return writer.error();
    writer_ = std::move(writer).value();
  }
  plant_ = std::move(plant);
  recordPath_ = recordPath;
  total_ = options.samples;
  {
    std::lock_guard lock(mutex_);
    samples_.clear();
    samples_.reserve(static_cast<std::size_t>(total_));
    done_ = false;
  }
  // The sink runs on the loop's thread: the sample goes to disk first, then to the GUI's buffer.
  options.sink = [this](const LoopSample& s) -> Status {
    const double row[] = {s.u, s.y};
    if (Status st = writer_->append(s.t, row); !st) return st;
    std::lock_guard lock(mutex_);
    samples_.push_back(s);
    return {};
  };
  running_ = true;
  stop_ = std::stop_source();
  thread_.reset(QThread::create([this, source = std::move(source), options,
                                 stop = stop_.get_token(), project, recordLayout, recordName] {
    SampleLoopSummary summary;
    if (project) {
      Result<std::unique_ptr<RecordWriter>> writer =
          openRecordWriter(recordPath_, recordLayout, recordName);
      if (!writer) {
        summary.end = LoopEnd::Failed;
        summary.message = writer.message();
        plant_->makeSafe();
        std::lock_guard lock(mutex_);
        summary_ = summary;
        done_ = true;
        return;
      }
      writer_ = std::move(writer).value();
    }
    summary = runSampleLoop(*plant_, source, options, stop);
    // A record cut short stays interrupted in a project file.
    const Status st =
        summary.end == LoopEnd::Completed ? writer_->close() : writer_->closeInterrupted();
    writer_.reset();  // on this thread, where its SQL connection lives
    if (!st && summary.end == LoopEnd::Completed) {
      summary.end = LoopEnd::Failed;
      summary.message = st.message();
    }
    std::lock_guard lock(mutex_);
    summary_ = summary;
    done_ = true;
  }));
  thread_->start();
  timer_.start(static_cast<int>(1000.0 / updateHz));
  return {};
}

void LoopJob::stop() {
  if (running_) stop_.request_stop();
}

Eigen::Index LoopJob::samplesDone() const {
  std::lock_guard lock(mutex_);
  return static_cast<Eigen::Index>(samples_.size());
}

TimeSeries LoopJob::recordSoFar() const {
  std::lock_guard lock(mutex_);
  const auto n = static_cast<Eigen::Index>(samples_.size());
  Eigen::VectorXd u(n), y(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    u[k] = samples_[static_cast<std::size_t>(k)].u;
    y[k] = samples_[static_cast<std::size_t>(k)].y;
  }
  Result<TimeSeries> record = loopRecord(ts_, input_, output_, std::move(u), std::move(y));
  if (!record) return {};
  return withActuator(record->withMetadata("source", plantName_), actuator_);
}

void LoopJob::poll() {
  bool done = false;
  {
    std::lock_guard lock(mutex_);
    done = done_;
  }
  emit updated(samplesDone(), total_);
  if (done) complete();
}

void LoopJob::complete() {
  timer_.stop();
  thread_->wait();
  running_ = false;
  plant_.reset();
  writer_.reset();
  emit finished(recordSoFar(), summary_);
}

}  // namespace airmotor
