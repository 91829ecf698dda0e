#include "train/structure_search.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <thread>
#include <variant>

#include "model/narx_mlp.h"
#include "validate/validation.h"

namespace airmotor {

std::string SearchOptions::validate() const {
  if (ny.empty() || nu.empty() || nk.empty()) return "give at least one ny, nu and nk";
  for (int v : ny)
    if (v < 0 || v > 100) return "ny: lags must be in 0..100";
  for (int v : nu)
    if (v < 1 || v > 100) return "nu: lags must be in 1..100";
  for (int v : nk)
    if (v < 0 || v > 100) return "nk: delays must be in 0..100";
  for (int h : hidden)
    if (h < 0 || h > 10000) return "hidden: sizes must be in 0..10000";
  if (threads < 0) return "threads must be >= 0 (0 = one per core)";
  if (!(fit.holdout > 0.0)) return "holdout: the search's fits stop early on a hold-out (> 0)";
  if (combine < 1 || combine > 100) return "combine: the candidates to combine must be 1..100";
  if (combine > 1 && fit.model != ModelKind::Mlp)
    return "combine: only NARX MLP candidates can be combined (give 1)";
  return {};
}

double scoreOf(const SearchCandidate& c, SearchScore score) {
  return score == SearchScore::Holdout ? c.holdoutMpoMse : c.estimationMpoMse;
}

bool selectable(const SearchCandidate& c, SearchScore score) {
  return c.error.empty() && c.stableOnEstimation && c.linearPartStable &&
         std::isfinite(scoreOf(c, score));
}

const char* searchScoreName(SearchScore score) {
  return score == SearchScore::Holdout ? "holdout" : "estimation";
}

std::optional<SearchScore> parseSearchScore(const std::string& name) {
  if (name == "estimation") return SearchScore::Estimation;
  if (name == "holdout") return SearchScore::Holdout;
  return std::nullopt;
}

std::vector<SearchCandidate> searchCandidates(const SearchOptions& options) {
  std::vector<SearchCandidate> out;
  const bool network = options.fit.model == ModelKind::Mlp || options.fit.model == ModelKind::Elman;
  std::vector<int> hidden = options.hidden;
  if (!network) hidden = {0};
  if (hidden.empty()) hidden = {options.fit.hidden.empty() ? 0 : options.fit.hidden.front()};
  for (int ny : options.ny)
    for (int nu : options.nu)
      for (int nk : options.nk)
        for (int h : hidden) {
          SearchCandidate c;
          c.structure.ny = ny;
          c.structure.nu = nu;
          c.structure.nk = nk;
          c.hidden = h;
          out.push_back(c);
        }
  return out;
}

namespace {

using Clock = std::chrono::steady_clock;

// Akaike's criteria of the OSA fit of `model` on `data` (training part; N the rows of all its
// records).
void akaike(const Model& model, const RecordSet& data, SearchCandidate& c) {
  const Eigen::Index lag = model.structure().maxLag();
  Eigen::Index rows = 0;
  for (const Record& r : data)
    rows += std::max<Eigen::Index>(0, r.data.size() - lag);
  const double n = static_cast<double>(rows);
  const double p = static_cast<double>(model.parameterCount());
  const double v = predictionMse(data, predictRecordsOsa(model, data), lag);
  c.aic = v > 0.0 ? n * std::log(v) + 2.0 * p : -std::numeric_limits<double>::infinity();
  c.fpe = p < n ? v * (n + p) / (n - p) : std::numeric_limits<double>::infinity();
}

// The free run over the whole estimation record (training and held-out parts, from its first
// samples; each record's from its own): its MSE, and whether it stays finite and inside the
// records' output range widened by its span on either side (the divergence verdict of
// validation.h).
void freeRunOnEstimation(const Model& model, const RecordSet& estimation, SearchCandidate& c) {
  const std::vector<Eigen::VectorXd> runs = simulateRecords(model, estimation);
  const OutputRange range = OutputRange::widenedOf(estimation.joined().y());
  const Eigen::Index lag = model.structure().maxLag();
  c.stableOnEstimation = true;
  for (const Eigen::VectorXd& run : runs)
    for (Eigen::Index k = lag; k < run.size(); ++k)
      if (!std::isfinite(run(k)) || !range.contains(run(k))) c.stableOnEstimation = false;
  c.estimationMpoMse = predictionMse(estimation, runs, lag);
}

// The scores, criteria and stability of a fitted model as a candidate's (the hold-out's
// scores only when `scoreHoldout`: a fit has them already).
void assess(const Model& model, const RecordSet& estimation, double holdout, SearchCandidate& c,
            bool scoreHoldout) {
  c.structure = model.structure();
  c.parameters = model.parameterCount();
  const Eigen::Index lag = model.structure().maxLag();
  if (const Result<HoldoutRecords> parts = splitHoldout(estimation, holdout, int(lag))) {
    akaike(model, parts->train, c);
    if (scoreHoldout) {
      c.holdoutOsaMse = predictionMse(parts->held, predictRecordsOsa(model, parts->held), lag);
      c.holdoutMpoMse = predictionMse(parts->held, simulateRecords(model, parts->held), lag);
    }
  }
  freeRunOnEstimation(model, estimation, c);
  c.linearPartStable = insideUnitCircle(outputPolynomialPoles(model.linearOutputLags()));
}

// SearchOptions::combine: the mean of the best selectable NARX MLP candidates, as many as are
// asked for and within kEnsembleScoreScreen of the least score, fewer while the mean is not
// selectable. Sets result.combined, result.combination and result.model when a mean of two or
// more is kept.
void combineBest(const RecordSet& estimation, const SearchOptions& options,
                 const std::vector<std::unique_ptr<Model>>& models, SearchResult& result) {
  std::vector<int> order;  // the selectable NARX MLPs, least score first
  std::vector<const NarxMlp*> networks(result.candidates.size(), nullptr);
  for (int i = 0; i < int(result.candidates.size()); ++i) {
    const Model* m = models[std::size_t(i)].get();
    if (!m || !selectable(result.candidates[std::size_t(i)], options.score)) continue;
    const ConcreteModel kind = m->concrete();
    if (const auto* const* network = std::get_if<const NarxMlp*>(&kind)) {
      networks[std::size_t(i)] = *network;
      order.push_back(i);
    }
  }
  const auto score = [&](int i) {
    return scoreOf(result.candidates[std::size_t(i)], options.score);
  };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return score(a) < score(b); });
  if (order.empty()) return;
  const double least = score(order.front());
  std::size_t count = std::min<std::size_t>(order.size(), std::size_t(options.combine));
  while (count > 1 && score(order[count - 1]) > kEnsembleScoreScreen * least)
    --count;
  for (; count >= 2; --count) {
    std::vector<const NarxMlp*> members;
    for (std::size_t k = 0; k < count; ++k)
      members.push_back(networks[std::size_t(order[k])]);
    Result<NarxMlp> mean = NarxMlp::mean(members);
    if (!mean) continue;
    SearchCandidate c;
    assess(*mean, estimation, options.fit.holdout, c, true);
    if (!selectable(c, options.score)) continue;
    result.combined.assign(order.begin(), order.begin() + std::ptrdiff_t(count));
    result.combination = c;
    result.model = std::make_unique<NarxMlp>(std::move(mean).value());
    return;
  }
}

}  // namespace

