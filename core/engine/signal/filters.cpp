#include "signal/filters.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace airmotor {
namespace {

bool isPositiveFinite(double v) {
  return std::isfinite(v) && v > 0.0;
}

Error notPositive(const std::string& what, double value) {
  std::ostringstream msg;
  msg << what << " must be a positive finite number of seconds; got " << value << '.';
  return Error{msg.str()};
}

// Mean of x(first..last), both inclusive.
double meanOf(const Eigen::VectorXd& x, Eigen::Index first, Eigen::Index last) {
  return x.segment(first, last - first + 1).mean();
}

}  // namespace

Result<Eigen::VectorXd> backDifference(const Eigen::VectorXd& v, double ts) {
  if (!isPositiveFinite(ts)) return notPositive("The sample time ts", ts);
  const Eigen::Index n = v.size();
  Eigen::VectorXd d = Eigen::VectorXd::Zero(n);
  if (n < 2) return d;
  d.tail(n - 1) = (v.tail(n - 1) - v.head(n - 1)) / ts;
  d(0) = d(1);
  return d;
}

Result<Eigen::VectorXd> movingAverage(const Eigen::VectorXd& x, Eigen::Index window, bool centred) {
  if (window < 1) {
    std::ostringstream msg;
    msg << "The moving-average window must be at least 1 sample; got " << window << '.';
    return Error{msg.str()};
  }
  if (centred && window % 2 == 0) {
    std::ostringstream msg;
    msg << "A centred moving-average window must be an odd number of samples; got " << window
        << '.';
    return Error{msg.str()};
  }
  const Eigen::Index n = x.size();
  Eigen::VectorXd y(n);
  // Each mean is summed afresh rather than kept as a running sum, so rounding errors do not
  // accumulate along long records; windows are short, so the cost O(n window) is small.
  if (centred) {
    const Eigen::Index h = window / 2;
    for (Eigen::Index k = 0; k < n; ++k) {
      const Eigen::Index hk = std::min({h, k, n - 1 - k});
      y(k) = meanOf(x, k - hk, k + hk);
    }
  } else {
    for (Eigen::Index k = 0; k < n; ++k)
      y(k) = meanOf(x, std::max<Eigen::Index>(0, k - window + 1), k);
  }
  return y;
}

Result<Eigen::VectorXd> lowPass(const Eigen::VectorXd& x, double ts, double tau) {
  if (!isPositiveFinite(ts)) return notPositive("The sample time ts", ts);
  if (!isPositiveFinite(tau)) return notPositive("The low-pass time constant tau", tau);
  const Eigen::Index n = x.size();
  Eigen::VectorXd y(n);
  if (n == 0) return y;
  // a = 1 - exp(-ts / tau) through expm1, which keeps its digits when ts << tau.
  const double a = -std::expm1(-ts / tau);
  y(0) = x(0);
  for (Eigen::Index k = 1; k < n; ++k)
    y(k) = y(k - 1) + a * (x(k) - y(k - 1));
  return y;
}

Eigen::VectorXd detrend(const Eigen::VectorXd& x, DetrendKind kind) {
  const Eigen::Index n = x.size();
  if (n == 0) return x;
  const double mean = x.mean();
  if (kind == DetrendKind::Constant) return (x.array() - mean).matrix();
  // Least squares on [1, k] with k centred on its mean (n - 1) / 2: the two columns are then
  // orthogonal, so offset and slope decouple and the normal equations are well conditioned.
  const Eigen::ArrayXd k = Eigen::ArrayXd::LinSpaced(n, 0.0, static_cast<double>(n - 1)) -
                           0.5 * static_cast<double>(n - 1);
  const Eigen::ArrayXd centredX = x.array() - mean;
  const double kk = (k * k).sum();
  const double slope = kk > 0.0 ? (k * centredX).sum() / kk : 0.0;
  return (centredX - slope * k).matrix();
}

}  // namespace airmotor
