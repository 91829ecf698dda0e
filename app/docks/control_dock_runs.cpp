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
#include "control/gain_schedule.h"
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
  if (relay_->isTesting()) return fail(tr("A relay test is going; cancel it first."));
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
  Settings s = currentSettings();
  // A profile: r follows it, and the run lasts at least as long as it does.
  const bool profiled = !profile_->text().trimmed().isEmpty();
  Result<SetpointProfile> profile = currentProfile();
  if (!profile) return fail(QString::fromStdString(profile.message()));
  if (profiled && profile->end > duration_->value()) duration_->setValue(profile->end);
  // A gain schedule: its gains at r(0) start the loop; the scheduler changes them from the first
  // sample on (as `airmotor control --schedule` does).
  std::optional<ScheduleFile> schedule;
  QString unitWarning;
  if (schedule_->isOn()) {
    Result<ScheduleFile> file = schedule_->file();
    if (!file) return fail(QString::fromStdString(file.message()));
    schedule = std::move(file).value();
    GainScheduler first(schedule->schedule, *limits);
    const ScheduledGains g = first.at(profile->at(0.0));
    s.kp = g.kp;
    s.ki = g.ki;
    if (!schedule->outputUnit.empty() && schedule->outputUnit != plant.output().unit)
      unitWarning = tr("Warning: the schedule's operating points are in %1, the plant measures "
                       "%2. ")
                        .arg(QString::fromStdString(schedule->outputUnit),
                             QString::fromStdString(plant.output().unit));
  }
  const PiOptions pi = loopPiOptions(plant, s.kp, s.ki, *limits, s.antiWindup, s.tt);
  if (std::string e = pi.validate(); !e.empty()) return fail(QString::fromStdString(e));
  QStringList regions;
  if (schedule)
    for (const ScheduledPoint& p : schedule->schedule.points)
      regions << QString::fromStdString(p.name.empty() ? std::to_string(regions.size()) : p.name);

  const int number = runs_.count() + 1;
  const SignalInfo in = plant.input(), out = plant.output();
  live_ = RunRecord{};
  liveCoverage_ = entry->data.coverage;
  live_.plant = entry->label;
  live_.kp = s.kp;
  live_.ki = s.ki;
  live_.setpoint = profiled ? profile->values.back() : s.setpoint;
  live_.antiWindup = s.antiWindup;
  live_.tt = s.tt;
  live_.limits = *limits;
  live_.input = in;
  live_.output = out;
  live_.ts = plant.ts();
  live_.profile = profiled ? profile_->text().trimmed() : QString();
  if (schedule) live_.schedule = schedule->schedule;
  live_.regions = regions;
  live_.name = ControlRunHistory::runName(number, s, s, regions);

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
    Result<ControlRunFile> csv =
        openControlRunFile(runFolder_, number, plant, s, *limits, live_.profile, regions);
    if (!csv) return fail(QString::fromStdString(csv.message()));
    file = std::move(csv).value();
    path = file.path;
    live_.recordPath = path;
  }
  startSettings_ = s;
  plannedSamples_ = std::llround(duration_->value() / plant.ts());

  ClosedLoopOptions loop;
  loop.duration = duration_->value();
  loop.setpoint = [p = *profile](double t) { return p.at(t); };
  loop.realtime = entry->hardware || paced_->isChecked();
  ControlLoopPlan plan;
  plan.profile = profiled;
  if (schedule) plan.scheduler = std::make_shared<GainScheduler>(schedule->schedule, *limits);
  liveScheduled_ = schedule.has_value();
  liveProfile_ = profiled;
  plot_->setSignals(in, out);
  const int index = plot_->beginRun(live_.name, loop.duration, limits->min, limits->max, regions);
  loop_.start(std::move(opened).value(), std::move(file), pi, loop, s, plannedSamples_,
              std::move(plan));
  setRunning(true);
  status_->setText(unitWarning +
                   tr("%1 on %2; recording to %3")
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
  updateStartable();
  compare_->setEnabled(!running && !runs_.empty());
  stop_->setEnabled(running);
  for (QWidget* w :
       std::initializer_list<QWidget*>{plant_, load_, limit_, duration_, paced_, seed_, profile_})
    w->setEnabled(!running);
  // What the schedule or the profile sets stays theirs while the run goes.
  for (QWidget* w : std::initializer_list<QWidget*>{kp_, ki_})
    w->setEnabled(!running || !liveScheduled_);
  setpoint_->setEnabled(!running || !liveProfile_);
  relay_->setLoopRunning(running);
  hardware_->setRunning(running);
  if (!running && isHardware()) {
    paced_->setEnabled(false);
    seed_->setEnabled(false);
  }
}

