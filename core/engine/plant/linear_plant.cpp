#include "plant/linear_plant.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "common/numbers.h"

namespace airmotor {
namespace {

constexpr Eigen::Index kMaxOrder = 10000;

// The first coefficient of v that is not finite, as "name_i is not finite (nan)", or empty.
std::string checkFinite(const Eigen::VectorXd& v, const char* name, Eigen::Index first) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v(i))) {
      std::ostringstream msg;
      msg << "The coefficient " << name << '_' << i + first << " must be finite, not " << v(i)
          << '.';
      return msg.str();
    }
  }
  return {};
}

}  // namespace

std::string LinearCoefficients::validate() const {
  std::ostringstream msg;
  if (b.size() < 1) {
    msg << "The numerator b needs at least one coefficient (b_0).";
  } else if (b.size() > kMaxOrder) {
    msg << "The numerator b has " << b.size() << " coefficients, more than " << kMaxOrder << '.';
  } else if (a.size() > kMaxOrder) {
    msg << "The denominator a has " << a.size() << " coefficients, more than " << kMaxOrder << '.';
  } else if (nk < 1 || nk > kMaxOrder) {
    msg << "The input delay nk must be 1 to " << kMaxOrder
        << " samples (step(u(k)) returns y(k+1)), not " << nk << '.';
  } else if (std::string e = checkFinite(a, "a", 1); !e.empty()) {
    return e;
  } else if (std::string e = checkFinite(b, "b", 0); !e.empty()) {
    return e;
  } else if (!std::isfinite(offset)) {
    msg << "The offset must be finite, not " << offset << '.';
  }
  return msg.str();
}

double LinearCoefficients::steadyState(double u) const {
  const double denominator = 1.0 + a.sum();
  if (std::abs(denominator) <= 1e-12 * (1.0 + a.cwiseAbs().sum())) return 0.0;
  return (b.sum() * u + offset) / denominator;
}

Result<LinearPlant> LinearPlant::create(double ts, LinearCoefficients c, LinearPlantOptions o) {
  if (!std::isfinite(ts) || ts <= 0.0)
    return Error{"The sample time ts must be positive, not " + messageNumber(ts) + " s."};
  if (std::string e = c.validate(); !e.empty()) return Error{e};
  const bool limitsGiven = o.input.min != 0.0 || o.input.max != 0.0;
  if (limitsGiven && !(o.input.min < o.input.max))
    return Error{"The input limits must have min < max, not " + messageNumber(o.input.min) +
                 " .. " + messageNumber(o.input.max) + "."};
  if (!limitsGiven) {
    o.input.min = -kInf;
    o.input.max = kInf;
  }
  const bool rangeGiven = o.output.min != 0.0 || o.output.max != 0.0;
  if (rangeGiven && !(o.output.min < o.output.max))
    return Error{"The output range must have min < max, not " + messageNumber(o.output.min) +
                 " .. " + messageNumber(o.output.max) + "."};
  if (std::isnan(o.restInput)) o.restInput = std::clamp(0.0, o.input.min, o.input.max);
  if (!(std::isfinite(o.restInput) && o.restInput >= o.input.min && o.restInput <= o.input.max))
    return Error{"The rest input " + messageNumber(o.restInput) +
                 " must lie within the input limits " + messageNumber(o.input.min) + " .. " +
                 messageNumber(o.input.max) + "."};
  if (!rangeGiven) {
    const double denominator = 1.0 + c.a.sum();
    const bool integrates = std::abs(denominator) <= 1e-12 * (1.0 + c.a.cwiseAbs().sum());
    if (std::isfinite(o.input.min) && std::isfinite(o.input.max) && !integrates) {
      const double y0 = c.steadyState(o.input.min);
      const double y1 = c.steadyState(o.input.max);
      const double lo = std::min(y0, y1), hi = std::max(y0, y1);
      const double widen = hi > lo ? 0.5 * (hi - lo) : 0.5 * std::max(1.0, std::abs(lo));
      o.output.min = lo - widen;
      o.output.max = hi + widen;
    } else {
      o.output.min = -kInf;
      o.output.max = kInf;
    }
  }
  if (o.input.name.empty()) o.input.name = "u";
  if (o.output.name.empty()) o.output.name = "y";

  LinearPlant plant;
  plant.name_ = o.name.empty() ? "linear" : std::move(o.name);
  plant.ts_ = ts;
  plant.input_ = std::move(o.input);
  plant.output_ = std::move(o.output);
  plant.restInput_ = o.restInput;
  plant.yPast_.assign(std::size_t(c.a.size()), 0.0);
  plant.uPast_.assign(std::size_t(c.nk + c.b.size() - 1), 0.0);
  plant.c_ = std::move(c);
  plant.reset(1);
  return plant;
}

