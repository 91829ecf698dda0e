#include "control/step_metrics.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "common/numbers.h"

namespace airmotor {

namespace {

// A limit cycle in the last share of the range: the swing about the window's mean, counted in
// half cycles with a hysteresis of half the settling band (so that noise inside the band is no
// oscillation), is sustained with at least four half cycles (two periods), a half swing beyond
// the band, and a second half of the window that swings at least half as much as the first.
void findOscillation(const Eigen::VectorXd& y, Eigen::Index from, const StepMetricsOptions& options,
                     double step, double ts, StepMetrics& m) {
  const Eigen::Index n = y.size();
  const Eigen::Index length = static_cast<Eigen::Index>(
      std::floor(options.oscillationShare * static_cast<double>(n - from)));
  if (length < 8 || !(step > 0.0)) return;
  const auto window = y.tail(length);
  const double mean = window.mean();
  const double band = options.settlingBand * step;
  const double hysteresis = 0.5 * band;
  int side = 0;
  std::vector<Eigen::Index> turns;  // where each half cycle began
  for (Eigen::Index k = 0; k < length; ++k) {
    const double d = window(k) - mean;
    const int now = d > hysteresis ? 1 : d < -hysteresis ? -1 : 0;
    if (now != 0 && now != side) {
      if (side != 0) turns.push_back(k);
      side = now;
    }
  }
  if (turns.size() < 4) return;
  const Eigen::Index half = length / 2;
  const auto swing = [&](Eigen::Index begin, Eigen::Index count) {
    const auto part = window.segment(begin, count);
    return 0.5 * (part.maxCoeff() - part.minCoeff());
  };
  const double amplitude = swing(0, length);
  if (!(amplitude > band) || swing(half, length - half) < 0.5 * swing(0, half)) return;
  m.oscillationAmplitude = amplitude;
  m.oscillationPeriod = 2.0 * static_cast<double>(turns.back() - turns.front()) /
                        static_cast<double>(turns.size() - 1) * ts;
}

}  // namespace

std::vector<std::string> stepVerdicts(const StepMetrics& m) {
  std::vector<std::string> verdicts;
  if (std::isfinite(m.peakResponsePercent) && m.peakResponsePercent < 10.0)
    verdicts.push_back("never reached 10 % of the step (at most " +
                       roundedNumber(m.peakResponsePercent, 3) + " %)");
  if (m.oscillationAmplitude > 0.0)
    verdicts.push_back("sustained oscillation of +-" + roundedNumber(m.oscillationAmplitude, 3) +
                       " with a period of " + roundedNumber(m.oscillationPeriod, 3) + " s");
  return verdicts;
}

StepMetrics stepMetrics(const Eigen::VectorXd& r, const Eigen::VectorXd& y,
                        const Eigen::VectorXd& u, const Eigen::VectorXd& uUnsat, double ts,
                        Eigen::Index from, const StepMetricsOptions& options) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  StepMetrics m;
  const Eigen::Index n = y.size();
  assert(r.size() == n && from >= 0);
  if (from >= n) {
    m.overshootPercent = m.riseTime = m.settlingTime = m.peakTime = m.steadyStateError = nan;
    return m;
  }
  const auto time = [&](Eigen::Index k) { return static_cast<double>(k - from) * ts; };
  for (Eigen::Index k = from; k < n; ++k) {
    const double e = r(k) - y(k);
    m.iae += std::abs(e) * ts;
    m.ise += e * e * ts;
    m.itae += time(k) * std::abs(e) * ts;
  }
  if (u.size() == n) {
    for (Eigen::Index k = from; k < n; ++k) {
      m.maxAbsU = std::max(m.maxAbsU, std::abs(u(k)));
      if (k > from) m.totalVariation += std::abs(u(k) - u(k - 1));
      if (uUnsat.size() == n) {
        const double tolerance = 1e-12 * std::max(1.0, std::abs(uUnsat(k)));
        if (std::abs(u(k) - uUnsat(k)) > tolerance) m.timeSaturated += ts;
      }
    }
  }

  const double y0 = y(from), target = r(n - 1), step = target - y0;
  const Eigen::Index tail = std::max<Eigen::Index>(
      1, static_cast<Eigen::Index>(std::ceil(options.steadyShare * static_cast<double>(n - from))));
  m.steadyStateError = target - y.tail(tail).mean();
  if (step == 0.0) {
    m.overshootPercent = 0.0;
    m.riseTime = m.peakTime = m.peakResponsePercent = nan;
    m.settlingTime = 0.0;
    for (Eigen::Index k = from; k < n; ++k)
      if (y(k) != target) m.settlingTime = nan;
    return m;
  }
  // The response as a share of the step: 0 at y0, 1 at the setpoint, whichever the direction.
  const auto share = [&](Eigen::Index k) { return (y(k) - y0) / step; };
  Eigen::Index peak = from, at10 = -1, at90 = -1, lastOutside = -1;
  for (Eigen::Index k = from; k < n; ++k) {
    const double s = share(k);
    if (s > share(peak)) peak = k;
    if (at10 < 0 && s >= 0.1) at10 = k;
    if (at90 < 0 && s >= 0.9) at90 = k;
    if (std::abs(y(k) - target) > options.settlingBand * std::abs(step)) lastOutside = k;
  }
  m.overshootPercent = std::max(0.0, share(peak) - 1.0) * 100.0;
  m.peakResponsePercent = share(peak) * 100.0;
  findOscillation(y, from, options, std::abs(step), ts, m);
  m.peakTime = time(peak);
  m.riseTime = at10 >= 0 && at90 >= 0 ? static_cast<double>(at90 - at10) * ts : nan;
  if (lastOutside < 0)
    m.settlingTime = 0.0;
  else if (lastOutside == n - 1)
    m.settlingTime = nan;
  else
    m.settlingTime = time(lastOutside + 1);
  return m;
}

}  // namespace airmotor
