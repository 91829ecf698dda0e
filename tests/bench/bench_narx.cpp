// NARX MLP training benchmark on the peer problem of ../shared/bench (4-15-1 tanh, 91
// parameters, lags y(k-1), y(k-2), u(k-1), u(k-2), min-max scaling on the estimation half,
// Levenberg-Marquardt, at most 500 epochs). One JSON line per seed, then one with the medians.
//   bench_narx [DATASET.csv] [SEEDS] [trainlm|trust-region] [RESTARTS] [P0DIR] [EVALUATIONS]
//              [refine|plain]
// With P0DIR (written by peer_start.py), every seed starts from the peers' own initial
// parameters P0DIR/p0_<seed>.txt instead of ours: the same start as scipy's run of that seed, so
// that the comparison is of the minimisers alone, not of two random generators' luck. Only the
// training call is timed, as in the peers. EVALUATIONS (with P0DIR) adds scipy's own budget,
// at most that many error evaluations (max_nfev = 500 in the peers' runs), to the 500 epochs.
// `plain` (with P0DIR) solves the steps on the normal equations alone, without the refinement
// through J (LevenbergMarquardtOptions::refineSteps), for comparison.
//   (default ../shared/bench/data/narendra_1k.csv, 5 seeds, both strategies)
#include <sys/resource.h>

#include <QString>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "io/csv.h"
#include "model/narx_mlp.h"
#include "signal/normalisation.h"
#include "signal/split.h"
#include "train/fit.h"

using namespace airmotor;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double peakRssMiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

