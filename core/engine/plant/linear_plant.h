#pragma once
// A discrete linear SISO plant given by its difference equation: for teaching (a first-order lag
// with dead time to tune a PI controller on) and for cross-checks against closed forms and
// identified ARX models.

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "common/result.h"
#include "model/arx.h"
#include "plant/plant.h"

namespace airmotor {

/// The difference equation A(q) y(k) = B(q) u(k - nk) + c, written out:
///   y(k) = -a_1 y(k-1) - .. - a_na y(k-na) + b_0 u(k-nk) + .. + b_(nb-1) u(k-nk-nb+1) + c.
/// nk >= 1 keeps it causal for a plant: step(u(k)) returns y(k+1), which with nk = 1 is
/// -a_1 y(k) - .. + b_0 u(k) + .. + c.
struct LinearCoefficients {
  Eigen::VectorXd a;    ///< a_1 .. a_na (na >= 0; none: a finite impulse response)
  Eigen::VectorXd b;    ///< b_0 .. b_(nb-1) (nb >= 1)
  int nk = 1;           ///< input delay in samples, >= 1
  double offset = 0.0;  ///< the constant c, output units

  /// Empty when valid: every coefficient finite, 1 <= nb, na and nb at most 10,000,
  /// 1 <= nk <= 10,000. Otherwise a sentence naming the field ("a_2", "b", "nk", "offset").
  std::string validate() const;
  /// The steady output for the constant input u: (sum b * u + c) / (1 + sum a), or 0 when
  /// 1 + sum a is zero (to 1e-12 of 1 + sum |a|: an integrator, which has no steady state).
  double steadyState(double u) const;
};

struct LinearPlantOptions {
  /// Name, unit and limits of the input; min == max == 0: no limits (+-infinity), or for
  /// fromArx the model's training input range. An empty name is "u".
  SignalInfo input;
  /// Name, unit and range of the output; min == max == 0: the steady outputs at the input limits
  /// (for fromArx the training output range) widened by 50 % of their span on either side,
  /// unbounded when the limits are or the plant integrates. An empty name is "y". The output is
  /// not clipped to it.
  SignalInfo output;
  /// The input at rest (also safeInput()); NaN = the point of the input limits nearest to zero.
  /// Must lie within the limits.
  double restInput = std::numeric_limits<double>::quiet_NaN();
  /// For name(); empty = "linear".
  std::string name;
};

/// A discrete linear plant at one sample time: no noise, no nonlinearity other than the input
/// limits, which step() clamps to.
class LinearPlant : public Plant {
 public:
  /// Fails, with a sentence naming the field, when ts is not positive and finite, the
  /// coefficients are invalid (LinearCoefficients::validate), or the limits or restInput are.
  static Result<LinearPlant> create(double ts, LinearCoefficients coefficients,
                                    LinearPlantOptions options = {});
  /// gain / (tau s + 1) behind a dead time of delaySamples samples, discretised exactly for a
  /// zero-order-hold input: a_1 = -exp(-ts / tau), b_0 = gain (1 - exp(-ts / tau)),
  /// nk = 1 + delaySamples. gain in output units per input unit, tau in s (> 0). Its step response
  /// from rest at 0 is y(k) = gain (1 - exp(-(k - delaySamples) ts / tau)) for k >= delaySamples.
  static Result<LinearPlant> firstOrder(double ts, double gain, double tau, int delaySamples,
                                        LinearPlantOptions options = {});
  /// A single-input ARX model as a plant at the sample time ts it was identified at, from its
  /// engineeringCoefficients(): a_i = -(the ARX's a_i), b the ARX's b, offset its constant c. An
  /// ARX with nk = 0 needs u(k+1) for y(k+1); the input is held (zero-order hold, as ModelPlant
  /// does), which folds b_0 into b_1 at nk = 1. Fails for a model of several inputs (naming the
  /// count) or as create() does.
  static Result<LinearPlant> fromArx(const ArxModel& model, double ts,
                                     LinearPlantOptions options = {});

  std::string name() const override { return name_; }
  double ts() const override { return ts_; }
  /// Fails unless ts is the plant's sample time (to 1e-9 relative): the coefficients hold for one
  /// sample time.
  Status setTs(double ts) override;
  SignalInfo input() const override { return input_; }
  SignalInfo output() const override { return output_; }
  double safeInput() const override { return restInput_; }

  /// At rest: every past input restInput, every past output its steady state
  /// coefficients().steadyState(restInput). No random effects; `seed` is unused.
  void reset(std::uint64_t seed) override;
  double measure() const override { return y_; }
  /// u(k) (NaN is taken as safeInput()) clamped to input(), held for one sample; returns y(k+1).
  double step(double u) override;

  const LinearCoefficients& coefficients() const { return c_; }

 private:
  LinearPlant() = default;

  LinearCoefficients c_;
  std::string name_;
  double ts_ = 1.0;
  SignalInfo input_;
  SignalInfo output_;
  double restInput_ = 0.0;
  std::vector<double> yPast_;  // y(k), y(k-1), .., y(k-na+1)
  std::vector<double> uPast_;  // u(k), u(k-1), .., u(k-nk-nb+2), the newest entered by step()
  double y_ = 0.0;
};

}  // namespace airmotor
