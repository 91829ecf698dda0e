// The Validation dock's result tabs: overlays, the metrics table with its number cells and
// verdict badges, and the correlation tests with their choosers.
#include "docks/validation_results.h"

#include <qcustomplot.h>

#include <QApplication>
#include <QClipboard>
#include <QColor>
#include <QComboBox>
#include <QFont>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "plot/frozen_column.h"
#include "plot/table_export.h"
#include "plot/validation_plots.h"

namespace airmotor {

namespace {

// The table's numeric columns: header and the value of one prediction's metrics.
struct MetricColumn {
  const char* header;
  double (*value)(const PredictionValidation&);
};
const MetricColumn kColumns[] = {
    {QT_TRANSLATE_NOOP("airmotor::ValidationResults", "ITAE"),
     [](const auto& p) { return p.metrics.itae; }},
    {QT_TRANSLATE_NOOP("airmotor::ValidationResults", "IAE"),
     [](const auto& p) { return p.metrics.iae; }},
    {QT_TRANSLATE_NOOP("airmotor::ValidationResults", "ISE"),
     [](const auto& p) { return p.metrics.ise; }},
    {QT_TRANSLATE_NOOP("airmotor::ValidationResults", "SSE"),
     [](const auto& p) { return p.metrics.sse; }},
    {QT_TRANSLATE_NOOP("airmotor::ValidationResults", "MSE"),
     [](const auto& p) { return p.metrics.mse; }},
    {QT_TRANSLATE_NOOP("airmotor::ValidationResults", "RMSE"),
     [](const auto& p) { return p.metrics.rmse; }},
    {QT_TRANSLATE_NOOP("airmotor::ValidationResults", "NDEI"),
     [](const auto& p) { return p.metrics.ndei; }},
    {QT_TRANSLATE_NOOP("airmotor::ValidationResults", "Fit %"),
     [](const auto& p) { return p.metrics.fitPercent; }},
    {QT_TRANSLATE_NOOP("airmotor::ValidationResults", "R²"),
     [](const auto& p) { return p.metrics.r2; }},
    {QT_TRANSLATE_NOOP("airmotor::ValidationResults", "max |e|"),
     [](const auto& p) { return p.metrics.maxAbsError; }},
};
constexpr int kLeadColumns = 3;  // model, part, prediction

// A number cell that sorts by value.
class NumberItem : public QTableWidgetItem {
 public:
  explicit NumberItem(double v)
      : QTableWidgetItem(std::isfinite(v) ? QString::number(v, 'g', 5) : QStringLiteral("—")),
        value_(v) {
    setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  }
  bool operator<(const QTableWidgetItem& other) const override {
    if (const auto* n = dynamic_cast<const NumberItem*>(&other)) return value_ < n->value_;
    return QTableWidgetItem::operator<(other);
  }

 private:
  double value_;
};

const PredictionValidation& residualOf(const ModelValidation& v, int residual) {
  switch (residual) {
    case 0:
      return v.estimation.osa;
    case 1:
      return v.test.osa;
    case 2:
      return v.estimation.mpo;
    default:
      return v.test.mpo;
  }
}

}  // namespace

ValidationResults::ValidationResults(QWidget* parent)
    : QTabWidget(parent),
      osaPlot_(new OverlayPlot),
      mpoPlot_(new OverlayPlot),
      table_(new QTableWidget),
      units_(new QLabel),
      shownModel_(new QComboBox),
      shownResidual_(new QComboBox),
      horizonPlot_(new HorizonPlot),
      staticMap_(new ValidationStaticMap) {
  addTab(makePredictionsTab(), tr("Predictions"));
  addTab(makeMetricsTab(), tr("Metrics"));
  addTab(makeCorrelationsTab(), tr("Correlation tests"));
  addTab(horizonPlot_, tr("Horizons"));
  setTabToolTip(3, tr("Fit k samples ahead, from one step ahead to the free run"));
  addTab(staticMap_, tr("Static map"));
}

QWidget* ValidationResults::makePredictionsTab() {
  auto* predictions = new QWidget;
  auto* predictionsLayout = new QVBoxLayout(predictions);
  predictionsLayout->setContentsMargins(0, 0, 0, 0);
  predictionsLayout->addWidget(osaPlot_);
  predictionsLayout->addWidget(mpoPlot_);
  // One time axis (issue 23): zooming or dragging either plot moves the other with it.
  QCPAxis* osaTime = osaPlot_->customPlot()->xAxis;
  QCPAxis* mpoTime = mpoPlot_->customPlot()->xAxis;
  for (auto [from, to] : {std::pair{osaTime, mpoTime}, std::pair{mpoTime, osaTime}}) {
    connect(from, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), to,
            [to](const QCPRange& range) {
              if (to->range() == range) return;
              to->setRange(range);
              to->parentPlot()->replot(QCustomPlot::rpQueuedReplot);
            });
  }
  return predictions;
}

