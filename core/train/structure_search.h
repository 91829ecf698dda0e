#pragma once
// Structure search: every candidate lag structure (and hidden size) of a model family fitted on
// the same training data and scored on the same held-out part's free run, with Akaike's
// criteria beside, so that the structure is chosen on data the fits have not seen.

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <stop_token>
#include <string>
#include <vector>

#include "common/result.h"
#include "model/model.h"
#include "signal/time_series.h"
#include "train/fit.h"

namespace airmotor {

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
  /// Akaike's criteria of the one-step-ahead fit on the training part (N rows, p parameters,
  /// V = SSE / N in output units^2): AIC = N ln V + 2 p, FPE = V (N + p) / (N - p) (infinite
  /// when p >= N).
  double aic = std::numeric_limits<double>::quiet_NaN();
  double fpe = std::numeric_limits<double>::quiet_NaN();
  double seconds = 0.0;
  /// Its free run over the whole estimation record stays finite and inside the record's output
  /// range widened by one span on either side; a candidate that diverges there is not selected.
  bool stableOnEstimation = false;
  std::string error;  ///< why its fit failed (then it is not scored); empty when it was fitted
};

struct SearchResult {
  std::vector<SearchCandidate> candidates;  ///< in the order ny, nu, nk, hidden (innermost)
  /// The least finite held-out free-run MSE among the candidates stable on the estimation record.
  int selected = -1;
  std::unique_ptr<Model> model;  ///< the selected candidate's model
  TrainingSummary summary;       ///< its training
  double seconds = 0.0;          ///< the whole search
  bool cancelled = false;        ///< stopped early: not every candidate was fitted
};

/// The candidates of `options` in the order they are fitted and reported.
std::vector<SearchCandidate> searchCandidates(const SearchOptions& options);

/// Fits every candidate on `estimation` (each with options.fit, its hold-out the same last
/// share of the record) side by side on options.threads threads, and selects the one with the
/// least finite held-out free-run MSE. `progress` is called (on a worker thread, one call at a
/// time) with each candidate as it is done. A stop request ends the search after the fits
/// running: Cancelled in the message, the candidates so far kept. Fails when the options are
/// invalid, the hold-out share is 0 (nothing to score on), or no candidate could be fitted.
Result<SearchResult> searchStructure(
    const TimeSeries& estimation, const SearchOptions& options,
    const std::function<void(const SearchCandidate& done, int finished, int total)>& progress = {},
    std::stop_token stop = {});

}  // namespace airmotor
