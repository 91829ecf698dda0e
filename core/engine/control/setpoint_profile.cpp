#include "control/setpoint_profile.h"

#include <algorithm>
#include <cmath>

#include "common/numbers.h"

namespace airmotor {

double SetpointProfile::at(double t) const {
  if (times.empty()) return 0.0;
  if (t <= times.front()) return values.front();
  const auto next = std::upper_bound(times.begin(), times.end(), t);
  if (next == times.end()) return values.back();
  const auto i = static_cast<std::size_t>(next - times.begin()) - 1;
  if (!linear) return values[i];
  const double w = (t - times[i]) / (times[i + 1] - times[i]);
  return values[i] + w * (values[i + 1] - values[i]);
}

std::string SetpointProfile::validate() const {
  if (times.empty() || times.size() != values.size())
    return "a profile needs at least one point, each with a time and a value";
  if (times.front() != 0.0) return "the first point's time must be 0 s";
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (!std::isfinite(values[i]) || !std::isfinite(times[i]))
      return "point " + std::to_string(i + 1) + " is not finite";
    if (i > 0 && !(times[i] > times[i - 1]))
      return "point " + std::to_string(i + 1) + "'s time " + messageNumber(times[i]) +
             " s must be after the previous one's (" + messageNumber(times[i - 1]) + " s)";
  }
  return {};
}

Result<SetpointProfile> parseSetpointProfile(const std::string& text) {
  const auto bad = [&](const std::string& why) {
    return Error{"--profile '" + text + "': " + why};
  };
  SetpointProfile p;
  double value = 0.0;
  if (parseFiniteNumber(text, value)) {
    p.times = {0.0};
    p.values = {value};
    return p;
  }
  const std::size_t colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  const std::string body = colon == std::string::npos ? std::string() : text.substr(colon + 1);
  if (kind == "steps" || kind == "ramp") {
    p.linear = kind == "ramp";
    for (const std::string& point : splitText(body, ',')) {
      const std::size_t eq = point.find('=');
      double t = 0.0;
      if (eq == std::string::npos || !parseFiniteNumber(point.substr(0, eq), t) ||
          !parseFiniteNumber(point.substr(eq + 1), value))
        return bad("expected " + kind + ":T0=R0,T1=R1,... (time in s = setpoint), got '" + point +
                   "'");
      p.times.push_back(t);
      p.values.push_back(value);
    }
  } else if (kind == "staircase") {
    const std::size_t slash = body.rfind('/');
    double dwell = 0.0;
    if (slash == std::string::npos || !parseFiniteNumber(body.substr(slash + 1), dwell) ||
        !(dwell > 0.0))
      return bad("expected staircase:R0,R1,.../DWELL with a dwell > 0 s");
    for (const std::string& level : splitText(body.substr(0, slash), ',')) {
      if (!parseFiniteNumber(level, value)) return bad("'" + level + "' is not a setpoint");
      p.times.push_back(dwell * static_cast<double>(p.times.size()));
      p.values.push_back(value);
    }
    p.end = dwell * static_cast<double>(p.times.size());
  } else {
    return bad(
        "expected a setpoint R, steps:T0=R0,T1=R1,..., ramp:T0=R0,T1=R1,... or "
        "staircase:R0,R1,.../DWELL");
  }
  if (std::string e = p.validate(); !e.empty()) return bad(e);
  return p;
}

std::vector<ProfileStep> profileSteps(const Eigen::VectorXd& r, const Eigen::VectorXd& y,
                                      const Eigen::VectorXd& u, const Eigen::VectorXd& uUnsat,
                                      double ts, const StepMetricsOptions& options) {
  std::vector<ProfileStep> steps;
  const Eigen::Index n = std::min(r.size(), y.size());
  if (n == 0) return steps;
  const double span = std::max(r.head(n).maxCoeff() - r.head(n).minCoeff(), 1.0);
  const auto changed = [&](Eigen::Index k) { return std::abs(r(k) - r(k - 1)) > 1e-9 * span; };
  std::vector<Eigen::Index> starts{0};
  for (Eigen::Index k = 1; k < n; ++k)
    if (changed(k) && (k == 1 || !changed(k - 1))) starts.push_back(k);
  starts.push_back(n);
  for (std::size_t i = 0; i + 1 < starts.size(); ++i) {
    ProfileStep s;
    s.from = starts[i];
    s.to = starts[i + 1];
    if (s.to - s.from < 1) continue;
    s.t = static_cast<double>(s.from) * ts;
    s.fromValue = s.from > 0 ? r(s.from - 1) : y(0);
    s.toValue = r(s.to - 1);
    const Eigen::Index m = s.to - s.from;
    const auto part = [&](const Eigen::VectorXd& v) {
      return v.size() >= s.to ? Eigen::VectorXd(v.segment(s.from, m)) : Eigen::VectorXd();
    };
    s.metrics = stepMetrics(part(r), part(y), part(u), part(uUnsat), ts, 0, options);
    steps.push_back(std::move(s));
  }
  return steps;
}

}  // namespace airmotor
