// The Control dock's running loop: the PI loop's thread, its sample buffer and its record file.
#include "docks/control_loop.h"

#include <QDateTime>
#include <QDir>
#include <span>
#include <string>

#include "control/gain_schedule.h"
#include "io/csv_stream.h"
#include "io/record_writer.h"
#include "plant/actuator.h"

namespace airmotor {

Result<ControlRunFile> openControlRunFile(const QString& folder, int number, const Plant& plant,
                                          const ControlLoopSettings& s, const InputRange& limits,
                                          const QString& profile, const QStringList& regions) {
  const SignalInfo in = plant.input(), out = plant.output();
  std::vector<Channel> outputs{{"y", out.unit, {}}, {"u", in.unit, {}}, {"u_unsat", in.unit, {}}};
  if (!regions.isEmpty()) outputs.push_back({"region", "", {}});
  Result<TimeSeries> layout = TimeSeries::create(plant.ts(), {{"r", out.unit, {}}}, outputs);
  if (!layout) return layout.error();
  TimeSeries head = *layout;
  if (!profile.isEmpty()) head = head.withMetadata("profile", profile.toStdString());
  if (!regions.isEmpty()) head = head.withMetadata("regions", regions.join(',').toStdString());
  QDir().mkpath(folder);
  const QString path = QDir(folder).filePath(
      QStringLiteral("control-%1-run%2.csv")
          .arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss-zzz")))
          .arg(number));
  Result<std::unique_ptr<CsvStreamWriter>> writer = CsvStreamWriter::open(
      path, withActuatorOf(head.withMetadata("source", "airmotor-workbench control dock")
                               .withMetadata("plant", plant.name())
                               .withMetadata("kp", std::to_string(s.kp))
                               .withMetadata("ki", std::to_string(s.ki))
                               .withMetadata("anti_windup", antiWindupName(s.antiWindup))
                               .withMetadata("limit", std::to_string(limits.min) + ":" +
                                                          std::to_string(limits.max)),
                           plant));
  if (!writer) return writer.error();
  return ControlRunFile{path, std::move(writer).value(), {}, {}};
}

ControlRunFile projectControlRun(const QString& project, TimeSeries layout, std::string name) {
  return ControlRunFile{project, nullptr, std::move(layout), std::move(name)};
}

ControlLoop::ControlLoop(QObject* parent) : QObject(parent) {
  connect(&job_, &Job::progressed, this, &ControlLoop::report);
  connect(&job_, &Job::finished, this, &ControlLoop::finish);
}

void ControlLoop::start(std::unique_ptr<Plant> plant, ControlRunFile file, const PiOptions& pi,
                        ClosedLoopOptions loop, const ControlLoopSettings& s,
                        Eigen::Index expectedSamples, ControlLoopPlan plan) {
  Q_ASSERT(!job_.isRunning());
  {
    std::lock_guard lock(mutex_);
    samples_.clear();
    samples_.reserve(std::size_t(std::max<Eigen::Index>(expectedSamples, 0)));
    pending_.reset();
    applied_.clear();
    result_.reset();
  }
  shown_ = 0;
  // Shared, so that the work can be copied into a std::function; only the loop's thread uses them.
  std::shared_ptr<Plant> plantShared = std::move(plant);
  std::shared_ptr<RecordWriter> writerShared = std::move(file.writer);
  const bool project = !writerShared;
  job_.start([this, plant = std::move(plantShared), writer = std::move(writerShared), pi, loop, s,
              project, path = file.path, layout = std::move(file.layout),
              name = std::move(file.name), scheduler = std::move(plan.scheduler),
              profile = plan.profile](std::stop_token stop) mutable {
    if (project) {
      Result<std::unique_ptr<RecordWriter>> opened =
          openRecordWriter(path, layout, name, 0.1, RecordKind::ControlRun);
      if (!opened) {
        ClosedLoopRun failed;
        failed.loop.safeStop = plant->makeSafe();
        failed.loop.end = LoopEnd::Failed;
        failed.loop.message = opened.message();
        std::lock_guard lock(mutex_);
        result_ = std::move(failed);
        return Status{};
      }
      writer = std::move(opened).value();
    }
    PiController controller(pi);
    ControlLoopSettings current = s;
    // On the loop's thread, before each sample: the GUI's newest settings, if any.
    loop.beforeSample = [this, &current, profile](Eigen::Index k, double t, PiController& c,
                                                  double& r) {
      std::optional<ControlLoopSettings> next;
      {
        std::lock_guard lock(mutex_);
        next.swap(pending_);
      }
      if (next) {
        if (next->kp != current.kp || next->ki != current.ki) c.setGains(next->kp, next->ki);
        if (next->antiWindup != current.antiWindup || next->tt != current.tt)
          c.setAntiWindup(next->antiWindup, next->tt);
        if (next->kp != current.kp || next->ki != current.ki ||
            next->setpoint != current.setpoint || next->antiWindup != current.antiWindup ||
            next->tt != current.tt) {
          current = *next;
          std::lock_guard lock(mutex_);
          applied_.push_back(
              {k, t, current.kp, current.ki, current.setpoint, current.antiWindup, current.tt});
        }
      }
      if (!profile) r = current.setpoint;
    };
    loop.scheduler = scheduler.get();
    loop.sink = [this, &writer, project, &scheduler](double t, double r, double y, double u,
                                                     double uUnsat) -> Status {
      // The layout's order: a CSV file's columns are t,r,y,u,u_unsat[,region] (as `airmotor
      // control` writes), a project's control run has the inputs r, u, u_unsat[, region] before
      // the output y.
      const int region = scheduler ? scheduler->lastRegion() : -1;
      const double g = region;
      const double csvRow[] = {r, y, u, uUnsat, g}, projectRow[] = {r, u, uUnsat, g, y},
                   projectPlain[] = {r, u, uUnsat, y};
      const std::span<const double> row = project
                                              ? (scheduler ? std::span<const double>(projectRow)
                                                           : std::span<const double>(projectPlain))
                                              : std::span<const double>(csvRow, scheduler ? 5 : 4);
      if (Status st = writer->append(t, row); !st) return st;
      {
        std::lock_guard lock(mutex_);
        samples_.push_back({t, r, y, u, uUnsat, region});
      }
      job_.notify();
      return {};
    };
    ClosedLoopRun run = runClosedLoop(*plant, controller, loop, stop);
    if (Status st = writer->close(); !st && run.loop.end == LoopEnd::Completed) {
      run.loop.end = LoopEnd::Failed;
      run.loop.message = st.message();
    }
    plant.reset();
    writer.reset();  // on this thread, where a project's SQL connection lives
    std::lock_guard lock(mutex_);
    result_ = std::move(run);
    return Status{};
  });
}

void ControlLoop::stop() {
  job_.requestStop();
}

void ControlLoop::setPending(const ControlLoopSettings& settings) {
  std::lock_guard lock(mutex_);
  pending_ = settings;
}

std::vector<ControlLiveChange> ControlLoop::liveChanges() const {
  std::lock_guard lock(mutex_);
  return applied_;
}

void ControlLoop::report() {
  std::vector<StepResponsePlot::Sample> fresh;
  {
    std::lock_guard lock(mutex_);
    fresh.assign(samples_.begin() + std::ptrdiff_t(shown_), samples_.end());
    shown_ = samples_.size();
  }
  emit samplesArrived(fresh, Eigen::Index(shown_));
}

// The loop's thread has ended: the last samples, then the run.
void ControlLoop::finish() {
  report();
  ClosedLoopRun run;
  std::vector<ControlLiveChange> changes;
  {
    std::lock_guard lock(mutex_);
    run = std::move(*result_);
    result_.reset();
    changes = std::move(applied_);
    applied_.clear();
    pending_.reset();
    samples_.clear();
  }
  emit finished(run, changes);
}

}  // namespace airmotor
