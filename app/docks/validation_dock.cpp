// The Validation dock: the model list and settings, validating in the background, the status and
// the warnings; the result tabs are docks/validation_results.h.
#include "docks/validation_dock.h"

#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <complex>

#include "io/mimo_json.h"
#include "io/model_json.h"
#include "io/validation_json.h"
#include "model/mimo.h"
#include "model/model.h"
#include "validate/prediction.h"

namespace airmotor {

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
      results_(new ValidationResults) {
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

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addLayout(buttons);
  layout->addWidget(status_);
  layout->addWidget(warning_);
  layout->addWidget(results_, 1);
  layout->addStretch(0);

  connect(run_, &QPushButton::clicked, this, &ValidationDock::validate);
  connect(load_, &QPushButton::clicked, this, &ValidationDock::loadModelInteractively);
  connect(results_, &ValidationResults::tableCopied, this, [this](int rows) {
    status_->setText(tr("Copied the table (%n row(s)).", nullptr, rows));
  });
  job_.setPriority(Job::Priority::Background);  // computation: the window first
  connect(&job_, &Job::finished, this, &ValidationDock::finish);
  connect(list_, &QListWidget::currentRowChanged, this, [this](int row) {
    if (row >= 0 && row < int(models_.size()))
      staticMap()->selectModel(models_[std::size_t(row)].name);
  });
}

ValidationDock::~ValidationDock() = default;  // job_ waits for a validation

void ValidationDock::setData(const TimeSeries& data, const QString& name) {
  data_ = data;
  dataName_ = name;
  dataLabel_->setText(tr("%1 (%n sample(s))", nullptr, int(data.size())).arg(name));
  staticMap()->setData(data);
}

void ValidationDock::setSplit(double fraction) {
  splitBox_->setValue(fraction);
}

void ValidationDock::addModel(const QString& name, std::shared_ptr<const Model> model) {
  addEntry({name, std::move(model), nullptr});
}

void ValidationDock::addMimoModel(const QString& name, std::shared_ptr<const MimoModel> model) {
  addEntry({name, nullptr, std::move(model)});
}

void ValidationDock::addEntry(Entry entry) {
  bool replaced = false;
  for (Entry& e : models_) {
    if (e.name != entry.name) continue;
    e = std::move(entry);
    replaced = true;
    break;
  }
  if (!replaced) {
    auto* item = new QListWidgetItem(entry.name, list_);
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(Qt::Checked);
    models_.push_back(std::move(entry));
  }
  staticMap()->setModels(singleOutputModels());
}

std::vector<NamedModel> ValidationDock::singleOutputModels() const {
  std::vector<NamedModel> list;
  for (const Entry& e : models_)
    if (e.model) list.push_back({e.name, e.model});
  return list;
}

bool ValidationDock::clearModels() {
  if (isRunning()) return false;
  models_.clear();
  list_->clear();
  staticMap()->setModels(singleOutputModels());
  results_->clearOutcomes();
  fillWarnings();
  return true;
}

bool ValidationDock::renameModel(const QString& name, const QString& newName) {
  for (std::size_t i = 0; i < models_.size(); ++i) {
    if (models_[i].name != name) continue;
    models_[i].name = newName;
    list_->item(int(i))->setText(newName);
    staticMap()->setModels(singleOutputModels());
    return true;
  }
  return false;
}

bool ValidationDock::removeModel(const QString& name) {
  for (std::size_t i = 0; i < models_.size(); ++i) {
    if (models_[i].name != name) continue;
    models_.erase(models_.begin() + std::ptrdiff_t(i));
    delete list_->takeItem(int(i));  // a running validation holds its own copy of the model
    staticMap()->setModels(singleOutputModels());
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
  return job_.isRunning();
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
  for (int i = 0; i < list_->count(); ++i) {
    // A model of several outputs was kept as its outcomes, "NAME: OUTPUT".
    const QString& name = models_[std::size_t(i)].name;
    const bool kept =
        names.contains(name) || std::any_of(names.begin(), names.end(), [&](const QString& n) {
          return n.startsWith(name + QStringLiteral(": "));
        });
    list_->item(i)->setCheckState(kept ? Qt::Checked : Qt::Unchecked);
  }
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
  runData_ = dataName_;
  ValidationOptions options;
  options.correlation.maxLag = lags_->value();
  // The Horizons tab: from one step ahead to the free run (N x 100 model steps a model and part).
  options.horizons = {1, 2, 5, 10, 20, 50, 100, kFreeRunHorizon};
  run_->setEnabled(false);
  status_->setText(tr("Validating %n model(s)...", nullptr, int(chosen.size())));
  outcomes_.clear();
  job_.start([this, chosen, split = split_, options](std::stop_token) {
    auto outcomes = std::make_shared<std::vector<Outcome>>();
    for (const Entry& e : chosen) {
      if (e.model) {
        outcomes->push_back(
            {e.name, e.model, validateModel(*e.model, split.estimation, split.test, options)});
        continue;
      }
      Result<std::vector<ModelValidation>> each =
          validateMimo(*e.mimo, RecordSet(split.estimation), RecordSet(split.test), options);
      if (!each) {
        outcomes->push_back({e.name, nullptr, each.error()});
        continue;
      }
      for (int i = 0; i < e.mimo->outputCount(); ++i)
        outcomes->push_back(
            {QStringLiteral("%1: %2").arg(
                 e.name, QString::fromStdString(split.test.outputs()[std::size_t(i)].name)),
             std::shared_ptr<const Model>(e.mimo, &e.mimo->member(i)),
             std::move((*each)[std::size_t(i)]), i});
    }
    job_.post([this, outcomes] { outcomes_ = std::move(*outcomes); });
    return Status{};
  });
  return true;
}

void ValidationDock::finish() {
  run_->setEnabled(true);
  std::vector<Outcome> outcomes = std::move(outcomes_);
  outcomes_.clear();
  validatedSplit_ = runSplit_;
  validatedLags_ = runLags_;
  validatedData_ = runData_;
  QStringList problems;
  bool ok = !outcomes.empty();
  for (const Outcome& o : outcomes) {
    ok = ok && o.result.ok();
    if (!o.result) {
      problems << QStringLiteral("%1: %2").arg(o.name, QString::fromStdString(o.result.message()));
      continue;
    }
    for (const PredictionValidation* p : {&o.result->estimation.osa, &o.result->estimation.mpo,
                                          &o.result->test.osa, &o.result->test.mpo})
      if (!p->ok())
        problems << QStringLiteral("%1: %2").arg(o.name, QString::fromStdString(p->error));
  }
  // A model of several outputs is one model of several outcomes (each output's first is 0).
  const int validatedCount = int(std::count_if(outcomes.begin(), outcomes.end(),
                                               [](const Outcome& o) { return o.output == 0; }));
  status_->setText(
      problems.isEmpty()
          ? tr("Validated %n model(s) on %1.", nullptr, validatedCount).arg(validatedData_)
          : problems.join(QLatin1Char('\n')));
  results_->setOutcomes(std::move(outcomes), split_, data_);
  fillWarnings();
  emit validationFinished(ok);
}

void ValidationDock::fillWarnings() {
  warnings_.clear();
  for (const Outcome& o : outcomes()) {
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

void ValidationDock::showSelectedCorrelations() {
  results_->showSelectedCorrelations();
}

void ValidationDock::showCorrelations(int model, int residual) {
  results_->showCorrelations(model, residual);
}

QString ValidationDock::outcomeName(int model) const {
  return model >= 0 && model < outcomeCount() ? outcomes()[std::size_t(model)].name : QString();
}

bool ValidationDock::outcomeOk(int model) const {
  return model >= 0 && model < outcomeCount() && outcomes()[std::size_t(model)].result.ok();
}

QStringList ValidationDock::validatedModels() const {
  QStringList names;
  for (const Outcome& o : outcomes())
    if (o.result) names << o.name;
  return names;
}

QJsonObject ValidationDock::validationJson(int index) const {
  int seen = 0;
  for (const Outcome& o : outcomes()) {
    if (!o.result) continue;
    if (seen++ == index) return validationToJson(*o.result);
  }
  return {};
}

QWidget* ValidationDock::takeResults() {
  auto* box = static_cast<QVBoxLayout*>(layout());
  box->removeWidget(results_);
  results_->setParent(nullptr);
  box->addStretch(1);  // the controls stay at the top
  return results_;
}

bool ValidationDock::showTab(const QString& name) {
  return results_->showTab(name);
}

QString ValidationDock::tableText(QChar separator) const {
  return results_->tableText(separator);
}

void ValidationDock::loadModelInteractively() {
  const QString path =
      QFileDialog::getOpenFileName(this, tr("Load model"), QString(), tr("Models (*.json *.fis)"));
  if (path.isEmpty()) return;
  if (isMimoModelFile(path)) {
    Result<MimoModel> mimo = readMimoModelJson(path);
    if (!mimo) {
      status_->setText(QString::fromStdString(mimo.message()));
      return;
    }
    addMimoModel(QFileInfo(path).completeBaseName(),
                 std::make_shared<const MimoModel>(std::move(mimo).value()));
    return;
  }
  Result<std::unique_ptr<Model>> m = readModelFile(path);
  if (!m) {
    status_->setText(QString::fromStdString(m.message()));
    return;
  }
  addModel(QFileInfo(path).completeBaseName(), std::shared_ptr<const Model>(std::move(m).value()));
}

}  // namespace airmotor
