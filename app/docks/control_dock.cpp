#include "docks/control_dock.h"

#include <QApplication>
#include <QCheckBox>
#include <QClipboard>
#include <QComboBox>
#include <QDateTime>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QSplitter>
#include <QStandardPaths>
#include <QVBoxLayout>
#include <cmath>
#include <limits>

#include "docks/control_tuning_panel.h"
#include "docks/display_names.h"
#include "docks/hardware_panel.h"
#include "io/csv_stream.h"
#include "io/model_json.h"
#include "io/plant_spec.h"
#include "model/model.h"
#include "plant/model_plant.h"
#include "plot/table_export.h"
#include "plot/value_text.h"
#include "validate/metrics.h"

namespace airmotor {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// An anti-windup mode as a run started; one changed while it ran follows an arrow.
QString modeText(AntiWindup start, AntiWindup end) {
  QString mode = QString::fromLatin1(antiWindupName(start));
  if (end != start) mode += QStringLiteral("→") + QString::fromLatin1(antiWindupName(end));
  return mode;
}

QDoubleSpinBox* spin(double min, double max, int decimals, double value, double step) {
  auto* b = new QDoubleSpinBox;
  b->setRange(min, max);
  b->setDecimals(decimals);
  b->setValue(value);
  b->setSingleStep(step);
  b->setKeyboardTracking(false);  // a typed number counts when it is complete
  return b;
}

}  // namespace

