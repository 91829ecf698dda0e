// Benchmark of model validation (core/engine/validate): the five residual correlation tests at
// L = 20 and the error metrics, each on a 1,000,000-sample random residual and input. Prints
// one JSON line per case, best and median of 7 runs. The target for the correlation tests is
// under 0.1 s; the exit code is 1 when the median misses it.
//
// Usage: bench_validate [THREADS]   (THREADS for the correlation tests; default 0 = all cores)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <thread>
#include <vector>

#include "bench_support.h"
#include "common/random.h"
#include "validate/correlation.h"
#include "validate/metrics.h"

using namespace airmotor;

namespace {

constexpr Eigen::Index kSamples = 1'000'000;
constexpr int kRuns = 7;
constexpr double kTargetSeconds = 0.1;

using bench::Timing;

Timing timeRuns(const std::function<bool()>& run) {
  return bench::timeRuns(kRuns, run);
}

}  // namespace

int main(int argc, char** argv) {
  const int threads = argc > 1 ? std::atoi(argv[1]) : 0;
  Random rng(7);
  Eigen::VectorXd e(kSamples), u(kSamples), y(kSamples);
  for (Eigen::Index t = 0; t < kSamples; ++t) {
    u(t) = rng.uniform(-850.0, -650.0);
    e(t) = rng.uniform(-1.0, 1.0);
    y(t) = 1500.0 + rng.uniform(-300.0, 300.0);
  }
  const Eigen::VectorXd yhat = y - e;

  CorrelationOptions options;
  options.maxLag = 20;
  options.threads = threads;
  int passing = 0;
  const Timing corr = timeRuns([&] {
    const Result<CorrelationSuite> suite = correlationTests(e, u, options);
    if (!suite) std::fprintf(stderr, "bench_validate: %s\n", suite.message().c_str());
    passing = 0;
    if (suite)
      for (const CorrelationTest& t : suite->tests)
        passing += t.pass ? 1 : 0;
    return suite.ok();
  });
  const unsigned cores = std::thread::hardware_concurrency();
  std::printf(
      "{\"case\":\"correlation_1m_L20\",\"samples\":%lld,\"max_lag\":%d,\"threads\":%d,"
      "\"cores\":%u,\"runs\":%d,\"seconds\":%.6f,\"seconds_best\":%.6f,"
      "\"lag_sums_per_second\":%.3e,\"tests_passing\":%d,\"target_seconds\":%.3f}\n",
      static_cast<long long>(kSamples), options.maxLag, threads, cores, kRuns, corr.median,
      corr.best, static_cast<double>(kSamples) * (8 * options.maxLag + 5) / corr.median, passing,
      kTargetSeconds);
  std::fflush(stdout);

  double rmse = 0.0;
  const Timing metrics = timeRuns([&] {
    const Result<ErrorMetrics> m = errorMetrics(y, yhat, 0.001);
    if (!m) std::fprintf(stderr, "bench_validate: %s\n", m.message().c_str());
    rmse = m ? m->rmse : 0.0;
    return m.ok();
  });
  std::printf(
      "{\"case\":\"error_metrics_1m\",\"samples\":%lld,\"runs\":%d,\"seconds\":%.6f,"
      "\"seconds_best\":%.6f,\"rmse\":%.6f}\n",
      static_cast<long long>(kSamples), kRuns, metrics.median, metrics.best, rmse);
  return corr.median <= kTargetSeconds ? 0 : 1;
}
