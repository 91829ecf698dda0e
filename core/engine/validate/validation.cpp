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

// A prediction of several records end to end (one record: the whole of it), evaluated from
// sample `from` of every record on; `range` (a free run's) judges whether it diverged.
PredictionValidation evaluate(Eigen::VectorXd prediction, const RecordSet& data, Eigen::Index from,
                              const CorrelationOptions& options, const char* what,
                              const OutputRange* range) {
  PredictionValidation v;
  v.prediction = std::move(prediction);
  const bool several = data.size() > 1;
  // Where each record starts in the prediction, and how many of its samples are evaluated.
  std::vector<Eigen::Index> offsets, scored;
  Eigen::Index total = 0, evaluatedCount = 0;
  for (const Record& r : data) {
    offsets.push_back(total);
    scored.push_back(std::max<Eigen::Index>(0, r.data.size() - from));
    total += r.data.size();
    evaluatedCount += scored.back();
  }
  // " of NAME" in a sentence about one record of several.
  const auto ofRecord = [&](std::size_t i) {
    return several ? std::string(" of ") + data.label(i) : std::string();
  };
  const std::vector<Channel>& inputs = data.front().inputs();
  for (std::size_t i = 0; i < data.size(); ++i) {
    const TimeSeries& record = data[i].data;
    for (Eigen::Index k = from; k < record.size(); ++k) {
      if (std::isfinite(v.prediction(offsets[i] + k))) continue;
      v.error = std::string("The ") + what + " prediction is not finite from sample " +
                std::to_string(k) + ofRecord(i) +
                " (t = " + std::to_string(static_cast<double>(k) * record.ts()) +
                " s) on: the model diverges on this record.";
      v.diverged = true;
      v.verdict = v.error;
      v.tests.failAll(std::string("The ") + what + " prediction diverged: it is not finite from " +
                      "sample " + std::to_string(k) + ofRecord(i) +
                      " on, so there is no residual to test.");
      for (const Channel& input : inputs)
        v.testsByInput.push_back({input.name, v.tests, {}});
      return v;
    }
  }
  // The evaluated samples of every record end to end: predictions, residuals and inputs.
  Eigen::VectorXd evaluated(evaluatedCount);
  v.residual.resize(evaluatedCount);
  for (std::size_t i = 0, at = 0; i < data.size(); at += std::size_t(scored[i]), ++i) {
    const Eigen::VectorXd& y = data[i].data.outputs().front().values;
    evaluated.segment(Eigen::Index(at), scored[i]) =
        v.prediction.segment(offsets[i] + from, scored[i]);
    v.residual.segment(Eigen::Index(at), scored[i]) =
        y.tail(scored[i]) - v.prediction.segment(offsets[i] + from, scored[i]);
  }
  // The free run's verdict: the first sample outside the range, and how far it went.
  if (range && evaluatedCount > 0) {
    for (std::size_t i = 0; i < data.size() && !v.diverged; ++i) {
      const TimeSeries& record = data[i].data;
      for (Eigen::Index k = from; k < record.size(); ++k) {
        if (range->contains(v.prediction(offsets[i] + k))) continue;
        const std::string& unit = record.outputs().front().unit;
        v.diverged = true;
        // The bounds appended, not "[" + ...: GCC 12 flags that chain with a false
        // -Wstringop-overflow in some unity batches.
        std::string bounds(1, '[');
        bounds.append(number(range->low)).append(", ").append(number(range->high)).push_back(']');
        v.verdict = std::string("The ") + what + " prediction leaves " + withUnit(bounds, unit) +
                    " (the estimation part's measured output range widened by its span on either "
                    "side) at sample " +
                    std::to_string(k) + ofRecord(i) + " (t = " + number(record.time(k)) +
                    " s) and spans " + number(evaluated.minCoeff()) + " .. " +
                    withUnit(number(evaluated.maxCoeff()), unit) +
                    ": the model diverges on this record, so its errors and correlation tests do "
                    "not describe a prediction.";
        break;
      }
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
  // The metrics pooled over the records' evaluated samples (one record: its own).
  std::vector<Eigen::VectorXd> pieces;  // each record's prediction, when there are several
  std::vector<MetricsPart> parts;
  if (several) {
    pieces.reserve(data.size());
    for (std::size_t i = 0; i < data.size(); ++i)
      pieces.push_back(v.prediction.segment(offsets[i], data[i].data.size()));
  }
  for (std::size_t i = 0; i < data.size(); ++i)
    if (scored[i] > 0)
      parts.push_back({&data[i].data.outputs().front().values, several ? &pieces[i] : &v.prediction,
                       data[i].data.ts(), SampleRange{from, -1}});
  Result<ErrorMetrics> metrics = pooledErrorMetrics(parts);
  if (!metrics) {
    v.error = metrics.message();
    judge();
    return v;
  }
  v.metrics = *metrics;
  // Every input's tests (issue 22); the first input's are `tests`, and their failure the error.
  std::vector<Eigen::Index> lengths;  // of the records' evaluated samples, when several
  if (several)
    for (Eigen::Index n : scored)
      if (n > 0) lengths.push_back(n);
  std::string firstFailure;
  for (std::size_t j = 0; j < inputs.size(); ++j) {
    Eigen::VectorXd u(evaluatedCount);
    for (std::size_t i = 0, at = 0; i < data.size(); at += std::size_t(scored[i]), ++i)
      u.segment(Eigen::Index(at), scored[i]) = data[i].data.inputs()[j].values.tail(scored[i]);
    Result<CorrelationSuite> tests = correlationTests(v.residual, u, options, lengths);
    InputCorrelation c{inputs[j].name, {}, {}};
    if (tests) {
      c.tests = std::move(tests).value();
    } else {
      if (v.testsByInput.empty()) firstFailure = tests.message();
      c.error = std::string("Correlation tests of the ") + what + " residual against input '" +
                inputs[j].name + "': " + tests.message();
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

// One record's share of a prediction: its metrics from sample `from` on, and whether it is not
// finite there or (range given) leaves the range.
RecordPrediction recordPrediction(const TimeSeries& record, const Eigen::VectorXd& prediction,
                                  Eigen::Index from, const OutputRange* range) {
  RecordPrediction p;
  if (record.size() <= from) {
    p.error = "The record has no sample past its " + std::to_string(from) +
              " initial conditions and skipped samples.";
    return p;
  }
  for (Eigen::Index k = from; k < record.size(); ++k)
    if (!std::isfinite(prediction(k)) || (range && !range->contains(prediction(k))))
      p.diverged = true;
  Result<ErrorMetrics> m =
      errorMetrics(record.outputs().front().values, prediction, record.ts(), {from, -1});
  if (m)
    p.metrics = *m;
  else
    p.error = m.message();
  return p;
}

// The records' predictions end to end (one record's as it is).
Eigen::VectorXd endToEnd(std::vector<Eigen::VectorXd> parts) {
  if (parts.size() == 1) return std::move(parts.front());
  Eigen::Index n = 0;
  for (const Eigen::VectorXd& p : parts)
    n += p.size();
  Eigen::VectorXd out(n);
  Eigen::Index at = 0;
  for (const Eigen::VectorXd& p : parts) {
    out.segment(at, p.size()) = p;
    at += p.size();
  }
  return out;
}

// Why `data` is too short to validate from sample `from` of each record on with these
// correlation lags; empty when it is not.
std::string tooShort(const RecordSet& data, Eigen::Index from, const ValidationOptions& options) {
  const bool several = data.size() > 1;
  const Eigen::Index needed = from + options.correlation.maxLag + 2;
  if (!several && data.front().size() < needed)
    return "The record has " + std::to_string(data.front().size()) + " samples; validating needs " +
           "at least " + std::to_string(needed) + " (" + std::to_string(from) +
           " initial conditions and skipped samples, then more " + "than the " +
           std::to_string(options.correlation.maxLag) + " correlation lags).";
  if (several) {
    Eigen::Index evaluated = 0;
    for (const Record& r : data)
      evaluated += std::max<Eigen::Index>(0, r.data.size() - from);
    if (evaluated < options.correlation.maxLag + 2)
      return "The " + std::to_string(data.size()) + " records have " + std::to_string(evaluated) +
             " samples past their " + std::to_string(from) +
             " initial conditions and skipped samples each; validating needs more than the " +
             std::to_string(options.correlation.maxLag) + " correlation lags (at least " +
             std::to_string(options.correlation.maxLag + 2) + ").";
  }
  return {};
}

// A set's validation from its predictions, one per record both ways: each record's metrics, and
// the pooled metrics, correlation tests and verdicts.
SetValidation assemble(std::vector<Eigen::VectorXd> osa, std::vector<Eigen::VectorXd> mpo,
                       const RecordSet& data, Eigen::Index from, const ValidationOptions& options,
                       const OutputRange& range) {
  SetValidation set;
  set.from = from;
  Eigen::Index offset = 0;
  for (std::size_t i = 0; i < data.size(); ++i) {
    const Record& r = data[i];
    set.records.push_back({r.name, r.first, offset, r.data.size(),
                           recordPrediction(r.data, osa[i], set.from, nullptr),
                           recordPrediction(r.data, mpo[i], set.from, &range)});
    offset += r.data.size();
  }
  set.osa = evaluate(endToEnd(std::move(osa)), data, set.from, options.correlation,
                     "one-step-ahead", nullptr);
  set.mpo =
      evaluate(endToEnd(std::move(mpo)), data, set.from, options.correlation, "free-run", &range);
  return set;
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
  return validateSet(model, RecordSet(data), options);
}

Result<SetValidation> validateSet(const Model& model, const RecordSet& data,
                                  const ValidationOptions& options) {
  if (std::string e = options.validate(); !e.empty()) return Error{e};
  if (data.empty()) return Error{"There is no record to validate on."};
  const bool several = data.size() > 1;
  for (std::size_t i = 0; i < data.size(); ++i)
    if (std::string e = checkNarxData(model.structure(), model.normalisation(), data[i].data);
        !e.empty())
      return Error{several ? data.label(i) + ": " + e : e};
  const Eigen::Index from = model.structure().maxLag() + options.skip;
  if (std::string e = tooShort(data, from, options); !e.empty()) return Error{e};
  const OutputRange range =
      options.freeRunRange ? *options.freeRunRange : OutputRange::widenedOf(data.joined().y());
  SetValidation set = assemble(predictRecordsOsa(model, data), simulateRecords(model, data), data,
                               from, options, range);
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
  return validateModel(model, RecordSet(estimation), RecordSet(test), options);
}

Result<ModelValidation> validateModel(const Model& model, const RecordSet& estimation,
                                      const RecordSet& test, const ValidationOptions& options) {
  ModelValidation v;
  ValidationOptions judged = options;
  if (!judged.freeRunRange && !estimation.empty() && !estimation.front().outputs().empty())
    judged.freeRunRange = OutputRange::widenedOf(estimation.joined().y());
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

Result<std::vector<ModelValidation>> validateMimo(const MimoModel& model,
                                                  const RecordSet& estimation,
                                                  const RecordSet& test,
                                                  const ValidationOptions& options) {
  if (std::string e = options.validate(); !e.empty()) return Error{e};
  if (estimation.empty() || test.empty()) return Error{"There is no record to validate on."};
  for (const RecordSet* set : {&estimation, &test})
    for (std::size_t r = 0; r < set->size(); ++r) {
      const TimeSeries& d = (*set)[r].data;
      if (static_cast<int>(d.inputs().size()) != model.inputCount() ||
          static_cast<int>(d.outputs().size()) != model.outputCount())
        return Error{set->label(r) + ": the data have " + std::to_string(d.inputs().size()) +
                     " inputs and " + std::to_string(d.outputs().size()) + " outputs; the model " +
                     std::to_string(model.inputCount()) + " and " +
                     std::to_string(model.outputCount()) + "."};
      for (int i = 0; i < model.outputCount(); ++i) {
        const Model& m = model.member(i);
        if (std::string e =
                checkNarxData(m.structure(), m.normalisation(), model.memberData(d, i).value());
            !e.empty())
          return Error{set->label(r) + ", output " + d.outputs()[std::size_t(i)].name + ": " + e};
      }
    }
  const Eigen::Index from = model.maxLag() + options.skip;
  for (const auto& [name, set] :
       {std::pair{"Estimation part: ", &estimation}, std::pair{"Test part: ", &test}})
    if (std::string e = tooShort(*set, from, options); !e.empty()) return Error{name + e};
  // Every record's predictions, all outputs at once.
  const auto run = [&model](const RecordSet& set, bool free) {
    std::vector<Eigen::MatrixXd> out;
    for (const Record& r : set)
      out.push_back(free ? model.simulate(r.data) : model.predictOsa(r.data));
    return out;
  };
  const std::vector<Eigen::MatrixXd> osaE = run(estimation, false), mpoE = run(estimation, true);
  const std::vector<Eigen::MatrixXd> osaT = run(test, false), mpoT = run(test, true);
  std::vector<Eigen::MatrixXd> aheadE, aheadT;
  if (!options.horizons.empty()) {
    Result<std::vector<Eigen::MatrixXd>> e = predictAhead(model, estimation, options.horizons);
    if (!e) return Error{"Estimation part: " + e.message()};
    Result<std::vector<Eigen::MatrixXd>> t = predictAhead(model, test, options.horizons);
    if (!t) return Error{"Test part: " + t.message()};
    aheadE = std::move(e).value();
    aheadT = std::move(t).value();
  }
  // Each horizon's prediction of output i evaluated as validateSet does.
  const auto horizons = [&options](SetValidation& set, const Eigen::MatrixXd& ahead,
                                   const RecordSet& data, const OutputRange& range) {
    for (std::size_t c = 0; c < options.horizons.size(); ++c) {
      const int h = options.horizons[c];
      const std::string what =
          h == kFreeRunHorizon ? std::string("free-run") : horizonName(h) + "-step-ahead";
      set.horizons.push_back(
          {h, evaluate(ahead.col(Eigen::Index(c)), data, set.from, options.correlation,
                       what.c_str(), h == 1 ? nullptr : &range)});
    }
  };
  std::vector<ModelValidation> out;
  for (int i = 0; i < model.outputCount(); ++i) {
    Result<RecordSet> e = mimoOutputRecords(estimation, i), t = mimoOutputRecords(test, i);
    if (!e) return e.error();
    if (!t) return t.error();
    const OutputRange range =
        options.freeRunRange ? *options.freeRunRange : OutputRange::widenedOf(e->joined().y());
    const auto column = [i](const std::vector<Eigen::MatrixXd>& runs) {
      std::vector<Eigen::VectorXd> c;
      for (const Eigen::MatrixXd& m : runs)
        c.push_back(m.col(i));
      return c;
    };
    ModelValidation v;
    v.estimation = assemble(column(osaE), column(mpoE), *e, from, options, range);
    v.test = assemble(column(osaT), column(mpoT), *t, from, options, range);
    if (!options.horizons.empty()) {
      horizons(v.estimation, aheadE[std::size_t(i)], *e, range);
      horizons(v.test, aheadT[std::size_t(i)], *t, range);
    }
    out.push_back(std::move(v));
  }
  return out;
}

}  // namespace airmotor
