// The Control dock's runs: starting the loop from the dock's settings, following it, keeping
// what it recorded, and repeating the last run's controller on another plant (the comparison).
#include "docks/control_dock.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <cmath>
#include <limits>

#include "common/numbers.h"
#include "docks/control_run_series.h"
#include "docks/hardware_panel.h"
#include "io/csv_stream.h"
#include "plot/value_text.h"

namespace airmotor {

// ---- Runs -----------------------------------------------------------------------------------

bool ControlDock::start() {
  const auto fail = [this](const QString& message) {
    status_->setText(message);
    return false;
  };
  if (running_) return fail(tr("A run is going; stop it first."));
  const ControlPlantEntry* entry = plants_.current();
  if (!entry) return fail(tr("Choose a plant first."));
  if (entry->hardware && !hardware_->isConnected())
    return fail(tr("Connect to the rig first (%1).").arg(hardware_->stateText()));
  Result<InputRange> limits = currentLimits();
  if (!limits) return fail(QString::fromStdString(limits.message()));
  const auto seed = static_cast<std::uint64_t>(seed_->value());
  Result<std::unique_ptr<Plant>> opened = entry->open(seed);
  if (!opened) return fail(QString::fromStdString(opened.message()));
  const Plant& plant = **opened;
  const Settings s = currentSettings();
  const PiOptions pi = loopPiOptions(plant, s.kp, s.ki, *limits, s.antiWindup, s.tt);
  if (std::string e = pi.validate(); !e.empty()) return fail(QString::fromStdString(e));

  const int number = runs_.count() + 1;
  const SignalInfo in = plant.input(), out = plant.output();
  live_ = RunRecord{};
  liveCoverage_ = entry->data.coverage;
  live_.plant = entry->label;
  live_.kp = s.kp;
  live_.ki = s.ki;
  live_.setpoint = s.setpoint;
  live_.antiWindup = s.antiWindup;
  live_.tt = s.tt;
  live_.limits = *limits;
  live_.input = in;
  live_.output = out;
  live_.ts = plant.ts();
  live_.name = ControlRunHistory::runName(number, s, s);

  // Every sample goes to disk as it happens: into the project file when there is one, else a
  // CSV file in the run folder (t,r,y,u,u_unsat, as `airmotor control` writes).
  ControlRunFile file;
  QString path;
  if (!projectFile_.isEmpty()) {
    const std::string name = "run " + std::to_string(number);
    path = tr("%1 (control run '%2')").arg(projectFile_, QString::fromStdString(name));
    live_.recordPath = path;
    Result<TimeSeries> layout = runStreamLayout(live_, plant);
    if (!layout) return fail(QString::fromStdString(layout.message()));
    file = projectControlRun(projectFile_, std::move(layout).value(), name);
  } else {
    Result<ControlRunFile> csv = openControlRunFile(runFolder_, number, plant, s, *limits);
    if (!csv) return fail(QString::fromStdString(csv.message()));
    file = std::move(csv).value();
    path = file.path;
    live_.recordPath = path;
  }
  startSettings_ = s;
  plannedSamples_ = std::llround(duration_->value() / plant.ts());

  ClosedLoopOptions loop;
  loop.duration = duration_->value();
  loop.setpoint = [r = s.setpoint](double) { return r; };
  loop.realtime = entry->hardware || paced_->isChecked();
  plot_->setSignals(in, out);
  const int index = plot_->beginRun(live_.name, loop.duration, limits->min, limits->max);
  loop_.start(std::move(opened).value(), std::move(file), pi, loop, s, plannedSamples_);
  setRunning(true);
  status_->setText(tr("%1 on %2; recording to %3")
                       .arg(live_.name, entry->label, QDir::toNativeSeparators(path)));
  emit runStarted(index);
  return true;
}

void ControlDock::stop() {
  if (running_) loop_.stop();
}

void ControlDock::setRunning(bool running) {
  running_ = running;
  if (!running && plantPending_) plantChanged();
  start_->setEnabled(!running);
  compare_->setEnabled(!running && !runs_.empty());
  stop_->setEnabled(running);
  for (QWidget* w :
       std::initializer_list<QWidget*>{plant_, load_, limit_, duration_, paced_, seed_, clear_})
    w->setEnabled(!running);
  hardware_->setRunning(running);
  if (!running && isHardware()) {
    paced_->setEnabled(false);
    seed_->setEnabled(false);
  }
}

// Hands the new samples to the plot (the loop ends the run once its result is in).
void ControlDock::samplesArrived(const std::vector<StepResponsePlot::Sample>& fresh,
                                 Eigen::Index recorded) {
  plot_->appendSamples(fresh);
  if (isHardware()) hardware_->showCounters(recorded);
  if (plannedSamples_ > 0)
    progress_->setValue(int(std::min<Eigen::Index>(1000, 1000 * recorded / plannedSamples_)));
}

void ControlDock::finishRun(const ClosedLoopRun& run, const std::vector<LiveChange>& changes) {
  live_.result = run;
  live_.changes = changes;
  setRunning(false);
  if (!liveCoverage_.empty() && live_.result.y.size() > 0)
    live_.outsideTrainingShare =
        liveCoverage_.outsideShare(Eigen::MatrixXd(live_.result.u), live_.result.y);
  const auto samples = live_.result.y.size();
  const QString counters =
      isHardware() ? QStringLiteral(" (") + hardware_->runEnded(run.loop, samples) + ")" : "";
  if (samples == 0) {
    plot_->discardLiveRun();
    status_->setText(
        tr("The run recorded nothing: %1").arg(QString::fromStdString(run.loop.message)));
    emit runFinished(-1);
    return;
  }
  Settings end = startSettings_;
  if (!live_.changes.empty()) {
    const LiveChange& c = live_.changes.back();
    end.kp = c.kp;
    end.ki = c.ki;
    end.antiWindup = c.antiWindup;
  }
  live_.name = ControlRunHistory::runName(runs_.count() + 1, startSettings_, end);
  const int index = runs_.add(live_);
  status_->setText(ControlRunHistory::endText(live_, counters));
  emit runFinished(index);
}

void ControlDock::addRun(RunRecord run) {
  runs_.addDrawn(std::move(run));
}

void ControlDock::clearRuns() {
  if (running_) return;
  runs_.clear();
  compare_->setEnabled(false);
  status_->setText(
      tr("Cleared the runs; their records stay in %1")
          .arg(QDir::toNativeSeparators(projectFile_.isEmpty() ? runFolder_ : projectFile_)));
}

bool ControlDock::compareWithPlant(const QString& spec) {
  const auto fail = [this](const QString& why) {
    status_->setText(why);
    return false;
  };
  if (running_ || comparison_) return fail(tr("A run is going; stop it first."));
  if (runs_.empty()) return fail(tr("Run the loop once first: the comparison repeats it."));
  const QString target = spec.isEmpty() ? comparePlant_->currentData().toString() : spec;
  Comparison c;
  c.reference = runs_.count() - 1;
  c.plant = plant_->currentData().toString();
  c.limit = limit_->text();
  c.settings = currentSettings();
  c.paced = paced_->isChecked();
  const RunRecord& ref = runs_.runs().back();
  if (!setPlant(target)) return fail(tr("No plant %1 to compare with.").arg(target));
  // The reference run's controller, its limits in counts.
  setLimit(QStringLiteral("%1:%2").arg(QString::fromStdString(shortestNumber(ref.limits.min)),
                                       QString::fromStdString(shortestNumber(ref.limits.max))));
  setGains(ref.kp, ref.ki);
  setSetpoint(ref.setpoint);
  setAntiWindup(ref.antiWindup, ref.tt);
  setPaced(false);
  comparison_ = c;
  if (!start()) {
    const QString why = status_->text();
    comparison_.reset();
    restoreSettings(c);
    return fail(why);
  }
  return true;
}

// The dock's own plant and settings, as they were before a comparison.
void ControlDock::restoreSettings(const Comparison& c) {
  setPlant(c.plant);
  setLimit(c.limit);
  setGains(c.settings.kp, c.settings.ki);
  setSetpoint(c.settings.setpoint);
  setAntiWindup(c.settings.antiWindup, c.settings.tt);
  setPaced(c.paced);
}

void ControlDock::comparisonEnded(int index) {
  compare_->setEnabled(!running_ && !runs_.empty());
  if (!comparison_) return;
  const Comparison c = *comparison_;
  comparison_.reset();
  double fit = std::numeric_limits<double>::quiet_NaN();
  QString text;
  if (index >= 0 && c.reference >= 0 && c.reference < runs_.count()) {
    const RunRecord& model = runs_.runs()[std::size_t(c.reference)];
    const RunRecord& plant = runs_.runs()[std::size_t(index)];
    fit = ControlRunHistory::closedLoopFit(model, plant);
    text = std::isfinite(fit)
               ? tr("Closed-loop fit of %1 (%2) against %3 (%4): %5 %")
                     .arg(model.name, model.plant, plant.name, plant.plant, shortNumber(fit))
               : tr("The comparison run could not be compared with %1.").arg(model.name);
  }
  restoreSettings(c);
  if (!text.isEmpty()) status_->setText(text + QStringLiteral(". ") + status_->text());
  lastFit_ = fit;
  emit compareFinished(fit);
}

}  // namespace airmotor
