#include "plant/model_plant.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>
#include <variant>

#include "common/numbers.h"
#include "common/overloaded.h"
#include "model/narx_anfis.h"

namespace airmotor {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxSettleSteps = 100000;
constexpr double kSettleTolerance = 1e-12;  // of the output range, per step
constexpr int kRestSamples = 21;            // rest outputs sampled when the output range is unknown

struct Range {
  double lo = -kInf;
  double hi = kInf;
  bool known() const { return std::isfinite(lo) && std::isfinite(hi) && lo <= hi; }
  double span() const { return hi - lo; }
};

// The intersection of an ANFIS's input ranges [first, first + count): the region where every
// one of those regressors lies in the range it was trained on. Unknown when count is 0.
Range anfisRange(const Anfis& anfis, int first, int count) {
  Range r;
  if (anfis.rangeLow().size() < first + count || count == 0) return r;
  for (int i = first; i < first + count; ++i) {
    r.lo = std::max(r.lo, anfis.rangeLow()(i));
    r.hi = std::min(r.hi, anfis.rangeHigh()(i));
  }
  return r;
}

// The input ranges a model keeps of its own training data (an ANFIS clips its regressors to
// them); null for a model whose normalisation was fitted on that data and holds its ranges.
const Anfis* ownRanges(const Model& model) {
  return std::visit(Overloaded{[](const NarxMlp*) -> const Anfis* { return nullptr; },
                               [](const ElmanModel*) -> const Anfis* { return nullptr; },
                               [](const ArxModel*) -> const Anfis* { return nullptr; },
                               [](const NarxAnfis* m) { return &m->anfis(); }},
                    model.concrete());
}

Range trainingInputRange(const Model& model) {
  if (const Anfis* anfis = ownRanges(model))
    return anfisRange(*anfis, model.structure().ny, model.structure().nu);
  const MinMaxScaling& s = model.normalisation().inputs[0];
  return {s.xMin, s.xMax};
}

Range trainingOutputRange(const Model& model) {
  if (const Anfis* anfis = ownRanges(model)) return anfisRange(*anfis, 0, model.structure().ny);
  const MinMaxScaling& s = model.normalisation().outputs[0];
  return {s.xMin, s.xMax};
}

struct Rest {
  double y = 0.0;
  bool settled = false;
};

// Free-runs the stepper at the constant input u from y0 until one step changes y by less than
// the tolerance (relative to `span`, or to |y| when the span is unknown or zero).
Rest settle(ModelStepper& stepper, double u, double y0, double span) {
  stepper.reset(y0, &u);
  double y = y0;
  for (int i = 0; i < kMaxSettleSteps; ++i) {
    const double next = stepper.step(&u);
    if (!std::isfinite(next)) return {next, false};
    const double scale = span > 0.0 ? span : std::max(1.0, std::abs(next));
    const bool settled = std::abs(next - y) < kSettleTolerance * scale;
    y = next;
    if (settled) return {y, true};
  }
  return {y, false};
}

}  // namespace

