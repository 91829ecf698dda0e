#include "validate/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace airmotor {
namespace {

Error notFinite(const char* what, Eigen::Index k, double value) {
  std::ostringstream msg;
  msg << what << " has a non-finite value (" << value << ") at sample " << k << '.';
  return Error{msg.str()};
}

// MSE, RMSE and the measures normalised by the spread of y, sum (y_k - mean(y))^2, from m.n and
// m.sse.
void setNormalisedMeasures(ErrorMetrics& m, double spread) {
  const double sumSquares = m.sse;
  m.mse = sumSquares / static_cast<double>(m.n);
  m.rmse = std::sqrt(m.mse);
  const auto count = static_cast<double>(m.n);
  if (spread > 0.0) {
    m.ndei = m.rmse / std::sqrt(spread / count);
    m.fitPercent = 100.0 * (1.0 - std::sqrt(sumSquares / spread));
    m.r2 = 1.0 - sumSquares / spread;
  } else if (sumSquares == 0.0) {
    // A constant output predicted exactly: the ratios are 0/0; report the perfect score.
    m.ndei = 0.0;
    m.fitPercent = 100.0;
    m.r2 = 1.0;
  } else {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    m.ndei = kInf;
    m.fitPercent = -kInf;
    m.r2 = -kInf;
  }
}

}  // namespace

Result<ErrorMetrics> errorMetrics(const Eigen::VectorXd& y, const Eigen::VectorXd& yhat, double ts,
                                  SampleRange range) {
  if (!(std::isfinite(ts) && ts > 0.0)) {
    std::ostringstream msg;
    msg << "The sample time ts must be a positive finite number of seconds; got " << ts << '.';
    return Error{msg.str()};
  }
  if (y.size() != yhat.size()) {
    std::ostringstream msg;
    msg << "The measured output y and the prediction yhat differ in length: " << y.size() << " and "
        << yhat.size() << " samples.";
    return Error{msg.str()};
  }
  if (range.first < 0) {
    std::ostringstream msg;
    msg << "The range start range.first must be at least 0; got " << range.first << '.';
    return Error{msg.str()};
  }
  if (range.last < -1 || range.last > y.size()) {
    std::ostringstream msg;
    msg << "The range end range.last must be -1 (to the end) or at most the " << y.size()
        << " samples of y; got " << range.last << '.';
    return Error{msg.str()};
  }
  const Eigen::Index first = range.first;
  const Eigen::Index last = range.last == -1 ? y.size() : range.last;
  if (first >= last) {
    std::ostringstream msg;
    msg << "The sample range [" << first << ", " << last << ") of the " << y.size()
        << " samples of y is empty: range.first must be below range.last.";
    return Error{msg.str()};
  }

  // One pass for the error sums, a second (after the mean) for the spread of y: the two-pass
  // form keeps its digits when y sits on a large offset (speeds of thousands of rev/min).
  double sumAbs = 0.0, sumTimeAbs = 0.0, sumSquares = 0.0, maxAbs = 0.0, sumY = 0.0;
  for (Eigen::Index k = first; k < last; ++k) {
    if (!std::isfinite(y(k))) return notFinite("The measured output y", k, y(k));
    if (!std::isfinite(yhat(k))) return notFinite("The prediction yhat", k, yhat(k));
    const double e = y(k) - yhat(k);
    const double a = std::abs(e);
    sumAbs += a;
    sumTimeAbs += static_cast<double>(k - first) * a;
    sumSquares += e * e;
    maxAbs = std::max(maxAbs, a);
    sumY += y(k);
  }
  const Eigen::Index n = last - first;
  const auto count = static_cast<double>(n);
  const double meanY = sumY / count;
  const double spread = (y.segment(first, n).array() - meanY).square().sum();

  ErrorMetrics m;
  m.n = n;
  m.itae = sumTimeAbs * ts * ts;
  m.iae = sumAbs * ts;
  m.ise = sumSquares * ts;
  m.sse = sumSquares;
  m.maxAbsError = maxAbs;
  setNormalisedMeasures(m, spread);
  return m;
}

Result<ErrorMetrics> pooledErrorMetrics(const std::vector<MetricsPart>& parts) {
  if (parts.empty()) return Error{"There is no record to compute metrics over."};
  std::vector<ErrorMetrics> each;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const MetricsPart& p = parts[i];
    Result<ErrorMetrics> m = errorMetrics(*p.y, *p.yhat, p.ts, p.range);
    if (!m) {
      if (parts.size() == 1) return m;
      return Error{"Record " + std::to_string(i + 1) + ": " + m.message()};
    }
    each.push_back(*m);
  }
  if (parts.size() == 1) return each.front();
  ErrorMetrics m;
  double sumY = 0.0;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const ErrorMetrics& e = each[i];
    m.n += e.n;
    m.itae += e.itae;
    m.iae += e.iae;
    m.ise += e.ise;
    m.sse += e.sse;
    m.maxAbsError = std::max(m.maxAbsError, e.maxAbsError);
    const SampleRange& r = parts[i].range;
    const Eigen::Index last = r.last == -1 ? parts[i].y->size() : r.last;
    sumY += parts[i].y->segment(r.first, last - r.first).sum();
  }
  const double meanY = sumY / static_cast<double>(m.n);
  double spread = 0.0;
  for (const MetricsPart& p : parts) {
    const Eigen::Index last = p.range.last == -1 ? p.y->size() : p.range.last;
    spread += (p.y->segment(p.range.first, last - p.range.first).array() - meanY).square().sum();
  }
  setNormalisedMeasures(m, spread);
  return m;
}

}  // namespace airmotor
