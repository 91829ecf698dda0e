#include "excitation/excitation_designer.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include "io/csv.h"
#include "plot/time_series_plot.h"
#include "signal/excitation.h"

namespace airmotor {
namespace {

QDoubleSpinBox* doubleBox(double min, double max, int decimals, const QString& suffix = {}) {
  auto* box = new QDoubleSpinBox;
  box->setRange(min, max);
  box->setDecimals(decimals);
  box->setSuffix(suffix);
  box->setKeyboardTracking(false);
  return box;
}

QSpinBox* intBox(int min, int max) {
  auto* box = new QSpinBox;
  box->setRange(min, max);
  box->setKeyboardTracking(false);
  return box;
}

struct Preset {
  const char* label;
  ExcitationSpec spec;
  const char* unit;
};

// The study's two experiments: PRBS between -850 and -650 DAC counts at 55 ms (the ANFIS data),
// and random steps between -5 and 5 held 1 to 5 s at 0.55 s (the MLP/Elman training input).
std::vector<Preset> presets() {
  ExcitationSpec studyPrbs;
  studyPrbs.kind = SignalKind::Prbs;
  studyPrbs.samples = 1000;
  studyPrbs.ts = 0.055;
  studyPrbs.min = -850;
  studyPrbs.max = -650;
  studyPrbs.clockPeriod = 10;
  ExcitationSpec studyAprbs;
  studyAprbs.kind = SignalKind::Aprbs;
  studyAprbs.samples = 1000;
  studyAprbs.ts = 0.55;
  studyAprbs.min = -5;
  studyAprbs.max = 5;
  studyAprbs.holdMin = 1;
  studyAprbs.holdMax = 5;
  return {
      {QT_TRANSLATE_NOOP("airmotor::ExcitationDesigner", "Custom"), ExcitationSpec{}, ""},
      {QT_TRANSLATE_NOOP("airmotor::ExcitationDesigner",
                         "Study: PRBS -850 to -650 counts, Ts 55 ms"),
       studyPrbs, "counts"},
      {QT_TRANSLATE_NOOP("airmotor::ExcitationDesigner", "Study: random steps -5 to 5, hold 1-5 s"),
       studyAprbs, "V"}};
}

}  // namespace

ExcitationDesigner::ExcitationDesigner(QWidget* parent)
    : QWidget(parent),
      preset_(new QComboBox),
      kind_(new QComboBox),
      samples_(intBox(1, 1'000'000)),
      ts_(doubleBox(1e-4, 3600, 4, tr(" s"))),
      min_(doubleBox(-1e6, 1e6, 3)),
      max_(doubleBox(-1e6, 1e6, 3)),
      holdMin_(doubleBox(1e-4, 1e5, 3, tr(" s"))),
      holdMax_(doubleBox(1e-4, 1e5, 3, tr(" s"))),
      stepTime_(doubleBox(0, 1e7, 3, tr(" s"))),
      register_(intBox(0, 32)),
      clock_(intBox(1, 100000)),
      levels_(new QComboBox),
      fMin_(doubleBox(0, 1e5, 4, tr(" Hz"))),
      fMax_(doubleBox(0, 1e5, 4, tr(" Hz"))),
      seed_(intBox(0, std::numeric_limits<int>::max())),
      unit_(new QLineEdit),
      form_(new QFormLayout),
      status_(new QLabel),
      save_(new QPushButton(tr("Save as CSV..."))),
      preview_(new TimeSeriesPlot) {
  for (const Preset& p : presets())
    preset_->addItem(tr(p.label));
  kind_->addItem(tr("PRBS (maximum-length LFSR)"), int(SignalKind::Prbs));
  kind_->addItem(tr("Multi-level PRBS (maximum-length, GF(q))"), int(SignalKind::MultilevelPrbs));
  kind_->addItem(tr("Random steps (APRBS)"), int(SignalKind::Aprbs));
  for (int q : {3, 5, 7})
    levels_->addItem(QString::number(q), q);
  kind_->addItem(tr("Step"), int(SignalKind::Step));
  kind_->addItem(tr("Multisine, random phases"), int(SignalKind::Multisine));
  register_->setSpecialValueText(tr("auto"));
  fMin_->setSpecialValueText(tr("auto"));
  fMax_->setSpecialValueText(tr("auto"));
  stepTime_->setToolTip(tr("Time of the step after the first sample"));
  preset_->setToolTip(tr("Start from one of the study's excitations, or a custom signal"));
  kind_->setToolTip(tr("The kind of excitation signal"));
  samples_->setToolTip(tr("Length of the signal, in samples"));
  ts_->setToolTip(tr("Sample time, in seconds"));
  min_->setToolTip(tr("Lowest level of the signal, in its unit"));
  max_->setToolTip(tr("Highest level of the signal, in its unit"));
  holdMin_->setToolTip(tr("Random steps: shortest time a level is held, in seconds"));
  holdMax_->setToolTip(tr("Random steps: longest time a level is held, in seconds"));
  register_->setToolTip(
      tr("PRBS: length of the shift register in bits (period 2^n - 1); auto fits the samples"));
  clock_->setToolTip(tr("PRBS: samples each bit (multi-level: each level) is held"));
  levels_->setToolTip(
      tr("Multi-level PRBS: equally spaced levels from low to high, each visited equally often, "
         "so that a nonlinear model sees the amplitudes between the two of a PRBS"));
  fMin_->setToolTip(tr("Multisine: lowest frequency, in Hz"));
  fMax_->setToolTip(tr("Multisine: highest frequency, in Hz"));
  seed_->setToolTip(tr("Seeds the random levels, holds or phases"));
  unit_->setToolTip(tr("Unit of the signal (e.g. V or counts), written to the CSV header"));
  save_->setToolTip(tr("Save the signal as a CSV file (time and u)"));
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  form_->addRow(tr("Preset"), preset_);
  form_->addRow(tr("Signal"), kind_);
  form_->addRow(tr("Samples"), samples_);
  form_->addRow(tr("Sample time"), ts_);
  form_->addRow(tr("Low / minimum"), min_);
  form_->addRow(tr("High / maximum"), max_);
  form_->addRow(tr("Shortest hold"), holdMin_);
  form_->addRow(tr("Longest hold"), holdMax_);
  form_->addRow(tr("Step time"), stepTime_);
  form_->addRow(tr("Register length"), register_);
  form_->addRow(tr("Samples per bit"), clock_);
  form_->addRow(tr("Levels"), levels_);
  form_->addRow(tr("Lowest frequency"), fMin_);
  form_->addRow(tr("Highest frequency"), fMax_);
  form_->addRow(tr("Seed"), seed_);
  form_->addRow(tr("Unit"), unit_);

  auto* left = new QVBoxLayout;
  left->addLayout(form_);
  left->addWidget(status_);
  left->addStretch(1);
  left->addWidget(save_);
  auto* layout = new QHBoxLayout(this);
  layout->addLayout(left, 0);
  layout->addWidget(preview_, 1);

  setSpec(ExcitationSpec{});
  connect(preset_, &QComboBox::activated, this, &ExcitationDesigner::applyPreset);
  connect(kind_, &QComboBox::currentIndexChanged, this, [this] {
    updateVisibleRows();
    regenerate();
  });
  for (QSpinBox* box : {samples_, register_, clock_, seed_})
    connect(box, &QSpinBox::valueChanged, this, &ExcitationDesigner::regenerate);
  connect(levels_, &QComboBox::currentIndexChanged, this, &ExcitationDesigner::regenerate);
  for (QDoubleSpinBox* box : {ts_, min_, max_, holdMin_, holdMax_, stepTime_, fMin_, fMax_})
    connect(box, &QDoubleSpinBox::valueChanged, this, &ExcitationDesigner::regenerate);
  connect(unit_, &QLineEdit::editingFinished, this, &ExcitationDesigner::regenerate);
  connect(save_, &QPushButton::clicked, this, &ExcitationDesigner::saveInteractively);
}

ExcitationSpec ExcitationDesigner::spec() const {
  ExcitationSpec s;
  s.kind = static_cast<SignalKind>(kind_->currentData().toInt());
  s.samples = samples_->value();
  s.ts = ts_->value();
  s.min = min_->value();
  s.max = max_->value();
  s.holdMin = holdMin_->value();
  s.holdMax = holdMax_->value();
  s.stepTime = stepTime_->value();
  s.registerLength = register_->value();
  s.clockPeriod = clock_->value();
  s.levels = levels_->currentData().toInt();
  s.fMin = fMin_->value();
  s.fMax = fMax_->value();
  s.seed = static_cast<std::uint64_t>(seed_->value());
  return s;
}

void ExcitationDesigner::setSpec(const ExcitationSpec& s) {
  updating_ = true;
  kind_->setCurrentIndex(kind_->findData(int(s.kind)));
  samples_->setValue(static_cast<int>(s.samples));
  ts_->setValue(s.ts);
  min_->setValue(s.min);
  max_->setValue(s.max);
  holdMin_->setValue(s.holdMin);
  holdMax_->setValue(s.holdMax);
  stepTime_->setValue(s.stepTime >= 0 ? s.stepTime : 0.1 * double(s.samples) * s.ts);
  register_->setValue(s.registerLength);
  clock_->setValue(s.clockPeriod);
  if (const int i = levels_->findData(s.levels); i >= 0) levels_->setCurrentIndex(i);
  fMin_->setValue(s.fMin);
  fMax_->setValue(s.fMax);
  seed_->setValue(static_cast<int>(s.seed));
  updating_ = false;
  updateVisibleRows();
  regenerate();
}

QString ExcitationDesigner::unit() const {
  return unit_->text().trimmed();
}

void ExcitationDesigner::setUnit(const QString& unit) {
  unit_->setText(unit);
  regenerate();
}

QString ExcitationDesigner::statusText() const {
  return status_->text();
}

void ExcitationDesigner::applyPreset(int index) {
  const std::vector<Preset> all = presets();
  if (index <= 0 || index >= int(all.size())) return;
  unit_->setText(QString::fromLatin1(all[index].unit));
  setSpec(all[index].spec);
  preset_->setCurrentIndex(index);
}

void ExcitationDesigner::updateVisibleRows() {
  const auto kind = static_cast<SignalKind>(kind_->currentData().toInt());
  form_->setRowVisible(holdMin_, kind == SignalKind::Aprbs);
  form_->setRowVisible(holdMax_, kind == SignalKind::Aprbs);
  form_->setRowVisible(stepTime_, kind == SignalKind::Step);
  const bool prbsLike = kind == SignalKind::Prbs || kind == SignalKind::MultilevelPrbs;
  form_->setRowVisible(register_, prbsLike);
  form_->setRowVisible(clock_, prbsLike);
  form_->setRowVisible(levels_, kind == SignalKind::MultilevelPrbs);
  form_->setRowVisible(fMin_, kind == SignalKind::Multisine);
  form_->setRowVisible(fMax_, kind == SignalKind::Multisine);
  form_->setRowVisible(seed_, kind != SignalKind::Step);
}

void ExcitationDesigner::regenerate() {
  if (updating_) return;
  const ExcitationSpec s = spec();
  Result<TimeSeries> made = generateExcitation(s, "u", unit().toStdString());
  if (!made) {
    status_->setText(tr("Cannot generate: %1").arg(QString::fromStdString(made.message())));
    status_->setStyleSheet(QStringLiteral("color: #b00020"));
    save_->setEnabled(false);
    return;
  }
  signal_ = std::move(made).value();
  QString summary = tr("%1 samples, %2 s").arg(signal_.size()).arg(double(signal_.size()) * s.ts);
  if (s.kind == SignalKind::MultilevelPrbs) {
    const PrbsPeriod period = prbsPeriod(s);
    summary += tr("; %1 levels, register of %2, period %3 samples (%4 s)")
                   .arg(s.levels)
                   .arg(period.registerLength)
                   .arg(period.samples)
                   .arg(period.samples * s.ts);
  } else if (s.kind == SignalKind::Prbs) {
    const PrbsPeriod period = prbsPeriod(s);
    summary += tr("; %1-bit register, period %2 samples (%3 s)")
                   .arg(period.registerLength)
                   .arg(period.samples)
                   .arg(period.samples * s.ts);
  }
  status_->setText(summary);
  status_->setStyleSheet({});
  save_->setEnabled(true);
  preview_->setSeries(signal_, kind_->currentText());
  emit signalChanged(signal_);
}

QString ExcitationDesigner::saveCsv(const QString& path) const {
  if (signal_.empty()) return tr("There is no valid signal to save.");
  const Status s = writeCsv(path, signal_);
  return s ? QString() : QString::fromStdString(s.message());
}

void ExcitationDesigner::saveInteractively() {
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Save excitation"), QStringLiteral("excitation.csv"), tr("CSV files (*.csv)"));
  if (path.isEmpty()) return;
  if (const QString error = saveCsv(path); !error.isEmpty())
    QMessageBox::warning(this, tr("Save failed"), error);
}

}  // namespace airmotor
