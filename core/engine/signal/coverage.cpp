#include "signal/coverage.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace airmotor {

long long ChannelCoverage::total() const {
  return std::accumulate(counts.begin(), counts.end(), 0LL);
}

int ChannelCoverage::bin(double value) const {
  if (!std::isfinite(value) || value < min || value > max || counts.empty()) return -1;
  if (!(max > min)) return 0;
  const auto n = static_cast<int>(counts.size());
  return std::clamp(static_cast<int>((value - min) / (max - min) * n), 0, n - 1);
}

namespace {

ChannelCoverage channelCoverage(const Eigen::VectorXd& v, int bins) {
  ChannelCoverage c;
  c.min = v.size() ? v.minCoeff() : 0.0;
  c.max = v.size() ? v.maxCoeff() : 0.0;
  c.counts.assign(std::size_t(c.max > c.min ? bins : 1), 0);
  for (Eigen::Index k = 0; k < v.size(); ++k)
    if (const int b = c.bin(v[k]); b >= 0) ++c.counts[std::size_t(b)];
  return c;
}

}  // namespace

TrainingCoverage TrainingCoverage::of(const TimeSeries& record) {
  TrainingCoverage t;
  const Eigen::MatrixXd U = record.inputMatrix();
  for (Eigen::Index j = 0; j < U.cols(); ++j)
    t.inputs.push_back(channelCoverage(U.col(j), kBins));
  if (!record.outputs().empty()) t.output = channelCoverage(record.y(), kBins);
  return t;
}

bool TrainingCoverage::covers(const ChannelCoverage& channel, double value) const {
  const int b = channel.bin(value);
  if (b < 0) return false;
  const double least = std::max(1.0, kMinShare * static_cast<double>(channel.total()));
  return static_cast<double>(channel.counts[std::size_t(b)]) >= least;
}

bool TrainingCoverage::covers(const double* u, double y) const {
  for (std::size_t j = 0; j < inputs.size(); ++j)
    if (!covers(inputs[j], u[j])) return false;
  return covers(output, y);
}

double TrainingCoverage::outsideShare(const Eigen::MatrixXd& U, const Eigen::VectorXd& y) const {
  if (empty() || y.size() == 0 || U.cols() != Eigen::Index(inputs.size()))
    return std::numeric_limits<double>::quiet_NaN();
  Eigen::Index outside = 0;
  std::vector<double> row(inputs.size());
  for (Eigen::Index k = 0; k < y.size(); ++k) {
    for (std::size_t j = 0; j < row.size(); ++j)
      row[j] = U(k, Eigen::Index(j));
    if (!covers(row.data(), y[k])) ++outside;
  }
  return static_cast<double>(outside) / static_cast<double>(y.size());
}

std::string TrainingCoverage::validate() const {
  const auto check = [](const ChannelCoverage& c, const std::string& name) -> std::string {
    if (!std::isfinite(c.min) || !std::isfinite(c.max) || c.min > c.max)
      return name + ": min and max must be finite, min <= max";
    if (c.counts.empty() || c.counts.size() > 10000)
      return name + ": counts must have 1 to 10000 bins";
    for (long long n : c.counts)
      if (n < 0) return name + ": counts must be >= 0";
    return {};
  };
  for (std::size_t j = 0; j < inputs.size(); ++j)
    if (std::string e = check(inputs[j], "inputs[" + std::to_string(j) + "]"); !e.empty()) return e;
  if (!inputs.empty())
    if (std::string e = check(output, "output"); !e.empty()) return e;
  return {};
}

}  // namespace airmotor
