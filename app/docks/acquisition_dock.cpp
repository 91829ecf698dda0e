#include "docks/acquisition_dock.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDateTime>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QStandardPaths>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "dialogs/plant_parameters_dialog.h"
#include "docks/display_names.h"
#include "docks/hardware_panel.h"
#include "excitation/excitation_designer.h"
#include "jobs/loop_job.h"

namespace airmotor {

AcquisitionDock::AcquisitionDock(QWidget* parent)
    : QWidget(parent),
      plant_(new QComboBox),
      excitation_(new QLabel),
      design_(new QPushButton(tr("Design..."))),
      parameters_(new QPushButton(tr("Parameters..."))),
      ts_(new QDoubleSpinBox),
      duration_(new QDoubleSpinBox),
      realtime_(new QCheckBox(tr("Real time (paced like the rig)"))),
      seed_(new QSpinBox),
      start_(new QPushButton(tr("Start"))),
      stop_(new QPushButton(tr("Stop"))),
      progress_(new QProgressBar),
      status_(new QLabel),
      hardware_(new HardwarePanel),
      designerDialog_(new QDialog(this)),
      designer_(new ExcitationDesigner),
      job_(new LoopJob(this)),
      recordFolder_(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
                    QStringLiteral("/records")),
      presets_(simulatorPresets()) {
  for (const PlantPreset& p : presets_)
    plant_->addItem(QString::fromStdString(p.label), QString::fromStdString(p.spec));
  plant_->addItem(tr("Hardware…"), hardwareSpec());
  plant_->setToolTip(
      tr("The plant to excite: the simulated air motor at a preset, or Hardware… for a rig "
         "behind a Modbus or Firmata backend"));
  ts_->setRange(0.001, 60);
  ts_->setDecimals(3);
  ts_->setSuffix(tr(" s"));
  duration_->setRange(0.01, 86400);
  duration_->setDecimals(2);
  duration_->setSuffix(tr(" s"));
  duration_->setValue(60);
  seed_->setRange(0, std::numeric_limits<int>::max());
  seed_->setValue(1);
  seed_->setToolTip(tr("Seeds the simulator's noise and supply fluctuation"));
  ts_->setToolTip(tr("Sample time of the record, in seconds"));
  duration_->setToolTip(tr("Length of the record, in seconds"));
  realtime_->setToolTip(
      tr("Pace the simulation in real time, one sample per sample time, as a rig would run"));
  design_->setToolTip(tr("Open the excitation designer to choose the input signal u"));
  start_->setToolTip(tr("Start the acquisition and record u and y (Ctrl+R)"));
  stop_->setToolTip(tr("Stop the acquisition; the samples so far are kept (Ctrl+Shift+R)"));
  excitation_->setWordWrap(true);
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  stop_->setEnabled(false);
  progress_->setRange(0, 1000);
  progress_->setValue(0);

  parameters_->setToolTip(tr("Edit every parameter of the simulated rig and save it as a preset"));
  auto* plantRow = new QHBoxLayout;
  plantRow->addWidget(plant_, 1);
  plantRow->addWidget(parameters_);
  auto* excitationRow = new QHBoxLayout;
  excitationRow->addWidget(excitation_, 1);
  excitationRow->addWidget(design_);
  auto* form = new QFormLayout;
  form->addRow(tr("Plant"), plantRow);
  form->addRow(tr("Excitation"), excitationRow);
  form->addRow(tr("Sample time"), ts_);
  form->addRow(tr("Duration"), duration_);
  form->addRow(tr("Seed"), seed_);
  form->addRow(QString(), realtime_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(start_);
  buttons->addWidget(stop_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(hardware_);
  layout->addLayout(buttons);
  layout->addWidget(progress_);
  layout->addWidget(status_);
  layout->addStretch(1);

  designerDialog_->setWindowTitle(tr("Excitation for the acquisition"));
  auto* close = new QDialogButtonBox(QDialogButtonBox::Close);
  connect(close, &QDialogButtonBox::rejected, designerDialog_, &QDialog::hide);
  auto* dialogLayout = new QVBoxLayout(designerDialog_);
  dialogLayout->addWidget(designer_);
  dialogLayout->addWidget(close);
  designerDialog_->resize(1000, 560);

  connect(plant_, &QComboBox::currentIndexChanged, this, &AcquisitionDock::plantChanged);
  connect(design_, &QPushButton::clicked, designerDialog_, &QDialog::show);
  connect(parameters_, &QPushButton::clicked, this, &AcquisitionDock::editParameters);
  connect(designer_, &ExcitationDesigner::signalChanged, this,
          &AcquisitionDock::updateExcitationSummary);
  connect(ts_, &QDoubleSpinBox::valueChanged, this, &AcquisitionDock::updateExcitationSummary);
  connect(duration_, &QDoubleSpinBox::valueChanged, this,
          &AcquisitionDock::updateExcitationSummary);
  connect(start_, &QPushButton::clicked, this, &AcquisitionDock::start);
  connect(stop_, &QPushButton::clicked, this, &AcquisitionDock::stop);
  connect(job_, &LoopJob::updated, this, [this](Eigen::Index done, Eigen::Index total) {
    progress_->setValue(total > 0 ? static_cast<int>(1000 * done / total) : 0);
    if (isHardware()) hardware_->showCounters(done);
    emit liveRecord(job_->recordSoFar(), duration_->value());
  });
  connect(job_, &LoopJob::finished, this, &AcquisitionDock::finished);
  connect(hardware_, &HardwarePanel::stateChanged, this, [this] {
    if (isHardware() && !job_->isRunning()) status_->setText(hardware_->stateText());
  });
  plantChanged();
}

AcquisitionDock::~AcquisitionDock() = default;

void AcquisitionDock::setPlant(const QString& spec) {
  const int i = plant_->findData(spec);
  if (i >= 0) plant_->setCurrentIndex(i);
}

QString AcquisitionDock::hardwareSpec() {
  return QStringLiteral("hardware:");
}

bool AcquisitionDock::isHardware() const {
  return plant() == hardwareSpec();
}

bool AcquisitionDock::addPlant(const QString& spec) {
  Result<PlantPreset> preset = describePlant(spec.toStdString());
  if (!preset) {
    status_->setText(QString::fromStdString(preset.message()));
    return false;
  }
  if (plant_->findData(spec) < 0) plant_->addItem(QString::fromStdString(preset->label), spec);
  setPlant(spec);
  return true;
}

void AcquisitionDock::editParameters() {
  Result<SimPreset> preset = simulatorPresetOf(plant().toStdString());
  if (!preset) {
    status_->setText(QString::fromStdString(preset.message()));
    return;
  }
  PlantParametersDialog dialog(*preset, this);
  if (dialog.exec() == QDialog::Accepted && !dialog.savedPath().isEmpty())
    addPlant(QStringLiteral("sim:") + dialog.savedPath());
}

QString AcquisitionDock::plant() const {
  return plant_->currentData().toString();
}

void AcquisitionDock::setTiming(double ts, double duration, bool realtime) {
  ts_->setValue(ts);
  duration_->setValue(duration);
  realtime_->setChecked(realtime);
}

void AcquisitionDock::setSeed(int seed) {
  seed_->setValue(seed);
}

QString AcquisitionDock::statusText() const {
  return status_->text();
}

QJsonObject AcquisitionDock::settingsJson() const {
  const ExcitationSpec e = designer_->spec();
  const std::string_view kind = signalKindName(e.kind);
  const QJsonObject excitation{
      {"signal", QString::fromUtf8(kind.data(), qsizetype(kind.size()))},
      {"min", e.min},
      {"max", e.max},
      {"hold_min", e.holdMin},
      {"hold_max", e.holdMax},
      {"step_time", e.stepTime},
      {"register_length", e.registerLength},
      {"clock", e.clockPeriod},
      {"levels", e.levels},
      {"f_min", e.fMin},
      {"f_max", e.fMax},
      {"seed", double(e.seed)},
  };
  return QJsonObject{{"plant", plant()},  // the key: labels are translated
                     {"ts", ts_->value()},
                     {"duration", duration_->value()},
                     {"realtime", realtime_->isChecked()},
                     {"seed", seed_->value()},
                     {"excitation", excitation}};
}

void AcquisitionDock::applySettingsJson(const QJsonObject& o) {
  const QString spec = o.value("plant").toString();
  if (!spec.isEmpty() && plant_->findData(spec) < 0 && spec.startsWith(QLatin1String("sim:")))
    addPlant(spec);  // a preset file of the user's; refused (status says why) when it is gone
  if (plant_->findData(spec) >= 0) setPlant(spec);
  setTiming(o.value("ts").toDouble(ts_->value()), o.value("duration").toDouble(duration_->value()),
            o.value("realtime").toBool(realtime_->isChecked()));
  if (o.value("seed").isDouble()) setSeed(o.value("seed").toInt());
  if (!o.value("excitation").isObject()) return;
  const QJsonObject x = o.value("excitation").toObject();
  ExcitationSpec e = designer_->spec();
  if (std::optional<SignalKind> kind = parseSignalKind(x.value("signal").toString().toStdString()))
    e.kind = *kind;
  for (const auto& [key, target] : {std::pair{"min", &e.min},
                                    {"max", &e.max},
                                    {"hold_min", &e.holdMin},
                                    {"hold_max", &e.holdMax},
                                    {"step_time", &e.stepTime},
                                    {"f_min", &e.fMin},
                                    {"f_max", &e.fMax}}) {
    if (x.value(QLatin1String(key)).isDouble()) *target = x.value(QLatin1String(key)).toDouble();
  }
  for (const auto& [key, target] : {std::pair{"register_length", &e.registerLength},
                                    {"clock", &e.clockPeriod},
                                    {"levels", &e.levels}}) {
    if (x.value(QLatin1String(key)).isDouble()) *target = x.value(QLatin1String(key)).toInt();
  }
  if (x.value("seed").isDouble()) e.seed = std::uint64_t(x.value("seed").toDouble());
  designer_->setSpec(e);
}

void AcquisitionDock::setRecordFolder(const QString& folder) {
  recordFolder_ = folder;
}

bool AcquisitionDock::isRunning() const {
  return job_->isRunning();
}

// A new plant brings the excitation levels and sample time its preset suggests.
void AcquisitionDock::plantChanged() {
  hardware_->setVisible(isHardware());
  if (isHardware()) {
    // A rig is always paced; it has no seed and no simulator parameters. The excitation keeps
    // its levels, inside the profile's input range.
    realtime_->setChecked(true);
    for (QWidget* w : std::initializer_list<QWidget*>{realtime_, seed_, parameters_})
      w->setEnabled(false);
    Result<RigProfile> profile = hardware_->profile();
    if (profile) {
      ExcitationSpec spec = designer_->spec();
      spec.min = std::clamp(spec.min, profile->input.min, profile->input.max);
      spec.max = std::clamp(spec.max, profile->input.min, profile->input.max);
      spec.ts = profile->ts;
      designer_->setUnit(QString::fromStdString(profile->input.unit));
      designer_->setSpec(spec);
      ts_->setValue(profile->ts);
    }
    status_->setText(hardware_->stateText());
    updateExcitationSummary();
    return;
  }
  for (QWidget* w : std::initializer_list<QWidget*>{realtime_, seed_, parameters_})
    w->setEnabled(true);
  Result<PlantPreset> preset = describePlant(plant().toStdString());
  if (!preset) {
    status_->setText(QString::fromStdString(preset.message()));
    return;
  }
  ExcitationSpec spec = designer_->spec();
  spec.min = preset->uMin;
  spec.max = preset->uMax;
  spec.ts = preset->ts;
  designer_->setUnit(QStringLiteral("counts"));
  designer_->setSpec(spec);
  ts_->setValue(preset->ts);
  status_->setText(presetDescriptionText(preset->description));
  updateExcitationSummary();
}

void AcquisitionDock::updateExcitationSummary() {
  const ExcitationSpec s = designer_->spec();
  excitation_->setText(tr("%1 from %2 to %3")
                           .arg(QString::fromUtf8(signalKindName(s.kind).data()).toUpper())
                           .arg(s.min)
                           .arg(s.max));
}

void AcquisitionDock::setProjectFile(const QString& path) {
  projectFile_ = path;
}

QString AcquisitionDock::newRecordPath() const {
  QDir().mkpath(recordFolder_);
  return QDir(recordFolder_)
      .filePath(
          QStringLiteral("acquisition-%1.csv")
              .arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss-zzz"))));
}

bool AcquisitionDock::start() {
  if (job_->isRunning()) return false;
  const auto fail = [this](const QString& message) {
    status_->setText(message);
    return false;
  };
  ExcitationSpec spec = designer_->spec();
  spec.ts = ts_->value();
  spec.samples =
      std::max<Eigen::Index>(1, std::llround(std::floor(duration_->value() / spec.ts + 1e-9)));
  Result<TimeSeries> signal = generateExcitation(spec);
  if (!signal) return fail(tr("Excitation: %1").arg(QString::fromStdString(signal.message())));
  const bool hardware = isHardware();
  if (hardware && !hardware_->isConnected())
    return fail(tr("Connect to the rig first (%1).").arg(hardware_->stateText()));
  Result<std::unique_ptr<Plant>> opened =
      hardware ? hardware_->makePlant()
               : openPlant(plant().toStdString(), static_cast<std::uint64_t>(seed_->value()));
  if (!opened) return fail(QString::fromStdString(opened.message()));
  if (Status s = (*opened)->setTs(spec.ts); !s) return fail(QString::fromStdString(s.message()));
  SampleLoopOptions options;
  options.samples = spec.samples;
  options.realtime = hardware || realtime_->isChecked();
  const QString path = projectFile_.isEmpty() ? newRecordPath() : projectFile_;
  recordName_ =
      projectFile_.isEmpty()
          ? QFileInfo(path).fileName()
          : tr("acquisition %1")
                .arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss")));
  // What `airmotor acquire` records: the excitation's kind, and on the simulator the seed that
  // replays the run (a lab exercise's grader does, io/lab_checks.h).
  std::vector<std::pair<std::string, std::string>> metadata{
      {"signal", std::string(signalKindName(spec.kind))}, {"plant", (*opened)->name()}};
  if (!hardware) metadata.emplace_back("seed", std::to_string(seed_->value()));
  if (Status s = job_->start(std::move(opened).value(), playSignal(signal->u()), options, path,
                             20.0, recordName_.toStdString(), std::move(metadata));
      !s)
    return fail(QString::fromStdString(s.message()));
  status_->setText(
      projectFile_.isEmpty()
          ? tr("Recording to %1").arg(QDir::toNativeSeparators(path))
          : tr("Recording to %1 in %2").arg(recordName_, QDir::toNativeSeparators(path)));
  setRunning(true);
  emit recordStarted(path);
  return true;
}

void AcquisitionDock::stop() {
  job_->stop();
}

void AcquisitionDock::setRunning(bool running) {
  start_->setEnabled(!running);
  stop_->setEnabled(running);
  for (QWidget* w : std::initializer_list<QWidget*>{plant_, parameters_, design_, ts_, duration_,
                                                    realtime_, seed_})
    w->setEnabled(!running);
  hardware_->setRunning(running);
  if (!running && isHardware()) {
    for (QWidget* w : std::initializer_list<QWidget*>{realtime_, seed_, parameters_})
      w->setEnabled(false);
  }
}

void AcquisitionDock::finished(const TimeSeries& record, const SampleLoopSummary& summary) {
  setRunning(false);
  QString message;
  switch (summary.end) {
    case LoopEnd::Completed:
      message = tr("Recorded %1 samples to %2").arg(record.size()).arg(job_->recordPath());
      if (summary.overruns > 0)
        message += tr(" (%1 samples overran their deadline)").arg(summary.overruns);
      break;
    case LoopEnd::Cancelled:
      message =
          tr("Stopped after %1 samples; they are in %2").arg(record.size()).arg(job_->recordPath());
      break;
    case LoopEnd::Failed:
      message = tr("Failed: %1. The %2 samples before it are in %3")
                    .arg(QString::fromStdString(summary.message))
                    .arg(record.size())
                    .arg(job_->recordPath());
      break;
  }
  if (isHardware()) message += QStringLiteral(". ") + hardware_->runEnded(summary, record.size());
  progress_->setValue(summary.end == LoopEnd::Completed ? 1000 : progress_->value());
  status_->setText(message);
  emit recordFinished(record, job_->recordPath(), message);
}

}  // namespace airmotor
