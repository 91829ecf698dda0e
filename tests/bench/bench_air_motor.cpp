// Benchmark of the built-in air-motor simulator (core/engine/plant/air_motor.h): one hour of rig
// time at the default ("low") preset, driven by the study's PRBS between -850 and -650 counts (a
// bit held 10 samples). The target is at most 3.6 s of wall time on one core (realtime factor >=
// 1000). Prints one JSON line; best of 3 runs.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "plant/air_motor.h"
#include "signal/excitation.h"

using namespace airmotor;

int main() {
  constexpr double kSimSeconds = 3600.0;
  constexpr int kRuns = 3;
  auto preset = simPreset("low");
  auto motor = AirMotor::create(preset->motor, preset->ts, "sim:low air motor");
  if (!motor) {
    std::fprintf(stderr, "%s\n", motor.message().c_str());
    return 1;
  }
  PrbsOptions o;
  o.samples = static_cast<Eigen::Index>(kSimSeconds / preset->ts);
  o.clockPeriod = 10;
  o.low = preset->uMin;
  o.high = preset->uMax;
  auto u = prbs(o);
  if (!u) {
    std::fprintf(stderr, "%s\n", u.message().c_str());
    return 1;
  }
  double best = 1e300;
  double checksum = 0.0;
  for (int run = 0; run < kRuns; ++run) {
    motor->reset(1);
    checksum = 0.0;
    const auto start = std::chrono::steady_clock::now();
    for (Eigen::Index k = 0; k < u->size(); ++k)
      checksum += motor->step((*u)(k));
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
    best = std::min(best, elapsed.count());
  }
  const double sim = static_cast<double>(u->size()) * preset->ts;
  std::printf(
      "{\"bench\":\"air_motor_hour\",\"preset\":\"low\",\"sim_seconds\":%.1f,\"samples\":%lld,"
      "\"runs\":%d,\"wall_seconds\":%.4f,\"realtime_factor\":%.0f,\"internal_step\":%.6g,"
      "\"mean_speed_rpm\":%.3f}\n",
      sim, static_cast<long long>(u->size()), kRuns, best, sim / best, motor->internalStep(),
      checksum / static_cast<double>(u->size()));
  return best <= kSimSeconds / 1000.0 ? 0 : 1;
}
