#include "docks/anfis_dock.h"

#include <qcustomplot.h>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMenu>
#include <QMouseEvent>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QTimer>
#include <QUndoCommand>
#include <QUndoStack>
#include <QVBoxLayout>
#include <cmath>

#include "io/fis.h"
#include "io/model_json.h"
#include "model/narx.h"
#include "plot/plot_export.h"
#include "plot/table_export.h"
#include "train/anfis_training.h"
#include "validate/metrics.h"

namespace airmotor {

namespace {

constexpr double kHalfWidth = 1.1774100225154747;  // sqrt(2 ln 2): a Gaussian is 0.5 there
constexpr double kSlopeAt = 1.5;                   // the bell's slope handle sits at c + 1.5 a
constexpr double kGrab = 12.0;                     // pixels within which a handle is grabbed

const QColor kColours[] = {QColor(0, 114, 178),   QColor(213, 94, 0),   QColor(0, 158, 115),
                           QColor(204, 121, 167), QColor(86, 180, 233), QColor(230, 159, 0)};

// The handles of a membership function: (x, y) in data coordinates.
std::vector<QPointF> handlesOf(const Membership& m) {
  switch (m.kind) {
    case MembershipKind::GBell: {
      const double a = m.p[0], c = m.p[2];
      return {{c, 1.0}, {c + a, 0.5}, {c + kSlopeAt * a, m.value(c + kSlopeAt * a)}};
    }
    case MembershipKind::Gauss:
      return {{m.p[1], 1.0}, {m.p[1] + kHalfWidth * m.p[0], 0.5}};
    case MembershipKind::Triangle:
      return {{m.p[0], 0.0}, {m.p[1], 1.0}, {m.p[2], 0.0}};
    case MembershipKind::Trapezoid:
      return {{m.p[0], 0.0}, {m.p[1], 1.0}, {m.p[2], 1.0}, {m.p[3], 0.0}};
  }
  return {};
}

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
      plotLayout_(new QVBoxLayout),
      parameters_(new QTableWidget),
      rules_(new QTableWidget),
      undo_(new QUndoStack(this)),
      continue_(new QPushButton(tr("Continue hybrid training"))),
      cancel_(new QPushButton(tr("Cancel"))),
      epochs_(new QSpinBox),
      poll_(new QTimer(this)) {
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

  auto* plotsHost = new QWidget;
  plotsHost->setLayout(plotLayout_);
  auto* scroll = new QScrollArea;
  scroll->setWidgetResizable(true);
  scroll->setWidget(plotsHost);
  parameters_->setColumnCount(6);
  parameters_->setHorizontalHeaderLabels(
      {tr("Input"), tr("MF"), tr("p1"), tr("p2"), tr("p3"), tr("p4")});
  parameters_->setToolTip(
      tr("gbellmf: a (width), b (slope), c (centre); gaussmf: sigma, c; "
         "trimf: a, b, c; trapmf: a, b, c, d. Type to edit."));
  parameters_->verticalHeader()->setVisible(false);
  rules_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  rules_->verticalHeader()->setVisible(false);
  rules_->setToolTip(tr("If input 1 is MF i1 and ... then y = p . [x, 1]"));
  // Both tables save as CSV from their context menu.
  for (QTableWidget* table : {parameters_, rules_}) {
    table->setContextMenuPolicy(Qt::CustomContextMenu);
    connect(table, &QWidget::customContextMenuRequested, this, [this, table](const QPoint& pos) {
      QMenu menu(this);
      menu.addAction(tr("Save table as CSV..."), this, [this, table] {
        saveTableInteractively(*table,
                               table == parameters_ ? QStringLiteral("anfis-mfs.csv")
                                                    : QStringLiteral("anfis-rules.csv"),
                               this);
      });
      menu.exec(table->viewport()->mapToGlobal(pos));
    });
  }
  auto* tables = new QTabWidget;
  tables->addTab(parameters_, tr("Membership functions"));
  tables->addTab(rules_, tr("Rules"));
  splitter_ = new QSplitter(Qt::Vertical);
  editor_ = scroll;
  splitter_->addWidget(scroll);
  splitter_->addWidget(tables);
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
  connect(parameters_, &QTableWidget::cellChanged, this, &AnfisDock::tableEdited);
  connect(continue_, &QPushButton::clicked, this, [this] { continueTraining(epochs_->value()); });
  connect(cancel_, &QPushButton::clicked, this, &AnfisDock::cancelTraining);
  connect(poll_, &QTimer::timeout, this, &AnfisDock::pollTraining);
  undoButton_->setEnabled(false);
  redoButton_->setEnabled(false);
  cancel_->setEnabled(false);
  refresh();
}

AnfisDock::~AnfisDock() {
  if (worker_.joinable()) {
    worker_.request_stop();
    worker_.join();
  }
}

bool AnfisDock::isTraining() const {
  return worker_.joinable() && poll_->isActive();
}

bool AnfisDock::continueTraining(int epochs) {
  if (!edited_ || !haveData_ || isTraining()) return false;
  const NarxStructure& s = edited_->structure();
  if (!checkNarxData(s, edited_->normalisation(), split_.estimation).empty() ||
      !checkNarxData(s, edited_->normalisation(), split_.test).empty())
    return false;
  if (worker_.joinable()) worker_.join();
  beforeTraining_ = edited_->parameters();
  {
    std::lock_guard lock(mutex_);
    latest_.resize(0);
    latestEpoch_ = -1;
    done_ = false;
  }
  const Eigen::MatrixXd X =
      narxRegressors(s, split_.estimation.inputMatrix(), split_.estimation.y());
  const Eigen::VectorXd t = narxTargets(s, split_.estimation.y());
  const Eigen::MatrixXd Xc = narxRegressors(s, split_.test.inputMatrix(), split_.test.y());
  const Eigen::VectorXd tc = narxTargets(s, split_.test.y());
  for (QWidget* w : std::initializer_list<QWidget*>{continue_, refit_, undoButton_, redoButton_,
                                                    chooser_, load_, parameters_})
    w->setEnabled(false);
  cancel_->setEnabled(true);
  fit_->setText(tr("Training..."));
  worker_ = std::jthread(
      [this, anfis = edited_->anfis(), X, t, Xc, tc, epochs](std::stop_token stop) mutable {
        AnfisTrainingOptions o;
        o.maxEpochs = epochs;
        // Each epoch's parameters for the plots (the record holds the model as it is then).
        Anfis* live = &anfis;
        TrainingSummary summary = trainAnfis(
            anfis, X, t, &Xc, &tc, o,
            [this, live](const EpochRecord& e) {
              std::lock_guard lock(mutex_);
              Eigen::VectorXd p(live->premiseCount() + live->consequentCount());
              p << live->premiseParameters(), live->consequentParameters();
              latest_ = std::move(p);
              latestEpoch_ = e.epoch;
            },
            stop);
        Eigen::VectorXd p(anfis.premiseCount() + anfis.consequentCount());
        p << anfis.premiseParameters(), anfis.consequentParameters();
        std::lock_guard lock(mutex_);
        latest_ = std::move(p);
        result_ = std::move(summary);
        done_ = true;
      });
  poll_->start(50);
  return true;
}

void AnfisDock::cancelTraining() {
  if (worker_.joinable()) worker_.request_stop();
}

void AnfisDock::pollTraining() {
  Eigen::VectorXd p;
  int epoch = -1;
  bool done = false;
  {
    std::lock_guard lock(mutex_);
    p = latest_;
    epoch = latestEpoch_;
    done = done_;
  }
  if (p.size() == edited_->parameterCount()) {
    edited_->setParameters(p);
    for (int j = 0; j < int(plots_.size()); ++j)
      drawInput(j);
    fit_->setText(tr("Training: epoch %1...").arg(epoch));
  }
  if (done) finishTraining();
}

void AnfisDock::finishTraining() {
  poll_->stop();
  if (worker_.joinable()) worker_.join();
  edited_->setParameters(latest_);
  for (QWidget* w :
       std::initializer_list<QWidget*>{continue_, refit_, chooser_, load_, parameters_})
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
  editor_->setParent(nullptr);
  return editor_;
}

void AnfisDock::select(int index) {
  undo_->clear();
  edited_.reset();
  if (index >= 0 && index < int(models_.size()))
    edited_ = std::make_unique<NarxAnfis>(*models_[std::size_t(index)].second);
  rebuild();
}

QCustomPlot* AnfisDock::plot(int input) const {
  return plots_[std::size_t(input)];
}

void AnfisDock::rebuild() {
  for (QCustomPlot* p : plots_)
    p->deleteLater();
  plots_.clear();
  if (edited_) {
    const Anfis& a = edited_->anfis();
    for (int j = 0; j < a.inputCount(); ++j) {
      auto* p = new QCustomPlot;
      p->setMinimumHeight(170);
      p->yAxis->setRange(-0.05, 1.1);
      p->yAxis->setLabel(tr("Membership (–)"));
      p->legend->setVisible(true);
      p->legend->setFont(QFont(QStringLiteral("sans"), 7));
      p->setContextMenuPolicy(Qt::CustomContextMenu);
      connect(p, &QWidget::customContextMenuRequested, this, [this, p](const QPoint& pos) {
        QMenu menu(this);
        addExportActions(menu, p, this);
        menu.exec(p->mapToGlobal(pos));
      });
      connect(p, &QCustomPlot::mousePress, this, [this, j](QMouseEvent* e) { press(j, e); });
      connect(p, &QCustomPlot::mouseMove, this, [this, j](QMouseEvent* e) { move(j, e); });
      connect(p, &QCustomPlot::mouseRelease, this, [this, j](QMouseEvent* e) { release(j, e); });
      plotLayout_->addWidget(p);
      plots_.push_back(p);
    }
  }
  refresh();
}

void AnfisDock::refresh() {
  for (int j = 0; j < int(plots_.size()); ++j)
    drawInput(j);
  fillTables();
  updateFit();
  for (QPushButton* b : {refit_, save_})
    b->setEnabled(edited_ != nullptr);
}

void AnfisDock::drawInput(int input) {
  QCustomPlot* p = plots_[std::size_t(input)];
  p->clearGraphs();
  p->clearItems();
  const Anfis& a = edited_->anfis();
  const auto& mfs = a.memberships()[std::size_t(input)];
  // The range: the input's own (the training data's), else the MFs' extent.
  double lo = a.rangeLow()(input), hi = a.rangeHigh()(input);
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    lo = mfs.front().p[0] - 1.0;
    hi = mfs.back().p[2] + 1.0;
  }
  const double margin = 0.05 * (hi - lo);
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
  p->xAxis->setLabel(unit && !unit->unit.empty()
                         ? QStringLiteral("%1 (%2)").arg(label, QString::fromStdString(unit->unit))
                         : label);
  for (std::size_t k = 0; k < mfs.size(); ++k) {
    QVector<double> xs, ys;
    for (int i = 0; i <= 300; ++i) {
      const double x = lo - margin + (hi - lo + 2 * margin) * i / 300.0;
      xs << x;
      ys << mfs[k].value(x);
    }
    QCPGraph* g = p->addGraph();
    g->setName(
        QStringLiteral("MF%1 %2").arg(k + 1).arg(QLatin1String(membershipKindName(mfs[k].kind))));
    g->setData(xs, ys, true);
    const QColor colour = kColours[k % std::size(kColours)];
    g->setPen(QPen(colour, 1.8));
    for (const QPointF& h : handlesOf(mfs[k])) {
      // A handle: a circle of fixed pixel size at data coordinates.
      auto* dot = new QCPItemTracer(p);
      dot->setStyle(QCPItemTracer::tsCircle);
      dot->setSize(10);
      dot->setPen(QPen(colour.darker(130), 1.4));
      dot->setBrush(QColor(255, 255, 255, 230));
      dot->position->setCoords(h.x(), h.y());
    }
  }
  p->xAxis->setRange(lo - margin, hi + margin);
  p->replot();
}

QPointF AnfisDock::handlePosition(int input, int mf, int handle) const {
  const QCustomPlot* p = plots_[std::size_t(input)];
  const QPointF h = handlesOf(
      edited_->anfis().memberships()[std::size_t(input)][std::size_t(mf)])[std::size_t(handle)];
  return {p->xAxis->coordToPixel(h.x()), p->yAxis->coordToPixel(h.y())};
}

void AnfisDock::fillTables() {
  filling_ = true;
  parameters_->setRowCount(0);
  rules_->setRowCount(0);
  if (!edited_) {
    filling_ = false;
    return;
  }
  const Anfis& a = edited_->anfis();
  for (int j = 0; j < a.inputCount(); ++j) {
    for (std::size_t k = 0; k < a.memberships()[std::size_t(j)].size(); ++k) {
      const Membership& m = a.memberships()[std::size_t(j)][k];
      const int row = parameters_->rowCount();
      parameters_->insertRow(row);
      auto* in = new QTableWidgetItem(QString::number(j + 1));
      auto* kind =
          new QTableWidgetItem(QStringLiteral("%1 %2").arg(k + 1).arg(membershipKindName(m.kind)));
      for (QTableWidgetItem* it : {in, kind})
        it->setFlags(it->flags() & ~Qt::ItemIsEditable);
      parameters_->setItem(row, 0, in);
      parameters_->setItem(row, 1, kind);
      for (int i = 0; i < 4; ++i) {
        auto* v = new QTableWidgetItem(
            i < m.parameterCount() ? QString::number(m.p[std::size_t(i)], 'g', 6) : QString());
        if (i >= m.parameterCount()) v->setFlags(v->flags() & ~Qt::ItemIsEditable);
        parameters_->setItem(row, 2 + i, v);
      }
    }
  }
  const int n = a.inputCount();
  rules_->setColumnCount(2 * n + 1);
  QStringList headers;
  for (int j = 0; j < n; ++j)
    headers << tr("in%1 MF").arg(j + 1);
  for (int j = 0; j < n; ++j)
    headers << tr("p%1").arg(j + 1);
  headers << tr("r");
  rules_->setHorizontalHeaderLabels(headers);
  for (int r = 0; r < a.ruleCount(); ++r) {
    rules_->insertRow(r);
    const Anfis::Rule& rule = a.rules()[std::size_t(r)];
    for (int j = 0; j < n; ++j)
      rules_->setItem(r, j, new QTableWidgetItem(QString::number(rule.mf[std::size_t(j)] + 1)));
    for (int i = 0; i <= n; ++i)
      rules_->setItem(r, n + i, new QTableWidgetItem(QString::number(rule.consequent(i), 'g', 5)));
  }
  filling_ = false;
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

void AnfisDock::press(int input, QMouseEvent* event) {
  if (!edited_ || event->button() != Qt::LeftButton) return;
  const auto& mfs = edited_->anfis().memberships()[std::size_t(input)];
  double best = kGrab;
  drag_ = {};
  for (std::size_t k = 0; k < mfs.size(); ++k) {
    const std::vector<QPointF> hs = handlesOf(mfs[k]);
    for (std::size_t h = 0; h < hs.size(); ++h) {
      const QPointF at = handlePosition(input, int(k), int(h));
      const double d = std::hypot(at.x() - event->position().x(), at.y() - event->position().y());
      if (d < best) {
        best = d;
        drag_ = {input, int(k), int(h), edited_->parameters()};
      }
    }
  }
  // While a handle is held the plot must not pan.
  plots_[std::size_t(input)]->setInteractions(drag_.input >= 0 ? QCP::Interactions()
                                                               : QCP::iRangeDrag);
}

void AnfisDock::move(int input, QMouseEvent* event) {
  if (drag_.input != input) return;
  const QCustomPlot* p = plots_[std::size_t(input)];
  const double x = p->xAxis->pixelToCoord(event->position().x());
  const double y = p->yAxis->pixelToCoord(event->position().y());
  Anfis& a = edited_->anfis();
  Membership& m = a.membership(input, drag_.mf);
  switch (m.kind) {
    case MembershipKind::GBell:
      if (drag_.handle == 0) m.p[2] = x;
      if (drag_.handle == 1) m.p[0] = std::abs(x - m.p[2]);
      if (drag_.handle == 2) {
        // The value at c + 1.5 a follows the pointer: 1 / (1 + 1.5^(2b)) = y.
        const double v = std::clamp(y, 0.01, 0.99);
        m.p[1] = std::log(1.0 / v - 1.0) / (2.0 * std::log(kSlopeAt));
      }
      break;
    case MembershipKind::Gauss:
      if (drag_.handle == 0) m.p[1] = x;
      if (drag_.handle == 1) m.p[0] = std::abs(x - m.p[1]) / kHalfWidth;
      break;
    case MembershipKind::Triangle:
    case MembershipKind::Trapezoid:
      m.p[std::size_t(drag_.handle)] = x;
      break;
  }
  m.constrain(1e-9 * std::max(1.0, std::abs(m.p[2])));
  drawInput(input);
  updateFit();
}

void AnfisDock::release(int input, QMouseEvent*) {
  if (drag_.input != input) return;
  plots_[std::size_t(input)]->setInteractions(QCP::iRangeDrag);
  if (edited_->parameters() != drag_.before)
    pushEdit(tr("Drag MF %1 of input %2").arg(drag_.mf + 1).arg(input + 1), drag_.before);
  drag_ = {};
  fillTables();
}

void AnfisDock::tableEdited(int row, int column) {
  if (filling_ || !edited_ || column < 2) return;
  int j = 0, k = row;
  const Anfis& a = edited_->anfis();
  while (j < a.inputCount() && k >= int(a.memberships()[std::size_t(j)].size()))
    k -= int(a.memberships()[std::size_t(j++)].size());
  if (j >= a.inputCount()) return;
  bool ok = false;
  const double v = parameters_->item(row, column)->text().toDouble(&ok);
  const Eigen::VectorXd before = edited_->parameters();
  Membership m = a.memberships()[std::size_t(j)][std::size_t(k)];
  m.p[std::size_t(column - 2)] = v;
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
