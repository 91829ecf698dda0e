#include "cli/signal_options.h"

#include <cctype>
#include <string>
#include <type_traits>
#include <utility>

namespace airmotor::cli {

const std::set<std::string>& signalOptionNames() {
  static const std::set<std::string> names{"signal",    "min",  "max",      "hold-min",
                                           "hold-max",  "seed", "register", "clock",
                                           "step-time", "fmin", "fmax",     "levels"};
  return names;
}

Status readSignalOptions(const Args& args, ExcitationSpec& s) {
  Result<std::string> signal = args.required("signal");
  if (!signal) return signal.error();
  const std::optional<SignalKind> kind = parseSignalKind(*signal);
  if (!kind)
    return Error{"--signal: expected prbs, mlprbs, aprbs, step or multisine, got '" + *signal +
                 "'"};
  s.kind = *kind;
  // Each option is checked in turn; the first bad one is reported.
  const auto num = [&args](const char* name, double& target) -> Status {
    Result<double> v = args.number(name, target);
    if (!v) return v.error();
    target = *v;
    return {};
  };
  const auto whole = [&args](const char* name, auto& target, long long min,
                             long long max) -> Status {
    Result<long long> v = args.integer(name, static_cast<long long>(target), min, max);
    if (!v) return v.error();
    target = static_cast<std::remove_reference_t<decltype(target)>>(*v);
    return {};
  };
  long long seed = static_cast<long long>(s.seed);
  for (Status st :
       {num("min", s.min), num("max", s.max), num("hold-min", s.holdMin),
        num("hold-max", s.holdMax), num("step-time", s.stepTime),
        whole("register", s.registerLength, 2, 32), whole("clock", s.clockPeriod, 1, 1'000'000),
        whole("levels", s.levels, 2, 64), num("fmin", s.fMin), num("fmax", s.fMax),
        whole("seed", seed, 0, 9'007'199'254'740'991LL)}) {
    if (!st) return st;
  }
  s.seed = static_cast<std::uint64_t>(seed);
  if (args.has("step-time") && s.stepTime < 0) return Error{"--step-time: expected a time >= 0 s"};
  return {};
}

namespace {

// The generators' validation messages start with the options field at fault; the command line
// user knows it by its option name, so the message is prefixed with that option.
std::string withOptionName(const std::string& message) {
  static const std::pair<const char*, const char*> kFields[] = {{"samples", "--samples"},
                                                                {"ts", "--ts"},
                                                                {"registerLength", "--register"},
                                                                {"clockPeriod", "--clock"},
                                                                {"levels", "--levels"},
                                                                {"low", "--min"},
                                                                {"high", "--max"},
                                                                {"initial", "--min"},
                                                                {"final", "--max"},
                                                                {"min", "--min"},
                                                                {"max", "--max"},
                                                                {"holdMin", "--hold-min"},
                                                                {"holdMax", "--hold-max"},
                                                                {"stepTime", "--step-time"},
                                                                {"fMin", "--fmin"},
                                                                {"fMax", "--fmax"},
                                                                {"no harmonic", "--fmin/--fmax"}};
  for (const auto& [field, option] : kFields) {
    const std::size_t n = std::char_traits<char>::length(field);
    if (message.compare(0, n, field) == 0 && (message.size() == n || !std::isalnum(message[n])))
      return std::string(option) + ": " + message;
  }
  return message;
}

}  // namespace

Result<TimeSeries> generateSignal(const ExcitationSpec& spec, const std::string& name,
                                  const std::string& unit) {
  Result<TimeSeries> series = generateExcitation(spec, name, unit);
  if (!series) return Error{withOptionName(series.message())};
  return series;
}

std::string signalOptionsUsage() {
  return R"(  --signal      prbs: maximum-length LFSR sequence switching between --min and --max
                mlprbs: multi-level maximum-length sequence over GF(--levels): --levels
                       equally spaced levels from --min to --max, every one visited
                aprbs: random steps, levels uniform in [--min, --max], held --hold-min to
                       --hold-max seconds
                step: --min until --step-time (default a tenth of the record), then --max
                multisine: random-phase sines at the record's harmonics in [--fmin, --fmax],
                       scaled to span [--min, --max]
  --min, --max  levels in the plant's input units
  --hold-min, --hold-max   APRBS hold times in seconds (default 1 and 5)
  --seed K      seed of the random choices and of the PRBS start state (default 1)
  --register N  PRBS register length 2..32 (default: shortest whose period covers the record)
  --clock N     PRBS samples per bit, multi-level PRBS per symbol (default 1)
  --levels Q    multi-level PRBS levels: 3, 5 or 7 (default 5)
  --fmin, --fmax  multisine band in Hz (default: 1/(N ts) to a quarter of 1/ts)
)";
}

}  // namespace airmotor::cli
