#include "docks/training_dock.h"

#include <utility>

#include "docks/structure_search_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QToolButton>
#include <QVBoxLayout>
#include <chrono>

#include "io/csv.h"
#include "io/mat_file.h"
#include "io/model_json.h"
#include "plot/training_plot.h"
#include "signal/split.h"

namespace airmotor {
namespace {

// The algorithm combo's item data: the algorithm and, for Levenberg-Marquardt, its strategy.
int algorithmCode(Algorithm algorithm, LmStrategy strategy) {
  return int(algorithm) * 10 + int(strategy);
}

QSpinBox* spin(int min, int max, int value) {
  auto* b = new QSpinBox;
  b->setRange(min, max);
  b->setValue(value);
  return b;
}

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

TrainingDock::TrainingDock(QWidget* parent)
    : QWidget(parent),
      data_(new QLabel(tr("No data set: open one or record one first."))),
      split_(new QDoubleSpinBox),
      model_(new QComboBox),
      ny_(spin(0, 50, 2)),
      nu_(spin(1, 50, 2)),
      nk_(spin(0, 50, 1)),
      hidden_(spin(1, 500, 15)),
      mfs_(spin(1, 10, 2)),
      mfKind_(new QComboBox),
      algorithm_(new QComboBox),
      epochs_(spin(1, 100000, 500)),
      restarts_(spin(1, 64, kDefaultMlpRestarts)),
      linear_(new QCheckBox(tr("Linear bypass"))),
      ensemble_(new QCheckBox(tr("Combine (ensemble)"))),
      freeRun_(spin(0, 100000, 0)),
      seed_(spin(0, std::numeric_limits<int>::max(), 1)),
      holdout_(new QDoubleSpinBox),
      train_(new QPushButton(tr("Train"))),
      cancel_(new QPushButton(tr("Cancel"))),
      search_(new QPushButton(tr("Search..."))),
      study_(new QToolButton),
      status_(new QLabel),
      plot_(new TrainingPlot),
      list_(new QListWidget),
      delete_(new QPushButton(tr("Delete"))),
      save_(new QPushButton(tr("Save as JSON..."))) {
  data_->setWordWrap(true);
  split_->setRange(0.05, 0.95);
  split_->setSingleStep(0.05);
  split_->setValue(0.5);
  split_->setToolTip(tr("Share of the record used for estimation; the rest is the test part"));
  model_->addItem(tr("NARX MLP"), int(ModelKind::Mlp));
  model_->addItem(tr("Elman network"), int(ModelKind::Elman));
  model_->addItem(tr("Linear ARX"), int(ModelKind::Arx));
  model_->addItem(tr("ANFIS (first-order TSK)"), int(ModelKind::Anfis));
  for (MembershipKind k : {MembershipKind::GBell, MembershipKind::Gauss, MembershipKind::Triangle,
                           MembershipKind::Trapezoid})
    mfKind_->addItem(QString::fromLatin1(membershipKindName(k)), int(k));
  mfs_->setToolTip(
      tr("ANFIS: membership functions per regressor on a grid over its range; "
         "rules = MFs^regressors (2 on 4 regressors: 16 rules)"));
  mfKind_->setToolTip(tr("ANFIS: the membership functions' shape"));
  model_->setToolTip(tr("The model structure to fit to the estimation part"));
  ny_->setToolTip(tr("ny: number of past outputs y(k-1) ... y(k-ny) in the regressor"));
  nu_->setToolTip(tr("nu: number of past inputs u(k-nk) ... u(k-nk-nu+1) in the regressor"));
  nk_->setToolTip(tr("nk: input delay, in samples"));
  hidden_->setToolTip(tr("Neurons in the hidden (tansig) layer of the MLP or Elman network"));
  epochs_->setToolTip(tr("Maximum number of training epochs"));
  restarts_->setToolTip(
      tr("Trainings from different random initial weights, combined into one network (Combine) "
         "or the one whose free run fits the held-out part best kept"));
  linear_->setToolTip(
      tr("NARX MLP: y = ARX(regressors) + MLP(regressors), the ARX part started from the "
         "least-squares fit and the network's output weights from zero, trained together: no "
         "start is worse than the linear model"));
  ensemble_->setToolTip(
      tr("NARX MLP: keep the mean of the restarts' networks, one network of restarts x hidden "
         "neurons, instead of the best one (a start whose held-out free run is not finite, is "
         "over 10x the best start's, or whose linear part is unstable is left out): its result "
         "varies less from seed to seed than one network's"));
  // As `airmotor train`: a NARX MLP has kDefaultMlpRestarts starts combined into one network.
  ensemble_->setChecked(true);
  seed_->setToolTip(tr("Seeds the random initial weights, so that a training can be repeated"));
  holdout_->setRange(0.0, 0.9);
  holdout_->setSingleStep(0.05);
  holdout_->setValue(kDefaultHoldout);
  holdout_->setToolTip(
      tr("Share of the estimation part held out of training (its last samples): training stops "
         "when the error on it has not improved for a while and keeps the best weights, and the "
         "restarts are compared on its free run. The test part is never used. 0 = train on all "
         "of the estimation part"));
  train_->setToolTip(tr("Train the model on the current data set (Ctrl+T)"));
  cancel_->setToolTip(tr("Stop the training; the best weights so far are kept"));
  search_->setToolTip(
      tr("Search structure: fit every ny, nu, nk (and hidden size) in given ranges with these "
         "settings, score each on the hold-out's free run, and add the best to the models"));
  delete_->setToolTip(tr("Remove the selected model from the list"));
  save_->setToolTip(tr("Save the selected model as a JSON file"));
  algorithm_->addItem(tr("Levenberg-Marquardt (trainlm)"),
                      algorithmCode(Algorithm::Lm, LmStrategy::Trainlm));
  algorithm_->addItem(tr("Levenberg-Marquardt, trust region (MINPACK)"),
                      algorithmCode(Algorithm::Lm, LmStrategy::TrustRegion));
  algorithm_->addItem(tr("Bayesian regularisation (trainbr)"),
                      algorithmCode(Algorithm::Br, LmStrategy::Trainlm));
  algorithm_->addItem(tr("Gradient descent"), algorithmCode(Algorithm::Gd, LmStrategy::Trainlm));
  algorithm_->addItem(tr("Gradient descent, adaptive rate"),
                      algorithmCode(Algorithm::Gda, LmStrategy::Trainlm));
  // The trust region first, as `airmotor train` defaults to it (cli/fit_options.cpp).
  algorithm_->setCurrentIndex(
      algorithm_->findData(algorithmCode(Algorithm::Lm, LmStrategy::TrustRegion)));
  algorithm_->setToolTip(
      tr("Trust region (the default): Moré's rule as MINPACK, which reaches MINPACK's minima. "
         "trainlm: mu x10 / x0.1 as MATLAB (the study's)"));
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  cancel_->setEnabled(false);
  list_->setMaximumHeight(list_->fontMetrics().lineSpacing() * 6);  // in the user's font

  auto* lags = new QHBoxLayout;
  for (auto [label, box] : {std::pair{tr("ny"), ny_}, {tr("nu"), nu_}, {tr("nk"), nk_}}) {
    lags->addWidget(new QLabel(label));
    lags->addWidget(box);
  }
  auto* form = new QFormLayout;
  form->addRow(tr("Data"), data_);
  form->addRow(tr("Estimation share"), split_);
  testSource_ = new QLabel(tr("the rest of the record"));
  testSource_->setToolTip(
      tr("Where the test part comes from: the record after the estimation "
         "share, or a separate file"));
  auto* testFile = new QPushButton(tr("File..."));
  testFile->setToolTip(
      tr("Test on a separate record (CSV or MAT with the same channels and sample time); the "
         "whole data set then estimates"));
  testClear_ = new QPushButton(tr("Clear"));
  testClear_->setToolTip(tr("Test on the rest of the record again"));
  testClear_->setEnabled(false);
  connect(testFile, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Test data"), QString(),
                                                      tr("Data (*.csv *.txt *.mat)"));
    if (!path.isEmpty() && !setTestFile(path))
      QMessageBox::warning(this, tr("Cannot use the test file"), status_->text());
  });
  connect(testClear_, &QPushButton::clicked, this, &TrainingDock::clearTestFile);
  auto* testRow = new QHBoxLayout;
  testRow->addWidget(testSource_, 1);
  testRow->addWidget(testFile);
  testRow->addWidget(testClear_);
  form->addRow(tr("Test data"), testRow);
  study_->setText(tr("Study"));
  study_->setPopupMode(QToolButton::InstantPopup);
  study_->setToolTip(
      tr("The study's settings for one of its models, as airmotor paper trains it: the "
         "estimation half, the lags, neurons or membership functions, the epochs and the "
         "hold-out, from the seed below"));
  auto* studyMenu = new QMenu(study_);
  for (const auto& [m, label] :
       {std::pair{study::StudyModel::Mlp, tr("NARX MLP")},
        std::pair{study::StudyModel::Elman, tr("Elman network")},
        std::pair{study::StudyModel::Anfis, tr("ANFIS (first-order TSK)")}})
    studyMenu->addAction(label, this, [this, m = m] { applyStudySettings(m); });
  study_->setMenu(studyMenu);
  auto* modelRow = new QHBoxLayout;
  modelRow->addWidget(model_, 1);
  modelRow->addWidget(study_);
  form->addRow(tr("Model"), modelRow);
  form->addRow(tr("Lags"), lags);
  auto* hiddenRow = new QHBoxLayout;
  hiddenRow->addWidget(hidden_, 1);
  hiddenRow->addWidget(linear_);
  form->addRow(tr("Hidden neurons"), hiddenRow);
  auto* anfisRow = new QHBoxLayout;
  anfisRow->addWidget(mfs_);
  anfisRow->addWidget(mfKind_, 1);
  form->addRow(tr("MFs per regressor"), anfisRow);
  form->addRow(tr("Algorithm"), algorithm_);
  form->addRow(tr("Epochs"), epochs_);
  auto* restartsRow = new QHBoxLayout;
  restartsRow->addWidget(restarts_, 1);
  restartsRow->addWidget(ensemble_);
  form->addRow(tr("Restarts"), restartsRow);
  form->addRow(tr("Free-run epochs"), freeRun_);
  freeRun_->setToolTip(
      tr("After the one-step-ahead epochs, this many more on the free-run (MPO) error, so that "
         "the model does not drift in free run (NARX MLP with ny >= 1; 0 = off)"));
  form->addRow(tr("Seed"), seed_);
  form->addRow(tr("Hold-out share"), holdout_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(train_);
  buttons->addWidget(cancel_);
  buttons->addWidget(search_);
  auto* listButtons = new QHBoxLayout;
  listButtons->addWidget(delete_);
  listButtons->addWidget(save_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addLayout(buttons);
  layout->addWidget(status_);
  layout->addWidget(plot_, 1);
  layout->addWidget(new QLabel(tr("Trained models (double-click to rename):")));
  layout->addWidget(list_);
  layout->addLayout(listButtons);

  connect(train_, &QPushButton::clicked, this, &TrainingDock::train);
  connect(cancel_, &QPushButton::clicked, this, &TrainingDock::cancel);
  connect(search_, &QPushButton::clicked, this, [this] {
    StructureSearchDialog* dialog = searchDialog();
    dialog->show();
    dialog->raise();
    dialog->activateWindow();
  });
  connect(model_, &QComboBox::currentIndexChanged, this, &TrainingDock::settingsChanged);
  connect(holdout_, &QDoubleSpinBox::valueChanged, this, &TrainingDock::settingsChanged);
  connect(split_, &QDoubleSpinBox::valueChanged, this, &TrainingDock::settingsChanged);
  connect(delete_, &QPushButton::clicked, this, &TrainingDock::deleteSelected);
  connect(save_, &QPushButton::clicked, this, &TrainingDock::saveSelected);
  connect(model_, &QComboBox::currentIndexChanged, this, [this] {
    // The box holds the kind's own restarts: the old kind's kept, the new kind's shown.
    const int kind = model_->currentData().toInt();
    if (kind < 0 || kind >= int(restartsByKind_.size())) return;
    restartsByKind_[std::size_t(restartsKind_)] = restarts_->value();
    restartsKind_ = kind;
    restarts_->setValue(restartsByKind_[std::size_t(kind)]);
  });
  connect(model_, &QComboBox::currentIndexChanged, this, &TrainingDock::updateControls);
  connect(list_, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
    const int row = list_->row(item);
    if (row < 0 || row >= int(models_.size()) || models_[std::size_t(row)].name == item->text())
      return;
    if (!renameModel(row, item->text())) {
      const QSignalBlocker block(list_);
      item->setText(models_[std::size_t(row)].name);  // refused: the old name stays
    }
  });
  job_.setPriority(Job::Priority::Background);  // computation: the window first
  connect(&job_, &Job::finished, this, &TrainingDock::finish);
  updateControls();
}

TrainingDock::~TrainingDock() = default;  // job_ stops the fit and waits for it

void TrainingDock::setData(const TimeSeries& data, const QString& name) {
  dataSet_ = data;
  dataName_ = name;
  // A test file is read again with the new data set's channels (or dropped if it does not fit);
  // a test data set is checked against them again, and so is the rest of the estimation group
  // (the data set itself leaves it: it is the group's first record now).
  if (!testFile_.isEmpty() && !setTestFile(testFile_)) clearTestFile();
  if (!testName_.isEmpty() && !setTestData(testData_, testName_)) clearTestFile();
  std::vector<std::pair<QString, TimeSeries>> more;
  for (auto& [moreName, series] : more_) {
    if (moreName == name) continue;
    Result<RecordSet> fits = RecordSet::create(
        {Record{dataSet_, name.toStdString()}, Record{series, moreName.toStdString()}});
    if (fits) more.emplace_back(moreName, std::move(series));
  }
  more_ = std::move(more);
  showDataLabel();
  updateControls();
  emit settingsChanged();
}

bool TrainingDock::setMoreData(std::vector<std::pair<QString, TimeSeries>> more) {
  if (!more.empty()) {
    if (dataSet_.empty()) {
      status_->setText(tr("Open or record a data set first: the others estimate with it."));
      return false;
    }
    std::vector<Record> records{Record{dataSet_, dataName_.toStdString()}};
    for (const auto& [name, series] : more) {
      if (name == dataName_) {
        status_->setText(tr("%1 is the data set on display: it estimates already.").arg(name));
        return false;
      }
      records.push_back(Record{series, name.toStdString()});
    }
    if (Result<RecordSet> set = RecordSet::create(std::move(records)); !set) {
      status_->setText(tr("Cannot estimate on these data sets together: %1")
                           .arg(QString::fromStdString(set.message())));
      return false;
    }
  }
  more_ = std::move(more);
  showDataLabel();
  updateControls();
  emit settingsChanged();
  return true;
}

QStringList TrainingDock::moreDataNames() const {
  QStringList names;
  for (const auto& entry : more_)
    names << entry.first;
  return names;
}

void TrainingDock::showDataLabel() {
  if (!hasSeparateTest())
    testSource_->setText(more_.empty() ? tr("the rest of the record")
                                       : tr("the rest of the records"));
  if (more_.empty()) {
    data_->setText(tr("%1 (%2 samples)").arg(dataName_).arg(dataSet_.size()));
    data_->setToolTip(QString());
    return;
  }
  Eigen::Index samples = dataSet_.size();
  QStringList names{dataName_};
  for (const auto& [name, series] : more_) {
    samples += series.size();
    names << name;
  }
  data_->setText(tr("%1 and %n more data set(s) (%2 samples in all)", "", int(more_.size()))
                     .arg(dataName_)
                     .arg(samples));
  data_->setToolTip(tr("Estimated on together, each from its own initial conditions: %1")
                        .arg(names.join(QStringLiteral(", "))));
}

bool TrainingDock::setTestFile(const QString& path) {
  if (dataSet_.empty()) {
    status_->setText(
        tr("Open or record a data set first: the test file is read with its "
           "channels."));
    return false;
  }
  CsvReadOptions read;
  read.inputColumns.clear();
  read.outputColumns.clear();
  for (const Channel& c : dataSet_.inputs())
    read.inputColumns.push_back(c.name);
  for (const Channel& c : dataSet_.outputs())
    read.outputColumns.push_back(c.name);
  read.ts = dataSet_.ts();
  Result<TimeSeries> test = isMatPath(path) ? readMat(path, read) : readCsv(path, read);
  if (!test) {
    status_->setText(QString::fromStdString(test.message()));
    return false;
  }
  if (!useTest(std::move(test).value(), path)) return false;
  testFile_ = path;
  testName_.clear();
  testSource_->setText(tr("%1 (%2 samples)").arg(QFileInfo(path).fileName()).arg(testData_.size()));
  return true;
}

bool TrainingDock::setTestData(const TimeSeries& data, const QString& name) {
  if (dataSet_.empty()) {
    status_->setText(tr("Open or record a data set first."));
    return false;
  }
  const auto names = [](const std::vector<Channel>& channels) {
    std::vector<std::string> list;
    for (const Channel& c : channels)
      list.push_back(c.name);
    return list;
  };
  if (names(data.inputs()) != names(dataSet_.inputs()) ||
      names(data.outputs()) != names(dataSet_.outputs())) {
    status_->setText(tr("%1 has other channels than the data set %2: it cannot test its models.")
                         .arg(name, dataName_));
    return false;
  }
  TimeSeries copy = data;  // (data may be testData_ itself)
  if (!useTest(std::move(copy), name)) return false;
  testFile_.clear();
  testName_ = name;
  testSource_->setText(tr("%1 (%2 samples)").arg(name).arg(testData_.size()));
  return true;
}

bool TrainingDock::useTest(TimeSeries test, const QString& label) {
  if (std::abs(test.ts() - dataSet_.ts()) > 1e-9 * dataSet_.ts()) {
    status_->setText(tr("%1: its sample time %2 s is not the data set's %3 s")
                         .arg(label)
                         .arg(test.ts())
                         .arg(dataSet_.ts()));
    return false;
  }
  testData_ = std::move(test);
  testClear_->setEnabled(true);
  updateControls();
  emit settingsChanged();
  status_->setText(tr("Testing on %1; the whole data set estimates.").arg(label));
  return true;
}

void TrainingDock::clearTestFile() {
  testFile_.clear();
  testName_.clear();
  testData_ = TimeSeries();
  testSource_->setText(more_.empty() ? tr("the rest of the record")
                                     : tr("the rest of the records"));
  testClear_->setEnabled(false);
  updateControls();
  emit settingsChanged();
}

Result<RecordSplit> TrainingDock::dataParts() const {
  if (dataSet_.empty() || dataSet_.outputs().empty() || dataSet_.inputs().empty())
    return Error{tr("Open or record a data set with inputs and an output first.").toStdString()};
  RecordSet records(dataSet_, dataName_.toStdString());
  if (!more_.empty()) {
    std::vector<Record> list{Record{dataSet_, dataName_.toStdString()}};
    for (const auto& [name, series] : more_)
      list.push_back(Record{series, name.toStdString()});
    Result<RecordSet> set = RecordSet::create(std::move(list));
    if (!set) return set.error();  // setMoreData and setData keep the group valid
    records = std::move(set).value();
  }
  if (hasSeparateTest())
    return splitByRecords(std::move(records), RecordSet(testData_, testName_.toStdString()));
  return splitByFraction(records, split_->value());
}

QString TrainingDock::modelText() const {
  return model_->currentText();
}

FitOptions TrainingDock::options() const {
  FitOptions o;
  o.model = static_cast<ModelKind>(model_->currentData().toInt());
  o.structure.ny = ny_->value();
  o.structure.nu = nu_->value();
  o.structure.nk = nk_->value();
  o.hidden = {hidden_->value()};
  const int code = algorithm_->currentData().toInt();
  o.algorithm = static_cast<Algorithm>(code / 10);
  o.lmStrategy = static_cast<LmStrategy>(code % 10);
  o.epochs = epochs_->value();
  o.restarts = restarts_->value();
  o.linear = o.model == ModelKind::Mlp && linear_->isChecked();
  o.ensemble = o.model == ModelKind::Mlp && ensemble_->isChecked();
  o.freeRunEpochs = freeRun_->value();
  o.seed = static_cast<std::uint64_t>(seed_->value());
  o.holdout = o.model == ModelKind::Arx ? 0.0 : holdout_->value();
  o.freeRunChecks = true;  // a NARX MLP is checked on its held-out free run (train's default)
  o.patience = patience_;
  if (o.model == ModelKind::Anfis) {
    // Jang's hybrid learning; a deterministic grid start, so no restarts.
    o.algorithm = Algorithm::Hybrid;
    o.mfs = mfs_->value();
    o.mf = static_cast<MembershipKind>(mfKind_->currentData().toInt());
    o.restarts = 1;
    o.freeRunEpochs = 0;
    o.autoRidge = true;  // the ridge chosen on the hold-out (train's default too)
  }
  o.checkEstimation = checksOnEstimationByDefault(o);  // as train's: an ensemble's starts
  return o;
}

void TrainingDock::setOptions(const FitOptions& o) {
  model_->setCurrentIndex(model_->findData(int(o.model)));
  ny_->setValue(o.structure.ny);
  nu_->setValue(o.structure.nu);
  nk_->setValue(o.structure.nk);
  if (!o.hidden.empty()) hidden_->setValue(o.hidden.front());
  algorithm_->setCurrentIndex(algorithm_->findData(algorithmCode(
      o.algorithm, o.algorithm == Algorithm::Lm ? o.lmStrategy : LmStrategy::Trainlm)));
  epochs_->setValue(o.epochs);
  restarts_->setValue(o.restarts);
  linear_->setChecked(o.linear);
  ensemble_->setChecked(o.ensemble);
  freeRun_->setValue(o.freeRunEpochs);
  if (o.model != ModelKind::Arx) holdout_->setValue(o.holdout);
  seed_->setValue(static_cast<int>(o.seed));
  mfs_->setValue(o.mfs);
  mfKind_->setCurrentIndex(mfKind_->findData(int(o.mf)));
  patience_ = o.patience;
}

void TrainingDock::setModelKind(ModelKind kind) {
  model_->setCurrentIndex(model_->findData(int(kind)));
}

double TrainingDock::split() const {
  return split_->value();
}
void TrainingDock::setSplit(double fraction) {
  split_->setValue(fraction);
}
void TrainingDock::applyStudySettings(study::StudyModel model) {
  setSplit(study::kSplit);
  setOptions(study::fitOptions(study::kFeasible, model, std::uint64_t(seed_->value())));
}

double TrainingDock::holdout() const {
  return holdout_->value();
}
void TrainingDock::setHoldout(double share) {
  holdout_->setValue(share);
}
QString TrainingDock::statusText() const {
  return status_->text();
}

void TrainingDock::updateControls() {
  const bool arx = model_->currentData().toInt() == int(ModelKind::Arx);
  for (QWidget* w :
       std::initializer_list<QWidget*>{hidden_, algorithm_, epochs_, restarts_, seed_, holdout_})
    w->setEnabled(!training_ && !arx);
  for (QWidget* w : std::initializer_list<QWidget*>{model_, ny_, nu_, nk_})
    w->setEnabled(!training_);
  split_->setEnabled(!training_ && !hasSeparateTest());
  const bool mlp = model_->currentData().toInt() == int(ModelKind::Mlp);
  for (QWidget* w : std::initializer_list<QWidget*>{freeRun_, linear_, ensemble_})
    w->setEnabled(!training_ && mlp);
  const bool anfis = model_->currentData().toInt() == int(ModelKind::Anfis);
  for (QWidget* w : std::initializer_list<QWidget*>{mfs_, mfKind_})
    w->setEnabled(!training_ && anfis);
  if (anfis)
    for (QWidget* w : std::initializer_list<QWidget*>{hidden_, algorithm_, restarts_})
      w->setEnabled(false);
  train_->setEnabled(!training_ && !dataSet_.empty());
  search_->setEnabled(!training_ && !dataSet_.empty());
  cancel_->setEnabled(training_);
  delete_->setEnabled(!models_.empty());
  save_->setEnabled(!models_.empty());
}

bool TrainingDock::train() {
  if (training_) return false;
  Result<RecordSplit> parts = dataParts();
  if (!parts) {
    status_->setText(QString::fromStdString(parts.message()));
    return false;
  }
  FitOptions o = options();
  o.structure.inputs = static_cast<int>(dataSet_.inputs().size());
  if (std::string e = o.validate(); !e.empty()) {
    status_->setText(QString::fromStdString(e));
    return false;
  }
  plot_->clear();
  // ANFIS trains in engineering units, the networks in normalised ones.
  const std::string unit = dataSet_.outputs().empty() ? std::string() : dataSet_.outputs()[0].unit;
  plot_->setErrorUnit(o.model != ModelKind::Anfis ? tr("normalised")
                      : unit.empty()              ? tr("output units²")
                                     : QStringLiteral("(%1)²").arg(QString::fromStdString(unit)));
  plot_->setStepLabel(o.algorithm == Algorithm::Lm || o.algorithm == Algorithm::Br ? tr("mu")
                      : o.algorithm == Algorithm::Hybrid                           ? tr("step size")
                                                         : tr("learning rate"));
  test_ = parts->test;
  result_.reset();
  mimoResult_.reset();
  training_ = true;
  started_ = now();
  updateControls();
  // Several outputs: a model per output, each taking the others as inputs (model/mimo.h).
  const std::size_t outputs = dataSet_.outputs().size();
  status_->setText(
      outputs > 1
          ? tr("Training a model for each of the %1 outputs (the curve: the first)...").arg(outputs)
          : tr("Training..."));
  // The test part stays unseen: a hold-out of the estimation part drives the training.
  job_.start([this, o, outputs, estimation = parts->estimation](std::stop_token stop) {
    const ProgressCallback progress = [this](const EpochRecord& e) {
      job_.post([this, e] { showEpoch(e); });
    };
    if (outputs > 1) {
      auto fit =
          std::make_shared<Result<MimoFitResult>>(fitMimo(estimation, nullptr, o, progress, stop));
      job_.post([this, fit] { mimoResult_ = fit; });
    } else {
      auto fit =
          std::make_shared<Result<FitResult>>(fitModel(estimation, nullptr, o, progress, stop));
      job_.post([this, fit] { result_ = fit; });
    }
    return Status{};
  });
  return true;
}

void TrainingDock::cancel() {
  if (training_) job_.requestStop();
}

void TrainingDock::showEpoch(const EpochRecord& e) {
  plot_->addEpoch(e);
  status_->setText(tr("Epoch %1, training MSE %2, %3 s")
                       .arg(e.epoch)
                       .arg(e.trainMse, 0, 'g', 4)
                       .arg(now() - started_, 0, 'f', 1));
}

void TrainingDock::finish() {
  training_ = false;
  const std::shared_ptr<Result<FitResult>> one = std::exchange(result_, nullptr);
  const std::shared_ptr<Result<MimoFitResult>> several = std::exchange(mimoResult_, nullptr);
  QString done, failed = QStringLiteral("no result");
  if (several) {
    if (*several)
      done = addFit(std::move(**several));
    else
      failed = QString::fromStdString(several->message());
  } else if (one) {
    if (*one)
      done = addFit(std::move(**one));
    else
      failed = QString::fromStdString(one->message());
  }
  updateControls();
  if (done.isEmpty()) {
    status_->setText(tr("Training failed: %1").arg(failed));
    emit trainingFinished(false);
    return;
  }
  status_->setText(done);
  emit modelAdded(int(models_.size()) - 1);
  emit trainingFinished(true);
}

QString TrainingDock::addFit(FitResult fit) {
  // The data block of the estimation part (its coverage is where the model was trained).
  Result<RecordSplit> parts = dataParts();
  TrainedModel entry =
      entryOf(std::shared_ptr<const Model>(std::move(fit.model)), fit.summary, test_,
              parts ? modelDataOf(parts->estimation, !more_.empty()) : modelDataOf(dataSet_), {});
  // A cancelled training's weights are kept, marked as such in the list (issue 23).
  if (fit.summary.reason == StopReason::Cancelled)
    entry.name += tr(" (cancelled after epoch %1)").arg(fit.summary.epochs);
  const double testMse = entry.testMse;
  appendModel(std::move(entry));
  const QString done = tr("%1 after %2 epochs (%3), %4 s; OSA test MSE %5")
                           .arg(QString::fromUtf8(stopReasonName(fit.summary.reason)))
                           .arg(fit.summary.epochs)
                           .arg(QString::fromStdString(fit.summary.message))
                           .arg(fit.seconds, 0, 'f', 2)
                           .arg(testMse, 0, 'g', 4);
  if (fit.members.size() < 2) return done;
  return done +
         tr("; the mean of %1 starts (the epochs are the best start's)").arg(fit.members.size());
}

QString TrainingDock::addFit(MimoFitResult fit) {
  Result<RecordSplit> parts = dataParts();
  TrainedModel entry;
  entry.mimo = std::shared_ptr<const MimoModel>(std::move(fit.model));
  for (const FitResult& member : fit.members)
    entry.memberTraining.push_back(member.summary);
  entry.summary = entry.memberTraining.front();
  entry.data = parts ? modelDataOf(parts->estimation, !more_.empty()) : modelDataOf(dataSet_);
  QStringList figures;
  for (int i = 0; i < entry.mimo->outputCount(); ++i) {
    Result<RecordSet> test = mimoMemberRecords(test_, i);
    const Model& member = entry.mimo->member(i);
    const double mse =
        test ? predictionMse(*test, predictRecordsOsa(member, *test), member.structure().maxLag())
             : -1.0;
    entry.memberTestMse.push_back(mse);
    figures << tr("%1 %2 after %3 epochs")
                   .arg(QString::fromStdString(dataSet_.outputs()[std::size_t(i)].name))
                   .arg(mse, 0, 'g', 4)
                   .arg(fit.members[std::size_t(i)].summary.epochs);
  }
  entry.name = tr("%1 %2 #%3")  // as entryOf names one, the type "mimo"
                   .arg(QStringLiteral("mimo"), dataName_)
                   .arg(models_.size() + 1);
  if (fit.members.front().summary.reason == StopReason::Cancelled) entry.name += tr(" (cancelled)");
  appendModel(std::move(entry));
  return tr("A model of %1 outputs, %2 s; OSA test MSE %3")
      .arg(fit.members.size())
      .arg(fit.seconds, 0, 'f', 2)
      .arg(figures.join(QStringLiteral(", ")));
}

StructureSearchDialog* TrainingDock::searchDialog() {
  if (!searchDialog_) searchDialog_ = new StructureSearchDialog(this);
  return searchDialog_;
}

}  // namespace airmotor