// A run and a relay test share the plot's live run: one at a time.
void ControlDock::updateStartable() {
  start_->setEnabled(!running_ && !relay_->isTesting());
  clear_->setEnabled(!running_ && !relay_->isTesting());
}

// ---- The relay test (ControlRelayPanel does the work) ---------------------------------------

void ControlDock::relayStarted(double uMin, double uMax, double duration) {
  const ControlPlantEntry* e = plants_.current();
  if (e) plot_->setSignals(e->input, e->output);
  const int index = plot_->beginRun(tr("Relay test (running)"), duration, uMin, uMax);
  updateStartable();
  status_->setText(relay_->resultText());
  emit runStarted(index);  // the plot is where the oscillation is seen
}

// The oscillation stays in the plot, named with its result, until the next run (it is not a run
// of the loop: not in the table, not in the project).
void ControlDock::relayFinished(bool succeeded, const QString& name) {
  if (plot_->hasLiveRun()) plot_->finishRunAsPreview(name);
  updateStartable();
  status_->setText(succeeded ? relay_->resultText().replace(QLatin1Char('\n'), QLatin1Char(' '))
                             : name);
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
  liveScheduled_ = liveProfile_ = false;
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
  live_.name = ControlRunHistory::runName(runs_.count() + 1, startSettings_, end, live_.regions);
  const int index = runs_.add(live_);
  QString text = ControlRunHistory::endText(live_, counters);
  // A profile's steps, each measured from its start (as `airmotor control --profile` lists them).
  if (!live_.profile.isEmpty()) {
    const ClosedLoopRun& r = live_.result;
    QStringList steps;
    for (const ProfileStep& step : profileSteps(r.r, r.y, r.u, r.uUnsat, live_.ts))
      steps << tr("at %1 s to %2: overshoot %3 %, ITAE %4")
                   .arg(shortNumber(step.t), shortNumber(step.toValue),
                        shortNumber(step.metrics.overshootPercent), shortNumber(step.metrics.itae));
    text += QLatin1Char(' ') +
            tr("Steps of %1: %2.").arg(live_.profile, steps.join(QStringLiteral("; ")));
  }
  status_->setText(text);
  emit runFinished(index);
}

void ControlDock::addRun(RunRecord run) {
  runs_.addDrawn(std::move(run));
}

void ControlDock::clearRuns() {
  if (running_ || relay_->isTesting()) return;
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
  c.profile = profile_->text();
  c.duration = duration_->value();
  c.scheduleOn = schedule_->isOn();
  const RunRecord& ref = runs_.runs().back();
  if (ref.schedule) {
    c.replacedSchedule = true;
    if (Result<ScheduleFile> file = schedule_->file()) c.schedule = *file;
  }
  if (!setPlant(target)) return fail(tr("No plant %1 to compare with.").arg(target));
  // The reference run's controller, its limits in counts.
  setLimit(QStringLiteral("%1:%2").arg(QString::fromStdString(shortestNumber(ref.limits.min)),
                                       QString::fromStdString(shortestNumber(ref.limits.max))));
  setGains(ref.kp, ref.ki);
  setSetpoint(ref.setpoint);
  setAntiWindup(ref.antiWindup, ref.tt);
  setPaced(false);
  // And what it followed: its profile (and length) and its schedule.
  profile_->setText(ref.profile);
  if (!ref.profile.isEmpty()) setDuration(double(ref.result.y.size()) * ref.ts);
  schedule_->setOn(ref.schedule.has_value());
  if (c.replacedSchedule) {
    ScheduleFile file;
    file.schedule = *ref.schedule;
    schedule_->setFile(file);
  }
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
  profile_->setText(c.profile);
  setDuration(c.duration);
  if (c.replacedSchedule && c.schedule)
    schedule_->setFile(*c.schedule);
  else if (c.replacedSchedule)
    schedule_->clear();
  schedule_->setOn(c.scheduleOn);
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
