#include "cli/data_options.h"

#include <limits>

#include <QString>

#include "io/csv.h"
#include "io/mat_file.h"

namespace airmotor::cli {

const std::set<std::string>& dataOptionNames() {
  static const std::set<std::string> names{"u", "y", "t", "ts"};
  return names;
}

Result<TimeSeries> readDataOption(const Args& args, const std::string& option) {
  Result<std::string> path = args.required(option);
  if (!path) return path.error();
  CsvReadOptions read;
  read.inputColumns.clear();
  const std::string inputs = args.value("u").value_or("u");
  for (std::size_t start = 0; start <= inputs.size();) {
    const std::size_t comma = std::min(inputs.find(',', start), inputs.size());
    if (comma == start) return Error{"--u: an empty column name in '" + inputs + "'"};
    read.inputColumns.push_back(inputs.substr(start, comma - start));
    start = comma + 1;
  }
  read.outputColumns = {args.value("y").value_or("y")};
  read.timeColumn = args.value("t").value_or("");
  Result<double> ts = args.number("ts", 0.0);
  if (!ts) return ts.error();
  if (args.has("ts") && *ts <= 0) return Error{"--ts: expected a positive number of seconds"};
  read.ts = *ts;
  // A .mat file (by its suffix) is read with the same column options as a CSV file.
  const QString file = QString::fromStdString(*path);
  return isMatPath(file) ? readMat(file, read) : readCsv(file, read);
}

Result<DataSplit> readDataParts(const Args& args, bool& usage) {
  usage = true;
  if (args.has("validation") && args.has("split"))
    return Error{"give --validation FILE or --split F, not both"};
  Result<double> split = args.number("split", 0.5);
  if (!split || *split <= 0 || *split >= 1)
    return Error{"--split: expected a fraction between 0 and 1"};
  Result<TimeSeries> data = readDataOption(args, "data");
  if (!data) {
    usage = data.message().rfind("--", 0) == 0;
    return data.error();
  }
  usage = false;
  if (!args.has("validation")) return splitByFraction(*data, *split);
  Result<TimeSeries> test = readDataOption(args, "validation");
  if (!test) return test.error();
  return splitByRecords(*data, *test);
}

double splitShareOf(const Args& args) {
  if (args.has("validation")) return std::numeric_limits<double>::quiet_NaN();
  Result<double> split = args.number("split", 0.5);
  return split ? *split : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace airmotor::cli
