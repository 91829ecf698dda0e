#include "docks/structure_search_dialog.h"

#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QShowEvent>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

#include "docks/training_dock.h"

namespace airmotor {
namespace {

constexpr double kUnscored = std::numeric_limits<double>::quiet_NaN();

// A number cell: shows `text`, sorts by its value (Qt::UserRole), the unscored (NaN) last.
class ScoreItem : public QTableWidgetItem {
 public:
  ScoreItem(double value, const QString& text) : QTableWidgetItem(text) {
    setData(Qt::UserRole, value);
    setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  }
  bool operator<(const QTableWidgetItem& other) const override {
    const double a = data(Qt::UserRole).toDouble();
    const double b = other.data(Qt::UserRole).toDouble();
    if (std::isnan(a)) return false;
    return std::isnan(b) || a < b;
  }
};

QString scoreText(double v, char format = 'g', int precision = 4) {
  if (std::isnan(v)) return QStringLiteral("-");
  if (std::isinf(v)) return v > 0 ? QStringLiteral("inf") : QStringLiteral("-inf");
  return QString::number(v, format, precision);
}

bool isNetworkKind(ModelKind kind) {
  return kind == ModelKind::Mlp || kind == ModelKind::Elman;
}

QSpinBox* searchLagBox(int min, int value, const QString& tip) {
  auto* b = new QSpinBox;
  b->setRange(min, 100);
  b->setValue(value);
  b->setToolTip(tip);
  return b;
}

}  // namespace

StructureSearchDialog::StructureSearchDialog(TrainingDock* dock)
    : QDialog(dock),
      dock_(dock),
      family_(new QLabel),
      holdout_(new QLabel),
      data_(new QLabel),
      nyFrom_(searchLagBox(0, 1, tr("Smallest number of past outputs in the regressor"))),
      nyTo_(searchLagBox(0, 4, tr("Largest number of past outputs in the regressor"))),
      nuFrom_(searchLagBox(1, 1, tr("Smallest number of past inputs in the regressor"))),
      nuTo_(searchLagBox(1, 4, tr("Largest number of past inputs in the regressor"))),
      nkFrom_(searchLagBox(0, 1, tr("Smallest input delay, in samples"))),
      nkTo_(searchLagBox(0, 1, tr("Largest input delay, in samples"))),
      hidden_(new QLineEdit(QStringLiteral("5,10,15"))),
      count_(new QLabel),
      search_(new QPushButton(tr("Search"))),
      cancel_(new QPushButton(tr("Cancel"))),
      progress_(new QProgressBar),
      status_(new QLabel),
      table_(new QTableWidget(0, ColumnCount)),
      add_(new QPushButton(tr("Add selected (★) to models"))) {
  setWindowTitle(tr("Search structure"));
  hidden_->setObjectName(QStringLiteral("hiddenSizes"));
  hidden_->setPlaceholderText(tr("the Training dock's"));
  hidden_->setToolTip(
      tr("MLP and Elman network: the hidden layer sizes to try, a list (5,10,15) or a range "
         "(5..20); empty: the Training dock's"));
  search_->setToolTip(
      tr("Fit every candidate on the estimation part with the Training dock's settings, side by "
         "side on the cores, and select the least free-run MSE over the estimation part"));
  cancel_->setToolTip(tr("Stop the search after the fits running; the candidates so far are kept"));
  add_->setToolTip(
      tr("Add the selected candidate (★, the least free-run MSE over the estimation part) to the "
         "Training dock's models, with its OSA MSE on the test part"));
  search_->setDefault(true);  // Return in the hidden sizes starts it
  progress_->setFormat(tr("%v of %m"));
  progress_->setValue(0);
  for (QLabel* l : {family_, holdout_, data_, status_, count_})
    l->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->verticalHeader()->hide();
  table_->verticalHeader()->setDefaultSectionSize(fontMetrics().lineSpacing() + 6);
  table_->setSortingEnabled(true);
  table_->horizontalHeader()->setSortIndicator(Index, Qt::AscendingOrder);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setSectionResizeMode(ErrorText, QHeaderView::Stretch);
  table_->horizontalHeader()->setDefaultAlignment(Qt::AlignCenter);
  table_->setWordWrap(false);

  const auto range = [this](QSpinBox* from, QSpinBox* to) {
    auto* row = new QHBoxLayout;
    row->addWidget(from);
    row->addWidget(new QLabel(tr("to")));
    row->addWidget(to);
    row->addStretch(1);
    return row;
  };
  auto* candidates = new QGroupBox(tr("Candidates"));
  auto* grid = new QFormLayout(candidates);
  grid->addRow(tr("ny (output lags)"), range(nyFrom_, nyTo_));
  grid->addRow(tr("nu (input lags)"), range(nuFrom_, nuTo_));
  grid->addRow(tr("nk (input delay)"), range(nkFrom_, nkTo_));
  grid->addRow(tr("Hidden sizes"), hidden_);
  grid->addRow(count_);
  auto* fromDock = new QGroupBox(tr("From the Training dock"));
  auto* settings = new QFormLayout(fromDock);
  settings->addRow(tr("Model"), family_);
  settings->addRow(tr("Hold-out share"), holdout_);
  settings->addRow(tr("Data"), data_);
  auto* rest =
      new QLabel(tr("Algorithm, epochs, restarts, seed and the rest: the Training dock's."));
  rest->setWordWrap(true);
  settings->addRow(rest);
  auto* top = new QHBoxLayout;
  top->addWidget(candidates);
  top->addWidget(fromDock, 1);
  auto* run = new QHBoxLayout;
  run->addWidget(search_);
  run->addWidget(cancel_);
  run->addWidget(progress_, 1);
  auto* close = new QPushButton(tr("Close"));
  close->setToolTip(tr("Close the dialog; a running search is cancelled"));
  auto* bottom = new QHBoxLayout;
  bottom->addWidget(add_);
  bottom->addStretch(1);
  bottom->addWidget(close);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addLayout(run);
  layout->addWidget(status_);
  layout->addWidget(table_, 1);
  layout->addLayout(bottom);
  resize(1150, 640);

  connect(search_, &QPushButton::clicked, this, &StructureSearchDialog::search);
  connect(cancel_, &QPushButton::clicked, this, &StructureSearchDialog::cancel);
  connect(add_, &QPushButton::clicked, this, &StructureSearchDialog::addSelectedToModels);
  connect(close, &QPushButton::clicked, this, &StructureSearchDialog::reject);
  for (QSpinBox* b : {nyFrom_, nyTo_, nuFrom_, nuTo_, nkFrom_, nkTo_})
    connect(b, &QSpinBox::valueChanged, this, &StructureSearchDialog::refreshSettings);
  connect(hidden_, &QLineEdit::textChanged, this, &StructureSearchDialog::refreshSettings);
  connect(dock_, &TrainingDock::settingsChanged, this, &StructureSearchDialog::refreshSettings);
  connect(&poll_, &QTimer::timeout, this, &StructureSearchDialog::poll);
  refreshSettings();
  updateControls();
}

StructureSearchDialog::~StructureSearchDialog() {
  if (thread_.joinable()) {
    thread_.request_stop();
    thread_.join();
  }
}

void StructureSearchDialog::setGrid(const SearchOptions& grid) {
  const auto set = [](const std::vector<int>& values, QSpinBox* from, QSpinBox* to) {
    if (values.empty()) return;
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    from->setValue(*lo);
    to->setValue(*hi);
  };
  set(grid.ny, nyFrom_, nyTo_);
  set(grid.nu, nuFrom_, nuTo_);
  set(grid.nk, nkFrom_, nkTo_);
  QStringList sizes;
  for (int h : grid.hidden)
    sizes << QString::number(h);
  hidden_->setText(sizes.join(QLatin1Char(',')));
}

Result<SearchOptions> StructureSearchDialog::searchOptions() const {
  SearchOptions o;
  o.fit = dock_->options();
  o.fit.holdout = dock_->holdout();  // the dock trains ARX on all of it; the search must score
  const auto range = [this](QSpinBox* from, QSpinBox* to, const QString& name,
                            std::vector<int>& values) -> Status {
    if (from->value() > to->value())
      return Error{tr("%1: the range's start is above its end").arg(name).toStdString()};
    values.clear();
    for (int v = from->value(); v <= to->value(); ++v)
      values.push_back(v);
    return {};
  };
  for (Status s : {range(nyFrom_, nyTo_, QStringLiteral("ny"), o.ny),
                   range(nuFrom_, nuTo_, QStringLiteral("nu"), o.nu),
                   range(nkFrom_, nkTo_, QStringLiteral("nk"), o.nk)})
    if (!s) return Error{s.message()};
  o.hidden.clear();
  if (isNetworkKind(o.fit.model)) {
    for (const QString& part : hidden_->text().split(QLatin1Char(','), Qt::SkipEmptyParts)) {
      const QString token = part.trimmed();
      const QStringList ends = token.split(QStringLiteral(".."));
      bool ok = ends.size() <= 2;
      int lo = ok ? ends.front().trimmed().toInt(&ok) : 0;
      int hi = lo;
      if (ok && ends.size() == 2) hi = ends.back().trimmed().toInt(&ok);
      if (!ok || lo < 0 || hi < lo || hi > 10000)
        return Error{tr("Hidden sizes: expected a list like 5,10,15 or a range like 5..20 "
                        "(0 to 10000), got \"%1\"")
                         .arg(token)
                         .toStdString()};
      for (int h = lo; h <= hi; ++h)
        if (std::find(o.hidden.begin(), o.hidden.end(), h) == o.hidden.end()) o.hidden.push_back(h);
    }
  }
  o.threads = 0;  // one fit per core
  if (std::string e = o.validate(); !e.empty()) return Error{e};
  return o;
}

QString StructureSearchDialog::statusText() const {
  return status_->text();
}

void StructureSearchDialog::showEvent(QShowEvent* event) {
  refreshSettings();
  QDialog::showEvent(event);
}

void StructureSearchDialog::reject() {
  if (searching_) {
    // The fits watch the stop token every epoch, so this waits an epoch of each, not a search.
    thread_.request_stop();
    thread_.join();
    poll();  // the last rows and the result
  }
  QDialog::reject();
}

void StructureSearchDialog::refreshSettings() {
  if (searching_) return;  // the settings shown are the running search's; refreshed at its end
  const FitOptions fit = dock_->options();
  family_->setText(dock_->modelText());
  holdout_->setText(
      tr("%1 of the estimation part, its last samples: the candidates stop early on it and are "
         "scored on their free run over the whole estimation part")
          .arg(dock_->holdout(), 0, 'f', 2));
  const Result<DataSplit> parts = dock_->dataParts();
  QString unit;
  if (parts) {
    data_->setText(tr("%1: %2 estimation samples (the test part's %3 are not used)")
                       .arg(dock_->dataName())
                       .arg(parts->estimation.size())
                       .arg(parts->test.size()));
    unit = QString::fromStdString(parts->estimation.outputs().front().unit);
  } else {
    data_->setText(QString::fromStdString(parts.message()));
  }
  if (table_->rowCount() == 0) setHeaders(unit);  // rows keep the unit of their search
  hidden_->setEnabled(isNetworkKind(fit.model));
  const Result<SearchOptions> o = searchOptions();
  count_->setText(o ? tr("%n candidate(s)", "", int(searchCandidates(*o).size()))
                    : QString::fromStdString(o.message()));
}

void StructureSearchDialog::setHeaders(const QString& unit) {
  const QString squared =
      unit.isEmpty() ? tr("(output units)²") : QStringLiteral("(%1)²").arg(unit);
  const QString mse = QStringLiteral("%1\n%2");
  table_->setHorizontalHeaderLabels(
      {QStringLiteral("#"), QStringLiteral("ny"), QStringLiteral("nu"), QStringLiteral("nk"),
       tr("Hidden"), tr("Parameters"), mse.arg(tr("MPO MSE"), squared),
       mse.arg(tr("Held-out MPO MSE"), squared), mse.arg(tr("Held-out OSA MSE"), squared),
       QStringLiteral("AIC"), mse.arg(QStringLiteral("FPE"), squared), tr("Time\n(s)"),
       tr("Error")});
  const std::pair<Column, QString> tips[] = {
      {Index, tr("The candidate's number in the search order; ★ marks the best")},
      {Hidden, tr("Neurons in the hidden layer (MLP, Elman network)")},
      {EstimationMpo,
       tr("Free-run (MPO) MSE over the whole estimation part, training and hold-out: the score, "
          "the least is selected")},
      {HoldoutMpo, tr("Free-run (MPO) MSE on the hold-out of the estimation part alone")},
      {HoldoutOsa, tr("One-step-ahead (OSA) MSE on the hold-out")},
      {Aic, tr("Akaike's information criterion of the one-step fit on the training part, "
               "N ln V + 2p: lower is better")},
      {Fpe, tr("Akaike's final prediction error, V (N + p) / (N - p)")},
      {Seconds, tr("Time the candidate's fit took, in seconds")},
      {ErrorText, tr("Why the candidate's fit failed, or that its free run leaves the estimation "
                     "record's output range widened by its span (then it is not selected)")}};
  for (const auto& [column, tip] : tips)
    table_->horizontalHeaderItem(column)->setToolTip(tip);
}

void StructureSearchDialog::updateControls() {
  search_->setEnabled(!searching_);
  cancel_->setEnabled(searching_);
  for (QSpinBox* b : {nyFrom_, nyTo_, nuFrom_, nuTo_, nkFrom_, nkTo_})
    b->setEnabled(!searching_);
  hidden_->setEnabled(!searching_ && isNetworkKind(dock_->options().model));
  add_->setEnabled(!searching_ && result_ && result_->model && !added_);
}

bool StructureSearchDialog::search() {
  if (searching_) return false;
  refreshSettings();
  Result<DataSplit> parts = dock_->dataParts();
  if (!parts) {
    status_->setText(QString::fromStdString(parts.message()));
    return false;
  }
  Result<SearchOptions> o = searchOptions();
  if (!o) {
    status_->setText(QString::fromStdString(o.message()));
    return false;
  }
  o->fit.structure.inputs = static_cast<int>(parts->estimation.inputs().size());
  {
    // Refused here, not once per candidate: options wrong whatever the lags.
    FitOptions check = o->fit;
    check.structure.ny = o->ny.front();
    check.structure.nu = o->nu.front();
    check.structure.nk = o->nk.front();
    if (std::string e = check.validate(); !e.empty()) {
      status_->setText(QString::fromStdString(e));
      return false;
    }
  }
  if (thread_.joinable()) thread_.join();
  grid_ = searchCandidates(*o);
  rows_.assign(grid_.size(), nullptr);
  best_ = -1;
  table_->setRowCount(0);
  result_.reset();
  added_ = false;
  parts_ = std::move(parts).value();
  setHeaders(QString::fromStdString(parts_.estimation.outputs().front().unit));
  familyKind_ = o->fit.model;
  {
    std::lock_guard lock(mutex_);
    pending_.clear();
    done_.reset();
  }
  progress_->setRange(0, int(grid_.size()));
  progress_->setValue(0);
  searching_ = true;
  started_.start();
  updateControls();
  status_->setText(tr("Searching %n candidate(s)...", "", int(grid_.size())));
  // The worker gets the estimation part only: the test part never reaches the search.
  thread_ =
      std::jthread([this, options = *o, estimation = parts_.estimation](std::stop_token stop) {
        Result<SearchResult> r = searchStructure(
            estimation, options,
            [this](const SearchCandidate& c, int finished, int total) {
              std::lock_guard lock(mutex_);
              pending_.push_back({c, finished, total});
            },
            stop);
        std::lock_guard lock(mutex_);
        done_.emplace(std::move(r));
      });
  poll_.start(50);
  return true;
}

void StructureSearchDialog::cancel() {
  if (!searching_) return;
  thread_.request_stop();
  cancel_->setEnabled(false);
  status_->setText(tr("Cancelling: waiting for the fits running..."));
}

int StructureSearchDialog::indexOf(const SearchCandidate& c) const {
  for (std::size_t i = 0; i < grid_.size(); ++i) {
    const SearchCandidate& g = grid_[i];
    if (g.structure.ny == c.structure.ny && g.structure.nu == c.structure.nu &&
        g.structure.nk == c.structure.nk && g.hidden == c.hidden)
      return int(i);
  }
  return -1;
}

QString StructureSearchDialog::describe(const SearchCandidate& c) const {
  return c.hidden > 0
             ? tr("ny %1 nu %2 nk %3 h %4")
                   .arg(c.structure.ny)
                   .arg(c.structure.nu)
                   .arg(c.structure.nk)
                   .arg(c.hidden)
             : tr("ny %1 nu %2 nk %3").arg(c.structure.ny).arg(c.structure.nu).arg(c.structure.nk);
}

void StructureSearchDialog::poll() {
  std::vector<Report> reports;
  bool done = false;
  {
    std::lock_guard lock(mutex_);
    reports.swap(pending_);
    done = done_.has_value();
  }
  for (const Report& r : reports) {
    const int i = indexOf(r.candidate);
    progress_->setValue(r.finished);
    if (i < 0) continue;
    grid_[std::size_t(i)] = r.candidate;
    showCandidate(i, r.candidate);
    const SearchCandidate& c = r.candidate;
    // The core's rule: the least score of the selectable ones, the first in order on a tie.
    const SearchScore score = SearchOptions{}.score;
    if (selectable(c, score) &&
        (best_ < 0 || scoreOf(c, score) < scoreOf(grid_[std::size_t(best_)], score) ||
         (scoreOf(c, score) == scoreOf(grid_[std::size_t(best_)], score) && i < best_)))
      markBest(i, false);
    else if (i == best_)
      markBest(i, false);  // its cells were made anew
  }
  if (!reports.empty() && !thread_.get_stop_token().stop_requested()) {
    const QString fitted = tr("%1 of %2 candidates fitted, %3 s")
                               .arg(reports.back().finished)
                               .arg(reports.back().total)
                               .arg(started_.elapsed() / 1000.0, 0, 'f', 1);
    status_->setText(best_ < 0 ? fitted
                               : tr("%1; best so far (★): %2, MPO MSE %3")
                                     .arg(fitted, describe(grid_[std::size_t(best_)]),
                                          scoreText(grid_[std::size_t(best_)].estimationMpoMse)));
  }
  if (done) finish();
}

void StructureSearchDialog::finish() {
  poll_.stop();
  if (thread_.joinable()) thread_.join();
  searching_ = false;
  Result<SearchResult> r = [this] {
    std::lock_guard lock(mutex_);
    Result<SearchResult> out = std::move(*done_);
    done_.reset();
    return out;
  }();
  if (!r) {
    status_->setText(
        tr("The search ended without a model: %1").arg(QString::fromStdString(r.message())));
    refreshSettings();
    updateControls();
    emit searchFinished(false);
    return;
  }
  // The result is the record of what was fitted: the rows show it.
  for (std::size_t i = 0; i < r->candidates.size(); ++i) {
    if (!rows_[i]) continue;
    grid_[i] = r->candidates[i];
    showCandidate(int(i), grid_[i]);
  }
  markBest(r->selected, true);
  // Once the table has laid out its new rows: scrolled there now, it would stop short.
  QTimer::singleShot(0, table_, [this, selected = std::size_t(r->selected)] {
    if (selected < rows_.size() && rows_[selected])
      table_->scrollToItem(rows_[selected], QAbstractItemView::PositionAtCenter);
  });
  const int fitted = int(std::count_if(rows_.begin(), rows_.end(), [](auto* p) { return p; }));
  const SearchCandidate& c = r->candidates[std::size_t(r->selected)];
  status_->setText(
      tr("Selected (★): %1, MPO MSE %2 over the estimation part; %3 of %4 candidates in %5 s%6")
          .arg(describe(c), scoreText(c.estimationMpoMse))
          .arg(fitted)
          .arg(r->candidates.size())
          .arg(r->seconds, 0, 'f', 1)
          .arg(r->cancelled ? tr(" (cancelled: not every candidate was fitted)") : QString()));
  result_ = std::move(r).value();
  refreshSettings();
  updateControls();
  emit searchFinished(true);
}

void StructureSearchDialog::showCandidate(int index, const SearchCandidate& c) {
  // Cells are set with sorting off, else the row moves under the next setItem.
  table_->setSortingEnabled(false);
  QTableWidgetItem*& first = rows_[std::size_t(index)];
  int row = first ? first->row() : table_->rowCount();
  if (!first) table_->insertRow(row);
  const auto set = [this, row](Column column, QTableWidgetItem* item) {
    item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    table_->setItem(row, column, item);
  };
  first = new ScoreItem(index, QString::number(index + 1));
  set(Index, first);
  set(Ny, new ScoreItem(c.structure.ny, QString::number(c.structure.ny)));
  set(Nu, new ScoreItem(c.structure.nu, QString::number(c.structure.nu)));
  set(Nk, new ScoreItem(c.structure.nk, QString::number(c.structure.nk)));
  set(Hidden,
      new ScoreItem(c.hidden, c.hidden > 0 ? QString::number(c.hidden) : QStringLiteral("-")));
  const bool fitted = c.error.empty();
  set(Parameters, new ScoreItem(fitted ? double(c.parameters) : kUnscored,
                                fitted ? QString::number(c.parameters) : QStringLiteral("-")));
  set(EstimationMpo, new ScoreItem(c.estimationMpoMse, scoreText(c.estimationMpoMse)));
  set(HoldoutMpo, new ScoreItem(c.holdoutMpoMse, scoreText(c.holdoutMpoMse)));
  set(HoldoutOsa, new ScoreItem(c.holdoutOsaMse, scoreText(c.holdoutOsaMse)));
  set(Aic, new ScoreItem(c.aic, scoreText(c.aic, 'f', 1)));
  set(Fpe, new ScoreItem(c.fpe, scoreText(c.fpe)));
  set(Seconds, new ScoreItem(c.seconds, scoreText(c.seconds, 'f', 2)));
  const QString error =
      c.error == "cancelled"  ? tr("cancelled")
      : !c.error.empty()      ? QString::fromStdString(c.error)
      : !c.stableOnEstimation ? tr("diverges in free run on the estimation record: not selected")
      : !c.linearPartStable ? tr("its linear part has a pole outside the unit circle: it diverges "
                                 "outside its training data, not selected")
                            : QString();
  auto* errorItem = new QTableWidgetItem(error);
  errorItem->setToolTip(error);
  set(ErrorText, errorItem);
  table_->setSortingEnabled(true);
}

void StructureSearchDialog::markBest(int index, bool final) {
  table_->setSortingEnabled(false);
  const auto style = [this](int candidate, bool best, bool final) {
    QTableWidgetItem* first = rows_[std::size_t(candidate)];
    if (!first) return;
    const int row = first->row();
    QColor tint = palette().color(QPalette::Highlight);
    tint.setAlpha(60);
    for (int column = 0; column < ColumnCount; ++column) {
      QTableWidgetItem* item = table_->item(row, column);
      if (!item) continue;
      QFont font = item->font();
      font.setBold(best);
      item->setFont(font);
      item->setBackground(best && final ? QBrush(tint) : QBrush());
    }
    first->setText(best ? QStringLiteral("★ %1").arg(candidate + 1)
                        : QString::number(candidate + 1));
    first->setToolTip(best
                          ? (final ? tr("Selected: the least free-run MSE over the estimation part")
                                   : tr("The least free-run MSE over the estimation part so far"))
                          : QString());
  };
  if (best_ >= 0 && best_ != index) style(best_, false, false);
  best_ = index;
  if (index >= 0) style(index, true, final);
  table_->setSortingEnabled(true);
}

bool StructureSearchDialog::addSelectedToModels() {
  if (searching_ || !result_ || !result_->model || added_) return false;
  const SearchCandidate& c = result_->candidates[std::size_t(result_->selected)];
  const std::string_view kind = modelKindName(familyKind_);
  const QString family = QString::fromUtf8(kind.data(), qsizetype(kind.size()));
  const QString base = c.hidden > 0 ? tr("search: %1 ny%2 nu%3 nk%4 h%5")
                                          .arg(family)
                                          .arg(c.structure.ny)
                                          .arg(c.structure.nu)
                                          .arg(c.structure.nk)
                                          .arg(c.hidden)
                                    : tr("search: %1 ny%2 nu%3 nk%4")
                                          .arg(family)
                                          .arg(c.structure.ny)
                                          .arg(c.structure.nu)
                                          .arg(c.structure.nk);
  // Names are unique in the dock (a rename to a taken one is refused): a second search of the
  // same structure gets a number.
  QString name = base;
  const auto taken = [this](const QString& n) {
    return std::any_of(dock_->models().begin(), dock_->models().end(),
                       [&n](const TrainingDock::TrainedModel& m) { return m.name == n; });
  };
  for (int k = 2; taken(name); ++k)
    name = QStringLiteral("%1 #%2").arg(base).arg(k);
  dock_->addFittedModel(std::move(result_->model), result_->summary, parts_, name);
  added_ = true;
  status_->setText(tr("Added \"%1\" to the Training dock's models: OSA test MSE %2")
                       .arg(name, scoreText(dock_->models().back().testMse)));
  updateControls();
  return true;
}

}  // namespace airmotor