QWidget* ValidationResults::makeMetricsTab() {
  auto* metrics = new QWidget;
  auto* metricsLayout = new QVBoxLayout(metrics);
  metricsLayout->setContentsMargins(0, 0, 0, 0);
  QStringList headers{tr("Model"), tr("Part"), tr("Prediction")};
  for (const MetricColumn& c : kColumns)
    headers << tr(c.header);
  headers << tr("Tests passed");
  table_->setColumnCount(int(headers.size()));
  table_->setHorizontalHeaderLabels(headers);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->verticalHeader()->setVisible(false);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->setToolTip(tr("Errors on the output's own scale; click a header to sort"));
  freezeFirstColumn(table_);  // the model's name stays in view while the metrics scroll
  auto* copyText = new QPushButton(tr("Copy as text"));
  auto* copyCsv = new QPushButton(tr("Copy as CSV"));
  copyText->setToolTip(tr("Tab-separated, for a spreadsheet or a report"));
  copyCsv->setToolTip(tr("Comma-separated values"));
  auto* saveCsv = new QPushButton(tr("Save as CSV..."));
  saveCsv->setToolTip(tr("Write the table to a CSV file"));
  connect(copyText, &QPushButton::clicked, this, [this] { copyTable(QLatin1Char('\t')); });
  connect(copyCsv, &QPushButton::clicked, this, [this] { copyTable(QLatin1Char(',')); });
  connect(saveCsv, &QPushButton::clicked, this,
          [this] { saveTableInteractively(*table_, QStringLiteral("validation.csv"), this); });
  auto* copyButtons = new QHBoxLayout;
  copyButtons->addStretch(1);
  copyButtons->addWidget(copyText);
  copyButtons->addWidget(copyCsv);
  copyButtons->addWidget(saveCsv);
  units_->setWordWrap(true);
  metricsLayout->addWidget(units_);
  metricsLayout->addWidget(table_, 1);
  metricsLayout->addLayout(copyButtons);
  return metrics;
}

QWidget* ValidationResults::makeCorrelationsTab() {
  auto* correlations = new QWidget;
  auto* correlationLayout = new QVBoxLayout(correlations);
  correlationLayout->setContentsMargins(0, 0, 0, 0);
  shownResidual_->addItems({tr("OSA residual, estimation part"), tr("OSA residual, test part"),
                            tr("Free-run residual, estimation part"),
                            tr("Free-run residual, test part")});
  shownModel_->setToolTip(tr("Whose residuals the tests show"));
  shownResidual_->setToolTip(tr("Which residual the tests show"));
  auto* pick = new QHBoxLayout;
  pick->addWidget(shownModel_, 1);
  pick->addWidget(shownResidual_, 1);
  correlationLayout->addLayout(pick);
  auto* grid = new QGridLayout;
  for (int i = 0; i < 5; ++i) {
    correlation_[std::size_t(i)] = new CorrelationPlot;
    grid->addWidget(correlation_[std::size_t(i)], i / 2, i % 2);
  }
  correlationLayout->addLayout(grid, 1);
  connect(shownModel_, &QComboBox::currentIndexChanged, this,
          &ValidationResults::showSelectedCorrelations);
  connect(shownResidual_, &QComboBox::currentIndexChanged, this,
          &ValidationResults::showSelectedCorrelations);
  return correlations;
}

void ValidationResults::setOutcomes(std::vector<ValidationOutcome> outcomes, const DataSplit& split,
                                    const TimeSeries& data) {
  outcomes_ = std::move(outcomes);
  fillTable(data);
  fillOverlays(split, data);
  fillHorizons();
  {
    const QSignalBlocker block(shownModel_);
    shownModel_->clear();
    for (const ValidationOutcome& o : outcomes_)
      shownModel_->addItem(o.name);
  }
  showCorrelations(0, shownResidual_->currentIndex());
}

void ValidationResults::clearOutcomes() {
  outcomes_.clear();
  table_->setSortingEnabled(false);
  table_->setRowCount(0);
  osaPlot_->clear();
  mpoPlot_->clear();
  horizonPlot_->clear();
  for (CorrelationPlot* p : correlation_)
    p->clear();
}