ControlDock::ControlDock(QWidget* parent)
    : QWidget(parent),
      runFolder_(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
                 QStringLiteral("/control-runs")),
      plant_(new QComboBox),
      load_(new QPushButton(tr("Load model..."))),
      kp_(spin(-1000.0, 1000.0, 4, -0.5, 0.1)),
      ki_(spin(-1000.0, 1000.0, 4, -3.0, 0.5)),
      setpoint_(spin(-1e6, 1e6, 1, 200.0, 10.0)),
      limit_(new QLineEdit(QStringLiteral("780"))),
      limitPreview_(new QLabel),
      antiWindup_(new QComboBox),
      tt_(spin(0.0, 1000.0, 3, 0.0, 0.05)),
      duration_(spin(0.1, 3600.0, 1, 20.0, 5.0)),
      paced_(new QCheckBox(tr("Paced (real time)"))),
      seed_(new QSpinBox),
      start_(new QPushButton(tr("Start"))),
      stop_(new QPushButton(tr("Stop"))),
      progress_(new QProgressBar),
      status_(new QLabel),
      hardware_(new HardwarePanel),
      tuning_(new ControlTuningPanel([this] { return tuningSetup(); })),
      table_(new StepMetricsTable),
      clear_(new QPushButton(tr("Clear runs"))),
      compare_(new QPushButton(tr("Compare with"))),
      comparePlant_(new QComboBox),
      plot_(new StepResponsePlot),
      view_(new QSplitter(Qt::Vertical)) {
  setObjectName(QStringLiteral("controlDock"));
  plant_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  plant_->setMinimumContentsLength(14);
  load_->setToolTip(tr("Add a model saved as JSON or .fis as a plant"));
  kp_->setToolTip(
      tr("Proportional gain, input units per output unit. The air motor's speed falls as its "
         "input count rises in the low region, so its gains are negative."));
  ki_->setToolTip(tr("Integral gain, input units per output unit and second (same sign as Kp)"));
  setpoint_->setToolTip(tr("The speed to reach: a step from rest at t = 0"));
  limit_->setToolTip(
      tr("Actuator limit: L for |u| <= L, a share of the travel from rest such as 33% (the "
         "study's), or a range LO:HI, in the plant's input units"));
  for (AntiWindup m : {AntiWindup::None, AntiWindup::Clamp, AntiWindup::BackCalculation})
    antiWindup_->addItem(antiWindupText(m), int(m));
  antiWindup_->setItemData(0, tr("The integral runs on while the actuator is limited"),
                           Qt::ToolTipRole);
  antiWindup_->setItemData(1,
                           tr("Conditional integration: held while it would push further "
                              "into the limit"),
                           Qt::ToolTipRole);
  antiWindup_->setItemData(2, tr("Back-calculation: the integral is pulled back by (u - v) / Tt"),
                           Qt::ToolTipRole);
  antiWindup_->setToolTip(tr("How the integral is kept from winding up while u is limited"));
  tt_->setSuffix(tr(" s"));
  tt_->setSpecialValueText(tr("Ti / 2"));
  tt_->setToolTip(tr("Back-calculation tracking time constant; 0 takes Ti / 2"));
  duration_->setSuffix(tr(" s"));
  duration_->setToolTip(tr("Length of the run"));
  paced_->setToolTip(
      tr("Pace the loop to the plant's sample time, as on the rig; off runs as fast as the plant "
         "computes"));
  seed_->setRange(0, 9999);
  seed_->setValue(1);
  seed_->setToolTip(tr("Seeds the simulator's noise and supply fluctuation"));
  start_->setToolTip(tr("Run a step response from rest with these settings (F5)"));
  stop_->setToolTip(tr("Stop after the current sample; the plant is left safe (Shift+F5)"));
  stop_->setEnabled(false);
  progress_->setRange(0, 1000);
  progress_->setValue(0);
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  clear_->setToolTip(tr("Remove every kept run from the plot and the table"));

  table_->setMinimumHeight(90);
  auto* copy = new QPushButton(tr("Copy table"));
  copy->setToolTip(tr("Tab-separated, for a spreadsheet or a report"));

  // Controls: three groups side by side, three rows high (the dock sits below the centre).
  const auto label = [](const QString& text, QWidget* buddy) {
    auto* l = new QLabel(text);
    l->setBuddy(buddy);
    return l;
  };
  auto* loop = new QGridLayout;
  loop->addWidget(label(tr("Plant"), plant_), 0, 0);
  loop->addWidget(plant_, 0, 1, 1, 3);
  loop->addWidget(load_, 0, 4);
  loop->addWidget(label(tr("Setpoint"), setpoint_), 1, 0);
  loop->addWidget(setpoint_, 1, 1);
  loop->addWidget(label(tr("Limit"), limit_), 1, 2);
  loop->addWidget(limit_, 1, 3);
  loop->addWidget(limitPreview_, 1, 4);
  loop->addWidget(label(tr("Duration"), duration_), 2, 0);
  loop->addWidget(duration_, 2, 1);
  loop->addWidget(label(tr("Seed"), seed_), 2, 2);
  loop->addWidget(seed_, 2, 3);
  loop->addWidget(paced_, 2, 4);
  loop->setColumnStretch(1, 1);
  loop->setColumnStretch(3, 1);
  auto* loopBox = new QGroupBox(tr("Plant and step"));
  loopBox->setLayout(loop);

  auto* pi = new QGridLayout;
  pi->addWidget(label(tr("Kp"), kp_), 0, 0);
  pi->addWidget(kp_, 0, 1);
  pi->addWidget(label(tr("Ki"), ki_), 0, 2);
  pi->addWidget(ki_, 0, 3);
  pi->addWidget(label(tr("Anti-windup"), antiWindup_), 1, 0);
  pi->addWidget(antiWindup_, 1, 1);
  pi->addWidget(label(tr("Tt"), tt_), 1, 2);
  pi->addWidget(tt_, 1, 3);
  pi->addWidget(start_, 2, 0);
  pi->addWidget(stop_, 2, 1);
  pi->addWidget(progress_, 2, 2, 1, 2);
  pi->addWidget(compare_, 3, 0);
  pi->addWidget(comparePlant_, 3, 1, 1, 3);
  compare_->setToolTip(
      tr("Closed-loop validation: run the last run's controller (gains, anti-windup, setpoint and "
         "its limits in counts) on this plant too, overlay it, and give how closely the last "
         "run's response follows it (closed-loop fit %). Is the test bed to be trusted?"));
  compare_->setEnabled(false);
  comparePlant_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  comparePlant_->setMinimumContentsLength(8);
  comparePlant_->setToolTip(tr("The plant to compare the last run with"));
  pi->setColumnStretch(1, 1);
  pi->setColumnStretch(3, 1);
  auto* piBox = new QGroupBox(tr("PI controller"));
  piBox->setLayout(pi);

  auto* controls = new QHBoxLayout;
  controls->addWidget(loopBox, 4);
  controls->addWidget(piBox, 3);
  controls->addWidget(tuning_, 3);

  // The view: the step response above the table of runs.
  auto* runsPanel = new QWidget;
  auto* runsLayout = new QVBoxLayout(runsPanel);
  runsLayout->setContentsMargins(0, 0, 0, 0);
  runsLayout->addWidget(table_, 1);
  auto* runsButtons = new QHBoxLayout;
  runsButtons->addStretch(1);
  runsButtons->addWidget(copy);
  auto* saveCsv = new QPushButton(tr("Save table as CSV..."));
  saveCsv->setToolTip(tr("Write the step metrics of every run to a CSV file"));
  connect(saveCsv, &QPushButton::clicked, this,
          [this] { saveTableInteractively(*table_, QStringLiteral("step-metrics.csv"), this); });
  runsButtons->addWidget(saveCsv);
  runsButtons->addWidget(clear_);
  runsLayout->addLayout(runsButtons);
  view_->addWidget(plot_);
  view_->addWidget(runsPanel);
  view_->setStretchFactor(0, 4);
  view_->setStretchFactor(1, 1);
  view_->setChildrenCollapsible(false);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(controls);
  layout->addWidget(hardware_);
  layout->addWidget(status_);
  layout->addWidget(view_, 1);

  connect(plant_, &QComboBox::currentIndexChanged, this, &ControlDock::plantChanged);
  connect(load_, &QPushButton::clicked, this, &ControlDock::loadModelInteractively);
  connect(limit_, &QLineEdit::textChanged, this, &ControlDock::updateLimitPreview);
  for (QDoubleSpinBox* b : {kp_, ki_, setpoint_, tt_})
    connect(b, &QDoubleSpinBox::valueChanged, this, &ControlDock::settingsEdited);
  connect(antiWindup_, &QComboBox::currentIndexChanged, this, &ControlDock::settingsEdited);
  connect(start_, &QPushButton::clicked, this, &ControlDock::start);
  connect(stop_, &QPushButton::clicked, this, &ControlDock::stop);
  connect(clear_, &QPushButton::clicked, this, &ControlDock::clearRuns);
  connect(compare_, &QPushButton::clicked, this, [this] { compareWithPlant(); });
  connect(this, &ControlDock::runFinished, this, &ControlDock::comparisonEnded);
  connect(copy, &QPushButton::clicked, this, [this] {
    QApplication::clipboard()->setText(tableText());
    status_->setText(tr("Copied the table (%n run(s)).", nullptr, table_->rowCount()));
  });
  connect(tuning_, &ControlTuningPanel::gainsApplied, this, &ControlDock::setGains);
  connect(tuning_, &ControlTuningPanel::refused, status_, &QLabel::setText);
  connect(tuning_, &ControlTuningPanel::suggestionFinished, this, &ControlDock::suggestionFinished);
  connect(&poll_, &QTimer::timeout, this, &ControlDock::poll);

  for (const PlantPreset& p : simulatorPresets()) {
    PlantEntry e;
    e.label = QString::fromStdString(p.label);
    e.key = QString::fromStdString(p.spec);
    e.simulator = true;
    e.open = [spec = p.spec](std::uint64_t seed) { return openPlant(spec, seed); };
    e.description = presetDescriptionText(p.description);
    // The middle of the preset's speed region, to the nearest 10.
    e.suggestedSetpoint = 10.0 * std::round((p.speedFrom + p.speedTo) / 20.0);
    comparePlant_->addItem(e.label, e.key);
    offer(std::move(e));
  }
  offerHardware();
  connect(hardware_, &HardwarePanel::stateChanged, this, [this](HardwarePanel::State state) {
    // A checked connection brings the profile's units, ranges and sample time.
    if (state == HardwarePanel::State::Connected && !running_) offerHardware();
    if (isHardware() && !running_) status_->setText(hardware_->stateText());
  });
  table_->setUnits(plants_.empty() ? SignalInfo{} : plants_.front().input,
                   plants_.empty() ? SignalInfo{} : plants_.front().output);
  plantChanged();
}

