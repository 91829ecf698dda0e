#include "control/gain_schedule.h"

#include <algorithm>
#include <cmath>

#include "common/numbers.h"
#include "plant/air_motor.h"

namespace airmotor {

const char* scheduleVariableName(ScheduleVariable v) {
  return v == ScheduleVariable::Measurement ? "measurement" : "setpoint";
}

const char* scheduleBlendName(ScheduleBlend b) {
  return b == ScheduleBlend::Interpolated ? "interpolated" : "switched";
}

std::string GainSchedule::validate() const {
  if (points.empty()) return "a schedule needs at least one point";
  if (!(hysteresis >= 0.0) || !std::isfinite(hysteresis))
    return "hysteresis must be finite and >= 0 (output units)";
  for (std::size_t i = 0; i < points.size(); ++i) {
    const ScheduledPoint& p = points[i];
    const std::string field = "points[" + std::to_string(i) + "].";
    if (!std::isfinite(p.at)) return field + "at must be finite";
    if (i > 0 && !(p.at > points[i - 1].at))
      return field + "at must be above points[" + std::to_string(i - 1) + "].at (" +
             messageNumber(points[i - 1].at) + "): points go in increasing order";
    if (!std::isfinite(p.kp)) return field + "kp must be finite";
    if (!std::isfinite(p.ki)) return field + "ki must be finite";
    if (p.kp * p.ki < 0.0) return field + "ki must have kp's sign";
    if ((p.kp != 0.0 && points[0].kp != 0.0 && (p.kp > 0.0) != (points[0].kp > 0.0)))
      return field + "kp must have points[0].kp's sign: one plant has one direction of action";
    if (std::isinf(p.uMin) || std::isinf(p.uMax))
      return field + "u_min and u_max must be finite (leave them out for the loop's range)";
    if (!std::isnan(p.uMin) && !std::isnan(p.uMax) && !(p.uMin <= p.uMax))
      return field + "u_min must not exceed u_max";
    if (!std::isnan(p.upTo) && i + 1 < points.size() &&
        !(p.upTo > p.at && p.upTo < points[i + 1].at))
      return field + "up_to must lie between its at (" + messageNumber(p.at) + ") and the next (" +
             messageNumber(points[i + 1].at) + ")";
  }
  return {};
}

double GainSchedule::boundary(std::size_t i) const {
  if (i + 1 >= points.size()) return std::numeric_limits<double>::infinity();
  const ScheduledPoint& p = points[i];
  return std::isnan(p.upTo) ? 0.5 * (p.at + points[i + 1].at) : p.upTo;
}

GainScheduler::GainScheduler(GainSchedule schedule, const InputRange& whole)
    : schedule_(std::move(schedule)), whole_(whole) {}

InputRange GainScheduler::rangeOf(const ScheduledPoint& p) const {
  InputRange r{std::isnan(p.uMin) ? whole_.min : std::max(p.uMin, whole_.min),
               std::isnan(p.uMax) ? whole_.max : std::min(p.uMax, whole_.max)};
  if (r.min > r.max) r.min = r.max = std::clamp(r.min, whole_.min, whole_.max);
  return r;
}

ScheduledGains GainScheduler::at(double v) {
  ScheduledGains g = pick(v);
  last_ = g.region;
  return g;
}

ScheduledGains GainScheduler::pick(double v) {
  const std::vector<ScheduledPoint>& points = schedule_.points;
  const auto n = static_cast<int>(points.size());
  ScheduledGains g;
  if (schedule_.blend == ScheduleBlend::Switched || n == 1 || !std::isfinite(v)) {
    // The band holding v; with hysteresis, the region in force is kept until v is that far
    // beyond its edges.
    int band = 0;
    while (band + 1 < n && v >= schedule_.boundary(static_cast<std::size_t>(band)))
      ++band;
    if (region_ >= 0 && band != region_ && std::isfinite(v)) {
      const double h = schedule_.hysteresis;
      const double low = region_ > 0 ? schedule_.boundary(static_cast<std::size_t>(region_ - 1))
                                     : -std::numeric_limits<double>::infinity();
      const double high = schedule_.boundary(static_cast<std::size_t>(region_));
      if (v >= low - h && v < high + h) band = region_;
    }
    if (!std::isfinite(v) && region_ >= 0) band = region_;
    region_ = band;
    const ScheduledPoint& p = points[static_cast<std::size_t>(band)];
    g.kp = p.kp;
    g.ki = p.ki;
    g.limits = rangeOf(p);
    g.region = band;
    return g;
  }
  // Interpolated: linear between the neighbours, held beyond the ends.
  if (v <= points.front().at || v >= points.back().at) {
    const ScheduledPoint& p = v <= points.front().at ? points.front() : points.back();
    g.kp = p.kp;
    g.ki = p.ki;
    g.limits = rangeOf(p);
    g.region = v <= points.front().at ? 0 : n - 1;
    return g;
  }
  int i = 0;
  while (i + 2 < n && v >= points[static_cast<std::size_t>(i + 1)].at)
    ++i;
  const ScheduledPoint& a = points[static_cast<std::size_t>(i)];
  const ScheduledPoint& b = points[static_cast<std::size_t>(i + 1)];
  const double w = (v - a.at) / (b.at - a.at);
  const InputRange ra = rangeOf(a), rb = rangeOf(b);
  g.kp = a.kp + w * (b.kp - a.kp);
  g.ki = a.ki + w * (b.ki - a.ki);
  g.limits = {ra.min + w * (rb.min - ra.min), ra.max + w * (rb.max - ra.max)};
  g.region = w < 0.5 ? i : i + 1;
  return g;
}

Result<std::vector<ScheduledPoint>> simulatorRegions(const std::vector<std::string>& names) {
  std::vector<ScheduledPoint> points;
  for (const std::string& name : names) {
    const std::optional<SimPreset> preset = simPreset(name);
    if (!preset)
      return Error{"'" + name + "' is not one of the simulator's regions (low, medium, high)"};
    ScheduledPoint p;
    p.name = name;
    p.at = 0.5 * (preset->speedFrom + preset->speedTo);
    p.upTo = preset->speedTo;
    points.push_back(p);
  }
  for (std::size_t i = 0; i + 1 < points.size(); ++i)
    if (!(points[i].upTo > points[i].at && points[i].upTo < points[i + 1].at))
      points[i].upTo = std::numeric_limits<double>::quiet_NaN();
  return points;
}

TuningRequest regionTuningRequest(const TuningRequest& base,
                                  const std::vector<ScheduledPoint>& points, std::size_t i) {
  TuningRequest r = base;
  r.setpoint = points[i].at;
  r.from = i > 0 ? points[i - 1].at : std::numeric_limits<double>::quiet_NaN();
  return r;
}

int applySchedule(GainScheduler& scheduler, double variable, PiController& controller) {
  const ScheduledGains g = scheduler.at(variable);
  const PiOptions& now = controller.options();
  if (g.kp != now.kp || g.ki != now.ki) controller.setGains(g.kp, g.ki);
  if (g.limits.min != now.uMin || g.limits.max != now.uMax)
    controller.setLimits(g.limits.min, g.limits.max);
  return g.region;
}

}  // namespace airmotor