// Each model's fit k samples ahead, test part solid and estimation part dashed; no point where
// the prediction diverged or failed.
void ValidationResults::fillHorizons() {
  std::vector<HorizonPlot::Curve> curves;
  for (std::size_t m = 0; m < outcomes_.size(); ++m) {
    const ValidationOutcome& o = outcomes_[m];
    if (!o.result) continue;
    for (const auto& [set, test] :
         {std::pair{&o.result->test, true}, std::pair{&o.result->estimation, false}}) {
      if (set->horizons.empty()) continue;
      HorizonPlot::Curve c;
      c.name = test ? tr("%1, test part").arg(o.name) : tr("%1, estimation part").arg(o.name);
      c.model = int(m);
      c.test = test;
      for (const HorizonValidation& h : set->horizons) {
        c.horizons.push_back(h.horizon);
        const PredictionValidation& p = h.prediction;
        c.fitPercent.push_back(p.ok() && !p.diverged ? p.metrics.fitPercent
                                                     : std::numeric_limits<double>::quiet_NaN());
      }
      curves.push_back(std::move(c));
    }
  }
  horizonPlot_->setCurves(curves, tr("Fit k samples ahead (1 = one step ahead)"));
}

namespace {

// How many of the data's outputs the outcomes predict.
int outputsShown(const std::vector<ValidationOutcome>& outcomes) {
  std::vector<int> seen;
  for (const ValidationOutcome& o : outcomes)
    if (std::find(seen.begin(), seen.end(), o.output) == seen.end()) seen.push_back(o.output);
  return int(seen.size());
}

}  // namespace

void ValidationResults::fillTable(const TimeSeries& data) {
  // The units of the outputs validated: one, or each output's (several outputs).
  QStringList units;
  const bool several = outputsShown(outcomes_) > 1;
  for (const ValidationOutcome& o : outcomes_) {
    if (o.output >= int(data.outputs().size())) continue;
    const Channel& y = data.outputs()[std::size_t(o.output)];
    const QString unit = y.unit.empty() ? tr("y's unit") : QString::fromStdString(y.unit);
    const QString entry =
        several ? QStringLiteral("%1: %2").arg(QString::fromStdString(y.name), unit) : unit;
    if (!units.contains(entry)) units << entry;
  }
  if (several) {
    units_->setText(tr("Errors on each output's own scale (%1): IAE in its unit·s, ITAE in its "
                       "unit·s², ISE in its unit²·s, SSE and MSE in its unit², RMSE and max |e| "
                       "in its unit; NDEI, fit % and R² have no unit. Tests passed: of the five "
                       "correlation tests at the 95 % level.")
                        .arg(units.join(QStringLiteral(", "))));
  } else {
    const QString u = units.isEmpty() ? tr("y's unit") : units.front();
    units_->setText(tr("Errors on the output's scale: IAE in %1·s, ITAE in %1·s², ISE in (%1)²·s, "
                       "SSE and MSE in (%1)², RMSE and max |e| in %1; NDEI, fit % and R² have no "
                       "unit. Tests passed: of the five correlation tests at the 95 % level.")
                        .arg(u));
  }
  table_->setSortingEnabled(false);
  table_->setRowCount(0);
  for (const ValidationOutcome& o : outcomes_) {
    if (!o.result) continue;
    const struct {
      const char* part;
      const char* kind;
      const PredictionValidation* p;
    } rows[] = {{QT_TR_NOOP("estimation"), QT_TR_NOOP("OSA"), &o.result->estimation.osa},
                {QT_TR_NOOP("estimation"), QT_TR_NOOP("MPO"), &o.result->estimation.mpo},
                {QT_TR_NOOP("test"), QT_TR_NOOP("OSA"), &o.result->test.osa},
                {QT_TR_NOOP("test"), QT_TR_NOOP("MPO"), &o.result->test.mpo}};
    for (const auto& r : rows) {
      const int row = table_->rowCount();
      table_->insertRow(row);
      table_->setItem(row, 0, new QTableWidgetItem(o.name));
      table_->setItem(row, 1, new QTableWidgetItem(tr(r.part)));
      table_->setItem(row, 2, new QTableWidgetItem(tr(r.kind)));
      int column = kLeadColumns;
      const double nan = std::numeric_limits<double>::quiet_NaN();
      for (const MetricColumn& c : kColumns)
        table_->setItem(row, column++, new NumberItem(r.p->ok() ? c.value(*r.p) : nan));
      int passed = 0;
      for (const CorrelationTest& t : r.p->tests.tests)
        passed += r.p->ok() && t.pass && t.notApplicable.empty();
      QTableWidgetItem* verdict = nullptr;
      if (r.p->diverged) {
        // A red badge: the numbers of this row are not those of a prediction.
        verdict = new QTableWidgetItem(tr("diverged"));
        verdict->setBackground(QColor(176, 24, 24));
        verdict->setForeground(Qt::white);
        QFont bold = verdict->font();
        bold.setBold(true);
        verdict->setFont(bold);
        verdict->setToolTip(QString::fromStdString(r.p->verdict));
      } else if (!r.p->ok()) {
        verdict = new QTableWidgetItem(tr("not computed"));
        verdict->setToolTip(QString::fromStdString(r.p->error));
      } else {
        verdict = new QTableWidgetItem(tr("%1 of 5").arg(passed));
      }
      table_->setItem(row, column, verdict);
    }
  }
  table_->setSortingEnabled(true);
}