ControlDock::~ControlDock() {
  if (thread_) {
    stopSource_.request_stop();
    thread_->wait();
  }
  // The tuning panel, a child, stops and waits for its tuning as it goes.
}

// ---- Plants ---------------------------------------------------------------------------------

bool ControlDock::offer(PlantEntry entry) {
  Result<std::unique_ptr<Plant>> plant = entry.open(static_cast<std::uint64_t>(seed_->value()));
  if (!plant) {
    status_->setText(tr("%1: %2").arg(entry.label, QString::fromStdString(plant.message())));
    return false;
  }
  entry.input = (*plant)->input();
  entry.output = (*plant)->output();
  entry.rest = (*plant)->safeInput();
  entry.ts = (*plant)->ts();
  if (const auto* model = dynamic_cast<const ModelPlant*>(plant->get()))
    entry.description += QLatin1Char(' ') + tr("Its input is clipped to the range it was trained "
                                               "on, %1 .. %2, before it enters the model.")
                                                .arg(shortNumber(model->modelInputMin()),
                                                     shortNumber(model->modelInputMax()));
  for (std::size_t i = 0; i < plants_.size(); ++i) {
    if (plants_[i].key != entry.key) continue;
    plants_[i] = std::move(entry);
    plant_->setItemText(int(i), plants_[i].label);
    if (int(i) == plant_->currentIndex()) plantChanged();
    return true;
  }
  plants_.push_back(std::move(entry));
  plant_->addItem(plants_.back().label, plants_.back().key);
  return true;
}

