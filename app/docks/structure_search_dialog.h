#pragma once

#include <QDialog>
#include <QElapsedTimer>
#include <QTimer>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "docks/structure_search_form.h"
#include "docks/structure_search_table.h"
#include "jobs/job.h"
#include "signal/split.h"
#include "train/structure_search.h"

class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace airmotor {

class TrainingDock;

/// Training dock > *Search...*: fits every candidate structure (ny, nu, nk in from..to ranges
/// and, for the MLP and Elman network, a list of hidden sizes) with the dock's other settings on
/// the dock's estimation part -- never its test part -- and scores each on the free run of the
/// dock's hold-out share (core/engine/train/structure_search.h). The search runs on a worker
/// thread; the table fills as candidates finish, the best so far in bold with a star, and *Add
/// selected (★) to models* puts the selected model into the dock's list. Non-modal; closing it
/// while a search runs cancels the search and waits for the fits running. The ranges are a
/// StructureSearchForm (docks/structure_search_form.h), the table a StructureSearchTable
/// (docks/structure_search_table.h).
class StructureSearchDialog : public QDialog {
  Q_OBJECT

 public:
  /// The table's columns, StructureSearchDialog::Index and so on: StructureSearchTable::Column says
  /// what their cells hold.
  using Column = StructureSearchTable::Column;
  using enum StructureSearchTable::Column;

  /// `dock` gives the data, the settings and the model list; it is the dialog's parent.
  explicit StructureSearchDialog(TrainingDock* dock);
  /// Cancels a running search and waits for it.
  ~StructureSearchDialog() override;

  /// Sets the ranges from the smallest to the largest of `grid`'s ny, nu, nk, and the hidden
  /// sizes to its list (empty: the dock's); `grid.fit` is ignored (the dock's settings count).
  void setGrid(const SearchOptions& grid);
  /// The search the dialog would run: the dock's fit options with its hold-out share (also for
  /// ARX), the ranges and hidden sizes; fails with a sentence naming the field.
  Result<SearchOptions> searchOptions() const;

  /// Starts a search; false (reason in statusText()) without data, on bad settings, or while a
  /// search runs. searchFinished follows.
  bool search();
  /// Asks the search to stop: it ends after the fits running, the candidates so far kept.
  void cancel();
  bool isSearching() const { return searching_; }
  /// The last search's result: empty while one runs or when it selected nothing; its model is
  /// moved into the dock by addSelectedToModels().
  const std::optional<SearchResult>& result() const { return result_; }
  /// Adds the selected candidate's model to the dock's list, named "search: <family> ny.. nu..
  /// nk.. h..", with its OSA MSE on the dock's test part; false when there is none or it was
  /// added already.
  bool addSelectedToModels();
  QTableWidget* table() const { return table_; }
  QString statusText() const;

 signals:
  /// The search ended; false when it failed or was cancelled before any candidate was fitted.
  void searchFinished(bool succeeded);

 protected:
  void showEvent(QShowEvent* event) override;
  /// Esc, Close and the window's close button: a running search is cancelled and waited for.
  void reject() override;

 private:
  /// One candidate fitted (the worker's report, on the GUI thread).
  void showReport(const SearchCandidate& candidate, int finished);
  /// After each batch of reports: the status line.
  void showProgress();
  void finish();
  /// The dock's settings and data into the labels and the candidate count (not while searching).
  void refreshSettings();
  void updateControls();
  int indexOf(const SearchCandidate& c) const;
  QString describe(const SearchCandidate& c) const;

  TrainingDock* dock_;
  QLabel* family_;
  QLabel* holdout_;
  QLabel* data_;
  StructureSearchForm* form_;
  QPushButton* search_;
  QPushButton* cancel_;
  QProgressBar* progress_;
  QLabel* status_;
  StructureSearchTable* table_;  // its rows and the best so far are the running search's
  QPushButton* add_;

  // The running or last search, GUI thread only.
  std::vector<SearchCandidate> grid_;      // its candidates in SearchResult's order
  RecordSplit parts_;                      // the data it ran on; the test part stays here
  ModelKind familyKind_ = ModelKind::Mlp;  // its family, for the model's name
  std::optional<SearchResult> result_;
  bool added_ = false;
  bool searching_ = false;
  QElapsedTimer started_;

  int fitted_ = 0, total_ = 0;  // the last report's counts
  bool cancelling_ = false;
  std::shared_ptr<Result<SearchResult>> done_;  // posted by the search's job
  Job job_;  // last: destroyed (stopped and waited for) before what its deliveries use
};

}  // namespace airmotor
