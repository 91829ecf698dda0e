// The Control dock's layout and wiring, and its choice of plant (its settings are in
// control_dock_settings.cpp, its runs in control_dock_runs.cpp).
#include "docks/control_dock.h"

#include <QApplication>
#include <QCheckBox>
#include <QClipboard>
#include <QComboBox>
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
#include <QSpinBox>
#include <QSplitter>
#include <QStandardPaths>
#include <QVBoxLayout>
#include <cmath>

#include "docks/buddy_label.h"
#include "docks/control_tuning_panel.h"
#include "docks/display_names.h"
#include "docks/hardware_panel.h"
#include "io/model_json.h"
#include "model/model.h"
#include "plot/table_export.h"
#include "plot/value_text.h"

namespace airmotor {
namespace {

QDoubleSpinBox* controlSpin(double min, double max, int decimals, double value, double step) {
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
      kp_(controlSpin(-1000.0, 1000.0, 4, -0.5, 0.1)),
      ki_(controlSpin(-1000.0, 1000.0, 4, -3.0, 0.5)),
      setpoint_(controlSpin(-1e6, 1e6, 1, 200.0, 10.0)),
      limit_(new QLineEdit(QStringLiteral("780"))),
      limitPreview_(new QLabel),
      antiWindup_(new QComboBox),
      tt_(controlSpin(0.0, 1000.0, 3, 0.0, 0.05)),
      duration_(controlSpin(0.1, 3600.0, 1, 20.0, 5.0)),
      paced_(new QCheckBox(tr("Paced (real time)"))),
      profile_(new QLineEdit),
      seed_(new QSpinBox),
      start_(new QPushButton(tr("Start"))),
      stop_(new QPushButton(tr("Stop"))),
      progress_(new QProgressBar),
      status_(new QLabel),
      hardware_(new HardwarePanel),
      tuning_(new ControlTuningPanel([this] { return tuningSetup(); })),
      schedule_(new ControlSchedulePanel([this] { return tuningSetup(); })),
      relay_(new ControlRelayPanel([this] { return tuningSetup(); })),
      table_(new StepMetricsTable),
      clear_(new QPushButton(tr("Clear runs"))),
      compare_(new QPushButton(tr("Compare with"))),
      comparePlant_(new QComboBox),
      plot_(new StepResponsePlot),
      view_(new QSplitter(Qt::Vertical)),
      plants_(plant_),
      runs_(plot_, table_) {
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
  profile_->setPlaceholderText(tr("none: a step to the setpoint"));
  profile_->setClearButtonEnabled(true);
  profile_->setToolTip(
      tr("The setpoint over time instead of one step: steps:0=100,5=300 (held from each time, "
         "s), ramp:0=0,4=200 (linear between the points), staircase:190,450,610/8 (each level "
         "for 8 s; the duration becomes at least its length). Empty: a step to the setpoint"));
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
  auto* loop = new QGridLayout;
  loop->addWidget(buddyLabel(tr("Plant"), plant_), 0, 0);
  loop->addWidget(plant_, 0, 1, 1, 3);
  loop->addWidget(load_, 0, 4);
  loop->addWidget(buddyLabel(tr("Setpoint"), setpoint_), 1, 0);
  loop->addWidget(setpoint_, 1, 1);
  loop->addWidget(buddyLabel(tr("Limit"), limit_), 1, 2);
  loop->addWidget(limit_, 1, 3);
  loop->addWidget(limitPreview_, 1, 4);
  loop->addWidget(buddyLabel(tr("Duration"), duration_), 2, 0);
  loop->addWidget(duration_, 2, 1);
  loop->addWidget(buddyLabel(tr("Seed"), seed_), 2, 2);
  loop->addWidget(seed_, 2, 3);
  loop->addWidget(paced_, 2, 4);
  loop->addWidget(buddyLabel(tr("Profile"), profile_), 3, 0);
  loop->addWidget(profile_, 3, 1, 1, 4);
  loop->setColumnStretch(1, 1);
  loop->setColumnStretch(3, 1);
  auto* loopBox = new QGroupBox(tr("Plant and step"));
  loopBox->setLayout(loop);

  auto* pi = new QGridLayout;
  pi->addWidget(buddyLabel(tr("Kp"), kp_), 0, 0);
  pi->addWidget(kp_, 0, 1);
  pi->addWidget(buddyLabel(tr("Ki"), ki_), 0, 2);
  pi->addWidget(ki_, 0, 3);
  pi->addWidget(buddyLabel(tr("Anti-windup"), antiWindup_), 1, 0);
  pi->addWidget(antiWindup_, 1, 1);
  pi->addWidget(buddyLabel(tr("Tt"), tt_), 1, 2);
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
  // Issue 25 below: the gain schedule's table beside the relay test.
  auto* moreControls = new QHBoxLayout;
  moreControls->addWidget(schedule_, 6);
  moreControls->addWidget(relay_, 4);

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
  layout->addLayout(moreControls);
  layout->addWidget(hardware_);
  layout->addWidget(status_);
  layout->addWidget(view_, 1);

  connect(plant_, &QComboBox::currentIndexChanged, this, &ControlDock::plantChanged);
  connect(load_, &QPushButton::clicked, this, &ControlDock::loadModelInteractively);
  connect(limit_, &QLineEdit::textChanged, this, &ControlDock::updateLimitPreview);
  for (QDoubleSpinBox* b : {kp_, ki_, setpoint_, tt_})
    connect(b, &QDoubleSpinBox::valueChanged, this, &ControlDock::settingsEdited);
  connect(setpoint_, &QDoubleSpinBox::valueChanged, this, [this] {
    if (!suggesting_) setpointChosen_ = true;
  });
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
  // The preview of suggested gains, drawn with the runs until the next run (or Apply) replaces it.
  connect(tuning_, &ControlTuningPanel::previewReady, this,
          [this](const QString& name, const ClosedLoopRun& run, double uMin, double uMax) {
            if (running_ || relay_->isTesting()) return;
            std::vector<StepResponsePlot::Sample> samples(std::size_t(run.t.size()));
            for (Eigen::Index k = 0; k < run.t.size(); ++k)
              samples[std::size_t(k)] = {run.t(k), run.r(k), run.y(k), run.u(k), run.uUnsat(k)};
            plot_->setPreview(name, samples, uMin, uMax);
          });
  connect(tuning_, &ControlTuningPanel::previewCleared, plot_, &StepResponsePlot::clearPreview);
  connect(profile_, &QLineEdit::editingFinished, this, &ControlDock::profileEdited);
  connect(schedule_, &ControlSchedulePanel::refused, status_, &QLabel::setText);
  connect(relay_, &ControlRelayPanel::refused, status_, &QLabel::setText);
  connect(relay_, &ControlRelayPanel::gainsApplied, this, &ControlDock::setGains);
  connect(relay_, &ControlRelayPanel::testStarted, this, &ControlDock::relayStarted);
  connect(relay_, &ControlRelayPanel::samplesArrived, this,
          [this](const std::vector<StepResponsePlot::Sample>& samples) {
            plot_->appendSamples(samples);
          });
  connect(relay_, &ControlRelayPanel::testFinished, this, &ControlDock::relayFinished);
  connect(&loop_, &ControlLoop::samplesArrived, this, &ControlDock::samplesArrived);
  connect(&loop_, &ControlLoop::finished, this, &ControlDock::finishRun);

  for (ControlPlantEntry& e : ControlPlantCatalogue::simulatorEntries()) {
    comparePlant_->addItem(e.label, e.key);
    offer(std::move(e));
  }
  offerHardware();
  connect(hardware_, &HardwarePanel::stateChanged, this, [this](HardwarePanel::State state) {
    // A checked connection brings the profile's units, ranges and sample time.
    if (state == HardwarePanel::State::Connected && !running_) offerHardware();
    if (isHardware() && !running_) status_->setText(hardware_->stateText());
  });
  const std::vector<ControlPlantEntry>& entries = plants_.entries();
  table_->setUnits(entries.empty() ? SignalInfo{} : entries.front().input,
                   entries.empty() ? SignalInfo{} : entries.front().output);
  plantChanged();
}

ControlDock::~ControlDock() {
  // loop_ (its job) stops the loop and waits for it; the tuning panel, a child, stops and waits
  // for its tuning as it goes.
}

// ---- Plants ---------------------------------------------------------------------------------

bool ControlDock::offer(ControlPlantEntry entry) {
  Result<ControlPlantCatalogue::Offered> offered =
      plants_.offer(std::move(entry), static_cast<std::uint64_t>(seed_->value()));
  if (!offered) {
    status_->setText(QString::fromStdString(offered.message()));
    return false;
  }
  if (*offered == ControlPlantCatalogue::Offered::ReplacedCurrent) plantChanged();
  return true;
}

bool ControlDock::addModel(const QString& name, std::shared_ptr<const Model> model,
                           const ModelData& data) {
  if (!model) return false;
  return offer(ControlPlantCatalogue::modelEntry(name, std::move(model), data));
}

bool ControlDock::setModelCoverage(const QString& name, const TrainingCoverage& coverage) {
  return plants_.setModelCoverage(name, coverage);
}

bool ControlDock::renameModel(const QString& name, const QString& newName) {
  const ControlPlantEntry* found = plants_.findModel(name);
  if (!found) return false;
  const ControlPlantEntry old = *found;
  const bool current = plants_.current() == found;
  if (!addModel(newName, old.source, old.data)) return false;
  removeModel(name);
  if (current) setPlant(newName);
  return true;
}

bool ControlDock::removeModel(const QString& name) {
  return plants_.removeModel(name);
}

bool ControlDock::removeModels() {
  if (running_) return false;
  plants_.removeModels();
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
  return offer(ControlPlantCatalogue::factoryEntry(name, std::move(open), simulator));
}

QString ControlDock::hardwareKey() {
  return ControlPlantCatalogue::hardwareKey();
}

bool ControlDock::isHardware() const {
  const ControlPlantEntry* e = plants_.current();
  return e && e->hardware;
}

// The Hardware... choice: its plant is made on the GUI thread and connects on the loop's.
void ControlDock::offerHardware() {
  offer(ControlPlantCatalogue::hardwareEntry(hardware_));
}

bool ControlDock::setPlant(const QString& specOrName) {
  return plants_.select(specOrName);
}

QString ControlDock::plant() const {
  const ControlPlantEntry* e = plants_.current();
  return e ? e->label : QString();
}

int ControlDock::plantCount() const {
  return plants_.count();
}

// A new plant brings its units, output range, suggested setpoint and pacing (on for the
// simulator, which stands in for the rig; off for a model, which is only a computation).
void ControlDock::plantChanged() {
  const ControlPlantEntry* e = plants_.current();
  if (running_) {
    plantPending_ = true;  // the run keeps its settings; the dock takes these when it ends
    return;
  }
  plantPending_ = false;
  plot_->clearPreview();  // a preview is of the plant it was worked out for
  if (!e) return;
  const QString out = unitText(e->output);
  const QString info = ControlPlantCatalogue::infoText(*e);
  plant_->setToolTip(tr("The plant in the loop: the simulated air motor at a preset, or an "
                        "identified model (trained in the Training dock or loaded from a file) "
                        "run as a plant.\n%1")
                         .arg(info));
  status_->setText(info);
  setpoint_->setSuffix(out.isEmpty() ? QString() : QLatin1Char(' ') + out);
  // The user's setpoint stays when the new plant can reach it; a preset's suggestion otherwise.
  const double chosen = setpoint_->value();
  suggesting_ = true;
  if (e->output.min < e->output.max && std::isfinite(e->output.min) && std::isfinite(e->output.max))
    setpoint_->setRange(e->output.min, e->output.max);
  else
    setpoint_->setRange(-1e6, 1e6);
  const bool fits = chosen >= setpoint_->minimum() && chosen <= setpoint_->maximum();
  if (std::isfinite(e->suggestedSetpoint) && (!setpointChosen_ || !fits))
    setpoint_->setValue(e->suggestedSetpoint);
  suggesting_ = false;
  paced_->setChecked(e->simulator || e->hardware);
  paced_->setEnabled(!e->hardware);  // a rig is always paced
  seed_->setEnabled(!e->hardware);
  hardware_->setVisible(e->hardware);
  if (e->hardware) status_->setText(hardware_->stateText() + QStringLiteral(". ") + info);
  plot_->setSignals(e->input, e->output);
  if (runs_.empty()) table_->setUnits(e->input, e->output);
  schedule_->setUnits(e->input, e->output);
  relay_->setUnits(e->input, e->output);
  // Both run the plant as fast as it computes: a simulator or a model, never the rig.
  const QString rig =
      tr("The relay test runs the plant as fast as it computes: choose the "
         "simulator or an identified model of the rig, not the rig itself.");
  relay_->setAvailable(!e->hardware, rig);
  schedule_->setTunable(!e->hardware, tr("A schedule is tuned on a simulated plant or a model, "
                                         "not on the rig; choose the simulator or an identified "
                                         "model of it."));
  updateLimitPreview();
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

}  // namespace airmotor