bool ControlDock::addModel(const QString& name, std::shared_ptr<const Model> model,
                           const ModelData& data) {
  if (!model) return false;
  ModelPlantOptions options = modelPlantOptionsOf(data);
  options.name = "model " + name.toStdString();
  PlantEntry e;
  e.label = tr("Model: %1").arg(name);
  e.key = name;
  e.open = [model, options](std::uint64_t seed) -> Result<std::unique_ptr<Plant>> {
    Result<ModelPlant> p = ModelPlant::create(model->clone(), options);
    if (!p) return p.error();
    auto plant = std::make_unique<ModelPlant>(std::move(p).value());
    plant->reset(seed);
    return std::unique_ptr<Plant>(std::move(plant));
  };
  e.description =
      (data.actuator ? tr("Identified %1 model at Ts %2 s, with the actuator range and rest value "
                          "of the plant its data came from.")
                     : tr("Identified %1 model at Ts %2 s; its data records no actuator, so its "
                          "actuator range is the input range it was trained on."))
          .arg(QString::fromStdString(model->type()))
          .arg(data.ts);
  e.suggestedSetpoint = kNan;
  e.model = true;
  e.source = model;
  e.data = data;
  return offer(std::move(e));
}

bool ControlDock::setModelCoverage(const QString& name, const TrainingCoverage& coverage) {
  for (PlantEntry& e : plants_) {
    if (!e.model || e.key != name) continue;
    e.data.coverage = coverage;
    return true;
  }
  return false;
}

bool ControlDock::renameModel(const QString& name, const QString& newName) {
  for (std::size_t i = 0; i < plants_.size(); ++i) {
    if (!plants_[i].model || plants_[i].key != name) continue;
    const PlantEntry old = plants_[i];
    const bool current = plant_->currentIndex() == int(i);
    if (!addModel(newName, old.source, old.data)) return false;
    removeModel(name);
    if (current) setPlant(newName);
    return true;
  }
  return false;
}

bool ControlDock::removeModel(const QString& name) {
  for (std::size_t i = 0; i < plants_.size(); ++i) {
    if (!plants_[i].model || plants_[i].key != name) continue;
    const bool current = plant_->currentIndex() == int(i);
    plants_.erase(plants_.begin() + std::ptrdiff_t(i));
    if (current) {
      plant_->removeItem(int(i));  // the next plant is selected (plantChanged)
    } else {
      const QSignalBlocker keep(plant_);
      plant_->removeItem(int(i));
    }
    return true;
  }
  return false;
}

bool ControlDock::removeModels() {
  if (running_) return false;
  const QString current = plant_->currentData().toString();
  for (int i = int(plants_.size()) - 1; i >= 0; --i) {
    if (!plants_[std::size_t(i)].model) continue;
    plants_.erase(plants_.begin() + i);
    plant_->removeItem(i);
  }
  const int again = plant_->findData(current);
  plant_->setCurrentIndex(again >= 0 ? again : 0);
  return true;
}

