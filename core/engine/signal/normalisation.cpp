#include "signal/normalisation.h"

#include <cassert>
#include <cmath>
#include <sstream>
#include <utility>

namespace airmotor {
namespace {

// mapminmax (+mapminmax/create.m) replaces the gain by 1 and the offset by yMin when the range
// is zero or not finite or the gain would exceed 1e14: such a row passes through unchanged.
constexpr double kMaxGain = 1e14;

bool isConstant(const MinMaxScaling& s) {
  const double range = s.xMax - s.xMin;
  if (!std::isfinite(range) || range == 0.0) return true;
  return std::abs((s.yMax - s.yMin) / range) > kMaxGain;
}

// lo + (hi - lo) * t, written so that t = 0 gives lo and t = 1 gives hi exactly (1 - t is exact
// for t in [0.5, 2]); this is what makes xMin <-> yMin and xMax <-> yMax exact.
double lerp(double lo, double hi, double t) {
  return t <= 0.5 ? lo + (hi - lo) * t : hi - (hi - lo) * (1.0 - t);
}

Result<std::vector<Channel>> mapChannels(const std::vector<Channel>& channels,
                                         const std::vector<MinMaxScaling>& scalings, bool inverse,
                                         const char* kind) {
  if (channels.size() != scalings.size()) {
    std::ostringstream msg;
    msg << "The series has " << channels.size() << ' ' << kind
        << " channels, but the normalisation was fitted on " << scalings.size() << '.';
    return Error{msg.str()};
  }
  std::vector<Channel> mapped;
  mapped.reserve(channels.size());
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const Channel& c = channels[i];
    mapped.push_back(
        {c.name, c.unit, inverse ? scalings[i].invert(c.values) : scalings[i].apply(c.values)});
  }
  return mapped;
}

Result<TimeSeries> mapSeries(const Normalisation& n, const TimeSeries& series, bool inverse) {
  Result<std::vector<Channel>> inputs = mapChannels(series.inputs(), n.inputs, inverse, "input");
  if (!inputs) return inputs.error();
  Result<std::vector<Channel>> outputs =
      mapChannels(series.outputs(), n.outputs, inverse, "output");
  if (!outputs) return outputs.error();
  // withChannels keeps ts, t0 and metadata, and rejects values that overflowed.
  return series.withChannels(std::move(inputs).value(), std::move(outputs).value());
}

std::vector<MinMaxScaling> fitChannels(const std::vector<Channel>& channels, double yMin,
                                       double yMax) {
  std::vector<MinMaxScaling> scalings;
  scalings.reserve(channels.size());
  for (const Channel& c : channels)
    scalings.push_back(MinMaxScaling::fit(c.values, yMin, yMax));
  return scalings;
}

}  // namespace

MinMaxScaling MinMaxScaling::fit(const Eigen::VectorXd& x, double yMin, double yMax) {
  assert(x.size() > 0 && "MinMaxScaling::fit needs at least one value");
  assert(yMin < yMax && "MinMaxScaling::fit needs yMin < yMax");
  return {x.minCoeff(), x.maxCoeff(), yMin, yMax};
}

double MinMaxScaling::gain() const {
  return isConstant(*this) ? 1.0 : (yMax - yMin) / (xMax - xMin);
}

double MinMaxScaling::apply(double x) const {
  if (isConstant(*this)) return x;
  return lerp(yMin, yMax, (x - xMin) / (xMax - xMin));
}

double MinMaxScaling::invert(double y) const {
  if (isConstant(*this)) return y;
  return lerp(xMin, xMax, (y - yMin) / (yMax - yMin));
}

Eigen::VectorXd MinMaxScaling::apply(const Eigen::VectorXd& x) const {
  return x.unaryExpr([this](double v) { return apply(v); });
}

Eigen::VectorXd MinMaxScaling::invert(const Eigen::VectorXd& y) const {
  return y.unaryExpr([this](double v) { return invert(v); });
}

Normalisation Normalisation::fit(const TimeSeries& series, double yMin, double yMax) {
  assert(!series.empty() && "Normalisation::fit needs a series with samples");
  return {fitChannels(series.inputs(), yMin, yMax), fitChannels(series.outputs(), yMin, yMax)};
}

Result<TimeSeries> Normalisation::apply(const TimeSeries& series) const {
  return mapSeries(*this, series, false);
}

Result<TimeSeries> Normalisation::invert(const TimeSeries& series) const {
  return mapSeries(*this, series, true);
}

}  // namespace airmotor