Result<ModelPlant> ModelPlant::create(std::unique_ptr<Model> model, ModelPlantOptions o) {
  if (!model) return Error{"A model plant needs a model."};
  if (model->structure().inputs != 1) {
    return Error{"A model plant needs a single-input model; this model has " +
                 std::to_string(model->structure().inputs) + " input channels."};
  }
  if (!std::isfinite(o.ts) || o.ts < kMinPlantTs)
    return Error{"The model plant's sample time ts must be at least " + messageNumber(kMinPlantTs) +
                 " s (the sample time the model was identified at), not " + messageNumber(o.ts) +
                 " s."};
  if (!std::isfinite(o.noise) || o.noise < 0.0)
    return Error{"The measurement noise must be 0 or more, not " + messageNumber(o.noise) + "."};
  const bool limitsGiven = o.input.min != 0.0 || o.input.max != 0.0;
  if (limitsGiven &&
      !(std::isfinite(o.input.min) && std::isfinite(o.input.max) && o.input.min < o.input.max))
    return Error{"The input limits must be finite with min < max, not " +
                 messageNumber(o.input.min) + " .. " + messageNumber(o.input.max) + "."};
  const bool rangeGiven = o.output.min != 0.0 || o.output.max != 0.0;
  if (rangeGiven &&
      !(std::isfinite(o.output.min) && std::isfinite(o.output.max) && o.output.min < o.output.max))
    return Error{"The output range must be finite with min < max, not " +
                 messageNumber(o.output.min) + " .. " + messageNumber(o.output.max) + "."};

  const Range trainedInput = trainingInputRange(*model);
  if (!trainedInput.known() && !limitsGiven)
    return Error{
        "The model's training input range is unknown (an ANFIS without input ranges); "
        "give the input limits."};
  const Range clip = trainedInput.known() ? trainedInput : Range{o.input.min, o.input.max};
  if (!limitsGiven) {
    o.input.min = clip.lo;
    o.input.max = clip.hi;
  }
  if (o.input.name.empty()) o.input.name = "u";
  if (o.output.name.empty()) o.output.name = "y";
  if (std::isnan(o.restInput)) o.restInput = std::clamp(0.0, o.input.min, o.input.max);
  if (!(o.restInput >= o.input.min && o.restInput <= o.input.max))
    return Error{"The rest input " + messageNumber(o.restInput) +
                 " must lie within the input limits " + messageNumber(o.input.min) + " .. " +
                 messageNumber(o.input.max) + "."};

  ModelPlant plant;
  plant.stepper_ = model->stepper();
  const double restU = std::clamp(o.restInput, clip.lo, clip.hi);
  Range trainedOutput = trainingOutputRange(*model);
  if (!trainedOutput.known()) {
    // The range of the model's steady states over the input range stands in for it.
    trainedOutput = {kInf, -kInf};
    for (int i = 0; i < kRestSamples; ++i) {
      const double u = clip.lo + (clip.hi - clip.lo) * i / (kRestSamples - 1);
      const Rest r = settle(*plant.stepper_, u, 0.0, 0.0);
      if (!std::isfinite(r.y)) continue;
      trainedOutput.lo = std::min(trainedOutput.lo, r.y);
      trainedOutput.hi = std::max(trainedOutput.hi, r.y);
    }
  }
  const double middle = trainedOutput.known() ? 0.5 * (trainedOutput.lo + trainedOutput.hi) : 0.0;
  const Rest rest =
      settle(*plant.stepper_, restU, middle, trainedOutput.known() ? trainedOutput.span() : 0.0);
  if (!std::isfinite(rest.y))
    return Error{"The model has no finite rest output at the input " + messageNumber(restU) +
                 ": its free run diverges there."};
  if (!rangeGiven) {
    if (!trainedOutput.known()) trainedOutput = {rest.y, rest.y};
    // A constant training output still gets a range to plot in.
    const double widen = trainedOutput.span() > 0.0
                             ? 0.5 * trainedOutput.span()
                             : 0.5 * std::max(1.0, std::abs(trainedOutput.lo));
    o.output.min = trainedOutput.lo - widen;
    o.output.max = trainedOutput.hi + widen;
  }

  plant.name_ = o.name.empty() ? "model:" + model->type() : o.name;
  plant.model_ = std::move(model);
  plant.ts_ = o.ts;
  plant.input_ = o.input;
  plant.output_ = o.output;
  plant.clipMin_ = clip.lo;
  plant.clipMax_ = clip.hi;
  plant.restInput_ = o.restInput;
  plant.restOutput_ = rest.y;
  plant.restSettled_ = rest.settled;
  plant.noise_ = o.noise;
  plant.reset(1);
  return plant;
}

Status ModelPlant::setTs(double ts) {
  if (std::abs(ts - ts_) <= 1e-9 * ts_) return {};
  return Error{"The model plant runs only at the sample time its model was identified at, " +
               messageNumber(ts_) + " s, not " + messageNumber(ts) + " s."};
}

double ModelPlant::noisy(double y) {
  if (noise_ == 0.0) return y;
  // Box-Muller on the platform-independent uniform source; 1 - u keeps log() finite.
  const double u1 = 1.0 - random_.uniform();
  const double u2 = random_.uniform();
  return y + noise_ * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

void ModelPlant::reset(std::uint64_t seed) {
  random_ = Random(seed);
  const double u = std::clamp(restInput_, clipMin_, clipMax_);
  stepper_->reset(restOutput_, &u);
  measured_ = noisy(restOutput_);
}

double ModelPlant::step(double u) {
  if (std::isnan(u)) u = restInput_;
  u = std::clamp(std::clamp(u, input_.min, input_.max), clipMin_, clipMax_);
  measured_ = noisy(stepper_->step(&u));
  return measured_;
}

}  // namespace airmotor
