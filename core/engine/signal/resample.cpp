#include "signal/resample.h"

#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

namespace airmotor {
namespace {

// Grid end points and range bounds within this fraction of a step count as hit, so that an end
// point that is a whole number of steps away is not lost to the rounding of t(end) - t(0) or of
// t0 + k ts (0.3 / 0.1 = 2.9999999999999996).
constexpr double kRelativeTolerance = 1e-9;

Error badSampleTime(double ts) {
  std::ostringstream msg;
  msg << "The new sample time ts must be a positive finite number of seconds; got " << ts << '.';
  return Error{msg.str()};
}

std::vector<Channel> withValues(const std::vector<Channel>& channels, const Eigen::MatrixXd& m,
                                Eigen::Index firstColumn) {
  std::vector<Channel> out;
  out.reserve(channels.size());
  for (std::size_t i = 0; i < channels.size(); ++i)
    out.push_back(
        {channels[i].name, channels[i].unit, m.col(firstColumn + static_cast<Eigen::Index>(i))});
  return out;
}

// Checks the arguments of interpolateOnGrid and holdOnGrid; an empty message when they are valid.
std::string gridArgumentsError(const Eigen::VectorXd& t, const Eigen::MatrixXd& values, double ts) {
  if (!std::isfinite(ts) || ts <= 0.0) return badSampleTime(ts).message;
  const Eigen::Index n = t.size();
  std::ostringstream msg;
  if (n < 2) {
    msg << "Putting values on a grid needs at least two samples in the time vector t; got " << n
        << '.';
    return msg.str();
  }
  if (values.rows() != n) {
    msg << "The values have " << values.rows() << " rows, but the time vector t has " << n
        << " samples.";
    return msg.str();
  }
  for (Eigen::Index k = 0; k < n; ++k) {
    if (!std::isfinite(t(k))) {
      msg << "The time vector t is not finite at sample " << k << " (" << t(k) << ").";
      return msg.str();
    }
    if (k > 0 && !(t(k) > t(k - 1))) {
      msg.precision(17);
      msg << "The time vector t must be strictly increasing, but t(" << k << ") = " << t(k)
          << " s follows t(" << k - 1 << ") = " << t(k - 1) << " s.";
      return msg.str();
    }
  }
  return {};
}

enum class GridRule { Linear, Hold };

Result<Eigen::MatrixXd> onGrid(const Eigen::VectorXd& t, const Eigen::MatrixXd& values, double ts,
                               GridRule rule) {
  if (std::string e = gridArgumentsError(t, values, ts); !e.empty()) return Error{e};
  const Eigen::Index n = t.size();
  const double steps = (t(n - 1) - t(0)) / ts;
  const auto count = static_cast<Eigen::Index>(std::floor(steps * (1.0 + kRelativeTolerance))) + 1;
  Eigen::MatrixXd out(count, values.cols());
  Eigen::Index j = 0;  // segment [t(j), t(j+1)) holding the current grid time
  for (Eigen::Index k = 0; k < count; ++k) {
    const double tk = t(0) + static_cast<double>(k) * ts;
    if (tk >= t(n - 1)) {
      // Only the last grid point can land here, at most a rounding error past the end.
      out.row(k) = values.row(n - 1);
      continue;
    }
    while (t(j + 1) <= tk)
      ++j;
    if (rule == GridRule::Hold) {
      out.row(k) = values.row(j);
    } else {
      const double w = (tk - t(j)) / (t(j + 1) - t(j));
      out.row(k) = values.row(j) + w * (values.row(j + 1) - values.row(j));
    }
  }
  return out;
}

}  // namespace

Result<Eigen::MatrixXd> interpolateOnGrid(const Eigen::VectorXd& t, const Eigen::MatrixXd& values,
                                          double ts) {
  return onGrid(t, values, ts, GridRule::Linear);
}

Result<Eigen::MatrixXd> holdOnGrid(const Eigen::VectorXd& t, const Eigen::MatrixXd& values,
                                   double ts) {
  return onGrid(t, values, ts, GridRule::Hold);
}

Result<TimeSeries> resample(const TimeSeries& series, double ts) {
  if (!std::isfinite(ts) || ts <= 0.0) return badSampleTime(ts);
  if (series.size() < 2) {
    std::ostringstream msg;
    msg << "Resampling needs a series of at least two samples; it has " << series.size() << '.';
    return Error{msg.str()};
  }
  const auto nu = static_cast<Eigen::Index>(series.inputs().size());
  Eigen::MatrixXd values(series.size(), nu + static_cast<Eigen::Index>(series.outputs().size()));
  values << series.inputMatrix(), series.outputMatrix();
  Result<Eigen::MatrixXd> grid = interpolateOnGrid(series.timeVector(), values, ts);
  if (!grid) return grid.error();
  // Metadata goes onto an empty series first (cheap copies), then withChannels keeps it.
  Result<TimeSeries> frame = TimeSeries::create(ts, {}, {}, series.t0());
  if (!frame) return frame;
  TimeSeries result = std::move(frame).value();
  for (const auto& [key, value] : series.metadata())
    result = result.withMetadata(key, value);
  return result.withChannels(withValues(series.inputs(), *grid, 0),
                             withValues(series.outputs(), *grid, nu));
}

Result<TimeSeries> selectTimeRange(const TimeSeries& series, double tBegin, double tEnd) {
  if (std::isnan(tBegin) || std::isnan(tEnd)) {
    return Error{"The time range bounds tBegin and tEnd must be numbers, not NaN."};
  }
  if (tBegin > tEnd) {
    std::ostringstream msg;
    msg << "The time range start tBegin (" << tBegin << " s) is after its end tEnd (" << tEnd
        << " s).";
    return Error{msg.str()};
  }
  // Sample times are t0 + k ts, which rounding can put a hair outside a bound typed as the
  // same decimal number; a billionth of a sample time still counts as inside.
  const double slack = kRelativeTolerance * series.ts();
  Eigen::Index first = 0;
  while (first < series.size() && series.time(first) < tBegin - slack)
    ++first;
  Eigen::Index last = first;  // one past the last selected sample
  while (last < series.size() && series.time(last) <= tEnd + slack)
    ++last;
  if (last == first) {
    std::ostringstream msg;
    msg << "No sample lies in the time range [" << tBegin << ", " << tEnd << "] s; ";
    if (series.empty()) {
      msg << "the series is empty.";
    } else {
      msg << "the series covers [" << series.time(0) << ", " << series.time(series.size() - 1)
          << "] s.";
    }
    return Error{msg.str()};
  }
  return series.slice(first, last - first);
}

}  // namespace airmotor