Result<SearchResult> searchStructure(
    const TimeSeries& estimation, const SearchOptions& options,
    const std::function<void(const SearchCandidate&, int, int)>& progress, std::stop_token stop) {
  return searchStructure(RecordSet(estimation), options, progress, stop);
}

Result<SearchResult> searchStructure(
    const RecordSet& estimation, const SearchOptions& options,
    const std::function<void(const SearchCandidate&, int, int)>& progress, std::stop_token stop) {
  const Clock::time_point begin = Clock::now();
  if (estimation.empty()) return Error{"The search needs at least one estimation record."};
  if (std::string e = options.validate(); !e.empty()) return Error{e};
  SearchResult result;
  result.candidates = searchCandidates(options);
  const int total = static_cast<int>(result.candidates.size());
  std::vector<std::unique_ptr<Model>> models(result.candidates.size());
  std::vector<TrainingSummary> summaries(result.candidates.size());

  std::atomic<int> next{0};
  std::mutex reporting;
  int finished = 0;
  const auto work = [&] {
    for (;;) {
      if (stop.stop_requested()) return;
      const int i = next++;
      if (i >= total) return;
      SearchCandidate& c = result.candidates[std::size_t(i)];
      const Clock::time_point start = Clock::now();
      FitOptions o = options.fit;
      o.structure.ny = c.structure.ny;
      o.structure.nu = c.structure.nu;
      o.structure.nk = c.structure.nk;
      if (o.model == ModelKind::Mlp || o.model == ModelKind::Elman)
        o.hidden = c.hidden > 0 ? std::vector<int>{c.hidden} : std::vector<int>{};
      o.threads = 1;
      Result<FitResult> fit = fitModel(estimation, nullptr, o, {}, stop);
      if (!fit) {
        c.error = fit.message();
      } else if (trainingFailed(fit->summary.reason)) {
        c.error = fit->summary.message;
      } else if (fit->summary.reason == StopReason::Cancelled) {
        c.error = "cancelled";
      } else {
        assess(*fit->model, estimation, o.holdout, c, false);
        c.holdoutMpoMse = fit->holdoutMpoMse;  // the fit's own scores of its hold-out
        c.holdoutOsaMse = fit->holdoutOsaMse;
        summaries[std::size_t(i)] = fit->summary;
        models[std::size_t(i)] = std::move(fit->model);
      }
      c.seconds = std::chrono::duration<double>(Clock::now() - start).count();
      std::lock_guard lock(reporting);
      ++finished;
      if (progress) progress(c, finished, total);
    }
  };
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const int threads = std::min(total, options.threads > 0 ? options.threads : int(cores));
  {
    std::vector<std::jthread> team;
    for (int t = 1; t < threads; ++t)
      team.emplace_back(work);
    work();
  }
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < total; ++i) {
    const SearchCandidate& c = result.candidates[std::size_t(i)];
    if (models[std::size_t(i)] && selectable(c, options.score) &&
        scoreOf(c, options.score) < best) {
      best = scoreOf(c, options.score);
      result.selected = i;
    }
  }
  result.cancelled = stop.stop_requested();
  if (result.selected < 0) {
    if (stop.stop_requested())
      return Error{"The search was cancelled before a candidate was fitted."};
    std::string why = "No candidate could be fitted";
    for (const SearchCandidate& c : result.candidates)
      if (!c.error.empty()) {
        why += ": " + c.error;
        break;
      }
    return Error{why};
  }
  if (options.combine > 1) combineBest(estimation, options, models, result);
  if (result.combined.empty()) result.model = std::move(models[std::size_t(result.selected)]);
  result.summary = std::move(summaries[std::size_t(result.selected)]);
  result.seconds = std::chrono::duration<double>(Clock::now() - begin).count();
  return result;
}

}  // namespace airmotor
