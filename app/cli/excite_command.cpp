#include <QJsonDocument>
#include <QJsonObject>
#include <QString>
#include <cctype>
#include <string>
#include <utility>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/signal_options.h"
#include "io/csv.h"
#include "signal/excitation.h"
#include "signal/excitation_spec.h"

namespace airmotor::cli {

std::string exciteUsage() {
  return R"(usage: airmotor excite --signal prbs|mlprbs|aprbs|step|multisine [--samples N] [--ts S]
                      [--min A] [--max B] [--hold-min S] [--hold-max S] [--seed K]
                      [--register N] [--clock N] [--levels Q] [--step-time S] [--fmin HZ] [--fmax HZ]
                      [--name COL] [--unit UNIT] [--json] --out FILE.csv

Writes an excitation signal as CSV with the columns t,COL (default t,u).
)" + signalOptionsUsage() +
         R"(  --samples N   number of samples (default 1000)
  --ts S        sample time in seconds (default 0.055)
  --min, --max  default -1 and 1
  --name COL, --unit UNIT   the column's name (default u) and unit
  --json        print one JSON object describing the signal written
)";
}

int runExcite(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err) {
  OptionSpec spec{{"samples", "ts", "name", "unit", "out"}, {"json", "help"}};
  spec.values.insert(signalOptionNames().begin(), signalOptionNames().end());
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

  ExcitationSpec s;
  if (Status st = readSignalOptions(args, s); !st) return usageError(st.message());
  Result<long long> samples = args.integer("samples", s.samples, 1, 1'000'000'000);
  if (!samples) return usageError(samples.message());
  s.samples = *samples;
  Result<double> ts = args.number("ts", s.ts);
  if (!ts) return usageError(ts.message());
  s.ts = *ts;
  if (s.ts <= 0) return usageError("--ts: expected a positive number of seconds");
  Result<std::string> path = args.required("out");
  if (!path) return usageError(path.message());
  Result<std::string> name = args.text("name", "u");
  if (!name) return usageError(name.message());
  Result<std::string> unit = args.text("unit", "");
  if (!unit) return usageError(unit.message());

  Result<TimeSeries> series = generateSignal(s, *name, *unit);
  if (!series) return usageError(series.message());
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
                  {"signal", QString::fromUtf8(signalKindName(s.kind).data())},
                  {"samples", double(written.size())},
                  {"ts", written.ts()},
                  {"duration", duration},
                  {"seed", double(s.seed)},
                  {"min", u.minCoeff()},
                  {"max", u.maxCoeff()},
                  {"mean", u.mean()},
                  {"out", QString::fromStdString(*path)}};
    if (s.kind == SignalKind::Prbs || s.kind == SignalKind::MultilevelPrbs) {
      const PrbsPeriod period = prbsPeriod(s);
      o.insert("register_length", period.registerLength);
      o.insert("period_samples", period.samples);
    }
    out << QJsonDocument(o).toJson(QJsonDocument::Compact).toStdString() << '\n';
  } else {
    out << "wrote " << written.size() << " samples (" << duration << " s) of "
        << signalKindName(s.kind) << " to " << *path << '\n';
  }
  return kSuccess;
}

}  // namespace airmotor::cli