bool ControlDock::loadModel(const QString& path, double tsIfUnknown) {
  const auto fail = [this](const std::string& message) {
    status_->setText(QString::fromStdString(message));
    return false;
  };
  Result<std::unique_ptr<Model>> model = readModelFile(path);
  if (!model) return fail(model.message());
  Result<ModelData> data = readModelData(path);
  if (!data) return fail(data.message());
  if (!(data->ts > 0.0)) data->ts = tsIfUnknown;
  if (!(data->ts > 0.0))
    return fail(path.toStdString() + ": the file does not record the model's sample time");
  const QString name = QFileInfo(path).completeBaseName();
  if (!addModel(name, std::shared_ptr<const Model>(std::move(model).value()), *data)) return false;
  setPlant(name);
  return true;
}

void ControlDock::loadModelInteractively() {
  const QString path =
      QFileDialog::getOpenFileName(this, tr("Load model"), QString(), tr("Models (*.json *.fis)"));
  if (path.isEmpty()) return;
  Result<ModelData> data = readModelData(path);
  double ts = 0.0;
  if (data && data->ts <= 0.0) {
    bool ok = false;
    ts = QInputDialog::getDouble(
        this, tr("Sample time of the model"),
        tr("%1 does not record the sample time the model was identified at.\nSample time (s):")
            .arg(QFileInfo(path).fileName()),
        0.055, 0.0001, 3600.0, 4, &ok);
    if (!ok) return;
  }
  loadModel(path, ts);
}

bool ControlDock::addPlant(const QString& name, PlantFactory open, bool simulator) {
  PlantEntry e;
  e.label = name;
  e.key = name;
  e.simulator = simulator;
  e.open = std::move(open);
  e.suggestedSetpoint = kNan;
  return offer(std::move(e));
}

QString ControlDock::hardwareKey() {
  return QStringLiteral("hardware:");
}

bool ControlDock::isHardware() const {
  const PlantEntry* e = currentEntry();
  return e && e->hardware;
}

// The Hardware... choice: its plant is made on the GUI thread and connects on the loop's.
void ControlDock::offerHardware() {
  PlantEntry e;
  e.label = tr("Hardware…");
  e.key = hardwareKey();
  e.hardware = true;
  e.open = [panel = hardware_](std::uint64_t) { return panel->makePlant(); };
  Result<RigProfile> profile = hardware_->profile();
  if (!profile) profile = builtinRigProfile("virtual-modbus");
  e.description = QString::fromStdString(profile->name);
  e.suggestedSetpoint = kNan;
  offer(std::move(e));
}

bool ControlDock::setPlant(const QString& specOrName) {
  for (std::size_t i = 0; i < plants_.size(); ++i) {
    if (plants_[i].key == specOrName || plants_[i].label == specOrName) {
      plant_->setCurrentIndex(int(i));
      return true;
    }
  }
  return false;
}

QString ControlDock::plant() const {
  const PlantEntry* e = currentEntry();
  return e ? e->label : QString();
}

int ControlDock::plantCount() const {
  return int(plants_.size());
}

const ControlDock::PlantEntry* ControlDock::currentEntry() const {
  const int i = plant_->currentIndex();
  return i >= 0 && i < int(plants_.size()) ? &plants_[std::size_t(i)] : nullptr;
}

// A new plant brings its units, output range, suggested setpoint and pacing (on for the
// simulator, which stands in for the rig; off for a model, which is only a computation).
void ControlDock::plantChanged() {
  const PlantEntry* e = currentEntry();
  if (running_) {
    plantPending_ = true;  // the run keeps its settings; the dock takes these when it ends
    return;
  }
  plantPending_ = false;
  if (!e) return;
  const QString in = unitText(e->input), out = unitText(e->output);
  const QString info =
      tr("Ts %1 s; u in %2 .. %3 %4 (at rest %5); y in %6 .. %7 %8. %9")
          .arg(e->ts)
          .arg(shortNumber(e->input.min), shortNumber(e->input.max), in, shortNumber(e->rest))
          .arg(shortNumber(e->output.min), shortNumber(e->output.max), out, e->description);
  plant_->setToolTip(tr("The plant in the loop: the simulated air motor at a preset, or an "
                        "identified model (trained in the Training dock or loaded from a file) "
                        "run as a plant.\n%1")
                         .arg(info));
  status_->setText(info);
  setpoint_->setSuffix(out.isEmpty() ? QString() : QLatin1Char(' ') + out);
  if (e->output.min < e->output.max && std::isfinite(e->output.min) && std::isfinite(e->output.max))
    setpoint_->setRange(e->output.min, e->output.max);
  else
    setpoint_->setRange(-1e6, 1e6);
  if (std::isfinite(e->suggestedSetpoint)) setpoint_->setValue(e->suggestedSetpoint);
  paced_->setChecked(e->simulator || e->hardware);
  paced_->setEnabled(!e->hardware);  // a rig is always paced
  seed_->setEnabled(!e->hardware);
  hardware_->setVisible(e->hardware);
  if (e->hardware) status_->setText(hardware_->stateText() + QStringLiteral(". ") + info);
  plot_->setSignals(e->input, e->output);
  if (runs_.empty()) table_->setUnits(e->input, e->output);
  updateLimitPreview();
}

