#pragma once

#include <Eigen/Core>
#include <functional>
#include <stop_token>
#include <string>
#include <vector>

#include "common/result.h"
#include "plant/plant.h"

namespace airmotor {

/// A slow staircase sweep of the command, up and then down, to measure the steady output for
/// each command level: the static map a lab starts with (dead zone, regions, hysteresis).
struct StaticMapOptions {
  double from = 0.0;      ///< first level, plant input units (e.g. 0 counts)
  double to = 2047.0;     ///< last level of the upward sweep
  int levels = 41;        ///< levels from `from` to `to`, inclusive (>= 2)
  double settle = 4.0;    ///< s held before averaging at each level
  double average = 1.0;   ///< s over which the output is averaged at each level
  bool downToo = true;    ///< sweep back down after reaching `to`
  bool realtime = false;  ///< pace to the plant's sample time (a rig), else as fast as it computes

  std::string validate() const;
};

struct StaticMapPoint {
  double u = 0.0;      ///< command level
  double y = 0.0;      ///< mean output over the averaging window
  double yStd = 0.0;   ///< its standard deviation
  bool rising = true;  ///< on the upward sweep
};

/// Runs the sweep on `plant` from its current state, as fast as it computes (or paced,
/// options.realtime), through the sample loop (so the plant's limits apply). Fails naming the
/// option, or with the loop's message; a stop request returns the points measured so far.
Result<std::vector<StaticMapPoint>> sweepStaticMap(
    Plant& plant, const StaticMapOptions& options,
    const std::function<void(double fraction)>& progress = {}, std::stop_token stop = {});

}  // namespace airmotor
