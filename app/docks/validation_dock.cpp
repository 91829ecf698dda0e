#include "docks/validation_dock.h"

#include <QApplication>
#include <QClipboard>
#include <QColor>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFont>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include "io/model_json.h"
#include "io/validation_json.h"
#include "model/model.h"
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
    {QT_TRANSLATE_NOOP("airmotor::ValidationDock", "ITAE"),
     [](const auto& p) { return p.metrics.itae; }},
    {QT_TRANSLATE_NOOP("airmotor::ValidationDock", "IAE"),
     [](const auto& p) { return p.metrics.iae; }},
    {QT_TRANSLATE_NOOP("airmotor::ValidationDock", "ISE"),
     [](const auto& p) { return p.metrics.ise; }},
    {QT_TRANSLATE_NOOP("airmotor::ValidationDock", "SSE"),
     [](const auto& p) { return p.metrics.sse; }},
    {QT_TRANSLATE_NOOP("airmotor::ValidationDock", "MSE"),
     [](const auto& p) { return p.metrics.mse; }},
    {QT_TRANSLATE_NOOP("airmotor::ValidationDock", "RMSE"),
     [](const auto& p) { return p.metrics.rmse; }},
    {QT_TRANSLATE_NOOP("airmotor::ValidationDock", "NDEI"),
     [](const auto& p) { return p.metrics.ndei; }},
    {QT_TRANSLATE_NOOP("airmotor::ValidationDock", "Fit %"),
     [](const auto& p) { return p.metrics.fitPercent; }},
    {QT_TRANSLATE_NOOP("airmotor::ValidationDock", "R²"),
     [](const auto& p) { return p.metrics.r2; }},
    {QT_TRANSLATE_NOOP("airmotor::ValidationDock", "max |e|"),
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

ValidationDock::ValidationDock(QWidget* parent)
    : QWidget(parent),
      dataLabel_(new QLabel(tr("No data set yet: open or record one."))),
      splitBox_(new QDoubleSpinBox),
      lags_(new QSpinBox),
      list_(new QListWidget),
      load_(new QPushButton(tr("Load model..."))),
      run_(new QPushButton(tr("Validate"))),
      status_(new QLabel),
      warning_(new QLabel),
      tabs_(new QTabWidget),
      osaPlot_(new OverlayPlot),
      mpoPlot_(new OverlayPlot),
      table_(new QTableWidget),
      shownModel_(new QComboBox),
      shownResidual_(new QComboBox),
      staticMap_(new ValidationStaticMap) {
  dataLabel_->setWordWrap(true);
  splitBox_->setRange(0.05, 0.95);
  splitBox_->setSingleStep(0.05);
  splitBox_->setValue(0.5);
  splitBox_->setToolTip(tr("Share of the record that is the estimation part; the rest is test"));
  lags_->setRange(1, 1000);
  lags_->setValue(20);
  lags_->setToolTip(tr("Correlation tests at lags -L..L"));
  list_->setMaximumHeight(list_->fontMetrics().lineSpacing() * 5);  // in the user's font
  list_->setToolTip(tr("Models to validate: trained ones join here; tick the ones to compare"));
  load_->setToolTip(tr("Add a model saved as JSON or .fis"));
  run_->setToolTip(
      tr("Validate the ticked models on the data set (OSA and free run; Ctrl+Shift+V)"));
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  warning_->setWordWrap(true);
  warning_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  warning_->setStyleSheet(
      QStringLiteral("QLabel { color: white; background: #b01818; "
                     "font-weight: bold; padding: 4px; border-radius: 3px; }"));
  warning_->hide();

  auto* form = new QFormLayout;
  form->addRow(tr("Data"), dataLabel_);
  auto* settings = new QHBoxLayout;
  settings->addWidget(splitBox_);
  settings->addWidget(new QLabel(tr("Lags")));
  settings->addWidget(lags_);
  form->addRow(tr("Estimation share"), settings);
  form->addRow(tr("Models"), list_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(load_);
  buttons->addWidget(run_);

  auto* predictions = new QWidget;
  auto* predictionsLayout = new QVBoxLayout(predictions);
  predictionsLayout->setContentsMargins(0, 0, 0, 0);
  predictionsLayout->addWidget(osaPlot_);
  predictionsLayout->addWidget(mpoPlot_);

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
  auto* copyText = new QPushButton(tr("Copy as text"));
  auto* copyCsv = new QPushButton(tr("Copy as CSV"));
  copyText->setToolTip(tr("Tab-separated, for a spreadsheet or a report"));
  copyCsv->setToolTip(tr("Comma-separated values"));
  auto* saveCsv = new QPushButton(tr("Save as CSV..."));
  saveCsv->setToolTip(tr("Write the table to a CSV file"));
  connect(saveCsv, &QPushButton::clicked, this,
          [this] { saveTableInteractively(*table_, QStringLiteral("validation.csv"), this); });
  auto* copyButtons = new QHBoxLayout;
  copyButtons->addStretch(1);
  copyButtons->addWidget(copyText);
  copyButtons->addWidget(copyCsv);
  copyButtons->addWidget(saveCsv);
  units_ = new QLabel;
  units_->setWordWrap(true);
  metricsLayout->addWidget(units_);
  metricsLayout->addWidget(table_, 1);
  metricsLayout->addLayout(copyButtons);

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

  tabs_->addTab(predictions, tr("Predictions"));
  tabs_->addTab(metrics, tr("Metrics"));
  tabs_->addTab(correlations, tr("Correlation tests"));
  tabs_->addTab(staticMap_, tr("Static map"));

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addLayout(buttons);
  layout->addWidget(status_);
  layout->addWidget(warning_);
  layout->addWidget(tabs_, 1);
  layout->addStretch(0);

  connect(run_, &QPushButton::clicked, this, &ValidationDock::validate);
  connect(load_, &QPushButton::clicked, this, &ValidationDock::loadModelInteractively);
  connect(copyText, &QPushButton::clicked, this, [this] { copyTable(QLatin1Char('\t')); });
  connect(copyCsv, &QPushButton::clicked, this, [this] { copyTable(QLatin1Char(',')); });
  connect(&watcher_, &QFutureWatcher<std::vector<Outcome>>::finished, this,
          &ValidationDock::finish);
  auto update = [this] {
    showCorrelations(shownModel_->currentIndex(), shownResidual_->currentIndex());
  };
  connect(shownModel_, &QComboBox::currentIndexChanged, this, update);
  connect(shownResidual_, &QComboBox::currentIndexChanged, this, update);
  connect(list_, &QListWidget::currentRowChanged, this, [this](int row) {
    if (row >= 0 && row < int(models_.size()))
      staticMap_->selectModel(models_[std::size_t(row)].name);
  });
}

ValidationDock::~ValidationDock() {
  watcher_.waitForFinished();
}

void ValidationDock::setData(const TimeSeries& data, const QString& name) {
  data_ = data;
  dataName_ = name;
  dataLabel_->setText(tr("%1 (%n sample(s))", nullptr, int(data.size())).arg(name));
  staticMap_->setData(data);
}

void ValidationDock::setSplit(double fraction) {
  splitBox_->setValue(fraction);
}

void ValidationDock::addModel(const QString& name, std::shared_ptr<const Model> model) {
  for (std::size_t i = 0; i < models_.size(); ++i) {
    if (models_[i].name == name) {
      models_[i].model = std::move(model);
      staticMap_->setModels(models_);
      return;
    }
  }
  models_.push_back({name, std::move(model)});
  auto* item = new QListWidgetItem(name, list_);
  item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
  item->setCheckState(Qt::Checked);
  staticMap_->setModels(models_);
}

bool ValidationDock::clearModels() {
  if (isRunning()) return false;
  models_.clear();
  list_->clear();
  staticMap_->setModels(models_);
  outcomes_.clear();
  fillWarnings();
  table_->setSortingEnabled(false);
  table_->setRowCount(0);
  osaPlot_->clear();
  mpoPlot_->clear();
  for (CorrelationPlot* p : correlation_)
    p->clear();
  return true;
}

bool ValidationDock::renameModel(const QString& name, const QString& newName) {
  for (std::size_t i = 0; i < models_.size(); ++i) {
    if (models_[i].name != name) continue;
    models_[i].name = newName;
    list_->item(int(i))->setText(newName);
    staticMap_->setModels(models_);
    return true;
  }
  return false;
}

bool ValidationDock::removeModel(const QString& name) {
  for (std::size_t i = 0; i < models_.size(); ++i) {
    if (models_[i].name != name) continue;
    models_.erase(models_.begin() + std::ptrdiff_t(i));
    delete list_->takeItem(int(i));  // a running validation holds its own copy of the model
    staticMap_->setModels(models_);
    return true;
  }
  return false;
}

QStringList ValidationDock::modelNames() const {
  QStringList names;
  for (const Entry& e : models_)
    names << e.name;
  return names;
}

int ValidationDock::modelCount() const {
  return int(models_.size());
}

bool ValidationDock::isRunning() const {
  return watcher_.isRunning();
}

QString ValidationDock::statusText() const {
  return status_->text();
}

bool ValidationDock::warningShown() const {
  return !warning_->isHidden();
}

bool ValidationDock::restore(const QStringList& names, double split, int lags) {
  if (isRunning()) return false;
  splitBox_->setValue(split);
  lags_->setValue(lags);
  for (int i = 0; i < list_->count(); ++i)
    list_->item(i)->setCheckState(names.contains(models_[std::size_t(i)].name) ? Qt::Checked
                                                                               : Qt::Unchecked);
  const bool started = validate();
  restoring_ = started;
  return started;
}

bool ValidationDock::validate() {
  if (isRunning()) return false;
  restoring_ = false;
  if (data_.empty() || data_.inputs().empty() || data_.outputs().empty()) {
    status_->setText(tr("Open or record a data set with inputs and an output first."));
    return false;
  }
  std::vector<Entry> chosen;
  for (int i = 0; i < list_->count(); ++i)
    if (list_->item(i)->checkState() == Qt::Checked) chosen.push_back(models_[std::size_t(i)]);
  if (chosen.empty()) {
    status_->setText(tr("Train a model or load one, and tick it."));
    return false;
  }
  Result<DataSplit> parts = splitByFraction(data_, splitBox_->value());
  if (!parts) {
    status_->setText(QString::fromStdString(parts.message()));
    return false;
  }
  split_ = std::move(parts).value();
  runSplit_ = splitBox_->value();
  runLags_ = lags_->value();
  ValidationOptions options;
  options.correlation.maxLag = lags_->value();
  run_->setEnabled(false);
  status_->setText(tr("Validating %n model(s)...", nullptr, int(chosen.size())));
  watcher_.setFuture(QtConcurrent::run([chosen, split = split_, options] {
    std::vector<Outcome> outcomes;
    for (const Entry& e : chosen)
      outcomes.push_back(
          {e.name, e.model, validateModel(*e.model, split.estimation, split.test, options)});
    return outcomes;
  }));
  return true;
}

void ValidationDock::finish() {
  run_->setEnabled(true);
  outcomes_ = watcher_.result();
  validatedSplit_ = runSplit_;
  validatedLags_ = runLags_;
  QStringList problems;
  for (const Outcome& o : outcomes_) {
    if (!o.result) {
      problems << QStringLiteral("%1: %2").arg(o.name, QString::fromStdString(o.result.message()));
      continue;
    }
    for (const PredictionValidation* p : {&o.result->estimation.osa, &o.result->estimation.mpo,
                                          &o.result->test.osa, &o.result->test.mpo})
      if (!p->ok())
        problems << QStringLiteral("%1: %2").arg(o.name, QString::fromStdString(p->error));
  }
  status_->setText(
      problems.isEmpty()
          ? tr("Validated %n model(s) on %1.", nullptr, int(outcomes_.size())).arg(dataName_)
          : problems.join(QLatin1Char('\n')));
  fillWarnings();
  fillTable();
  fillOverlays();
  {
    const QSignalBlocker block(shownModel_);
    shownModel_->clear();
    for (const Outcome& o : outcomes_)
      shownModel_->addItem(o.name);
  }
  showCorrelations(0, shownResidual_->currentIndex());
  bool ok = !outcomes_.empty();
  for (const Outcome& o : outcomes_)
    ok = ok && o.result.ok();
  emit validationFinished(ok);
}

void ValidationDock::fillWarnings() {
  warnings_.clear();
  for (const Outcome& o : outcomes_) {
    if (!o.result) continue;
    const struct {
      const char* part;
      const PredictionValidation* p;
    } runs[] = {{QT_TR_NOOP("estimation"), &o.result->estimation.mpo},
                {QT_TR_NOOP("test"), &o.result->test.mpo}};
    for (const auto& r : runs) {
      if (!r.p->diverged) continue;
      warnings_ << tr("%1: the free run DIVERGED on the %2 part (not finite, or outside the "
                      "estimation output's range widened by its span): it is no prediction, and "
                      "every correlation test fails.")
                       .arg(o.name, tr(r.part));
    }
    if (o.result->poles && !o.result->poles->stable) {
      double largest = 0.0;
      for (const std::complex<double>& z : o.result->poles->poles)
        largest = std::max(largest, std::abs(z));
      warnings_ << tr("%1 is UNSTABLE: a pole of A(q) lies on or outside the unit circle "
                      "(largest |pole| %2).")
                       .arg(o.name, QString::number(largest, 'g', 4));
    }
  }
  warning_->setText(warnings_.join(QLatin1Char('\n')));
  warning_->setVisible(!warnings_.isEmpty());
}

void ValidationDock::fillTable() {
  const Channel* y = data_.outputs().empty() ? nullptr : &data_.outputs().front();
  const QString u = y && !y->unit.empty() ? QString::fromStdString(y->unit) : tr("y's unit");
  units_->setText(tr("Errors on the output's scale: IAE in %1·s, ITAE in %1·s², ISE in (%1)²·s, "
                     "SSE and MSE in (%1)², RMSE and max |e| in %1; NDEI, fit % and R² have no "
                     "unit. Tests passed: of the five correlation tests at the 95 % level.")
                      .arg(u));
  table_->setSortingEnabled(false);
  table_->setRowCount(0);
  for (const Outcome& o : outcomes_) {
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

void ValidationDock::fillOverlays() {
  osaPlot_->clear();
  mpoPlot_->clear();
  if (outcomes_.empty()) return;
  const TimeSeries& est = split_.estimation;
  const TimeSeries& test = split_.test;
  auto join = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    std::vector<double> v(a.data(), a.data() + a.size());
    v.insert(v.end(), b.data(), b.data() + b.size());
    return v;
  };
  const std::vector<double> t = join(est.timeVector(), test.timeVector());
  const Channel& y = data_.outputs().front();
  const QString yLabel = y.unit.empty()
                             ? QString::fromStdString(y.name)
                             : QStringLiteral("%1 (%2)").arg(QString::fromStdString(y.name),
                                                             QString::fromStdString(y.unit));
  for (bool osa : {true, false}) {
    std::vector<OverlayPlot::Line> lines{{tr("measured"), t, join(est.y(), test.y())}};
    for (const Outcome& o : outcomes_) {
      if (!o.result) continue;
      const SetValidation& e = o.result->estimation;
      const SetValidation& s = o.result->test;
      lines.push_back({QStringLiteral("%1 %2").arg(o.name, osa ? tr("OSA") : tr("MPO")), t,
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

void ValidationDock::showSelectedCorrelations() {
  showCorrelations(shownModel_->currentIndex(), shownResidual_->currentIndex());
}

QString ValidationDock::outcomeName(int model) const {
  return model >= 0 && model < outcomeCount() ? outcomes_[std::size_t(model)].name : QString();
}

bool ValidationDock::outcomeOk(int model) const {
  return model >= 0 && model < outcomeCount() && outcomes_[std::size_t(model)].result.ok();
}

QStringList ValidationDock::validatedModels() const {
  QStringList names;
  for (const Outcome& o : outcomes_)
    if (o.result) names << o.name;
  return names;
}

QJsonObject ValidationDock::validationJson(int index) const {
  int seen = 0;
  for (const Outcome& o : outcomes_) {
    if (!o.result) continue;
    if (seen++ == index) return validationToJson(*o.result);
  }
  return {};
}

void ValidationDock::showCorrelations(int model, int residual) {
  for (CorrelationPlot* p : correlation_)
    p->clear();
  if (model < 0 || model >= int(outcomes_.size()) || !outcomes_[std::size_t(model)].result) return;
  const PredictionValidation& p = residualOf(*outcomes_[std::size_t(model)].result, residual);
  if (!p.ok()) return;
  for (std::size_t i = 0; i < correlation_.size(); ++i)
    correlation_[i]->setTest(p.tests.tests[i]);
}

QWidget* ValidationDock::takeResults() {
  auto* box = static_cast<QVBoxLayout*>(layout());
  box->removeWidget(tabs_);
  tabs_->setParent(nullptr);
  box->addStretch(1);  // the controls stay at the top
  return tabs_;
}

bool ValidationDock::showTab(const QString& name) {
  const QStringList names{QStringLiteral("predictions"), QStringLiteral("metrics"),
                          QStringLiteral("correlations"), QStringLiteral("static-map")};
  const int index = int(names.indexOf(name));
  if (index < 0) return false;
  tabs_->setCurrentIndex(index);
  return true;
}

QString ValidationDock::tableText(QChar separator) const {
  return tableToText(*table_, separator);
}

void ValidationDock::copyTable(QChar separator) {
  QApplication::clipboard()->setText(tableText(separator));
  status_->setText(tr("Copied the table (%n row(s)).", nullptr, table_->rowCount()));
}

void ValidationDock::loadModelInteractively() {
  const QString path =
      QFileDialog::getOpenFileName(this, tr("Load model"), QString(), tr("Models (*.json *.fis)"));
  if (path.isEmpty()) return;
  Result<std::unique_ptr<Model>> m = readModelFile(path);
  if (!m) {
    status_->setText(QString::fromStdString(m.message()));
    return;
  }
  addModel(QFileInfo(path).completeBaseName(), std::shared_ptr<const Model>(std::move(m).value()));
}

}  // namespace airmotor
