#include "docks/control_tuning_panel.h"

#include <QComboBox>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>
#include <cmath>
#include <utility>

#include "plot/value_text.h"

namespace airmotor {

ControlTuningPanel::ControlTuningPanel(SetupSource source, QWidget* parent)
    : QGroupBox(tr("Tuning"), parent),
      source_(std::move(source)),
      method_(new QComboBox),
      suggest_(new QPushButton(tr("Suggest gains"))),
      suggestionText_(new QLabel),
      apply_(new QPushButton(tr("Apply"))) {
  method_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  method_->setMinimumContentsLength(6);
  method_->addItem(tr("SIMC"), int(TuningMethod::Simc));
  method_->addItem(tr("ITAE"), int(TuningMethod::Itae));
  method_->setToolTip(
      tr("SIMC: Skogestad's rule from a first-order-plus-dead-time fit of a step test. ITAE: "
         "SIMC refined in closed-loop simulations with this limit and anti-windup for the least "
         "ITAE, overshoot at most 10 %"));
  suggest_->setToolTip(tr("Suggest Kp and Ki for this plant, setpoint and limit"));
  suggestionText_->setWordWrap(true);
  suggestionText_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  suggestionText_->setText(tr("No suggestion yet."));
  apply_->setToolTip(tr("Copy the suggested gains into Kp and Ki"));
  apply_->setEnabled(false);

  auto* tune = new QGridLayout;
  tune->addWidget(method_, 0, 0);
  tune->addWidget(suggest_, 0, 1);
  tune->addWidget(apply_, 0, 2);
  tune->addWidget(suggestionText_, 1, 0, 2, 3, Qt::AlignTop);
  tune->setColumnStretch(0, 1);
  setLayout(tune);

  // One button: Suggest gains, and Cancel while a suggestion is being worked out.
  connect(suggest_, &QPushButton::clicked, this, [this] {
    if (isSuggesting())
      cancelSuggestion();
    else
      suggestGains(TuningMethod(method_->currentData().toInt()));
  });
  connect(apply_, &QPushButton::clicked, this, &ControlTuningPanel::applySuggestion);
  tuning_.setPriority(Job::Priority::Background);  // computation: the window first
  connect(&tuning_, &Job::finished, this, &ControlTuningPanel::finishSuggestion);
}

ControlTuningPanel::~ControlTuningPanel() = default;  // tuning_ stops a tuning and waits for it

bool ControlTuningPanel::suggestGains(TuningMethod method) {
  const auto fail = [this](const QString& message) {
    suggestionText_->setText(message);
    emit refused(message);
    return false;
  };
  if (isSuggesting()) return fail(tr("A suggestion is being worked out."));
  const Setup setup = source_();
  if (!setup.open) return fail(tr("Choose a plant first."));
  if (!setup.limits) return fail(QString::fromStdString(setup.limits.message()));
  TuningRequest request;
  request.method = method;
  request.setpoint = setup.setpoint;
  request.duration = setup.duration;
  request.limits = *setup.limits;
  request.antiWindup = setup.antiWindup;
  request.tt = setup.tt;
  request.seed = setup.seed;
  inputUnit_ = unitText(setup.input);
  outputUnit_ = unitText(setup.output);
  const auto makePlant = [open = setup.open, seed = request.seed] { return open(seed); };
  outcome_.reset();
  tuning_.start([this, makePlant, request](std::stop_token stop) {
    auto outcome = std::make_shared<Result<TuningResult>>(suggestPiGains(makePlant, request, stop));
    tuning_.post([this, outcome] { outcome_ = outcome; });
    return Status{};
  });
  suggest_->setText(tr("Cancel"));
  suggest_->setToolTip(tr("Stop the tuning"));
  apply_->setEnabled(false);
  suggestionText_->setText(tr("Working out %1 gains for %2 at %3 %4...")
                               .arg(method_->itemText(method_->findData(int(method))), setup.plant,
                                    shortNumber(request.setpoint), unitText(setup.output)));
  return true;
}

void ControlTuningPanel::cancelSuggestion() {
  tuning_.requestStop();
}

void ControlTuningPanel::finishSuggestion() {
  suggest_->setText(tr("Suggest gains"));
  suggest_->setToolTip(tr("Suggest Kp and Ki for this plant, setpoint and limit"));
  const Result<TuningResult> outcome =
      outcome_ ? *outcome_ : Result<TuningResult>(Error{"the tuning returned nothing"});
  if (!outcome) {
    suggestion_.reset();
    apply_->setEnabled(false);
    suggestionText_->setText(
        tr("No suggestion: %1").arg(QString::fromStdString(outcome.message())));
    emit suggestionFinished(false);
    return;
  }
  suggestion_ = *outcome;
  const TuningResult& s = *suggestion_;
  // The units of the plant that was tuned, even if another one was chosen meanwhile.
  const QString& y = outputUnit_;
  const QString& u = inputUnit_;
  suggestionText_->setText(tr("FOPDT around u = %1 %2: K = %3 %4 per %2, τ = %5 s, θ = %6 s.\n"
                              "Suggested Kp %7, Ki %8 (ITAE %9, overshoot %10 %).")
                               .arg(shortNumber(s.operatingInput), u, shortNumber(s.model.gain), y,
                                    shortNumber(s.model.timeConstant),
                                    shortNumber(s.model.deadTime), shortNumber(s.gains.kp),
                                    shortNumber(s.gains.ki))
                               .arg(shortNumber(s.itae), shortNumber(s.overshootPercent)));
  suggestionText_->setToolTip(QString::fromStdString(s.summary));
  apply_->setEnabled(true);
  emit suggestionFinished(true);
}

void ControlTuningPanel::applySuggestion() {
  if (suggestion_) emit gainsApplied(suggestion_->gains.kp, suggestion_->gains.ki);
}

}  // namespace airmotor
