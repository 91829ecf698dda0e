#include "docks/control_relay_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <cmath>
#include <limits>
#include <utility>

#include "docks/buddy_label.h"
#include "plot/value_text.h"

namespace airmotor {
ControlRelayPanel::ControlRelayPanel(SetupSource source, QWidget* parent)
    : QGroupBox(tr("Relay test"), parent),
      source_(std::move(source)),
      rule_(new QComboBox),
      amplitude_(new QDoubleSpinBox),
      hysteresis_(new QDoubleSpinBox),
      cycles_(new QSpinBox),
      test_(new QPushButton(tr("Run relay test"))),
      apply_(new QPushButton(tr("Apply"))),
      summary_(new QLabel) {
  rule_->addItem(tr("Tyreus-Luyben"), int(RelayRule::TyreusLuyben));
  rule_->addItem(tr("Ziegler-Nichols"), int(RelayRule::ZieglerNichols));
  rule_->addItem(tr("SIMC"), int(RelayRule::Simc));
  rule_->setToolTip(
      tr("The PI rule applied to Ku and Pu. Tyreus-Luyben: Kp = Ku / 3.2, Ti = 2.2 Pu (calm). "
         "Ziegler-Nichols: Kp = 0.45 Ku, Ti = Pu / 1.2 (fast, oscillatory). SIMC: Skogestad's rule "
         "on the first-order-plus-dead-time model the test implies"));
  amplitude_->setRange(0.0, 1e6);
  amplitude_->setDecimals(1);
  amplitude_->setSingleStep(10.0);
  amplitude_->setSpecialValueText(tr("auto"));
  amplitude_->setKeyboardTracking(false);
  amplitude_->setToolTip(
      tr("The relay's step d about the input that holds the setpoint, input units; auto: 10 % "
         "of the limit's span"));
  // Below 0 reads "auto": 3 deviations of the noise; 0 is a relay without hysteresis.
  hysteresis_->setRange(-1.0, 1e6);
  hysteresis_->setDecimals(1);
  hysteresis_->setSingleStep(1.0);
  hysteresis_->setSpecialValueText(tr("auto"));
  hysteresis_->setValue(-1.0);
  hysteresis_->setKeyboardTracking(false);
  hysteresis_->setToolTip(
      tr("The relay switches only when the error passes ± this, output units, so that noise "
         "cannot chatter it; auto: 3 standard deviations of the noise"));
  cycles_->setRange(1, 100);
  cycles_->setValue(4);
  cycles_->setToolTip(
      tr("Steady periods of the oscillation to average for Ku and Pu; the test stops by itself "
         "once that many agree (or after 60 s of relay)"));
  apply_->setToolTip(tr("Copy the relay test's gains into Kp and Ki"));
  apply_->setEnabled(false);
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  summary_->setText(tr("No relay test yet."));

  // Two rows of settings and buttons, the result below them.
  auto* grid = new QGridLayout;
  grid->addWidget(buddyLabel(tr("Rule"), rule_), 0, 0);
  grid->addWidget(rule_, 0, 1, 1, 3);
  grid->addWidget(test_, 0, 4, 1, 2);
  grid->addWidget(apply_, 0, 6);
  grid->addWidget(buddyLabel(tr("Amplitude"), amplitude_), 1, 0);
  grid->addWidget(amplitude_, 1, 1);
  grid->addWidget(buddyLabel(tr("Hysteresis"), hysteresis_), 1, 2);
  grid->addWidget(hysteresis_, 1, 3);
  grid->addWidget(buddyLabel(tr("Cycles"), cycles_), 1, 4);
  grid->addWidget(cycles_, 1, 5, 1, 2);
  grid->addWidget(summary_, 2, 0, 1, 7, Qt::AlignTop);
  grid->setColumnStretch(1, 2);
  grid->setColumnStretch(3, 2);
  grid->setColumnStretch(5, 1);
  grid->setRowStretch(2, 1);
  setLayout(grid);

  // One button: Run relay test, and Cancel while it runs.
  connect(test_, &QPushButton::clicked, this, [this] {
    if (isTesting())
      cancelTest();
    else
      startTest();
  });
  connect(apply_, &QPushButton::clicked, this, &ControlRelayPanel::applyGains);
  connect(rule_, &QComboBox::currentIndexChanged, this, &ControlRelayPanel::showResult);
  connect(&job_, &Job::progressed, this, &ControlRelayPanel::takeSamples);
  connect(&job_, &Job::finished, this, &ControlRelayPanel::finishTest);
  updateButton();
}

ControlRelayPanel::~ControlRelayPanel() = default;  // job_ stops the test and waits for it

void ControlRelayPanel::setRule(RelayRule rule) {
  rule_->setCurrentIndex(rule_->findData(int(rule)));
}
RelayRule ControlRelayPanel::rule() const {
  return RelayRule(rule_->currentData().toInt());
}
void ControlRelayPanel::setAmplitude(double d) {
  amplitude_->setValue(d);
}
void ControlRelayPanel::setHysteresis(double eps) {
  hysteresis_->setValue(std::isnan(eps) ? hysteresis_->minimum() : eps);
}
void ControlRelayPanel::setCycles(int cycles) {
  cycles_->setValue(cycles);
}
QString ControlRelayPanel::resultText() const {
  return summary_->text();
}

void ControlRelayPanel::setUnits(const SignalInfo& input, const SignalInfo& output) {
  const QString in = unitText(input), out = unitText(output);
  amplitude_->setSuffix(in.isEmpty() ? QString() : QLatin1Char(' ') + in);
  hysteresis_->setSuffix(out.isEmpty() ? QString() : QLatin1Char(' ') + out);
}

void ControlRelayPanel::setAvailable(bool available, const QString& reason) {
  unavailable_ = available ? QString() : reason;
  updateButton();
}

void ControlRelayPanel::setLoopRunning(bool running) {
  loopRunning_ = running;
  updateButton();
}

void ControlRelayPanel::updateButton() {
  if (isTesting()) {
    test_->setText(tr("Cancel"));
    test_->setToolTip(tr("Stop the relay test; the plant is left safe"));
    test_->setEnabled(true);
    return;
  }
  test_->setText(tr("Run relay test"));
  test_->setEnabled(unavailable_.isEmpty() && !loopRunning_);
  test_->setToolTip(!unavailable_.isEmpty()
                        ? unavailable_
                        : tr("Put a relay in the loop at this setpoint and limit: the plant "
                             "oscillates at its ultimate period, which gives Ku, Pu and PI "
                             "gains without a model"));
}

bool ControlRelayPanel::startTest() {
  const auto fail = [this](const QString& message) {
    summary_->setText(message);
    emit refused(message);
    return false;
  };
  if (isTesting()) return fail(tr("A relay test is going."));
  if (!unavailable_.isEmpty()) return fail(unavailable_);
  if (loopRunning_) return fail(tr("A run is going; stop it first."));
  const Setup setup = source_();
  if (!setup.open) return fail(tr("Choose a plant first."));
  if (!setup.limits) return fail(QString::fromStdString(setup.limits.message()));
  RelayOptions o;
  o.setpoint = setup.setpoint;
  o.amplitude = amplitude_->value();
  o.hysteresis =
      hysteresis_->value() < 0.0 ? std::numeric_limits<double>::quiet_NaN() : hysteresis_->value();
  o.cycles = cycles_->value();
  o.settle = kRelayDefaultSettle;  // RelayOptions' own maxDuration (60 s) bounds the relay
  o.limits = *setup.limits;
  o.seed = setup.seed;
  // On the test's thread, every sample: into the buffer the GUI takes at the job's pace.
  o.sample = [this](double t, double r, double y, double u) {
    {
      std::lock_guard lock(mutex_);
      fresh_.push_back({t, r, y, u, u, -1});
    }
    job_.notify();
  };
  inputUnit_ = unitText(setup.input);
  outputUnit_ = unitText(setup.output);
  ts_ = setup.ts;
  result_.reset();
  outcome_.reset();
  {
    std::lock_guard lock(mutex_);
    fresh_.clear();
  }
  const auto makePlant = [open = setup.open, seed = setup.seed] { return open(seed); };
  job_.start([this, makePlant, o](std::stop_token stop) {
    auto outcome = std::make_shared<Result<RelayResult>>(runRelayTest(makePlant, o, stop));
    job_.post([this, outcome] { outcome_ = outcome; });
    return Status{};
  });
  updateButton();
  apply_->setEnabled(false);
  summary_->setText(
      tr("Relay test on %1 at %2 %3...").arg(setup.plant, shortNumber(o.setpoint), outputUnit_));
  emit testStarted(o.limits.min, o.limits.max, o.settle + o.maxDuration);
  return true;
}

void ControlRelayPanel::cancelTest() {
  job_.requestStop();
}

void ControlRelayPanel::takeSamples() {
  std::vector<StepResponsePlot::Sample> batch;
  {
    std::lock_guard lock(mutex_);
    batch.swap(fresh_);
  }
  if (!batch.empty()) emit samplesArrived(batch);
}

void ControlRelayPanel::finishTest() {
  takeSamples();
  updateButton();
  const Result<RelayResult> outcome =
      outcome_ ? *outcome_ : Result<RelayResult>(Error{"the relay test returned nothing"});
  outcome_.reset();
  if (!outcome) {
    summary_->setText(tr("No relay result: %1").arg(QString::fromStdString(outcome.message())));
    apply_->setEnabled(false);
    emit testFinished(false, tr("Relay test: %1").arg(QString::fromStdString(outcome.message())));
    return;
  }
  result_ = *outcome;
  showResult();
  apply_->setEnabled(true);
  emit testFinished(true, tr("Relay test: Ku %1 %2 per %3, Pu %4 s")
                              .arg(shortNumber(result_->ultimateGain), inputUnit_, outputUnit_,
                                   shortNumber(result_->ultimatePeriod)));
}

std::optional<PiGains> ControlRelayPanel::gains() const {
  if (!result_) return std::nullopt;
  return relayPiGains(*result_, rule(), ts_);
}

void ControlRelayPanel::applyGains() {
  if (std::optional<PiGains> g = gains()) emit gainsApplied(g->kp, g->ki);
}

// Ku, Pu, the oscillation, the FOPDT they imply and the chosen rule's gains.
void ControlRelayPanel::showResult() {
  if (!result_) return;
  const RelayResult& r = *result_;
  const PiGains g = *gains();
  const QString& u = inputUnit_;
  const QString& y = outputUnit_;
  summary_->setText(tr("Ku = %1 %2 per %3, Pu = %4 s: %5 cycles of ±%6 %3.\n"
                       "Relay ±%7 %2 about u = %8 %2; K = %9 %3 per %2.\n"
                       "FOPDT τ = %10 s, θ = %11 s. %12: Kp %13, Ki %14.")
                        .arg(shortNumber(r.ultimateGain), u, y, shortNumber(r.ultimatePeriod))
                        .arg(r.cycles)
                        .arg(shortNumber(r.oscillationAmplitude), shortNumber(r.amplitude),
                             shortNumber(r.bias), shortNumber(r.processGain),
                             shortNumber(r.model.timeConstant), shortNumber(r.model.deadTime),
                             rule_->currentText(), shortNumber(g.kp))
                        .arg(shortNumber(g.ki)));
  summary_->setToolTip(QString::fromStdString(r.summary));
}

}  // namespace airmotor
