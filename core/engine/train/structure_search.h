#pragma once
// Structure search: every candidate lag structure (and hidden size) of a model family fitted on
// the same training data and scored on the same held-out part's free run, with Akaike's
// criteria beside, so that the structure is chosen on data the fits have not seen.

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "common/result.h"
#include "model/model.h"
#include "signal/time_series.h"
#include "train/fit.h"

namespace airmotor {

/// What the candidates are ranked on (both are free-run MSEs, in output units^2).
/// - Estimation: the free run over the whole estimation record (training and held-out parts).
///   Measured on three real records (tests/bench/README.md), its ranking of the candidates
///   agrees with their test ranking far better (Spearman 0.62-0.74) than the held-out part's alone
///   (-0.40 to 0.12): a held-out tail of 100-200 samples is too short to rank 32 fits on.
/// - Holdout: the free run over the held-out part alone.
enum class SearchScore { Estimation, Holdout };

/// How many of its best candidates a NARX MLP search combines by default in `airmotor search`
/// and the search dialog (SearchOptions::combine; the engine's own default is 1, the best
/// alone). Measured on measured records over ten seeds (tests/bench/README.md): near-equal
/// scores on the estimation part are no ranking of the test free runs, and the mean of the
/// five best is steadier than any one of them.
inline constexpr int kDefaultSearchCombine = 5;

struct SearchOptions {
  /// Everything but the structure: model, algorithm, epochs, restarts, seed, linear bypass,
  /// the hold-out share (> 0: the candidates are scored on it), ...
  FitOptions fit;
  std::vector<int> ny{1, 2, 3, 4};
  std::vector<int> nu{1, 2, 3, 4};
  std::vector<int> nk{1};
  /// Hidden sizes to try (MLP, Elman; one layer each); empty: fit.hidden as it is.
  std::vector<int> hidden;
  /// Fits side by side: 0 = one per core, each on one thread.
  int threads = 0;
  SearchScore score = SearchScore::Estimation;
  /// NARX MLP searches: the model handed back is the mean (NarxMlp::mean) of up to `combine`
  /// selectable candidates of least score (those within kEnsembleScoreScreen times the least),
  /// fewer while the mean is not selectable itself; 1: the selected candidate alone. Other
  /// model kinds must have 1.
  int combine = 1;

  /// Empty when valid, else a sentence naming the field.
  std::string validate() const;
};

/// One candidate and how it scored. Errors are in output units^2.
struct SearchCandidate {
  NarxStructure structure;
  int hidden = 0;  ///< neurons of its hidden layer (0: none, or not a network)
  Eigen::Index parameters = 0;
  double holdoutMpoMse = std::numeric_limits<double>::quiet_NaN();  ///< its score
  double holdoutOsaMse = std::numeric_limits<double>::quiet_NaN();
  /// The free run over the whole estimation record (from its first samples), after the lags.
  double estimationMpoMse = std::numeric_limits<double>::quiet_NaN();
  /// Akaike's criteria of the one-step-ahead fit on the training part (N rows, p parameters,
  /// V = SSE / N in output units^2): AIC = N ln V + 2 p, FPE = V (N + p) / (N - p) (infinite
  /// when p >= N).
  double aic = std::numeric_limits<double>::quiet_NaN();
  double fpe = std::numeric_limits<double>::quiet_NaN();
  double seconds = 0.0;
  /// Its free run over the whole estimation record stays finite and inside the record's output
  /// range widened by one span on either side; a candidate that diverges there is not selected.
  bool stableOnEstimation = false;
  /// The poles of its linear part (Model::linearOutputLags: what its free run follows where its
  /// tanh layers saturate, outside the training data) are inside the unit circle, or it has
  /// none. A candidate whose linear part is unstable diverges as soon as a record takes it out
  /// of its training range (measured: a bypass MLP of the cascaded tanks, in range on the whole
  /// estimation record, at -1e6 V 40 samples after the test record left it); it is not
  /// selected.
  bool linearPartStable = true;
  std::string error;  ///< why its fit failed (then it is not scored); empty when it was fitted
};

struct SearchResult {
  std::vector<SearchCandidate> candidates;  ///< in the order ny, nu, nk, hidden (innermost)
  /// The least finite score (SearchOptions::score) among the candidates stable on the
  /// estimation record.
  int selected = -1;
  /// The candidates whose mean `model` is (SearchOptions::combine), least score first; empty
  /// when `model` is the selected candidate's alone.
  std::vector<int> combined;
  /// The mean as a candidate (valid when `combined` is not empty): its structure (the members'
  /// widest lags), parameters (zero weights of the lags a member does not read included),
  /// scores, Akaike's criteria and stability, as a fitted candidate's (hidden 0).
  SearchCandidate combination;
  std::unique_ptr<Model> model;  ///< the selected candidate's model, or the mean of `combined`
  TrainingSummary summary;       ///< the selected candidate's training
  double seconds = 0.0;          ///< the whole search
  bool cancelled = false;        ///< stopped early: not every candidate was fitted
};

/// The figure `score` ranks `c` on (NaN when it was not fitted).
double scoreOf(const SearchCandidate& c, SearchScore score);

/// `c` can be selected: fitted, stable on the estimation record, its linear part stable, and
/// with a finite score.
bool selectable(const SearchCandidate& c, SearchScore score);

/// "estimation" or "holdout"; parseSearchScore is its inverse (nullopt for any other text).
const char* searchScoreName(SearchScore score);
std::optional<SearchScore> parseSearchScore(const std::string& name);

/// The candidates of `options` in the order they are fitted and reported.
std::vector<SearchCandidate> searchCandidates(const SearchOptions& options);

/// Fits every candidate on `estimation` (each with options.fit, its hold-out the same last
/// share of the record) side by side on options.threads threads, selects the selectable one
/// with the least score (the first of equal ones), and combines the best (options.combine).
/// `progress` is called (on a worker thread, one call at a time) with each candidate as it is done.
/// A stop request ends the search after the fits running: Cancelled in the message, the candidates
/// so far kept. Fails when the options are invalid, the hold-out share is 0 (nothing to score on),
/// or no candidate could be fitted.
Result<SearchResult> searchStructure(
    const TimeSeries& estimation, const SearchOptions& options,
    const std::function<void(const SearchCandidate& done, int finished, int total)>& progress = {},
    std::stop_token stop = {});

/// The same on several records of one experiment set (issue 22): every fit on them as fitModel
/// (RecordSet) fits, the hold-out the last share of their samples laid end to end, the free run
/// over the estimation records each from its own initial conditions, its MSE and AIC/FPE pooled
/// over the rows of all records, the divergence range that of all their outputs. On one record
/// exactly searchStructure(TimeSeries).
Result<SearchResult> searchStructure(
    const RecordSet& estimation, const SearchOptions& options,
    const std::function<void(const SearchCandidate& done, int finished, int total)>& progress = {},
    std::stop_token stop = {});

}  // namespace airmotor
