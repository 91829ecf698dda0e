#include "docks/control_tuning_panel.h"

#include <QComboBox>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QTimer>
#include <cmath>
#include <utility>

#include "plot/step_metrics_table.h"
#include "plot/value_text.h"

namespace airmotor {

ControlTuningPanel::ControlTuningPanel(SetupSource source, QWidget* parent)
    : QGroupBox(tr("Tuning"), parent),
      source_(std::move(source)),
      method_(new QComboBox),
      suggest_(new QPushButton(tr("Suggest gains"))),
      suggestionText_(new QLabel),
      apply_(new QPushButton(tr("Apply"))),
      response_(new QSlider(Qt::Horizontal)),
      responseText_(new QLabel),
      previewText_(new QLabel),
      previewTimer_(new QTimer(this)) {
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
  apply_->setToolTip(tr("Copy the previewed gains into Kp and Ki"));
  apply_->setEnabled(false);
  response_->setRange(kRobust, kFast);
  response_->setValue(0);
  response_->setPageStep(2);
  response_->setTickPosition(QSlider::TicksBelow);
  response_->setEnabled(false);
  response_->setToolTip(
      tr("Robust (left) to fast (right): SIMC's closed-loop time constant τc from 8 θ to θ / 4. "
         "The middle is the suggestion itself. The preview follows; Apply applies what it shows"));
  response_->setAccessibleName(tr("Response: robust to fast"));
  responseText_->setWordWrap(true);
  previewText_->setWordWrap(true);
  previewText_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  previewTimer_->setSingleShot(true);
  previewTimer_->setInterval(150);

  auto* tune = new QGridLayout;
  tune->addWidget(method_, 0, 0);
  tune->addWidget(suggest_, 0, 1);
  tune->addWidget(apply_, 0, 2);
  tune->addWidget(suggestionText_, 1, 0, 1, 3, Qt::AlignTop);
  tune->addWidget(new QLabel(tr("Robust")), 2, 0, Qt::AlignLeft);
  tune->addWidget(response_, 2, 1);
  tune->addWidget(new QLabel(tr("Fast")), 2, 2, Qt::AlignLeft);
  tune->addWidget(responseText_, 3, 0, 1, 3);
  tune->addWidget(previewText_, 4, 0, 1, 3, Qt::AlignTop);
  tune->setColumnStretch(0, 1);
  tune->setColumnStretch(1, 2);
  setLayout(tune);

  // One button: Suggest gains, and Cancel while a suggestion is being worked out.
  connect(suggest_, &QPushButton::clicked, this, [this] {
    if (isSuggesting())
      cancelSuggestion();
    else
      suggestGains(TuningMethod(method_->currentData().toInt()));
  });
  connect(apply_, &QPushButton::clicked, this, &ControlTuningPanel::applySuggestion);
  connect(response_, &QSlider::valueChanged, this, [this] {
    preview_.reset();
    showPreview();
    previewTimer_->start();
  });
  connect(previewTimer_, &QTimer::timeout, this, &ControlTuningPanel::startPreview);
  tuning_.setPriority(Job::Priority::Background);  // computation: the window first
  connect(&tuning_, &Job::finished, this, [this] {
    if (previewing_)
      finishPreview();
    else
      finishSuggestion();
  });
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
  makePlant_ = makePlant;
  request_ = request;
  plantName_ = setup.plant;
  outcome_.reset();
  previewOutcome_.reset();
  previewing_ = false;
  previewPending_ = false;
  previewTimer_->stop();
  preview_.reset();
  emit previewCleared();
  tuning_.start([this, makePlant, request](std::stop_token stop) {
    auto outcome = std::make_shared<Result<TuningResult>>(suggestPiGains(makePlant, request, stop));
    // The suggestion's own preview, in the same job: its step on the plant, and the margins.
    std::shared_ptr<Result<GainPreview>> preview;
    if (*outcome)
      preview = std::make_shared<Result<GainPreview>>(previewPiGains(
          makePlant, request, (*outcome)->gains, (*outcome)->model, (*outcome)->ts, stop));
    tuning_.post([this, outcome, preview] {
      outcome_ = outcome;
      previewOutcome_ = preview;
    });
    return Status{};
  });
  suggest_->setText(tr("Cancel"));
  suggest_->setToolTip(tr("Stop the tuning"));
  apply_->setEnabled(false);
  response_->setEnabled(false);
  {
    const QSignalBlocker quiet(response_);
    response_->setValue(0);  // a new suggestion is previewed as it is
  }
  responseText_->clear();
  previewText_->clear();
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
    response_->setEnabled(false);
    previewText_->clear();
    responseText_->clear();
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
  response_->setEnabled(true);
  if (previewOutcome_ && *previewOutcome_) preview_ = **previewOutcome_;
  showPreview();
  if (previewOutcome_ && !*previewOutcome_)
    previewText_->setText(
        tr("No preview: %1").arg(QString::fromStdString(previewOutcome_->message())));
  emit suggestionFinished(true);
}

void ControlTuningPanel::applySuggestion() {
  if (std::optional<PiGains> g = previewGains()) emit gainsApplied(g->kp, g->ki);
}

void ControlTuningPanel::setResponsePosition(int position) {
  response_->setValue(position);
}

int ControlTuningPanel::responsePosition() const {
  return response_->value();
}

std::optional<PiGains> ControlTuningPanel::previewGains() const {
  if (!suggestion_) return std::nullopt;
  if (response_->value() == 0) return suggestion_->gains;
  const double theta = suggestion_->model.deadTime + 0.5 * suggestion_->ts;
  const double tauC = theta * std::exp2(-0.5 * response_->value());
  return simcPi(suggestion_->model, tauC, suggestion_->ts);
}

QString ControlTuningPanel::previewText() const {
  return previewText_->text();
}

void ControlTuningPanel::startPreview() {
  const std::optional<PiGains> gains = previewGains();
  if (!gains || !makePlant_) return;
  if (tuning_.isRunning()) {
    previewPending_ = true;  // the next one starts when this one is in
    if (previewing_) tuning_.requestStop();
    return;
  }
  previewPending_ = false;
  previewing_ = true;
  previewOutcome_.reset();
  tuning_.start([this, makePlant = makePlant_, request = request_, gains = *gains,
                 model = suggestion_->model, ts = suggestion_->ts](std::stop_token stop) {
    auto preview = std::make_shared<Result<GainPreview>>(
        previewPiGains(makePlant, request, gains, model, ts, stop));
    tuning_.post([this, preview] { previewOutcome_ = preview; });
    return Status{};
  });
  previewText_->setText(
      tr("Previewing Kp %1, Ki %2...").arg(shortNumber(gains->kp), shortNumber(gains->ki)));
}

void ControlTuningPanel::finishPreview() {
  previewing_ = false;
  if (previewPending_) {
    startPreview();
    return;
  }
  const std::optional<PiGains> gains = previewGains();
  if (previewOutcome_ && *previewOutcome_ && gains && (*previewOutcome_)->gains.kp == gains->kp &&
      (*previewOutcome_)->gains.ki == gains->ki)
    preview_ = **previewOutcome_;
  showPreview();
  if (previewOutcome_ && !*previewOutcome_)
    previewText_->setText(
        tr("No preview: %1").arg(QString::fromStdString(previewOutcome_->message())));
}

// The slider's words, the preview's metrics, margins and warnings, and the plot's preview run.
void ControlTuningPanel::showPreview() {
  const std::optional<PiGains> gains = previewGains();
  if (!suggestion_ || !gains) return;
  const double theta = suggestion_->model.deadTime + 0.5 * suggestion_->ts;
  if (response_->value() == 0)
    responseText_->setText(
        tr("The suggestion: Kp %1, Ki %2.").arg(shortNumber(gains->kp), shortNumber(gains->ki)));
  else
    responseText_->setText(tr("SIMC with τc = %1 s (θ = %2 s): Kp %3, Ki %4.")
                               .arg(shortNumber(theta * std::exp2(-0.5 * response_->value())),
                                    shortNumber(theta), shortNumber(gains->kp),
                                    shortNumber(gains->ki)));
  if (!preview_) {
    emit previewCleared();
    return;
  }
  const GainPreview& p = *preview_;
  const StepMetrics& m = p.run.metrics;
  const QString& y = outputUnit_;
  QStringList lines;
  lines << tr("Preview on %1: overshoot %2 %, settling %3.")
               .arg(plantName_, shortNumber(m.overshootPercent),
                    std::isfinite(m.settlingTime) ? tr("%1 s").arg(shortNumber(m.settlingTime))
                                                  : tr("none within the run"));
  if (p.margins)
    lines << tr("Gain margin %1, phase margin %2° (on the FOPDT).")
                 .arg(std::isfinite(p.margins->gainMargin) ? shortNumber(p.margins->gainMargin)
                                                           : tr("infinite"),
                      shortNumber(p.margins->phaseMargin));
  else
    lines << tr("No margins: %1").arg(QString::fromStdString(p.margins.message()));
  QStringList warnings;
  // The engine's conditions (GainPreview), worded in the interface's language.
  if (p.neverMoved)
    warnings << tr(
        "the actuator sits at its limit and the output hardly moves: the limit lies "
        "below the plant's breakaway or inside its dead band");
  if (const QString w = StepMetricsTable::warningText(m, y); !w.isEmpty()) warnings << w;
  if (p.smallMargins) warnings << tr("small stability margins: the loop is close to oscillating");
  if (p.unsettled) warnings << tr("it does not settle within the run");
  QString text = lines.join(QLatin1Char(' ')).toHtmlEscaped();
  if (!warnings.isEmpty())
    text += QStringLiteral("<br><span style=\"color:#b00020\">%1</span>")
                .arg(tr("Warning: %1.").arg(warnings.join(QStringLiteral("; "))).toHtmlEscaped());
  previewText_->setText(text);
  emit previewReady(tr("Preview (not applied): Kp %1, Ki %2")
                        .arg(shortNumber(p.gains.kp), shortNumber(p.gains.ki)),
                    p.run, request_.limits.min, request_.limits.max);
}

}  // namespace airmotor
