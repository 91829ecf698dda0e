#include "io/time_steps.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace airmotor::io_detail {

TimeSteps timeSteps(const Eigen::VectorXd& t) {
  const Eigen::Index n = t.size();
  auto step = [&t](Eigen::Index k) { return t[k + 1] - t[k]; };  // step k ends at row k + 1
  std::vector<double> sorted(static_cast<std::size_t>(n - 1));
  for (Eigen::Index k = 0; k + 1 < n; ++k)
    sorted[static_cast<std::size_t>(k)] = step(k);
  const auto mid = sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2);
  std::nth_element(sorted.begin(), mid, sorted.end());
  TimeSteps s;
  s.median = *mid;
  if (sorted.size() % 2 == 0) s.median = 0.5 * (s.median + *std::max_element(sorted.begin(), mid));
  s.min = s.max = step(0);
  for (Eigen::Index k = 1; k + 1 < n; ++k) {
    const double d = step(k);
    if (std::abs(d - s.median) > std::abs(step(s.worst) - s.median)) s.worst = k;
    s.min = std::min(s.min, d);
    s.max = std::max(s.max, d);
  }
  s.worstDeviation = std::abs(step(s.worst) - s.median) / s.median;
  s.mean = (t[n - 1] - t[0]) / static_cast<double>(n - 1);
  return s;
}

bool toSeconds(const std::string& unit, Eigen::VectorXd& t) {
  if (unit.empty() || unit == "s") return true;
  if (unit == "ms")
    t /= 1e3;
  else if (unit == "us" || unit == "\xC2\xB5s")
    t /= 1e6;
  else if (unit == "ns")
    t /= 1e9;
  else if (unit == "min")
    t *= 60.0;
  else if (unit == "h")
    t *= 3600.0;
  else
    return false;
  return true;
}

Eigen::Index firstNotAfter(const Eigen::VectorXd& t) {
  for (Eigen::Index k = 1; k < t.size(); ++k)
    if (!(t[k] > t[k - 1])) return k;
  return 0;
}

StepJudgement judgeSteps(const Eigen::VectorXd& t, double declared, std::optional<double> t0,
                         double tolerance, bool resample) {
  StepJudgement j;
  j.timing.t0 = t[0];
  if (t.size() < 2) {
    if (declared <= 0.0)
      j.problem = StepJudgement::NoSampleTime;
    else
      j.timing.ts = declared;
    return j;
  }
  j.steps = timeSteps(t);
  // On a regular grid the mean step equals the median step, but the mean is not biased by the
  // rounding of printed times (it only sees the first and last), so it is the sample time.
  const double mean = j.steps.mean;
  const bool irregular = j.steps.worstDeviation > tolerance;
  const bool disagrees = declared > 0.0 && std::abs(declared - mean) > tolerance * mean;
  if (resample && (irregular || disagrees)) {
    j.timing.ts = declared > 0.0 ? declared : j.steps.median;
    j.timing.resample = true;
    return j;
  }
  if (irregular) {
    j.problem = StepJudgement::Irregular;
    return j;
  }
  if (disagrees) {
    j.problem = StepJudgement::Disagrees;
    return j;
  }
  j.timing.ts = declared > 0.0 ? declared : mean;
  if (t0) {
    if (std::abs(*t0 - j.timing.t0) > tolerance * j.timing.ts) {
      j.problem = StepJudgement::FirstTimeDiffers;
      return j;
    }
    j.timing.t0 = *t0;
  }
  return j;
}

}  // namespace airmotor::io_detail
