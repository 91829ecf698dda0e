#include "validate/validation.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <optional>
#include <sstream>
#include <utility>
#include <variant>

#include "common/overloaded.h"
#include "model/arx.h"
#include "model/narx.h"
#include "validate/prediction.h"

namespace airmotor {

OutputRange OutputRange::widenedOf(const Eigen::VectorXd& y) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (double v : y) {
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  OutputRange range;
  const double span = hi - lo;
  if (!(span > 0.0) || !std::isfinite(span)) return range;  // no finite value, or constant
  range.low = lo - span;
  range.high = hi + span;
  return range;
}

std::string ValidationOptions::validate() const {
  if (std::string e = correlation.validate(); !e.empty()) return e;
  if (skip < 0) return "skip must be >= 0 samples, got " + std::to_string(skip) + ".";
  if (freeRunRange && !(freeRunRange->low <= freeRunRange->high))
    return "The free-run range freeRunRange must have low <= high (and no NaN).";
  for (std::size_t i = 0; i < horizons.size(); ++i) {
    if (horizons[i] < 0)
      return "horizons must be >= 1 sample (or the free run), got " + std::to_string(horizons[i]) +
             ".";
    if (std::find(horizons.begin(), horizons.begin() + std::ptrdiff_t(i), horizons[i]) !=
        horizons.begin() + std::ptrdiff_t(i))
      return "horizons holds " + horizonName(horizons[i]) + " twice.";
  }
  return {};
}

bool ModelValidation::anyDiverged() const {
  return estimation.osa.diverged || estimation.mpo.diverged || test.osa.diverged ||
         test.mpo.diverged;
}

namespace {

// A number as a reader wants it in a sentence: six significant digits.
std::string number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

std::string withUnit(const std::string& value, const std::string& unit) {
  return unit.empty() ? value : value + " " + unit;
}

PredictionValidation evaluate(Eigen::VectorXd prediction, const TimeSeries& data, Eigen::Index from,
                              const CorrelationOptions& options, const char* what,
                              const OutputRange* range) {
  PredictionValidation v;
  v.prediction = std::move(prediction);
  const Eigen::Index n = data.size() - from;
  const Eigen::VectorXd& y = data.outputs().front().values;
  for (Eigen::Index k = from; k < data.size(); ++k) {
    if (!std::isfinite(v.prediction(k))) {
      v.error = std::string("The ") + what + " prediction is not finite from sample " +
                std::to_string(k) + " (t = " + std::to_string(static_cast<double>(k) * data.ts()) +
                " s) on: the model diverges on this record.";
      v.diverged = true;
      v.verdict = v.error;
      v.tests.failAll(std::string("The ") + what + " prediction diverged: it is not finite from " +
                      "sample " + std::to_string(k) + " on, so there is no residual to test.");
      for (const Channel& input : data.inputs())
        v.testsByInput.push_back({input.name, v.tests, {}});
      return v;
    }
  }
  // The free run's verdict: the first sample outside the range, and how far it went.
  if (range && n > 0) {
    const auto evaluated = v.prediction.tail(n);
    for (Eigen::Index k = from; k < data.size(); ++k) {
      if (range->contains(v.prediction(k))) continue;
      const std::string& unit = data.outputs().front().unit;
      v.diverged = true;
      // The bounds appended, not "[" + ...: GCC 12 flags that chain with a false
      // -Wstringop-overflow in some unity batches.
      std::string bounds(1, '[');
      bounds.append(number(range->low)).append(", ").append(number(range->high)).push_back(']');
      v.verdict = std::string("The ") + what + " prediction leaves " + withUnit(bounds, unit) +
                  " (the estimation part's measured output range widened by its span on either "
                  "side) at sample " +
                  std::to_string(k) + " (t = " + number(data.time(k)) + " s) and spans " +
                  number(evaluated.minCoeff()) + " .. " +
                  withUnit(number(evaluated.maxCoeff()), unit) +
                  ": the model diverges on this record, so its errors and correlation tests do "
                  "not describe a prediction.";
      break;
    }
  }
  const auto judge = [&v, what] {
    if (!v.diverged) return;
    const std::string reason = std::string("The ") + what +
                               " prediction diverged: it leaves the estimation part's output "
                               "range widened by one span on either side, so its residual is no "
                               "prediction's to judge.";
    v.tests.failAll(reason);
    for (InputCorrelation& c : v.testsByInput)
      c.tests.failAll(reason);
  };
  v.residual = y.tail(n) - v.prediction.tail(n);
  Result<ErrorMetrics> metrics = errorMetrics(y, v.prediction, data.ts(), SampleRange{from, -1});
  if (!metrics) {
    v.error = metrics.message();
    judge();
    return v;
  }
  v.metrics = *metrics;
  // Every input's tests (issue 22); the first input's are `tests`, and their failure the error.
  std::string firstFailure;
  for (const Channel& input : data.inputs()) {
    Result<CorrelationSuite> tests = correlationTests(v.residual, input.values.tail(n), options);
    InputCorrelation c{input.name, {}, {}};
    if (tests) {
      c.tests = std::move(tests).value();
    } else {
      if (v.testsByInput.empty()) firstFailure = tests.message();
      c.error = std::string("Correlation tests of the ") + what + " residual against input '" +
                input.name + "': " + tests.message();
    }
    v.testsByInput.push_back(std::move(c));
  }
  assert(!v.testsByInput.empty());  // checkNarxData: a model has at least one input
  if (!v.testsByInput.front().error.empty()) {
    v.error = std::string("Correlation tests of the ") + what + " residual: " + firstFailure;
    judge();
    return v;
  }
  v.tests = v.testsByInput.front().tests;
  judge();
  return v;
}

PoleVerdict poleVerdict(const ArxModel& arx) {
  PoleVerdict p;
  p.poles = arx.poles();
  p.stable = arx.isStable();
  if (!p.stable) {
    double largest = 0.0;
    int outside = 0;
    for (const std::complex<double>& z : p.poles) {
      largest = std::max(largest, std::abs(z));
      outside += !(std::abs(z) < 1.0);
    }
    p.verdict =
        "The ARX model is unstable: the largest of its poles (the roots of A(q)) has "
        "|p| = " +
        number(largest) + " (" + std::to_string(outside) + " of " + std::to_string(p.poles.size()) +
        " on or outside the unit circle), so its free run grows without bound.";
  }
  return p;
}

}  // namespace

Result<SetValidation> validateSet(const Model& model, const TimeSeries& data,
                                  const ValidationOptions& options) {
  if (std::string e = options.validate(); !e.empty()) return Error{e};
  if (std::string e = checkNarxData(model.structure(), model.normalisation(), data); !e.empty())
    return Error{e};
  SetValidation set;
  set.from = model.structure().maxLag() + options.skip;
  const Eigen::Index needed = set.from + options.correlation.maxLag + 2;
  if (data.size() < needed)
    return Error{"The record has " + std::to_string(data.size()) + " samples; validating needs " +
                 "at least " + std::to_string(needed) + " (" + std::to_string(set.from) +
                 " initial conditions and skipped samples, then more than the " +
                 std::to_string(options.correlation.maxLag) + " correlation lags)."};
  const OutputRange range =
      options.freeRunRange ? *options.freeRunRange : OutputRange::widenedOf(data.y());
  set.osa = evaluate(model.predictOsa(data), data, set.from, options.correlation, "one-step-ahead",
                     nullptr);
  set.mpo = evaluate(model.simulate(data), data, set.from, options.correlation, "free-run", &range);
  if (!options.horizons.empty()) {
    Result<Eigen::MatrixXd> ahead = predictAhead(model, data, options.horizons);
    if (!ahead) return ahead.error();
    for (std::size_t c = 0; c < options.horizons.size(); ++c) {
      const int h = options.horizons[c];
      const std::string what =
          h == kFreeRunHorizon ? std::string("free-run") : horizonName(h) + "-step-ahead";
      set.horizons.push_back(
          {h, evaluate(ahead->col(Eigen::Index(c)), data, set.from, options.correlation,
                       what.c_str(), h == 1 ? nullptr : &range)});
    }
  }
  return set;
}

Result<ModelValidation> validateModel(const Model& model, const TimeSeries& estimation,
                                      const TimeSeries& test, const ValidationOptions& options) {
  ModelValidation v;
  ValidationOptions judged = options;
  if (!judged.freeRunRange && !estimation.outputs().empty())
    judged.freeRunRange = OutputRange::widenedOf(estimation.y());
  Result<SetValidation> e = validateSet(model, estimation, judged);
  if (!e) return Error{"Estimation part: " + e.message()};
  Result<SetValidation> t = validateSet(model, test, judged);
  if (!t) return Error{"Test part: " + t.message()};
  v.estimation = std::move(e).value();
  v.test = std::move(t).value();
  // Poles for a model whose dynamics are an output polynomial A(q): ARX's alone.
  v.poles = std::visit(Overloaded{[](const NarxMlp*) { return std::optional<PoleVerdict>(); },
                                  [](const ElmanModel*) { return std::optional<PoleVerdict>(); },
                                  [](const ArxModel* m) { return std::optional(poleVerdict(*m)); },
                                  [](const NarxAnfis*) { return std::optional<PoleVerdict>(); }},
                       model.concrete());
  return v;
}

}  // namespace airmotor
