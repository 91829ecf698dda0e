// The Control dock's settings: the values the next run starts with and the running loop
// follows, the limit they resolve to, as the project file keeps them and as the tuning tunes for.
#include "docks/control_dock.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QJsonDocument>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>

#include "docks/display_names.h"
#include "plot/value_text.h"

namespace airmotor {

Result<InputRange> ControlDock::currentLimits() const {
  const ControlPlantEntry* e = plants_.current();
  if (!e) return Error{tr("Choose a plant first.").toStdString()};
  return parseLimit(limit_->text().trimmed().toStdString(), e->input, e->rest);
}

void ControlDock::updateLimitPreview() {
  const Result<InputRange> r = currentLimits();
  const ControlPlantEntry* e = plants_.current();
  if (r) {
    limitPreview_->setText(
        tr("%1 .. %2 %3")
            .arg(shortNumber(r->min), shortNumber(r->max), e ? unitText(e->input) : ""));
    limitPreview_->setStyleSheet(QString());
    limitPreview_->setToolTip(tr("The range of the limit stage"));
  } else {
    limitPreview_->setText(tr("invalid"));
    limitPreview_->setStyleSheet(QStringLiteral("color: #b00020"));
    limitPreview_->setToolTip(QString::fromStdString(r.message()));
  }
}

// ---- Settings -------------------------------------------------------------------------------

void ControlDock::setGains(double kp, double ki) {
  kp_->setValue(kp);
  ki_->setValue(ki);
}
void ControlDock::setSetpoint(double r) {
  setpoint_->setValue(r);
}
void ControlDock::setLimit(const QString& text) {
  limit_->setText(text);
}
void ControlDock::setAntiWindup(AntiWindup mode, double tt) {
  tt_->setValue(tt);
  antiWindup_->setCurrentIndex(antiWindup_->findData(int(mode)));
}
void ControlDock::setDuration(double seconds) {
  duration_->setValue(seconds);
}
void ControlDock::setPaced(bool paced) {
  paced_->setChecked(paced);
}
void ControlDock::setProfile(const QString& text) {
  profile_->setText(text);
  profileEdited();
}

// The profile as typed; an empty text is a step to the setpoint. The error names the text.
Result<SetpointProfile> ControlDock::currentProfile() const {
  const QString text = profile_->text().trimmed();
  if (text.isEmpty()) {
    SetpointProfile step;
    step.times = {0.0};
    step.values = {setpoint_->value()};
    return step;
  }
  Result<SetpointProfile> p = parseSetpointProfile(text.toStdString());
  if (p) return p;
  // The engine words it for the command line ("--profile 'TEXT': ...").
  QString why = QString::fromStdString(p.message());
  if (why.startsWith(QLatin1String("--profile "))) why.remove(0, 10);
  return Error{tr("Setpoint profile %1").arg(why).toStdString()};
}

// A staircase (or any profile with a length) longer than the run lengthens the run to it.
void ControlDock::profileEdited() {
  if (profile_->text().trimmed().isEmpty()) return;
  const Result<SetpointProfile> p = currentProfile();
  if (!p) {
    status_->setText(QString::fromStdString(p.message()));
    return;
  }
  if (p->end > duration_->value()) duration_->setValue(p->end);
}
void ControlDock::setRunFolder(const QString& folder) {
  runFolder_ = folder;
}
void ControlDock::setProjectFile(const QString& path) {
  projectFile_ = path;
}
QString ControlDock::statusText() const {
  return status_->text();
}

ControlDock::Settings ControlDock::currentSettings() const {
  Settings s;
  s.kp = kp_->value();
  s.ki = ki_->value();
  s.setpoint = setpoint_->value();
  s.antiWindup = AntiWindup(antiWindup_->currentData().toInt());
  s.tt = tt_->value();
  return s;
}

// While a run goes, the newest settings wait for the loop's next sample (beforeSample).
void ControlDock::settingsEdited() {
  if (!running_) return;
  Settings s = currentSettings();
  // What the schedule or the profile sets is not the user's to change while they run.
  if (liveScheduled_) {
    s.kp = startSettings_.kp;
    s.ki = startSettings_.ki;
  }
  if (liveProfile_) s.setpoint = startSettings_.setpoint;
  loop_.setPending(s);
}

std::vector<ControlDock::LiveChange> ControlDock::liveChanges() const {
  return loop_.liveChanges();
}

QJsonObject ControlDock::settingsJson() const {
  QJsonObject o{
      {"kp", kp_->value()},
      {"ki", ki_->value()},
      {"setpoint", setpoint_->value()},
      {"limit", limit_->text()},
      {"anti_windup",
       QString::fromLatin1(antiWindupName(AntiWindup(antiWindup_->currentData().toInt())))},
      {"tt", tt_->value()},
      {"duration", duration_->value()},
      {"paced", paced_->isChecked()},
      {"plant", plant_->currentData().toString()},  // the key: labels are translated
  };
  o.insert("profile", profile_->text());
  o.insert("schedule_on", schedule_->isOn());
  if (Result<ScheduleFile> file = schedule_->file())
    o.insert("schedule", QJsonDocument::fromJson(scheduleToJson(*file)).object());
  return o;
}

void ControlDock::applySettingsJson(const QJsonObject& o) {
  if (o.contains("plant")) {
    const int i = plant_->findData(o.value("plant").toString());
    if (i >= 0) plant_->setCurrentIndex(i);
  }
  if (o.value("kp").isDouble() && o.value("ki").isDouble())
    setGains(o.value("kp").toDouble(), o.value("ki").toDouble());
  if (o.value("setpoint").isDouble()) setSetpoint(o.value("setpoint").toDouble());
  if (o.value("limit").isString()) setLimit(o.value("limit").toString());
  if (std::optional<AntiWindup> mode =
          parseAntiWindup(o.value("anti_windup").toString().toStdString()))
    setAntiWindup(*mode, o.value("tt").toDouble(tt_->value()));
  if (o.value("duration").isDouble()) setDuration(o.value("duration").toDouble());
  if (o.value("paced").isBool()) setPaced(o.value("paced").toBool());
  if (o.value("schedule").isObject()) {
    const QByteArray json = QJsonDocument(o.value("schedule").toObject()).toJson();
    if (Result<ScheduleFile> file = scheduleFromJson(json, "the project's control settings"))
      schedule_->setFile(*file);
  }
  if (o.value("schedule_on").isBool()) schedule_->setOn(o.value("schedule_on").toBool());
  if (o.value("profile").isString()) setProfile(o.value("profile").toString());
}

// ---- Tuning (ControlTuningPanel does the work) ----------------------------------------------

// What the tuning panel tunes for: the chosen plant with the current settings.
ControlTuningPanel::Setup ControlDock::tuningSetup() const {
  ControlTuningPanel::Setup setup;
  const ControlPlantEntry* hardware = plants_.current();
  if (hardware && hardware->hardware) {
    // Tuning runs many unpaced simulations of the plant; a rig cannot be one of them.
    setup.plant = hardware->label;
    setup.open = [](std::uint64_t) -> Result<std::unique_ptr<Plant>> {
      return Error{"no tuning on the rig"};
    };
    setup.limits = Error{tr("Gains are suggested for a simulated plant or a model, not for the "
                            "rig; choose the simulator or an identified model of it.")
                             .toStdString()};
    return setup;
  }
  if (const ControlPlantEntry* entry = plants_.current()) {
    setup.open = entry->open;
    setup.plant = entry->label;
    setup.key = entry->key;
    setup.ts = entry->ts;
    setup.input = entry->input;
    setup.output = entry->output;
  }
  setup.limits = currentLimits();
  setup.setpoint = setpoint_->value();
  setup.duration = duration_->value();
  setup.antiWindup = AntiWindup(antiWindup_->currentData().toInt());
  setup.tt = tt_->value();
  setup.seed = static_cast<std::uint64_t>(seed_->value());
  return setup;
}

}  // namespace airmotor
