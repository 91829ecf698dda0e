#include "io/step_metrics_json.h"

#include <cmath>
#include <limits>
#include <utility>

namespace airmotor {
namespace {

// Every metric with its key, so that writing and reading cannot drift apart.
constexpr std::pair<const char*, double StepMetrics::*> kMetrics[] = {
    {"overshoot_percent", &StepMetrics::overshootPercent},
    {"rise_time", &StepMetrics::riseTime},
    {"settling_time", &StepMetrics::settlingTime},
    {"peak_time", &StepMetrics::peakTime},
    {"steady_state_error", &StepMetrics::steadyStateError},
    {"iae", &StepMetrics::iae},
    {"ise", &StepMetrics::ise},
    {"itae", &StepMetrics::itae},
    {"max_abs_u", &StepMetrics::maxAbsU},
    {"time_saturated", &StepMetrics::timeSaturated},
    {"total_variation", &StepMetrics::totalVariation},
    {"peak_response_percent", &StepMetrics::peakResponsePercent},
    {"oscillation_amplitude", &StepMetrics::oscillationAmplitude},
    {"oscillation_period", &StepMetrics::oscillationPeriod},
};

}  // namespace

QJsonObject stepMetricsToJson(const StepMetrics& metrics) {
  QJsonObject o;
  for (const auto& [key, member] : kMetrics) {
    const double v = metrics.*member;
    o.insert(QLatin1String(key), std::isfinite(v) ? QJsonValue(v) : QJsonValue());
  }
  return o;
}

StepMetrics stepMetricsFromJson(const QJsonObject& json) {
  StepMetrics m;
  for (const auto& [key, member] : kMetrics) {
    const QJsonValue v = json.value(QLatin1String(key));
    m.*member = v.isDouble() ? v.toDouble() : std::numeric_limits<double>::quiet_NaN();
  }
  return m;
}

}  // namespace airmotor
