#include <QJsonDocument>
#include <QJsonObject>
#include <QString>
#include <cctype>
#include <string>
#include <utility>

#include "cli/args.h"
#include "cli/commands.h"
#include "io/csv.h"
#include "signal/excitation.h"
#include "signal/excitation_spec.h"

namespace airmotor::cli {

std::string exciteUsage() {
  return R"(usage: airmotor excite --signal prbs|aprbs|step|multisine [--samples N] [--ts S]
                      [--min A] [--max B] [--hold-min S] [--hold-max S] [--seed K]
                      [--register N] [--clock N] [--step-time S] [--fmin HZ] [--fmax HZ]
                      [--name COL] [--unit UNIT] [--json] --out FILE.csv

Writes an excitation signal as CSV with the columns t,COL (default t,u).
  --signal      prbs: maximum-length LFSR sequence switching between --min and --max
                aprbs: random steps, levels uniform in [--min, --max], held --hold-min to
                       --hold-max seconds
                step: --min until --step-time (default a tenth of the record), then --max
                multisine: random-phase sines at the record's harmonics in [--fmin, --fmax],
                       scaled to span [--min, --max]
  --samples N   number of samples (default 1000)
  --ts S        sample time in seconds (default 0.055)
  --min, --max  levels in the plant's input units (default -1 and 1)
  --hold-min, --hold-max   APRBS hold times in seconds (default 1 and 5)
  --seed K      seed of the random choices and of the PRBS start state (default 1)
  --register N  PRBS register length 2..32 (default: shortest whose period covers the record)
  --clock N     PRBS samples per bit (default 1)
  --fmin, --fmax  multisine band in Hz (default: 1/(N ts) to a quarter of 1/ts)
  --json        print one JSON object describing the signal written
)";
}

namespace {

// The generators' validation messages start with the options field at fault; the command line
// user knows it by its option name, so the message is prefixed with that option.
std::string withOptionName(const std::string& message) {
  static const std::pair<const char*, const char*> kFields[] = {{"samples", "--samples"},
                                                                {"ts", "--ts"},
                                                                {"registerLength", "--register"},
                                                                {"clockPeriod", "--clock"},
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

int runExcite(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err) {
  const OptionSpec spec{{"signal", "samples", "ts", "min", "max", "hold-min", "hold-max", "seed",
                         "register", "clock", "step-time", "fmin", "fmax", "name", "unit", "out"},
                        {"json", "help"}};
  const auto usageError = [&err](const std::string& message) {
    err << "airmotor excite: " << message << '\n';
    return kUsage;
  };
  Result<Args> parsed = Args::parse(arguments, spec);
  if (!parsed) return usageError(parsed.message());
  const Args& args = *parsed;
  if (args.flag("help")) {
    out << exciteUsage();
    return kSuccess;
  }

  Result<std::string> signal = args.required("signal");
  if (!signal) return usageError(signal.message());
  const std::optional<SignalKind> kind = parseSignalKind(*signal);
  if (!kind)
    return usageError("--signal: expected prbs, aprbs, step or multisine, got '" + *signal + "'");

  ExcitationSpec s;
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
  for (Status st :
       {whole("samples", s.samples, 1, 1'000'000'000), num("ts", s.ts), num("min", s.min),
        num("max", s.max), num("hold-min", s.holdMin), num("hold-max", s.holdMax),
        num("step-time", s.stepTime), whole("register", s.registerLength, 2, 32),
        whole("clock", s.clockPeriod, 1, 1'000'000), num("fmin", s.fMin), num("fmax", s.fMax)}) {
    if (!st) return usageError(st.message());
  }
  Result<long long> seed = args.integer("seed", 1, 0, 9'007'199'254'740'991LL);
  if (!seed) return usageError(seed.message());
  s.seed = static_cast<std::uint64_t>(*seed);
  if (s.ts <= 0) return usageError("--ts: expected a positive number of seconds");
  if (args.has("step-time") && s.stepTime < 0)
    return usageError("--step-time: expected a time >= 0 s");
  Result<std::string> path = args.required("out");
  if (!path) return usageError(path.message());
  Result<std::string> name = args.text("name", "u");
  if (!name) return usageError(name.message());
  Result<std::string> unit = args.text("unit", "");
  if (!unit) return usageError(unit.message());

  Result<TimeSeries> series = generateExcitation(s, *name, *unit);
  if (!series) return usageError(withOptionName(series.message()));
  std::string command = "airmotor excite";
  for (const std::string& a : arguments)
    command += ' ' + a;
  const TimeSeries written = series->withMetadata("source", command);
  if (Status st = writeCsv(QString::fromStdString(*path), written); !st) {
    err << "airmotor excite: " << st.message() << '\n';
    return kFailure;
  }

  const double duration = double(written.size()) * written.ts();
  const Eigen::VectorXd& u = written.u();
  if (args.flag("json")) {
    QJsonObject o{{"command", "excite"},
                  {"signal", QString::fromStdString(*signal)},
                  {"samples", double(written.size())},
                  {"ts", written.ts()},
                  {"duration", duration},
                  {"seed", double(s.seed)},
                  {"min", u.minCoeff()},
                  {"max", u.maxCoeff()},
                  {"mean", u.mean()},
                  {"out", QString::fromStdString(*path)}};
    if (s.kind == SignalKind::Prbs) {
      PrbsOptions p;
      p.samples = s.samples;
      p.registerLength = s.registerLength;
      p.clockPeriod = s.clockPeriod;
      const int n = prbsRegisterLength(p);
      o.insert("register_length", n);
      o.insert("period_samples", double((1ull << n) - 1) * s.clockPeriod);
    }
    out << QJsonDocument(o).toJson(QJsonDocument::Compact).toStdString() << '\n';
  } else {
    out << "wrote " << written.size() << " samples (" << duration << " s) of " << *signal << " to "
        << *path << '\n';
  }
  return kSuccess;
}

}  // namespace airmotor::cli