void ValidationResults::fillOverlays(const DataSplit& split, const TimeSeries& data) {
  osaPlot_->clear();
  mpoPlot_->clear();
  if (outcomes_.empty()) return;
  const TimeSeries& est = split.estimation;
  const TimeSeries& test = split.test;
  auto join = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    std::vector<double> v(a.data(), a.data() + a.size());
    v.insert(v.end(), b.data(), b.data() + b.size());
    return v;
  };
  const std::vector<double> t = join(est.timeVector(), test.timeVector());
  // Every output an outcome predicts is drawn measured (a model of several outputs: each).
  std::vector<int> shown;
  for (const ValidationOutcome& o : outcomes_)
    if (o.output < int(data.outputs().size()) && o.output < int(est.outputs().size()) &&
        std::find(shown.begin(), shown.end(), o.output) == shown.end())
      shown.push_back(o.output);
  if (shown.empty()) shown.push_back(0);
  std::sort(shown.begin(), shown.end());
  QStringList labels;
  for (int k : shown) {
    const Channel& y = data.outputs()[std::size_t(k)];
    labels << (y.unit.empty() ? QString::fromStdString(y.name)
                              : QStringLiteral("%1 (%2)").arg(QString::fromStdString(y.name),
                                                              QString::fromStdString(y.unit)));
  }
  const QString yLabel = labels.join(QStringLiteral(", "));
  for (bool osa : {true, false}) {
    std::vector<OverlayPlot::Line> lines;
    for (int k : shown)
      lines.push_back(
          {shown.size() > 1
               ? tr("measured %1").arg(QString::fromStdString(data.outputs()[std::size_t(k)].name))
               : tr("measured"),
           t, join(est.outputs()[std::size_t(k)].values, test.outputs()[std::size_t(k)].values)});
    for (const ValidationOutcome& o : outcomes_) {
      if (!o.result) continue;
      const SetValidation& e = o.result->estimation;
      const SetValidation& s = o.result->test;
      // The test part's fit in the legend (issue 23), where a student reads it off the figure.
      const PredictionValidation& scored = osa ? s.osa : s.mpo;
      const QString fit = scored.ok() && std::isfinite(scored.metrics.fitPercent)
                              ? tr(", test fit %1 %").arg(scored.metrics.fitPercent, 0, 'f', 1)
                              : QString();
      lines.push_back({QStringLiteral("%1 %2%3").arg(o.name, osa ? tr("OSA") : tr("MPO"), fit), t,
                       join(osa ? e.osa.prediction : e.mpo.prediction,
                            osa ? s.osa.prediction : s.mpo.prediction)});
    }
    const double splitTime = test.size() > 0 ? test.time(0) : std::nan("");
    (osa ? osaPlot_ : mpoPlot_)
        ->setLines(lines,
                   osa ? tr("One-step-ahead prediction (OSA)") : tr("Free-run prediction (MPO)"),
                   yLabel, splitTime);
  }
}

void ValidationResults::showSelectedCorrelations() {
  showCorrelations(shownModel_->currentIndex(), shownResidual_->currentIndex());
}

void ValidationResults::showCorrelations(int model, int residual) {
  for (CorrelationPlot* p : correlation_)
    p->clear();
  if (model < 0 || model >= int(outcomes_.size()) || !outcomes_[std::size_t(model)].result) return;
  const PredictionValidation& p = residualOf(*outcomes_[std::size_t(model)].result, residual);
  if (!p.ok()) return;
  for (std::size_t i = 0; i < correlation_.size(); ++i)
    correlation_[i]->setTest(p.tests.tests[i]);
}

bool ValidationResults::showTab(const QString& name) {
  const QStringList names{QStringLiteral("predictions"), QStringLiteral("metrics"),
                          QStringLiteral("correlations"), QStringLiteral("horizons"),
                          QStringLiteral("static-map")};
  const int index = int(names.indexOf(name));
  if (index < 0) return false;
  setCurrentIndex(index);
  return true;
}

QString ValidationResults::tableText(QChar separator) const {
  return tableToText(*table_, separator);
}

void ValidationResults::copyTable(QChar separator) {
  QApplication::clipboard()->setText(tableText(separator));
  emit tableCopied(table_->rowCount());
}

}  // namespace airmotor
