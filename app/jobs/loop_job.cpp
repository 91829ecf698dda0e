#include "jobs/loop_job.h"

#include "io/record_writer.h"

namespace airmotor {

LoopJob::LoopJob(QObject* parent) : QObject(parent) {
  qRegisterMetaType<TimeSeries>();
  qRegisterMetaType<SampleLoopSummary>();
  connect(&job_, &Job::progressed, this, [this] { emit updated(samplesDone(), total_); });
  connect(&job_, &Job::finished, this, &LoopJob::complete);
}

LoopJob::~LoopJob() = default;  // job_ stops the loop and waits for its thread

Status LoopJob::start(std::unique_ptr<Plant> plant, InputSource source, SampleLoopOptions options,
                      const QString& recordPath, double updateHz, const std::string& recordName,
                      std::vector<std::pair<std::string, std::string>> metadata) {
  if (job_.isRunning()) return Error{"a run is already in progress"};
  input_ = plant->input();
  output_ = plant->output();
  ts_ = plant->ts();
  plantName_ = plant->name();
  actuator_ = actuatorOf(*plant);
  metadata_ = std::move(metadata);
  Result<TimeSeries> layout = loopRecord(ts_, input_, output_);
  if (!layout) return layout.error();
  const TimeSeries recordLayout = labelled(*layout);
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
  }
  // The sink runs on the loop's thread: the sample goes to disk first, then to the GUI's buffer.
  options.sink = [this](const LoopSample& s) -> Status {
    const double row[] = {s.u, s.y};
    if (Status st = writer_->append(s.t, row); !st) return st;
    {
      std::lock_guard lock(mutex_);
      samples_.push_back(s);
    }
    job_.notify();
    return {};
  };
  job_.setInterval(static_cast<int>(1000.0 / updateHz));
  job_.start([this, source = std::move(source), options, project, recordLayout,
              recordName](std::stop_token stop) {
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
        return Status{};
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
    return Status{};
  });
  return {};
}

void LoopJob::stop() {
  job_.requestStop();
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
  return labelled(*record);
}

TimeSeries LoopJob::labelled(const TimeSeries& record) const {
  TimeSeries out = record.withMetadata("source", plantName_);
  for (const auto& [key, value] : metadata_)
    out = out.withMetadata(key, value);
  return withActuator(out, actuator_);
}

void LoopJob::complete() {
  emit updated(samplesDone(), total_);
  plant_.reset();
  writer_.reset();
  emit finished(recordSoFar(), summary_);
}

}  // namespace airmotor
