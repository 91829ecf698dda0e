// The structure-search dialog: the Training dock's settings, running the search on a worker
// thread and showing its reports as they come, and adding the selected model to the dock.
#include "docks/structure_search_dialog.h"

#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QShowEvent>
#include <QVBoxLayout>
#include <algorithm>

#include "docks/training_dock.h"

namespace airmotor {

StructureSearchDialog::StructureSearchDialog(TrainingDock* dock)
    : QDialog(dock),
      dock_(dock),
      family_(new QLabel),
      holdout_(new QLabel),
      data_(new QLabel),
      form_(new StructureSearchForm),
      search_(new QPushButton(tr("Search"))),
      cancel_(new QPushButton(tr("Cancel"))),
      progress_(new QProgressBar),
      status_(new QLabel),
      table_(new StructureSearchTable),
      add_(new QPushButton(tr("Add selected (★) to models"))) {
  setWindowTitle(tr("Search structure"));
  search_->setToolTip(
      tr("Fit every candidate on the estimation part with the Training dock's settings, side by "
         "side on the cores, and select the least free-run MSE over the estimation part"));
  cancel_->setToolTip(tr("Stop the search after the fits running; the candidates so far are kept"));
  add_->setToolTip(
      tr("Add the search's model to the Training dock's models, with its OSA MSE on the test "
         "part: the selected candidate (★, the least free-run MSE over the estimation part), or "
         "for an MLP the mean of it and the next best (+)"));
  search_->setDefault(true);  // Return in the hidden sizes starts it
  progress_->setFormat(tr("%v of %m"));
  progress_->setValue(0);
  for (QLabel* l : {family_, holdout_, data_, status_})
    l->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  table_->verticalHeader()->setDefaultSectionSize(fontMetrics().lineSpacing() + 6);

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
  top->addWidget(form_);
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
  connect(form_, &StructureSearchForm::changed, this, &StructureSearchDialog::refreshSettings);
  connect(dock_, &TrainingDock::settingsChanged, this, &StructureSearchDialog::refreshSettings);
  job_.setPriority(Job::Priority::Background);  // computation: the window first
  connect(&job_, &Job::progressed, this, &StructureSearchDialog::showProgress);
  connect(&job_, &Job::finished, this, &StructureSearchDialog::finish);
  refreshSettings();
  updateControls();
}

StructureSearchDialog::~StructureSearchDialog() = default;  // job_ stops a search and waits

void StructureSearchDialog::setGrid(const SearchOptions& grid) {
  form_->setGrid(grid);
}

Result<SearchOptions> StructureSearchDialog::searchOptions() const {
  SearchOptions o;
  o.fit = dock_->options();
  o.fit.holdout = dock_->holdout();  // the dock trains ARX on all of it; the search must score
  if (Status s = form_->readGrid(o); !s) return Error{s.message()};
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
    cancelling_ = true;
    job_.stopAndWait();  // the last rows and the result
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
  const Result<RecordSplit> parts = dock_->dataParts();
  QString unit;
  if (parts) {
    const QStringList more = dock_->moreDataNames();
    const QString name =
        more.isEmpty()
            ? dock_->dataName()
            : tr("%1 and %n more data set(s)", "", int(more.size())).arg(dock_->dataName());
    data_->setText(tr("%1: %2 estimation samples (the test part's %3 are not used)")
                       .arg(name)
                       .arg(parts->estimation.samples())
                       .arg(parts->test.samples()));
    unit = QString::fromStdString(parts->estimation.front().outputs().front().unit);
  } else {
    data_->setText(QString::fromStdString(parts.message()));
  }
  if (table_->rowCount() == 0) table_->setHeaders(unit);  // rows keep the unit of their search
  form_->setHiddenEnabled(searchesHiddenSizes(fit.model));
  form_->setCombineEnabled(combinesCandidates(fit.model));
  const Result<SearchOptions> o = searchOptions();
  const int count = o ? int(searchCandidates(*o).size()) : 0;
  form_->setCountText(o ? tr("%n candidate(s)", "", count) : QString::fromStdString(o.message()));
  // Before the first search the bar counts the candidates it would fit ("0 of 48"); after one,
  // it keeps what that search fitted.
  if (o && !result_ && table_->rowCount() == 0) {
    progress_->setRange(0, count);
    progress_->setValue(0);
  }
}

void StructureSearchDialog::updateControls() {
  search_->setEnabled(!searching_);
  cancel_->setEnabled(searching_);
  form_->setRangesEnabled(!searching_);
  form_->setHiddenEnabled(!searching_ && searchesHiddenSizes(dock_->options().model));
  form_->setCombineEnabled(!searching_ && combinesCandidates(dock_->options().model));
  add_->setEnabled(!searching_ && result_ && result_->model && !added_);
}

bool StructureSearchDialog::search() {
  if (searching_) return false;
  refreshSettings();
  Result<RecordSplit> parts = dock_->dataParts();
  if (!parts) {
    status_->setText(QString::fromStdString(parts.message()));
    return false;
  }
  Result<SearchOptions> o = searchOptions();
  if (!o) {
    status_->setText(QString::fromStdString(o.message()));
    return false;
  }
  o->fit.structure.inputs = static_cast<int>(parts->estimation.front().inputs().size());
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
  grid_ = searchCandidates(*o);
  table_->reset(grid_.size());
  result_.reset();
  added_ = false;
  parts_ = std::move(parts).value();
  table_->setHeaders(QString::fromStdString(parts_.estimation.front().outputs().front().unit));
  familyKind_ = o->fit.model;
  done_.reset();
  fitted_ = total_ = 0;
  cancelling_ = false;
  progress_->setRange(0, int(grid_.size()));
  progress_->setValue(0);
  searching_ = true;
  started_.start();
  updateControls();
  status_->setText(tr("Searching %n candidate(s)...", "", int(grid_.size())));
  // The worker gets the estimation part only: the test part never reaches the search.
  job_.start([this, options = *o, estimation = parts_.estimation](std::stop_token stop) {
    auto r = std::make_shared<Result<SearchResult>>(searchStructure(
        estimation, options,
        [this](const SearchCandidate& c, int finished, int total) {
          job_.post([this, c, finished, total] {
            total_ = total;
            showReport(c, finished);
          });
        },
        stop));
    job_.post([this, r] { done_ = r; });
    return Status{};
  });
  return true;
}

void StructureSearchDialog::cancel() {
  if (!searching_) return;
  cancelling_ = true;
  job_.requestStop();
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

void StructureSearchDialog::showReport(const SearchCandidate& candidate, int finished) {
  fitted_ = finished;
  progress_->setValue(finished);
  const int i = indexOf(candidate);
  if (i < 0) return;
  grid_[std::size_t(i)] = candidate;
  table_->showCandidate(i, candidate);
  const SearchCandidate& c = candidate;
  // The core's rule: the least score of the selectable ones, the first in order on a tie.
  const SearchScore score = SearchOptions{}.score;
  const int best = table_->best();
  if (selectable(c, score) &&
      (best < 0 || scoreOf(c, score) < scoreOf(grid_[std::size_t(best)], score) ||
       (scoreOf(c, score) == scoreOf(grid_[std::size_t(best)], score) && i < best)))
    table_->markBest(i, false);
  else if (i == best)
    table_->markBest(i, false);  // its cells were made anew
}

void StructureSearchDialog::showProgress() {
  if (cancelling_ || total_ == 0) return;
  const QString fitted = tr("%1 of %2 candidates fitted, %3 s")
                             .arg(fitted_)
                             .arg(total_)
                             .arg(started_.elapsed() / 1000.0, 0, 'f', 1);
  const int best = table_->best();
  status_->setText(best < 0 ? fitted
                            : tr("%1; best so far (★): %2, MPO MSE %3")
                                  .arg(fitted, describe(grid_[std::size_t(best)]),
                                       searchScoreText(grid_[std::size_t(best)].estimationMpoMse)));
}

void StructureSearchDialog::finish() {
  searching_ = false;
  Result<SearchResult> r =
      done_ ? std::move(*done_) : Result<SearchResult>(Error{"the search returned nothing"});
  done_.reset();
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
    if (!table_->hasRow(int(i))) continue;
    grid_[i] = r->candidates[i];
    table_->showCandidate(int(i), grid_[i]);
  }
  table_->markBest(r->selected, true);
  table_->markCombined(r->combined);
  // Once the table has laid out its new rows: scrolled there now, it would stop short.
  QTimer::singleShot(0, table_,
                     [this, selected = r->selected] { table_->scrollToCandidate(selected); });
  const int fitted = table_->rowsShown();
  const SearchCandidate& c = r->candidates[std::size_t(r->selected)];
  const QString chosen =
      r->combined.empty()
          ? tr("Selected (★): %1, MPO MSE %2 over the estimation part")
                .arg(describe(c), searchScoreText(c.estimationMpoMse))
          : tr("The mean of the %n best (★, +): %1, MPO MSE %2 over the estimation part (the "
               "best alone %3)",
               "", int(r->combined.size()))
                .arg(describe(r->combination), searchScoreText(r->combination.estimationMpoMse),
                     searchScoreText(c.estimationMpoMse));
  status_->setText(
      tr("%1; %2 of %3 candidates in %4 s%5")
          .arg(chosen)
          .arg(fitted)
          .arg(r->candidates.size())
          .arg(r->seconds, 0, 'f', 1)
          .arg(r->cancelled ? tr(" (cancelled: not every candidate was fitted)") : QString()));
  add_->setText(r->combined.empty() ? tr("Add selected (★) to models")
                                    : tr("Add the mean (★, +) to models"));
  result_ = std::move(r).value();
  refreshSettings();
  updateControls();
  emit searchFinished(true);
}

bool StructureSearchDialog::addSelectedToModels() {
  if (searching_ || !result_ || !result_->model || added_) return false;
  const bool combined = !result_->combined.empty();
  const SearchCandidate& c =
      combined ? result_->combination : result_->candidates[std::size_t(result_->selected)];
  const std::string_view kind = modelKindName(familyKind_);
  const QString family = QString::fromUtf8(kind.data(), qsizetype(kind.size()));
  const QString lags =
      tr("ny%1 nu%2 nk%3").arg(c.structure.ny).arg(c.structure.nu).arg(c.structure.nk);
  const QString base =
      combined ? tr("search: %1 mean of %2 %3").arg(family).arg(result_->combined.size()).arg(lags)
      : c.hidden > 0 ? tr("search: %1 %2 h%3").arg(family, lags).arg(c.hidden)
                     : tr("search: %1 %2").arg(family, lags);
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
                       .arg(name, searchScoreText(dock_->models().back().testMse)));
  updateControls();
  return true;
}

}  // namespace airmotor
