#include "docks/anfis_dock.h"

#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QTimer>
#include <QUndoCommand>
#include <QUndoStack>
#include <QVBoxLayout>

#include "anfis/anfis_surface.h"
#include "anfis/anfis_tables.h"
#include "anfis/membership_editor.h"
#include "io/fis.h"
#include "io/model_json.h"
#include "model/narx.h"
#include "train/anfis_training.h"
#include "validate/metrics.h"

namespace airmotor {

namespace {

class EditCommand : public QUndoCommand {
 public:
  EditCommand(AnfisDock* dock, const QString& text, Eigen::VectorXd before, Eigen::VectorXd after)
      : QUndoCommand(text), dock_(dock), before_(std::move(before)), after_(std::move(after)) {}
  void undo() override { dock_->setParameters(before_); }
  void redo() override { dock_->setParameters(after_); }

 private:
  AnfisDock* dock_;
  Eigen::VectorXd before_;
  Eigen::VectorXd after_;
};

}  // namespace

AnfisDock::AnfisDock(QWidget* parent)
    : QWidget(parent),
      chooser_(new QComboBox),
      load_(new QPushButton(tr("Load model..."))),
      refit_(new QPushButton(tr("Refit consequents"))),
      undoButton_(new QPushButton(tr("Undo"))),
      redoButton_(new QPushButton(tr("Redo"))),
      save_(new QPushButton(tr("Save as .fis..."))),
      fit_(new QLabel(tr("Train an ANFIS model (Training dock) or load one."))),
      editor_(new MembershipEditor),
      surface_(new AnfisSurface),
      views_(new QTabWidget),
      tables_(new AnfisTables),
      undo_(new QUndoStack(this)),
      continue_(new QPushButton(tr("Continue hybrid training"))),
      cancel_(new QPushButton(tr("Cancel"))),
      epochs_(new QSpinBox) {
  epochs_->setRange(1, 100000);
  epochs_->setValue(100);
  epochs_->setSuffix(tr(" epochs"));
  continue_->setToolTip(
      tr("More epochs of Jang's hybrid learning from the model as edited; the "
         "test part is the checking data"));
  cancel_->setToolTip(tr("Stop the training; the best parameters so far are kept"));
  chooser_->setToolTip(tr("The ANFIS model to edit (a copy: the trained one stays as it was)"));
  load_->setToolTip(tr("Open an ANFIS model saved as .fis or JSON"));
  refit_->setToolTip(
      tr("Least-squares consequents for the membership functions as they are now, on the "
         "estimation part"));
  save_->setToolTip(tr("Save the edited model as a MATLAB/Octave .fis file"));
  undoButton_->setToolTip(tr("Undo the last edit of the membership functions or consequents"));
  redoButton_->setToolTip(tr("Redo the edit just undone"));
  epochs_->setToolTip(tr("Epochs of hybrid training (least squares and gradient) to run"));
  fit_->setWordWrap(true);
  undoButton_->setShortcut(QKeySequence::Undo);
  redoButton_->setShortcut(QKeySequence::Redo);

  auto* top = new QHBoxLayout;
  top->addWidget(chooser_, 1);
  top->addWidget(load_);
  auto* buttons = new QHBoxLayout;
  for (QPushButton* b : {refit_, undoButton_, redoButton_, save_})
    buttons->addWidget(b);
  auto* training = new QHBoxLayout;
  training->addWidget(continue_);
  training->addWidget(epochs_);
  training->addWidget(cancel_);

  views_->addTab(editor_, tr("Membership functions"));
  views_->addTab(surface_, tr("Surface"));
  splitter_ = new QSplitter(Qt::Vertical);
  splitter_->addWidget(views_);
  splitter_->addWidget(tables_);
  splitter_->setStretchFactor(0, 3);
  splitter_->setStretchFactor(1, 2);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addLayout(buttons);
  layout->addLayout(training);
  layout->addWidget(fit_);
  layout->addWidget(splitter_, 1);

  connect(chooser_, &QComboBox::currentIndexChanged, this, &AnfisDock::select);
  connect(load_, &QPushButton::clicked, this, &AnfisDock::loadModel);
  connect(refit_, &QPushButton::clicked, this, &AnfisDock::refitConsequents);
  connect(undoButton_, &QPushButton::clicked, undo_, &QUndoStack::undo);
  connect(redoButton_, &QPushButton::clicked, undo_, &QUndoStack::redo);
  connect(save_, &QPushButton::clicked, this, &AnfisDock::saveFis);
  connect(undo_, &QUndoStack::canUndoChanged, undoButton_, &QWidget::setEnabled);
  connect(undo_, &QUndoStack::canRedoChanged, redoButton_, &QWidget::setEnabled);
  connect(tables_, &AnfisTables::parameterTyped, this, &AnfisDock::parameterTyped);
  connect(editor_, &MembershipEditor::dragStarted, this, [this] {
    if (edited_) dragBefore_ = edited_->parameters();
  });
  connect(editor_, &MembershipEditor::membershipEdited, this, &AnfisDock::membershipDragged);
  connect(editor_, &MembershipEditor::dragFinished, this, &AnfisDock::dragFinished);
  connect(continue_, &QPushButton::clicked, this, [this] { continueTraining(epochs_->value()); });
  connect(cancel_, &QPushButton::clicked, this, &AnfisDock::cancelTraining);
  job_.setPriority(Job::Priority::Background);  // computation: the window first
  connect(&job_, &Job::progressed, this, &AnfisDock::showTrainingProgress);
  connect(&job_, &Job::finished, this, &AnfisDock::finishTraining);
  undoButton_->setEnabled(false);
  redoButton_->setEnabled(false);
  cancel_->setEnabled(false);
  refresh();
}

AnfisDock::~AnfisDock() = default;  // job_ stops a training and waits for it

bool AnfisDock::isTraining() const {
  return job_.isRunning();
}

bool AnfisDock::continueTraining(int epochs) {
  if (!edited_ || !haveData_ || isTraining()) return false;
  const NarxStructure& s = edited_->structure();
  if (!checkNarxData(s, edited_->normalisation(), split_.estimation).empty() ||
      !checkNarxData(s, edited_->normalisation(), split_.test).empty())
    return false;
  beforeTraining_ = edited_->parameters();
  latest_.resize(0);
  latestEpoch_ = -1;
  const Eigen::MatrixXd X =
      narxRegressors(s, split_.estimation.inputMatrix(), split_.estimation.y());
  const Eigen::VectorXd t = narxTargets(s, split_.estimation.y());
  const Eigen::MatrixXd Xc = narxRegressors(s, split_.test.inputMatrix(), split_.test.y());
  const Eigen::VectorXd tc = narxTargets(s, split_.test.y());
  for (QWidget* w : std::initializer_list<QWidget*>{continue_, refit_, undoButton_, redoButton_,
                                                    chooser_, load_, tables_->membershipTable()})
    w->setEnabled(false);
  cancel_->setEnabled(true);
  fit_->setText(tr("Training..."));
  job_.start([this, anfis = edited_->anfis(), X, t, Xc, tc, epochs](std::stop_token stop) mutable {
    AnfisTrainingOptions o;
    o.maxEpochs = epochs;
    const auto parameters = [](const Anfis& a) {
      Eigen::VectorXd p(a.premiseCount() + a.consequentCount());
      p << a.premiseParameters(), a.consequentParameters();
      return p;
    };
    // Each epoch's parameters for the plots (the record holds the model as it is then).
    const Anfis* live = &anfis;
    TrainingSummary summary = trainAnfis(
        anfis, X, t, &Xc, &tc, o,
        [&](const EpochRecord& e) {
          job_.post([this, p = parameters(*live), epoch = e.epoch] {
            latest_ = p;
            latestEpoch_ = epoch;
          });
        },
        stop);
    job_.post([this, p = parameters(anfis), summary = std::move(summary)] {
      latest_ = p;
      result_ = summary;
    });
    return Status{};
  });
  return true;
}

void AnfisDock::cancelTraining() {
  job_.requestStop();
}

// After each batch of epochs, the latest parameters are drawn (not every epoch's).
void AnfisDock::showTrainingProgress() {
  if (!job_.isRunning() || latest_.size() != edited_->parameterCount()) return;
  edited_->setParameters(latest_);
  drawMemberships();
  fit_->setText(tr("Training: epoch %1...").arg(latestEpoch_));
}

void AnfisDock::finishTraining() {
  edited_->setParameters(latest_);
  for (QWidget* w : std::initializer_list<QWidget*>{continue_, refit_, chooser_, load_,
                                                    tables_->membershipTable()})
    w->setEnabled(true);
  undoButton_->setEnabled(undo_->canUndo());
  redoButton_->setEnabled(undo_->canRedo());
  cancel_->setEnabled(false);
  if (edited_->parameters() != beforeTraining_)
    pushEdit(tr("Hybrid training, %n epoch(s)", nullptr, result_.epochs), beforeTraining_);
  refresh();
  const bool ok = result_.reason != StopReason::Cancelled && !trainingFailed(result_.reason);
  fit_->setText(fit_->text() + QLatin1Char(' ') +
                tr("Training: %1 (best checking epoch %2).")
                    .arg(QString::fromStdString(result_.message))
                    .arg(result_.bestEpoch));
  emit trainingFinished(ok);
}

void AnfisDock::setData(const TimeSeries& data, double split) {
  Result<DataSplit> parts = splitByFraction(data, split);
  haveData_ = parts.ok();
  if (parts) split_ = std::move(parts).value();
  updateFit();
}

void AnfisDock::addModel(const QString& name, const std::shared_ptr<const Model>& model) {
  auto anfis = std::dynamic_pointer_cast<const NarxAnfis>(model);
  if (!anfis) return;
  models_.emplace_back(name, anfis);
  chooser_->addItem(name);
  chooser_->setCurrentIndex(chooser_->count() - 1);
  emit modelSelected();
}

void AnfisDock::clearModels() {
  if (isTraining()) {
    cancelTraining();
    finishTraining();  // waits for the worker: it stops within an epoch
  }
  chooser_->clear();  // selects nothing: the editor empties
  models_.clear();
  select(-1);
}

QStringList AnfisDock::modelNames() const {
  QStringList names;
  for (const auto& m : models_)
    names << m.first;
  return names;
}

bool AnfisDock::renameModel(const QString& name, const QString& newName) {
  for (std::size_t i = 0; i < models_.size(); ++i) {
    if (models_[i].first != name) continue;
    models_[i].first = newName;
    chooser_->setItemText(int(i), newName);
    return true;
  }
  return false;
}

bool AnfisDock::removeModel(const QString& name) {
  for (std::size_t i = 0; i < models_.size(); ++i) {
    if (models_[i].first != name) continue;
    const bool edited = chooser_->currentIndex() == int(i);
    if (edited && isTraining()) {
      cancelTraining();
      finishTraining();  // waits for the worker: it stops within an epoch
    }
    models_.erase(models_.begin() + std::ptrdiff_t(i));
    if (edited) {
      chooser_->removeItem(int(i));  // selects the next model (select() rebuilds the editor)
    } else {
      const QSignalBlocker keep(chooser_);  // the model being edited stays, with its undo
      chooser_->removeItem(int(i));
    }
    return true;
  }
  return false;
}

QWidget* AnfisDock::takeEditor() {
  views_->setParent(nullptr);
  return views_;
}

void AnfisDock::select(int index) {
  undo_->clear();
  edited_.reset();
  if (index >= 0 && index < int(models_.size()))
    edited_ = std::make_unique<NarxAnfis>(*models_[std::size_t(index)].second);
  rebuild();
}

QCustomPlot* AnfisDock::plot(int input) const {
  return editor_->plot(input);
}

int AnfisDock::plotCount() const {
  return editor_->plotCount();
}

void AnfisDock::rebuild() {
  editor_->setInputCount(edited_ ? edited_->anfis().inputCount() : 0);
  refresh();
}

void AnfisDock::refresh() {
  drawMemberships();
  fillTables();
  updateFit();
  for (QPushButton* b : {refit_, save_})
    b->setEnabled(edited_ != nullptr);
}

void AnfisDock::drawMemberships() {
  QStringList labels;
  for (int j = 0; j < editor_->plotCount(); ++j) {
    const MembershipInput in = membershipInput(j);
    labels << in.label;
    editor_->setInput(j, in);
  }
  if (!edited_) {
    surface_->setAnfis(nullptr, {}, {});
    return;
  }
  const std::string unit =
      split_.estimation.outputs().empty() ? std::string() : split_.estimation.outputs()[0].unit;
  surface_->setAnfis(&edited_->anfis(), labels,
                     unit.empty() ? QStringLiteral("y(k)")
                                  : QStringLiteral("y(k) (%1)").arg(QString::fromStdString(unit)));
}

MembershipInput AnfisDock::membershipInput(int input) const {
  const Anfis& a = edited_->anfis();
  MembershipInput in;
  in.memberships = a.memberships()[std::size_t(input)];
  in.low = a.rangeLow()(input);
  in.high = a.rangeHigh()(input);
  // The regressor's name and the unit of its channel (output, or input (j - ny) / nu).
  const NarxStructure& st = edited_->structure();
  const std::vector<std::string> names = narxRegressorNames(st);
  const Channel* unit = nullptr;
  if (input < st.ny) {
    if (!split_.estimation.outputs().empty()) unit = &split_.estimation.outputs()[0];
  } else {
    const auto channel = std::size_t((input - st.ny) / st.nu);
    if (channel < split_.estimation.inputs().size()) unit = &split_.estimation.inputs()[channel];
  }
  const QString label = input < int(names.size())
                            ? QString::fromStdString(names[std::size_t(input)])
                            : tr("input %1").arg(input + 1);
  in.label = unit && !unit->unit.empty()
                 ? QStringLiteral("%1 (%2)").arg(label, QString::fromStdString(unit->unit))
                 : label;
  return in;
}

QPointF AnfisDock::handlePosition(int input, int mf, int handle) const {
  return editor_->handlePosition(input, mf, handle);
}

void AnfisDock::fillTables() {
  if (!edited_) {
    tables_->setAnfis(nullptr);
    return;
  }
  tables_->setAnfis(&edited_->anfis(), narxRegressorNames(edited_->structure()), "y(k)");
}

QTableWidget* AnfisDock::parameterTable() const {
  return tables_->membershipTable();
}

void AnfisDock::updateFit() {
  if (!edited_) {
    fit_->setText(tr("Train an ANFIS model (Training dock) or load one."));
    return;
  }
  if (!haveData_ ||
      !checkNarxData(edited_->structure(), edited_->normalisation(), split_.test).empty()) {
    fit_->setText(tr("%1 rules. Open or record a data set to see the fit.")
                      .arg(edited_->anfis().ruleCount()));
    return;
  }
  const TimeSeries& test = split_.test;
  const Eigen::Index from = edited_->structure().maxLag();
  const auto fitOf = [&](const Eigen::VectorXd& prediction) -> QString {
    Result<ErrorMetrics> m = errorMetrics(test.y(), prediction, test.ts(), {from, -1});
    return m ? QString::number(m->fitPercent, 'f', 2) + QStringLiteral(" %") : tr("diverges");
  };
  fit_->setText(tr("%1 rules. Fit on the test part: one step ahead %2, free run %3.")
                    .arg(edited_->anfis().ruleCount())
                    .arg(fitOf(edited_->predictOsa(test)), fitOf(edited_->simulate(test))));
}

QString AnfisDock::fitText() const {
  return fit_->text();
}

void AnfisDock::setParameters(const Eigen::VectorXd& p) {
  if (!edited_) return;
  edited_->setParameters(p);
  refresh();
}

void AnfisDock::pushEdit(const QString& text, const Eigen::VectorXd& before) {
  undo_->push(new EditCommand(this, text, before, edited_->parameters()));
}

void AnfisDock::membershipDragged(int input, int mf, const Membership& m) {
  if (!edited_) return;
  edited_->anfis().membership(input, mf) = m;
  updateFit();
}

void AnfisDock::dragFinished(int input, int mf) {
  if (!edited_ || dragBefore_.size() != edited_->parameterCount()) return;
  if (edited_->parameters() != dragBefore_)
    pushEdit(tr("Drag MF %1 of input %2").arg(mf + 1).arg(input + 1), dragBefore_);
  dragBefore_.resize(0);
  fillTables();
}

void AnfisDock::parameterTyped(int j, int k, int parameter, const QString& text) {
  if (!edited_ || j >= edited_->anfis().inputCount()) return;
  bool ok = false;
  const double v = text.toDouble(&ok);
  const Eigen::VectorXd before = edited_->parameters();
  Membership m = edited_->anfis().memberships()[std::size_t(j)][std::size_t(k)];
  m.p[std::size_t(parameter)] = v;
  if (!ok || !m.validate().empty()) {
    fit_->setText(tr("Not a valid value: %1")
                      .arg(ok ? QString::fromStdString(m.validate()) : tr("type a number")));
    QMetaObject::invokeMethod(
        this, [this] { fillTables(); }, Qt::QueuedConnection);
    return;
  }
  edited_->anfis().membership(j, k) = m;
  pushEdit(tr("Edit MF %1 of input %2").arg(k + 1).arg(j + 1), before);
  QMetaObject::invokeMethod(
      this, [this] { refresh(); }, Qt::QueuedConnection);
}

bool AnfisDock::refitConsequents() {
  if (!edited_ || !haveData_) return false;
  const NarxStructure& s = edited_->structure();
  if (!checkNarxData(s, edited_->normalisation(), split_.estimation).empty()) return false;
  const Eigen::MatrixXd X =
      narxRegressors(s, split_.estimation.inputMatrix(), split_.estimation.y());
  const Eigen::VectorXd t = narxTargets(s, split_.estimation.y());
  const Eigen::VectorXd before = edited_->parameters();
  if (Status st = airmotor::refitConsequents(edited_->anfis(), X, t); !st) {
    fit_->setText(QString::fromStdString(st.message()));
    return false;
  }
  pushEdit(tr("Refit consequents"), before);
  refresh();
  return true;
}

void AnfisDock::saveFis() {
  if (!edited_) return;
  const QString path = QFileDialog::getSaveFileName(this, tr("Save ANFIS"), QString(),
                                                    tr("Fuzzy inference system (*.fis)"));
  if (path.isEmpty()) return;
  Status st = writeFis(path, *edited_);
  fit_->setText(st ? tr("Saved %1").arg(path) : QString::fromStdString(st.message()));
}

void AnfisDock::loadModel() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Load ANFIS"), QString(),
                                                    tr("ANFIS models (*.fis *.json)"));
  if (path.isEmpty()) return;
  Result<std::unique_ptr<Model>> m = readModelFile(path);
  if (!m) {
    fit_->setText(QString::fromStdString(m.message()));
    return;
  }
  if (!dynamic_cast<const NarxAnfis*>(m->get())) {
    fit_->setText(tr("%1 is not an ANFIS model.").arg(path));
    return;
  }
  addModel(QFileInfo(path).completeBaseName(), std::shared_ptr<const Model>(std::move(m).value()));
}

}  // namespace airmotor