Result<LinearPlant> LinearPlant::firstOrder(double ts, double gain, double tau, int delaySamples,
                                            LinearPlantOptions options) {
  if (!std::isfinite(ts) || ts <= 0.0)
    return Error{"The sample time ts must be positive, not " + messageNumber(ts) + " s."};
  if (!std::isfinite(gain))
    return Error{"The gain must be finite, not " + messageNumber(gain) + "."};
  if (!std::isfinite(tau) || tau <= 0.0)
    return Error{"The time constant tau must be positive, not " + messageNumber(tau) + " s."};
  if (delaySamples < 0 || delaySamples >= kMaxOrder)
    return Error{"The dead time must be 0 to " + std::to_string(kMaxOrder - 1) + " samples, not " +
                 std::to_string(delaySamples) + "."};
  const double pole = std::exp(-ts / tau);
  LinearCoefficients c;
  c.a = Eigen::VectorXd::Constant(1, -pole);
  // 1 - exp(-x) without cancellation for small ts / tau.
  c.b = Eigen::VectorXd::Constant(1, -gain * std::expm1(-ts / tau));
  c.nk = 1 + delaySamples;
  if (options.name.empty()) {
    std::ostringstream name;
    name << "first order: K " << gain << ", tau " << tau << " s, dead time " << delaySamples
         << " samples";
    options.name = name.str();
  }
  return create(ts, std::move(c), std::move(options));
}

Result<LinearPlant> LinearPlant::fromArx(const ArxModel& model, double ts,
                                         LinearPlantOptions options) {
  const NarxStructure& s = model.structure();
  if (s.inputs != 1)
    return Error{"A linear plant has one input; this ARX model has " + std::to_string(s.inputs) +
                 " input channels."};
  const Eigen::VectorXd theta = model.engineeringCoefficients();
  LinearCoefficients c;
  c.a = -theta.head(s.ny);
  c.b = theta.segment(s.ny, s.nu);
  c.offset = theta(theta.size() - 1);
  c.nk = s.nk;
  if (c.nk == 0) {
    // y(k+1) = .. + b_0 u(k+1) + b_1 u(k) + ..: with the input held, u(k+1) = u(k).
    Eigen::VectorXd held = c.b.tail(std::max<Eigen::Index>(1, c.b.size() - 1));
    if (c.b.size() > 1) held(0) += c.b(0);
    c.b = held;
    c.nk = 1;
  }
  if (options.input.min == 0.0 && options.input.max == 0.0) {
    options.input.min = model.normalisation().inputs[0].xMin;
    options.input.max = model.normalisation().inputs[0].xMax;
  }
  if (options.output.min == 0.0 && options.output.max == 0.0) {
    const MinMaxScaling& y = model.normalisation().outputs[0];
    const double widen =
        y.xMax > y.xMin ? 0.5 * (y.xMax - y.xMin) : 0.5 * std::max(1.0, std::abs(y.xMin));
    options.output.min = y.xMin - widen;
    options.output.max = y.xMax + widen;
  }
  if (options.name.empty()) options.name = "linear:arx";
  return create(ts, std::move(c), std::move(options));
}

Status LinearPlant::setTs(double ts) {
  if (std::abs(ts - ts_) <= 1e-9 * ts_) return {};
  return Error{"The linear plant's coefficients hold for its sample time " + messageNumber(ts_) +
               " s only, not " + messageNumber(ts) + " s."};
}

void LinearPlant::reset(std::uint64_t /*seed*/) {
  y_ = c_.steadyState(restInput_);
  std::fill(yPast_.begin(), yPast_.end(), y_);
  std::fill(uPast_.begin(), uPast_.end(), restInput_);
}

double LinearPlant::step(double u) {
  if (std::isnan(u)) u = restInput_;
  u = std::clamp(u, input_.min, input_.max);
  if (!uPast_.empty()) {
    std::copy_backward(uPast_.begin(), uPast_.end() - 1, uPast_.end());
    uPast_[0] = u;
  }
  // y(k+1) = -sum a_i y(k+1-i) + sum b_i u(k+1-nk-i) + c; y(k+1-i) at i - 1, u(k-m) at m.
  double y = c_.offset;
  for (Eigen::Index i = 0; i < c_.b.size(); ++i)
    y += c_.b(i) * uPast_[std::size_t(c_.nk - 1 + i)];
  for (Eigen::Index i = 0; i < c_.a.size(); ++i)
    y -= c_.a(i) * yPast_[std::size_t(i)];
  if (!yPast_.empty()) {
    std::copy_backward(yPast_.begin(), yPast_.end() - 1, yPast_.end());
    yPast_[0] = y;
  }
  y_ = y;
  return y_;
}

}  // namespace airmotor