// A fit of the 4-15-1 network from the peers' start for `seed`: the model as fitModel() makes it
// (normalisation on the estimation part), its parameters read from the file, then
// Levenberg-Marquardt alone, timed.
Result<FitResult> fromPeerStart(const DataSplit& parts, const FitOptions& o, const std::string& dir,
                                int seed, int evaluations, bool refine) {
  const std::string file = dir + "/p0_" + std::to_string(seed) + ".txt";
  std::ifstream in(file);
  Eigen::VectorXd p0(91);
  for (Eigen::Index i = 0; i < p0.size(); ++i)
    if (!(in >> p0(i))) return Error{file + ": expected 91 parameters"};
  MlpOptions mlp;
  Result<NarxMlp> model =
      NarxMlp::create(o.structure, mlp, Normalisation::fit(parts.estimation), o.seed);
  if (!model) return model.error();
  model->setParameters(p0);
  Result<NarxMlpProblem> problem = NarxMlpProblem::create(*model, parts.estimation);
  if (!problem) return problem.error();
  LevenbergMarquardtOptions lm;
  lm.strategy = o.lmStrategy;
  lm.maxEpochs = o.epochs;
  lm.maxEvaluations = evaluations;
  lm.refineSteps = refine;
  const auto start = std::chrono::steady_clock::now();
  FitResult fit;
  fit.summary = trainLevenbergMarquardt(*problem, nullptr, lm);
  fit.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  model->setParameters(problem->parameters());
  fit.model = std::make_unique<NarxMlp>(std::move(model).value());
  return fit;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path =
      argc > 1 ? argv[1] : std::string(AIRMOTOR_SOURCE_DIR "/../shared/bench/data/narendra_1k.csv");
  const int seeds = argc > 2 ? std::atoi(argv[2]) : 5;
  std::vector<LmStrategy> strategies{LmStrategy::Trainlm, LmStrategy::TrustRegion};
  if (argc > 3) {
    const std::optional<LmStrategy> s = parseLmStrategy(argv[3]);
    if (!s) {
      std::fprintf(stderr, "bench_narx: unknown strategy '%s'\n", argv[3]);
      return 2;
    }
    strategies = {*s};
  }
  const int restarts = argc > 4 ? std::max(1, std::atoi(argv[4])) : 1;
  const std::string startDir = argc > 5 ? argv[5] : "";
  const int evaluations = argc > 6 ? std::max(0, std::atoi(argv[6])) : 0;
  const bool refine = !(argc > 7 && std::string(argv[7]) == "plain");
  Result<TimeSeries> data = readCsv(QString::fromStdString(path));
  if (!data) {
    std::fprintf(stderr, "bench_narx: %s\n", data.message().c_str());
    return 1;
  }
  Result<DataSplit> parts = splitByFraction(*data, 0.5);
  if (!parts) {
    std::fprintf(stderr, "bench_narx: %s\n", parts.message().c_str());
    return 1;
  }
  const char* startName = startDir.empty() ? "ours" : "peers";
  for (LmStrategy strategy : strategies) {
    std::vector<double> seconds, osaTrain, osaTest, mpoTest, epochs;
    for (int seed = 0; seed < seeds; ++seed) {
      FitOptions o;
      o.structure = {2, 2, 1, 1};
      o.hidden = {15};
      o.algorithm = Algorithm::Lm;
      o.lmStrategy = strategy;
      o.epochs = 500;
      // Restarts take the seeds seed * R .. seed * R + R - 1: no two runs share a start.
      o.seed = static_cast<std::uint64_t>(seed) * static_cast<std::uint64_t>(restarts);
      o.restarts = restarts;
      Result<FitResult> fit = startDir.empty()
                                  ? fitModel(parts->estimation, nullptr, o)
                                  : fromPeerStart(*parts, o, startDir, seed, evaluations, refine);
      if (!fit) {
        std::fprintf(stderr, "bench_narx: %s\n", fit.message().c_str());
        return 1;
      }
      const Model& m = *fit->model;
      seconds.push_back(fit->seconds);
      epochs.push_back(fit->summary.epochs);
      osaTrain.push_back(predictionMse(parts->estimation.y(), m.predictOsa(parts->estimation), 2));
      osaTest.push_back(predictionMse(parts->test.y(), m.predictOsa(parts->test), 2));
      mpoTest.push_back(predictionMse(parts->test.y(), m.simulate(parts->test), 2));
      std::printf(
          "{\"bench\":\"narx_mlp_lm\",\"start\":\"%s\",\"strategy\":\"%s\",\"restarts\":%d,"
          "\"max_evaluations\":%d,\"refined_steps\":%s,"
          "\"dataset\":\"%s\","
          "\"seed\":%d,\"train_"
          "seconds\":%.6g,"
          "\"epochs\":%d,\"stop_reason\":\"%s\",\"osa_mse_train\":%.6g,\"osa_mse_test\":%.6g,"
          "\"mpo_mse_test\":%.6g,\"parameters\":%ld}\n",
          startName, lmStrategyName(strategy), restarts, evaluations, refine ? "true" : "false",
          path.c_str(), seed, seconds.back(), fit->summary.epochs,
          stopReasonName(fit->summary.reason), osaTrain.back(), osaTest.back(), mpoTest.back(),
          static_cast<long>(m.parameterCount()));
      std::fflush(stdout);
    }
    std::printf(
        "{\"bench\":\"narx_mlp_lm_median\",\"start\":\"%s\",\"strategy\":\"%s\",\"restarts\":%d,"
        "\"max_evaluations\":%d,\"refined_steps\":%s,"
        "\"dataset\":\"%s\","
        "\"seeds\":%d,"
        "\"train_seconds\":%.6g,"
        "\"epochs\":%.6g,\"osa_mse_train\":%.6g,\"osa_mse_test\":%.6g,\"mpo_mse_test\":%.6g,"
        "\"peak_rss_mib\":%.1f}\n",
        startName, lmStrategyName(strategy), restarts, evaluations, refine ? "true" : "false",
        path.c_str(), seeds, median(seconds), median(epochs), median(osaTrain), median(osaTest),
        median(mpoTest), peakRssMiB());
  }
  return 0;
}
