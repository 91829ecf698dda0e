// `airmotor export --data FILE --mat OUT.mat`: a data set as a MATLAB .mat file (DESIGN.md
// sections 5 and 6). runExport hands over to runExportData when --data is among its arguments.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/data_options.h"
#include "io/mat_file.h"

namespace airmotor::cli {

std::string exportDataUsage() {
  return R"(usage: airmotor export --data FILE.csv|FILE.mat [--u COL[,COL]] [--y COL] [--t COL] [--ts S]
                       [--resample linear|zoh] --mat OUT.mat [--mat-version 5|7.3] [--json]

Writes a data set as a MATLAB .mat file: the time vector t, one double column vector per input
and output named by its column, and the scalar sample time ts (in s), which MATLAB's load,
Octave and scipy.io.loadmat read, and every airmotor command reads back (--data OUT.mat).
  --mat-version V   5 (default, compressed) or 7.3 (HDF5)
  --json            print {"out", "version", "samples", "ts", "inputs", "outputs"}
)" + dataOptionsUsage();
}

int runExportData(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err) {
  OptionSpec spec{{"data", "mat", "mat-version"}, {"json", "help"}};
  spec.values.insert(dataOptionNames().begin(), dataOptionNames().end());
  const auto usageError = [&err](const std::string& message) {
    err << "airmotor export: " << message << '\n';
    return kUsage;
  };
  const auto failure = [&err](const std::string& message) {
    err << "airmotor export: " << message << '\n';
    return kFailure;
  };
  Result<Args> parsed = Args::parse(arguments, spec);
  if (!parsed) return usageError(parsed.message());
  const Args& args = *parsed;
  if (args.flag("help")) {
    out << exportDataUsage();
    return kSuccess;
  }
  Result<std::string> matPath = args.required("mat");
  if (!matPath) return usageError(matPath.message());
  if (!isMatPath(QString::fromStdString(*matPath)))
    return usageError("--mat: the file name must end in .mat, got '" + *matPath + "'");
  const std::string version = args.value("mat-version").value_or("5");
  MatWriteOptions write;
  if (version == "5") {
    write.version = MatVersion::V5;
  } else if (version == "7.3") {
    write.version = MatVersion::V7_3;
  } else {
    return usageError("--mat-version: expected 5 or 7.3, got '" + version + "'");
  }
  bool usage = false;
  Result<TimeSeries> data = readDataOption(args, "data", err, usage);
  if (!data) return usage ? usageError(data.message()) : failure(data.message());
  if (Status st = writeMat(QString::fromStdString(*matPath), *data, write); !st)
    return failure(st.message());

  if (args.flag("json")) {
    QJsonArray inputs, outputs;
    for (const Channel& c : data->inputs())
      inputs.append(QString::fromStdString(c.name));
    for (const Channel& c : data->outputs())
      outputs.append(QString::fromStdString(c.name));
    const QJsonObject result{{"out", QString::fromStdString(*matPath)},
                             {"version", QString::fromStdString(version)},
                             {"samples", static_cast<double>(data->size())},
                             {"ts", data->ts()},
                             {"inputs", inputs},
                             {"outputs", outputs}};
    out << QJsonDocument(result).toJson(QJsonDocument::Compact).toStdString() << '\n';
  } else {
    out << data->size() << " samples written to " << *matPath << " (MATLAB v" << version << ")\n";
  }
  return kSuccess;
}

}  // namespace airmotor::cli
