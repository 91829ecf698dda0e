#include "plant/static_map.h"

#include <cmath>

#include "plant/sample_loop.h"

namespace airmotor {

std::string StaticMapOptions::validate() const {
  if (!std::isfinite(from) || !std::isfinite(to)) return "from and to must be finite";
  if (from == to) return "from and to must differ";
  if (levels < 2) return "levels must be at least 2, got " + std::to_string(levels);
  if (!(settle >= 0.0) || !std::isfinite(settle)) return "settle must be a time >= 0 s";
  if (!(average > 0.0) || !std::isfinite(average)) return "average must be a positive time in s";
  return {};
}

Result<std::vector<StaticMapPoint>> sweepStaticMap(
    Plant& plant, const StaticMapOptions& options,
    const std::function<void(double fraction)>& progress, std::stop_token stop) {
  if (std::string e = options.validate(); !e.empty()) return Error{e};
  const double ts = plant.ts();
  const auto settle = static_cast<Eigen::Index>(std::llround(options.settle / ts));
  const auto average = std::max<Eigen::Index>(1, std::llround(options.average / ts));
  const Eigen::Index hold = settle + average;

  // The staircase: levels up, then (optionally) the same levels down, each held `hold` samples.
  std::vector<StaticMapPoint> points;
  for (int i = 0; i < options.levels; ++i) {
    const double u = options.from + (options.to - options.from) * i / (options.levels - 1);
    points.push_back({u, 0.0, 0.0, true});
  }
  if (options.downToo)
    for (int i = options.levels - 2; i >= 0; --i)
      points.push_back({points[i].u, 0.0, 0.0, false});
  const auto steps = static_cast<Eigen::Index>(points.size());
  Eigen::VectorXd input(steps * hold);
  for (Eigen::Index i = 0; i < steps; ++i)
    input.segment(i * hold, hold).setConstant(points[i].u);

  // Averages of y over the last `average` samples of every level, accumulated as they come.
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(steps), sumSq = Eigen::VectorXd::Zero(steps);
  SampleLoopOptions loop;
  loop.samples = input.size();
  loop.realtime = options.realtime;
  loop.sink = [&](const LoopSample& s) {
    const Eigen::Index level = s.k / hold;
    if (s.k % hold >= settle) {
      sum[level] += s.y;
      sumSq[level] += s.y * s.y;
    }
    return Status{};
  };
  if (progress) {
    loop.progress = [&progress](Eigen::Index done, Eigen::Index total) {
      progress(static_cast<double>(done) / static_cast<double>(total));
    };
  }
  const SampleLoopSummary summary = runSampleLoop(plant, playSignal(input), loop, stop);
  if (summary.end == LoopEnd::Failed) return Error{summary.message};

  const Eigen::Index complete = summary.samples / hold;  // levels fully measured
  points.resize(static_cast<std::size_t>(complete));
  const double n = static_cast<double>(average);
  for (Eigen::Index i = 0; i < complete; ++i) {
    points[i].y = sum[i] / n;
    points[i].yStd = std::sqrt(std::max(0.0, sumSq[i] / n - points[i].y * points[i].y));
  }
  return points;
}

}  // namespace airmotor