Result<InputRange> ControlDock::currentLimits() const {
  const PlantEntry* e = currentEntry();
  if (!e) return Error{tr("Choose a plant first.").toStdString()};
  return parseLimit(limit_->text().trimmed().toStdString(), e->input, e->rest);
}

void ControlDock::updateLimitPreview() {
  const Result<InputRange> r = currentLimits();
  const PlantEntry* e = currentEntry();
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
void ControlDock::setRunFolder(const QString& folder) {
  runFolder_ = folder;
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
  std::lock_guard lock(mutex_);
  pending_ = currentSettings();
}

std::vector<ControlDock::LiveChange> ControlDock::liveChanges() const {
  std::lock_guard lock(mutex_);
  return applied_;
}

// ---- Runs -----------------------------------------------------------------------------------

QString ControlDock::runName(int number, const Settings& start, const Settings& end) const {
  const auto value = [](double a, double b) {
    return a == b ? airmotor::shortNumber(a)
                  : QStringLiteral("%1→%2").arg(airmotor::shortNumber(a), airmotor::shortNumber(b));
  };
  return tr("Run %1: Kp %2, Ki %3, %4")
      .arg(number)
      .arg(value(start.kp, end.kp), value(start.ki, end.ki),
           modeText(start.antiWindup, end.antiWindup));
}

bool ControlDock::start() {
  const auto fail = [this](const QString& message) {
    status_->setText(message);
    return false;
  };
  if (running_) return fail(tr("A run is going; stop it first."));
  const PlantEntry* entry = currentEntry();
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

  // Every sample goes to disk as it happens (t,r,y,u,u_unsat, as `airmotor control` writes).
  const SignalInfo in = plant.input(), out = plant.output();
  Result<TimeSeries> layout =
      TimeSeries::create(plant.ts(), {{"r", out.unit, {}}},
                         {{"y", out.unit, {}}, {"u", in.unit, {}}, {"u_unsat", in.unit, {}}});
  if (!layout) return fail(QString::fromStdString(layout.message()));
  QDir().mkpath(runFolder_);
  const int number = int(runs_.size()) + 1;
  const QString path =
      QDir(runFolder_)
          .filePath(
              QStringLiteral("control-%1-run%2.csv")
                  .arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss-zzz")))
                  .arg(number));
  Result<std::unique_ptr<CsvStreamWriter>> writer = CsvStreamWriter::open(
      path, withActuatorOf(layout->withMetadata("source", "airmotor-workbench control dock")
                               .withMetadata("plant", plant.name())
                               .withMetadata("kp", std::to_string(s.kp))
                               .withMetadata("ki", std::to_string(s.ki))
                               .withMetadata("anti_windup", antiWindupName(s.antiWindup))
                               .withMetadata("limit", std::to_string(limits->min) + ":" +
                                                          std::to_string(limits->max)),
                           plant));
  if (!writer) return fail(QString::fromStdString(writer.message()));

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
  live_.recordPath = path;
  live_.name = runName(number, s, s);
  startSettings_ = s;
  plannedSamples_ = std::llround(duration_->value() / plant.ts());
  {
    std::lock_guard lock(mutex_);
    samples_.clear();
    samples_.reserve(std::size_t(std::max<Eigen::Index>(plannedSamples_, 0)));
    pending_.reset();
    applied_.clear();
    result_.reset();
  }
  shown_ = 0;

  ClosedLoopOptions loop;
  loop.duration = duration_->value();
  loop.setpoint = [r = s.setpoint](double) { return r; };
  loop.realtime = entry->hardware || paced_->isChecked();
  plot_->setSignals(in, out);
  const int index = plot_->beginRun(live_.name, loop.duration, limits->min, limits->max);
  stopSource_ = std::stop_source();
  thread_.reset(QThread::create([this, plant = std::move(opened).value(),
                                 writer = std::move(writer).value(), pi, loop, s,
                                 stop = stopSource_.get_token()]() mutable {
    PiController controller(pi);
    Settings current = s;
    // On the loop's thread, before each sample: the GUI's newest settings, if any.
    loop.beforeSample = [this, &current](Eigen::Index k, double t, PiController& c, double& r) {
      std::optional<Settings> next;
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
      r = current.setpoint;
    };
    loop.sink = [this, &writer](double t, double r, double y, double u, double uUnsat) -> Status {
      const double row[] = {r, y, u, uUnsat};
      if (Status st = writer->append(t, row); !st) return st;
      std::lock_guard lock(mutex_);
      samples_.push_back({t, r, y, u, uUnsat});
      return {};
    };
    ClosedLoopRun run = runClosedLoop(*plant, controller, loop, stop);
    if (Status st = writer->close(); !st && run.loop.end == LoopEnd::Completed) {
      run.loop.end = LoopEnd::Failed;
      run.loop.message = st.message();
    }
    plant.reset();
    std::lock_guard lock(mutex_);
    result_ = std::move(run);
  }));
  thread_->start();
  setRunning(true);
  poll_.start(40);  // 25 updates a second, however fast the loop runs
  status_->setText(tr("%1 on %2; recording to %3")
                       .arg(live_.name, entry->label, QDir::toNativeSeparators(path)));
  emit runStarted(index);
  return true;
}

void ControlDock::stop() {
  if (running_) stopSource_.request_stop();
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

// Hands the new samples to the plot; ends the run once the loop's result is in.
void ControlDock::poll() {
  std::vector<StepResponsePlot::Sample> fresh;
  bool done = false;
  {
    std::lock_guard lock(mutex_);
    fresh.assign(samples_.begin() + std::ptrdiff_t(shown_), samples_.end());
    shown_ = samples_.size();
    done = result_.has_value();
  }
  plot_->appendSamples(fresh);
  if (isHardware()) hardware_->showCounters(Eigen::Index(shown_));
  if (plannedSamples_ > 0)
    progress_->setValue(
        int(std::min<Eigen::Index>(1000, 1000 * Eigen::Index(shown_) / plannedSamples_)));
  if (done) finishRun();
}

void ControlDock::finishRun() {
  poll_.stop();
  thread_->wait();
  {
    std::lock_guard lock(mutex_);
    live_.result = std::move(*result_);
    result_.reset();
    live_.changes = std::move(applied_);
    applied_.clear();
    pending_.reset();
    samples_.clear();
  }
  setRunning(false);
  if (!liveCoverage_.empty() && live_.result.y.size() > 0)
    live_.outsideTrainingShare =
        liveCoverage_.outsideShare(Eigen::MatrixXd(live_.result.u), live_.result.y);
  const ClosedLoopRun& run = live_.result;
  const QString path = QDir::toNativeSeparators(live_.recordPath);
  const auto samples = run.y.size();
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
  live_.name = runName(int(runs_.size()) + 1, startSettings_, end);
  plot_->finishRun(live_.name);
  runs_.push_back(live_);
  const int index = int(runs_.size()) - 1;
  addTableRow(runs_.back());
  const double seconds = double(samples) * live_.ts;
  switch (run.loop.end) {
    case LoopEnd::Completed:
      status_->setText(tr("%1 completed: overshoot %2 %, ITAE %3; %4 samples in %5")
                           .arg(live_.name, shortNumber(run.metrics.overshootPercent),
                                shortNumber(run.metrics.itae))
                           .arg(samples)
                           .arg(path + counters));
      break;
    case LoopEnd::Cancelled:
      status_->setText(tr("%1 stopped after %2 s; the plant was left safe. %3 samples in %4")
                           .arg(live_.name, shortNumber(seconds))
                           .arg(samples)
                           .arg(path + counters));
      break;
    case LoopEnd::Failed:
      status_->setText(
          tr("%1 failed: %2. The plant was left safe; the %3 samples before it are in %4")
              .arg(live_.name, QString::fromStdString(run.loop.message))
              .arg(samples)
              .arg(path + counters));
      break;
  }
  if (std::isfinite(live_.outsideTrainingShare) && live_.outsideTrainingShare > 0.0)
    status_->setText(tr("Warning: %1 % of the run drove the model where its training data was "
                        "not (outside its range, or where the data hardly went): its response "
                        "there is a guess. %2")
                         .arg(shortNumber(100.0 * live_.outsideTrainingShare), status_->text()));
  emit runFinished(index);
}

void ControlDock::addRun(RunRecord run) {
  const ClosedLoopRun& r = run.result;
  const Eigen::Index n = r.y.size();
  plot_->setSignals(run.input, run.output);
  if (runs_.empty()) table_->setUnits(run.input, run.output);
  plot_->beginRun(run.name, n > 0 ? double(n) * run.ts : run.ts, run.limits.min, run.limits.max);
  std::vector<StepResponsePlot::Sample> samples(static_cast<std::size_t>(n));
  for (Eigen::Index k = 0; k < n; ++k)
    samples[std::size_t(k)] = {r.t[k], r.r[k], r.y[k], r.u[k], r.uUnsat[k]};
  plot_->appendSamples(samples);
  plot_->finishRun(run.name);
  runs_.push_back(std::move(run));
  addTableRow(runs_.back());
}

QJsonObject ControlDock::settingsJson() const {
  return QJsonObject{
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
}

// The run's row: its settings as it started and, where changed while it ran, as it ended.
void ControlDock::addTableRow(const RunRecord& run) {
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
  r.antiWindup = modeText(run.antiWindup, modeEnd);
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

void ControlDock::clearRuns() {
  if (running_) return;
  runs_.clear();
  table_->clearRuns();
  plot_->clearRuns();
  compare_->setEnabled(false);
  status_->setText(
      tr("Cleared the runs; their records stay in %1").arg(QDir::toNativeSeparators(runFolder_)));
}

QWidget* ControlDock::takeView() {
  auto* box = static_cast<QVBoxLayout*>(layout());
  box->removeWidget(view_);
  view_->setParent(nullptr);
  box->addStretch(1);  // the controls stay at the top
  return view_;
}

QString ControlDock::tableText() const {
  return table_->text();
}

// ---- Tuning (ControlTuningPanel does the work) ----------------------------------------------

// What the tuning panel tunes for: the chosen plant with the current settings.
ControlTuningPanel::Setup ControlDock::tuningSetup() const {
  ControlTuningPanel::Setup setup;
  const PlantEntry* hardware = currentEntry();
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
  if (const PlantEntry* entry = currentEntry()) {
    setup.open = entry->open;
    setup.plant = entry->label;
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

bool ControlDock::suggestGains(TuningMethod method) {
  return tuning_->suggestGains(method);
}

void ControlDock::cancelSuggestion() {
  tuning_->cancelSuggestion();
}

bool ControlDock::isSuggesting() const {
  return tuning_->isSuggesting();
}

const std::optional<TuningResult>& ControlDock::suggestion() const {
  return tuning_->suggestion();
}

void ControlDock::applySuggestion() {
  tuning_->applySuggestion();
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
  c.reference = int(runs_.size()) - 1;
  c.plant = plant_->currentData().toString();
  c.limit = limit_->text();
  c.settings = currentSettings();
  c.paced = paced_->isChecked();
  const RunRecord& ref = runs_.back();
  if (!setPlant(target)) return fail(tr("No plant %1 to compare with.").arg(target));
  // The reference run's controller, its limits in counts.
  setLimit(QStringLiteral("%1:%2").arg(ref.limits.min, 0, 'g', 17).arg(ref.limits.max, 0, 'g', 17));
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
  if (index >= 0 && c.reference >= 0 && c.reference < int(runs_.size())) {
    const RunRecord& model = runs_[std::size_t(c.reference)];
    const RunRecord& plant = runs_[std::size_t(index)];
    const Eigen::Index n = std::min(model.result.y.size(), plant.result.y.size());
    if (n > 0) {
      Result<ErrorMetrics> m = errorMetrics(plant.result.y.head(n), model.result.y.head(n),
                                            plant.ts > 0.0 ? plant.ts : 1.0);
      if (m) fit = m->fitPercent;
    }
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
