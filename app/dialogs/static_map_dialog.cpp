#include "dialogs/static_map_dialog.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMetaObject>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include "io/plant_spec.h"
#include "plot/static_map_plot.h"

namespace airmotor {
namespace {

QDoubleSpinBox* box(double min, double max, double value, int decimals, const QString& suffix) {
  auto* b = new QDoubleSpinBox;
  b->setRange(min, max);
  b->setDecimals(decimals);
  b->setValue(value);
  b->setSuffix(suffix);
  return b;
}

}  // namespace

StaticMapDialog::StaticMapDialog(QWidget* parent)
    : QDialog(parent),
      plant_(new QComboBox),
      direction_(new QComboBox),
      from_(box(0, 2047, 0, 0, tr(" counts"))),
      to_(box(1, 2047, 2047, 0, tr(" counts"))),
      levels_(new QSpinBox),
      settle_(box(0, 600, 4, 1, tr(" s"))),
      average_(box(0.05, 600, 1, 2, tr(" s"))),
      run_(new QPushButton(tr("Run sweep"))),
      stop_(new QPushButton(tr("Stop"))),
      progress_(new QProgressBar),
      status_(new QLabel),
      plot_(new StaticMapPlot) {
  setWindowTitle(tr("Static map: steady speed against command"));
  for (const PlantPreset& p : simulatorPresets())
    plant_->addItem(QString::fromStdString(p.label), QString::fromStdString(p.spec));
  direction_->addItem(tr("Reverse (negative counts, as the study)"), -1.0);
  direction_->addItem(tr("Forward (positive counts)"), 1.0);
  levels_->setRange(2, 500);
  levels_->setValue(41);
  plant_->setToolTip(tr("The simulated air motor to sweep"));
  direction_->setToolTip(tr("The sign of the commands: the air motor turns one way or the other"));
  from_->setToolTip(tr("Smallest command magnitude of the sweep, in DAC counts"));
  to_->setToolTip(tr("Largest command magnitude of the sweep, in DAC counts"));
  levels_->setToolTip(tr("Number of command levels between From and To"));
  settle_->setToolTip(tr("Time the speed is left to settle at each level, in seconds"));
  average_->setToolTip(tr("Time over which the steady speed is averaged, in seconds"));
  run_->setToolTip(tr("Step through the levels and plot the steady speed in rev/min"));
  stop_->setToolTip(tr("Stop the sweep; the levels measured so far are kept"));
  progress_->setRange(0, 1000);
  stop_->setEnabled(false);
  status_->setWordWrap(true);

  auto* form = new QFormLayout;
  form->addRow(tr("Plant"), plant_);
  form->addRow(tr("Direction"), direction_);
  form->addRow(tr("From |u|"), from_);
  form->addRow(tr("To |u|"), to_);
  form->addRow(tr("Levels"), levels_);
  form->addRow(tr("Settle at each level"), settle_);
  form->addRow(tr("Average over"), average_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(run_);
  buttons->addWidget(stop_);
  auto* left = new QVBoxLayout;
  left->addLayout(form);
  left->addLayout(buttons);
  left->addWidget(progress_);
  left->addWidget(status_);
  left->addStretch(1);
  auto* layout = new QHBoxLayout(this);
  layout->addLayout(left, 0);
  layout->addWidget(plot_, 1);
  resize(1100, 600);

  connect(run_, &QPushButton::clicked, this, &StaticMapDialog::run);
  connect(stop_, &QPushButton::clicked, this, &StaticMapDialog::stop);
  job_.setPriority(Job::Priority::Background);  // computation: the window first
  connect(&job_, &Job::finished, this, [this] {
    finish(result_ ? std::move(*result_) : Result<std::vector<StaticMapPoint>>(Error{"no result"}));
    result_.reset();
  });
  plot_->setMap({}, tr("Command |u| (counts)"), tr("Steady speed (rev/min)"));
}

StaticMapDialog::~StaticMapDialog() = default;  // job_ stops a sweep and waits for it

QString StaticMapDialog::statusText() const {
  return status_->text();
}

void StaticMapDialog::setSweep(const StaticMapOptions& o) {
  direction_->setCurrentIndex(o.to < 0 ? 0 : 1);
  from_->setValue(std::abs(o.from));
  to_->setValue(std::abs(o.to));
  levels_->setValue(o.levels);
  settle_->setValue(o.settle);
  average_->setValue(o.average);
}

void StaticMapDialog::addPlant(const QString& spec, const QString& label) {
  if (plant_->findData(spec) < 0) plant_->addItem(label, spec);
  plant_->setCurrentIndex(plant_->findData(spec));
}

bool StaticMapDialog::run() {
  if (running_) return false;
  const double sign = direction_->currentData().toDouble();
  StaticMapOptions options;
  options.from = sign * from_->value();
  options.to = sign * to_->value();
  options.levels = levels_->value();
  options.settle = settle_->value();
  options.average = average_->value();
  if (std::string e = options.validate(); !e.empty()) {
    status_->setText(QString::fromStdString(e));
    return false;
  }
  Result<std::unique_ptr<Plant>> plant = openPlant(plant_->currentData().toString().toStdString());
  if (!plant) {
    status_->setText(QString::fromStdString(plant.message()));
    return false;
  }
  running_ = true;
  run_->setEnabled(false);
  stop_->setEnabled(true);
  progress_->setValue(0);
  status_->setText(tr("Sweeping..."));
  job_.start([this, options,
              plant = std::shared_ptr<Plant>(std::move(plant).value())](std::stop_token stop) {
    auto progress = [this](double fraction) {
      job_.post([this, fraction] { progress_->setValue(int(1000 * fraction)); });
    };
    auto result = std::make_shared<Result<std::vector<StaticMapPoint>>>(
        sweepStaticMap(*plant, options, progress, stop));
    job_.post([this, result] { result_ = result; });
    return Status{};
  });
  return true;
}

void StaticMapDialog::stop() {
  if (running_) job_.requestStop();
}

void StaticMapDialog::finish(Result<std::vector<StaticMapPoint>> result) {
  running_ = false;
  run_->setEnabled(true);
  stop_->setEnabled(false);
  if (!result) {
    status_->setText(tr("Sweep failed: %1").arg(QString::fromStdString(result.message())));
    emit sweepFinished();
    return;
  }
  points_ = std::move(result).value();
  progress_->setValue(1000);
  std::vector<OutputRegion> regions;
  for (const PlantPreset& p : simulatorPresets()) {
    if (p.speedTo > p.speedFrom)
      regions.push_back({QString::fromStdString(p.region), p.speedFrom, p.speedTo});
  }
  plot_->setMap(points_, tr("Command |u| (counts)"), tr("Steady speed (rev/min)"), regions);
  status_->setText(tr("%1 levels measured").arg(points_.size()));
  emit sweepFinished();
}

}  // namespace airmotor
