// The Control dock's kept runs: the overlay, the metrics table's rows and the runs' texts.
#include "docks/control_run_history.h"

#include <QDir>
#include <cmath>

#include "plot/step_metrics_table.h"
#include "plot/step_response_plot.h"
#include "plot/value_text.h"
#include "validate/metrics.h"

namespace airmotor {
namespace {

// An anti-windup mode as a run started; one changed while it ran follows an arrow.
QString runModeText(AntiWindup start, AntiWindup end) {
  QString mode = QString::fromLatin1(antiWindupName(start));
  if (end != start) mode += QStringLiteral("→") + QString::fromLatin1(antiWindupName(end));
  return mode;
}

}  // namespace

// What a run followed besides its gains, for its row's tooltip (empty for a plain step).
QString ControlRunHistory::schedulePartText(const ControlRunRecord& run) {
  QString text;
  if (!run.profile.isEmpty()) text += tr("\nSetpoint profile %1").arg(run.profile);
  if (!run.regions.isEmpty())
    text += tr("\nGain schedule on the %1: %2")
                .arg(run.schedule && run.schedule->variable == ScheduleVariable::Measurement
                         ? tr("measurement")
                         : tr("setpoint"),
                     run.regions.join(QStringLiteral(", ")));
  return text;
}

ControlRunHistory::ControlRunHistory(StepResponsePlot* plot, StepMetricsTable* table)
    : plot_(plot), table_(table) {}

int ControlRunHistory::add(ControlRunRecord run) {
  plot_->finishRun(run.name);
  runs_.push_back(std::move(run));
  addTableRow(runs_.back());
  return int(runs_.size()) - 1;
}

void ControlRunHistory::addDrawn(ControlRunRecord run) {
  const ClosedLoopRun& r = run.result;
  const Eigen::Index n = r.y.size();
  plot_->setSignals(run.input, run.output);
  if (runs_.empty()) table_->setUnits(run.input, run.output);
  plot_->beginRun(run.name, n > 0 ? double(n) * run.ts : run.ts, run.limits.min, run.limits.max,
                  run.regions);
  const bool regions = r.region.size() == n && !run.regions.isEmpty();
  std::vector<StepResponsePlot::Sample> samples(static_cast<std::size_t>(n));
  for (Eigen::Index k = 0; k < n; ++k)
    samples[std::size_t(k)] = {r.t[k], r.r[k],      r.y[k],
                               r.u[k], r.uUnsat[k], regions ? r.region[k] : -1};
  plot_->appendSamples(samples);
  plot_->finishRun(run.name);
  runs_.push_back(std::move(run));
  addTableRow(runs_.back());
}

void ControlRunHistory::clear() {
  runs_.clear();
  table_->clearRuns();
  plot_->clearRuns();
}

// The run's row: its settings as it started and, where changed while it ran, as it ended.
void ControlRunHistory::addTableRow(const ControlRunRecord& run) {
  const int row = table_->rowCount();
  StepMetricsRow r;
  r.name = tr("Run %1").arg(row + 1);
  r.colour = plot_->runColour(row);
  r.toolTip = tr("%1\nRecorded in %2").arg(run.name, QDir::toNativeSeparators(run.recordPath));
  r.plant = run.plant;
  r.kp = r.kpEnd = run.kp;
  r.ki = r.kiEnd = run.ki;
  AntiWindup modeEnd = run.antiWindup;
  if (!run.changes.empty()) {
    r.kpEnd = run.changes.back().kp;
    r.kiEnd = run.changes.back().ki;
    modeEnd = run.changes.back().antiWindup;
  }
  // A switched schedule's gains as it ended: those of the last region in force.
  const Eigen::VectorXi& region = run.result.region;
  if (run.schedule && run.schedule->blend == ScheduleBlend::Switched && region.size() > 0 &&
      region[region.size() - 1] >= 0 &&
      std::size_t(region[region.size() - 1]) < run.schedule->points.size()) {
    const ScheduledPoint& last = run.schedule->points[std::size_t(region[region.size() - 1])];
    r.kpEnd = last.kp;
    r.kiEnd = last.ki;
  }
  r.toolTip += schedulePartText(run);
  r.antiWindup = runModeText(run.antiWindup, modeEnd);
  r.limits = run.limits;
  r.setpoint = run.setpoint;
  r.metrics = run.result.metrics;
  switch (run.result.loop.end) {
    case LoopEnd::Completed:
      r.end = tr("completed");
      break;
    case LoopEnd::Cancelled:
      r.end = tr("stopped");
      break;
    case LoopEnd::Failed:
      r.end = tr("failed");
      break;
  }
  r.endToolTip = QString::fromStdString(run.result.loop.message);
  table_->setUnits(run.input, run.output);
  table_->addRun(r);
}

QString ControlRunHistory::runName(int number, const ControlLoopSettings& start,
                                   const ControlLoopSettings& end, const QStringList& regions) {
  if (!regions.isEmpty())
    return tr("Run %1: schedule %2, %3")
        .arg(number)
        .arg(regions.join(QLatin1Char('/')), runModeText(start.antiWindup, end.antiWindup));
  const auto value = [](double a, double b) {
    return a == b ? airmotor::shortNumber(a)
                  : QStringLiteral("%1→%2").arg(airmotor::shortNumber(a), airmotor::shortNumber(b));
  };
  return tr("Run %1: Kp %2, Ki %3, %4")
      .arg(number)
      .arg(value(start.kp, end.kp), value(start.ki, end.ki),
           runModeText(start.antiWindup, end.antiWindup));
}

QString ControlRunHistory::endText(const ControlRunRecord& record, const QString& counters) {
  const ClosedLoopRun& run = record.result;
  const QString path = QDir::toNativeSeparators(record.recordPath);
  const auto samples = run.y.size();
  const double seconds = double(samples) * record.ts;
  QString text;
  switch (run.loop.end) {
    case LoopEnd::Completed:
      text = tr("%1 completed: overshoot %2 %, ITAE %3; %4 samples in %5")
                 .arg(record.name, shortNumber(run.metrics.overshootPercent),
                      shortNumber(run.metrics.itae))
                 .arg(samples)
                 .arg(path + counters);
      break;
    case LoopEnd::Cancelled:
      text = tr("%1 stopped after %2 s; the plant was left safe. %3 samples in %4")
                 .arg(record.name, shortNumber(seconds))
                 .arg(samples)
                 .arg(path + counters);
      break;
    case LoopEnd::Failed:
      text = tr("%1 failed: %2. The plant was left safe; the %3 samples before it are in %4")
                 .arg(record.name, QString::fromStdString(run.loop.message))
                 .arg(samples)
                 .arg(path + counters);
      break;
  }
  if (std::isfinite(record.outsideTrainingShare) && record.outsideTrainingShare > 0.0)
    text = tr("Warning: %1 % of the run drove the model where its training data was "
              "not (outside its range, or where the data hardly went): its response "
              "there is a guess. %2")
               .arg(shortNumber(100.0 * record.outsideTrainingShare), text);
  return text;
}

double ControlRunHistory::closedLoopFit(const ControlRunRecord& reference,
                                        const ControlRunRecord& run) {
  const Eigen::Index n = std::min(reference.result.y.size(), run.result.y.size());
  if (n <= 0) return std::numeric_limits<double>::quiet_NaN();
  Result<ErrorMetrics> m =
      errorMetrics(run.result.y.head(n), reference.result.y.head(n), run.ts > 0.0 ? run.ts : 1.0);
  return m ? m->fitPercent : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace airmotor
