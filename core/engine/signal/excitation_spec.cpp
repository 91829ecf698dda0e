#include "signal/excitation_spec.h"

#include "signal/excitation.h"

#include <cmath>

namespace airmotor {

std::string_view signalKindName(SignalKind kind) {
  switch (kind) {
    case SignalKind::Prbs:
      return "prbs";
    case SignalKind::Aprbs:
      return "aprbs";
    case SignalKind::Step:
      return "step";
    case SignalKind::Multisine:
      return "multisine";
    case SignalKind::MultilevelPrbs:
      return "mlprbs";
  }
  return "prbs";
}

std::optional<SignalKind> parseSignalKind(std::string_view name) {
  for (SignalKind k : {SignalKind::Prbs, SignalKind::Aprbs, SignalKind::Step, SignalKind::Multisine,
                       SignalKind::MultilevelPrbs})
    if (signalKindName(k) == name) return k;
  return std::nullopt;
}

namespace {

PrbsOptions prbsOptionsOf(const ExcitationSpec& spec) {
  PrbsOptions o;
  o.samples = spec.samples;
  o.registerLength = spec.registerLength;
  o.clockPeriod = spec.clockPeriod;
  o.low = spec.min;
  o.high = spec.max;
  o.seed = spec.seed;
  return o;
}

MultilevelPrbsOptions multilevelPrbsOptionsOf(const ExcitationSpec& spec) {
  MultilevelPrbsOptions o;
  o.samples = spec.samples;
  o.levels = spec.levels;
  o.registerLength = spec.registerLength;
  o.clockPeriod = spec.clockPeriod;
  o.low = spec.min;
  o.high = spec.max;
  o.seed = spec.seed;
  return o;
}

Result<Eigen::VectorXd> generateValues(const ExcitationSpec& spec) {
  switch (spec.kind) {
    case SignalKind::Prbs:
      return prbs(prbsOptionsOf(spec));
    case SignalKind::MultilevelPrbs:
      return multilevelPrbs(multilevelPrbsOptionsOf(spec));
    case SignalKind::Aprbs: {
      AprbsOptions o;
      o.samples = spec.samples;
      o.ts = spec.ts;
      o.min = spec.min;
      o.max = spec.max;
      o.holdMin = spec.holdMin;
      o.holdMax = spec.holdMax;
      o.seed = spec.seed;
      return aprbs(o);
    }
    case SignalKind::Step: {
      StepOptions o;
      o.samples = spec.samples;
      o.ts = spec.ts;
      o.initial = spec.min;
      o.final = spec.max;
      o.stepTime =
          spec.stepTime >= 0 ? spec.stepTime : 0.1 * static_cast<double>(spec.samples) * spec.ts;
      return step(o);
    }
    case SignalKind::Multisine: {
      MultisineOptions o;
      o.samples = spec.samples;
      o.ts = spec.ts;
      o.min = spec.min;
      o.max = spec.max;
      o.fMin = spec.fMin;
      o.fMax = spec.fMax;
      o.seed = spec.seed;
      return multisine(o);
    }
  }
  return Error{"unknown signal kind"};
}

}  // namespace

PrbsPeriod prbsPeriod(const ExcitationSpec& spec) {
  if (spec.kind == SignalKind::MultilevelPrbs) {
    const int n = multilevelPrbsRegisterLength(multilevelPrbsOptionsOf(spec));
    return {n, (std::pow(double(spec.levels), n) - 1.0) * spec.clockPeriod};
  }
  const int n = prbsRegisterLength(prbsOptionsOf(spec));
  return {n, static_cast<double>((std::uint64_t{1} << n) - 1) * spec.clockPeriod};
}

Result<TimeSeries> generateExcitation(const ExcitationSpec& spec, const std::string& name,
                                      const std::string& unit) {
  Result<Eigen::VectorXd> values = generateValues(spec);
  if (!values) return values.error();
  Result<TimeSeries> series =
      TimeSeries::create(spec.ts, {Channel{name, unit, std::move(values).value()}}, {});
  if (!series) return series.error();
  return series->withMetadata("signal", std::string(signalKindName(spec.kind)))
      .withMetadata("seed", std::to_string(spec.seed));
}

}  // namespace airmotor
