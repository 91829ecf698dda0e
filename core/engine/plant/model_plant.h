#pragma once
// An identified model run as a plant: closed-loop tests, controller tuning and teaching on the
// model instead of the rig or the physical simulator.

#include <cstdint>
#include <limits>
#include <memory>
#include <string>

#include "common/random.h"
#include "common/result.h"
#include "model/model.h"
#include "plant/actuator.h"
#include "plant/plant.h"

namespace airmotor {

struct ModelPlantOptions {
  /// The sample time the model was identified at, s (> 0; required: a model does not know it).
  double ts = 0.0;
  /// Name, unit and limits of the actuator. When min == max == 0, the limits are the model's
  /// training input range. An empty name is "u".
  SignalInfo input;
  /// Name, unit and range of the measurement. When min == max == 0, the model's training output
  /// range widened by 50 % of its span on either side. An empty name is "y".
  SignalInfo output;
  /// The input at rest (also safeInput()); NaN = the point of the input limits nearest to zero
  /// (zero when they hold it, else their nearer end; with the default limits, the end of the
  /// training input range nearest to zero). Must lie within the input limits.
  double restInput = std::numeric_limits<double>::quiet_NaN();
  /// Standard deviation of white Gaussian noise added to every measurement, output units; 0 =
  /// none. Seeded by reset(seed).
  double noise = 0.0;
  /// For name(); empty = "model:<type>" (e.g. "model:narx-mlp").
  std::string name;

  /// Takes the input limits and the rest value of `actuator`: that of the plant the model's data
  /// came from (issue 19), so that a limit resolves to the same counts as on that plant. The
  /// model's input is still clipped to its training range.
  void setActuator(const Actuator& actuator) {
    input.min = actuator.min;
    input.max = actuator.max;
    restInput = actuator.rest;
  }
};

/// A single-input model (Model::stepper(), free run) behind the Plant interface, at the model's
/// own sample time. step(u) clamps u to input().min..max (the Plant contract), then clips it to
/// the model's training input range before it enters the model: a model is valid only where it
/// was trained, and MATLAB's evalfis clips a fuzzy system's inputs the same way. A non-finite
/// model output is returned as it is (the sample loop reports it), not hidden. measure() and
/// step() return the model's output plus the noise; the output is not clipped to output().
///
/// The training ranges: the normalisation's input 0 and output 0 (x_min .. x_max) for the
/// networks and ARX; for an ANFIS, which works in engineering units, its input ranges (those of
/// the regressor's input lags for the input, of its output lags for the output; without output
/// lags the range of the rest outputs over the input range).
///
/// Rest: reset() puts the model at its steady state for restInput (clipped to the training
/// range): found once, by create(), by running the model at that constant input from the middle
/// of the training output range until y changes by less than 1e-12 of that range in one step,
/// for at most 100,000 steps; a model that does not settle in that time (an oscillating or very
/// slow one) starts from the last output reached, which is then not a fixed point
/// (restSettled() tells).
class ModelPlant : public Plant {
 public:
  /// Fails, with a sentence naming the field or the count, when the model has more than one input
  /// channel, ts is not positive, the limits or restInput or noise are invalid, the training input
  /// range is unknown (an ANFIS without ranges) and no input limits are given, or the model has no
  /// finite rest output.
  static Result<ModelPlant> create(std::unique_ptr<Model> model, ModelPlantOptions options);

  std::string name() const override { return name_; }
  double ts() const override { return ts_; }
  /// Fails unless ts is the model's sample time (to 1e-9 relative): a model runs only at the
  /// sample time it was identified at.
  Status setTs(double ts) override;
  SignalInfo input() const override { return input_; }
  SignalInfo output() const override { return output_; }
  double safeInput() const override { return restInput_; }

  /// The model at rest at restInput (see the class comment); `seed` seeds the noise.
  void reset(std::uint64_t seed) override;
  double measure() const override { return measured_; }
  /// u(k) (NaN is taken as safeInput(), as the simulator does) clamped to input(), clipped to the
  /// training range, held for one sample; returns y(k+1) (= measure() afterwards).
  double step(double u) override;

  const Model& model() const { return *model_; }
  /// The range u is clipped to before it enters the model (the training input range, or the
  /// input limits when that is unknown).
  double modelInputMin() const { return clipMin_; }
  double modelInputMax() const { return clipMax_; }
  /// The model's output at rest (without noise), and whether it settled there.
  double restOutput() const { return restOutput_; }
  bool restSettled() const { return restSettled_; }

 private:
  ModelPlant() = default;
  double noisy(double y);

  std::unique_ptr<Model> model_;
  std::unique_ptr<ModelStepper> stepper_;
  std::string name_;
  double ts_ = 0.0;
  SignalInfo input_;
  SignalInfo output_;
  double clipMin_ = 0.0;
  double clipMax_ = 0.0;
  double restInput_ = 0.0;
  double restOutput_ = 0.0;
  bool restSettled_ = false;
  double noise_ = 0.0;
  Random random_{1};
  double measured_ = 0.0;
};

}  // namespace airmotor
