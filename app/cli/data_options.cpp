#include "cli/data_options.h"

#include <cmath>
#include <limits>
#include <tuple>

#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>
#include <QString>
#include <algorithm>
#include <vector>

#include "io/mat_file.h"

namespace airmotor::cli {

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names)
    out += (out.empty() ? "" : ", ") + n;
  return out;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// The read options as the command line gives them; a role it leaves open stays empty (the time
// column "" either way: the reader's default).
Result<CsvReadOptions> givenOptions(const Args& args) {
  CsvReadOptions read;
  read.inputColumns.clear();
  read.outputColumns.clear();
  // --u a,b and --y a,b: several inputs, several outputs.
  for (const auto& [option, columns] :
       {std::pair{"u", &read.inputColumns}, std::pair{"y", &read.outputColumns}}) {
    const std::optional<std::string> list = args.value(option);
    if (!list) continue;
    for (std::size_t start = 0; start <= list->size();) {
      const std::size_t comma = std::min(list->find(',', start), list->size());
      if (comma == start)
        return Error{std::string("--") + option + ": an empty column name in '" + *list + "'"};
      columns->push_back(list->substr(start, comma - start));
      start = comma + 1;
    }
  }
  read.timeColumn = args.value("t").value_or("");
  Result<double> ts = args.number("ts", 0.0);
  if (!ts) return ts.error();
  if (args.has("ts") && *ts <= 0) return Error{"--ts: expected a positive number of seconds"};
  read.ts = *ts;
  if (std::optional<std::string> rule = args.value("resample")) {
    if (*rule == "linear")
      read.resample = Resampling::Linear;
    else if (*rule == "zoh")
      read.resample = Resampling::ZeroOrderHold;
    else
      return Error{"--resample: expected linear or zoh, got '" + *rule + "'"};
  }
  return read;
}

// "the input could be any of a, b (give --u COL[,COL...])", or that none is left.
std::string unsure(const char* role, const ColumnGuess& guess, const char* option) {
  if (guess.candidates.empty())
    return std::string("no column is left for the ") + role + " (give " + option + ")";
  return std::string("the ") + role + " could be any of " + joined(guess.candidates) + " (give " +
         option + ")";
}

// A name given on the command line that the header lacks stands for the one column that is the
// name with a unit suffix (--y y1 takes y1_rpm, as columnUnit reads units); several such columns
// are refused with the candidates. Says in `resolved` whether any name was taken so.
Status unitSuffixedNames(std::vector<std::string>& names, const std::vector<std::string>& columns,
                         const std::string& path, const char* option, bool& resolved) {
  CsvHeader bare;  // names only: a unit from the name's suffix, not from '# unit.' lines
  bare.columns = columns;
  for (std::string& name : names) {
    if (contains(columns, name)) continue;
    std::vector<std::string> found;
    for (const std::string& c : columns)
      if (c.size() > name.size() + 1 && c.compare(0, name.size(), name) == 0 &&
          c[name.size()] == '_' && columnUnit(bare, c) == c.substr(name.size() + 1))
        found.push_back(c);
    if (found.size() > 1)
      return Error{path + ": --" + option + " " + name + " could be any of " + joined(found) +
                   " (give the whole name)"};
    if (found.size() == 1) {
      name = found.front();
      resolved = true;
    }
  }
  return {};
}

}  // namespace

const std::set<std::string>& dataOptionNames() {
  static const std::set<std::string> names{"u", "y", "t", "ts", "resample"};
  return names;
}

std::string dataOptionsUsage() {
  return R"(Columns: --u COL[,COL...] inputs, --y COL output (train and validate: --y COL,COL...
several, a model per output in one file), --t COL time column, --ts S sample time
(needed when the file has neither a time column nor a '# ts=' line). Without them the columns
u, y and t are taken when the file has them, else those the import dialog guesses (u_V, y_V,
t_s, ...), and a line on stderr says which ("FILE: using u_V as input, y_V as output, t_s as
time"); when the names do not tell (several candidates for a role, or none), the command
stops with exit code 2, listing the candidates and the option to give. A .mat file's
variables are chosen the same way. A name given without its unit suffix takes the column with
it (--y y1 for y1_rpm). With --validation, its file is read with the columns
chosen on --data.
  --resample R  an irregular time column (or one disagreeing with --ts) put onto a regular grid
                at --ts, else at the median step: linear (interpolated) or zoh (each sample
                held until the next); without it such a file is refused
)";
}

Result<CsvReadOptions> dataColumns(const Args& args, const std::string& path, std::string& notice,
                                   bool& usage, const ModelDefaults& model) {
  notice.clear();
  usage = true;
  Result<CsvReadOptions> given = givenOptions(args);
  if (!given) return given.error();
  CsvReadOptions read = std::move(given).value();
  // The model's own columns stand in for --u and --y it was not given.
  const bool modelInputs = model.data && !args.has("u") && !model.data->inputColumns.empty();
  const bool modelOutputs = model.data && !args.has("y") && !model.data->outputColumns.empty();
  if (modelInputs) read.inputColumns = model.data->inputColumns;
  if (modelOutputs) read.outputColumns = model.data->outputColumns;
  const bool hasU = args.has("u") || modelInputs;
  const bool hasY = args.has("y") || modelOutputs;
  const bool modelTs = model.data && !args.has("ts") && model.data->ts > 0.0;

  const QString file = QString::fromStdString(path);
  Result<CsvHeader> header = isMatPath(file) ? readMatHeader(file) : readCsvHeader(file);
  if (!header) {
    usage = false;
    return header.error();
  }
  const std::vector<std::string>& columns = header->columns;
  bool guessed = false;
  for (const auto& [given, names, option] : {std::tuple{args.has("u"), &read.inputColumns, "u"},
                                             std::tuple{args.has("y"), &read.outputColumns, "y"}}) {
    if (!given) continue;
    if (Status s = unitSuffixedNames(*names, columns, path, option, guessed); !s)
      return Error{s.message()};
  }
  if (args.has("t")) {
    std::vector<std::string> time{read.timeColumn};
    if (Status s = unitSuffixedNames(time, columns, path, "t", guessed); !s)
      return Error{s.message()};
    read.timeColumn = time.front();
  }
  for (const auto& [taken, names, role, option] :
       {std::tuple{modelInputs, &read.inputColumns, "an input", "--u COL[,COL...]"},
        std::tuple{modelOutputs, &read.outputColumns, "the output", "--y COL"}}) {
    if (!taken) continue;
    for (const std::string& c : *names)
      if (!contains(columns, c))
        return Error{path + ": has no column '" + c + "', " + role + " of the data " + model.file +
                     " was trained on (give " + option +
                     " to take another); the header has: " + joined(columns)};
  }
  // The roles still open are guessed among the columns no option took.
  CsvHeader rest = *header;
  rest.columns.clear();
  for (const std::string& c : columns)
    if (!contains(read.inputColumns, c) && !contains(read.outputColumns, c) && c != read.timeColumn)
      rest.columns.push_back(c);
  const ColumnRoles roles = guessColumnRoles(rest);

  std::vector<std::string> problems;
  const bool neitherNamed = !hasU && !hasY && roles.input.byPosition &&
                            roles.input.candidates == roles.output.candidates &&
                            !roles.input.sure() && !contains(rest.columns, "u") &&
                            !contains(rest.columns, "y");
  if (neitherNamed)
    problems.push_back(
        "no column is named as an input or an output (u..., y..., ...input..., "
        "...output...), and the input and the output could be any of " +
        joined(roles.input.candidates) + " (give --u COL[,COL...] and --y COL)");
  if (!hasU && !neitherNamed) {
    if (contains(rest.columns, "u")) {
      read.inputColumns = {"u"};
    } else if (roles.input.sure()) {
      read.inputColumns = {roles.input.column};
      guessed = true;
    } else {
      problems.push_back(unsure("input", roles.input, "--u COL[,COL...]"));
    }
  }
  if (!hasY && !neitherNamed) {
    if (contains(rest.columns, "y")) {
      read.outputColumns = {"y"};
    } else if (roles.output.sure()) {
      read.outputColumns = {roles.output.column};
      guessed = true;
    } else {
      problems.push_back(unsure("output", roles.output, "--y COL"));
    }
  }
  // The time column is optional: none found leaves the sample time to --ts or the file; the
  // reader takes "t" itself when the file has it.
  if (!args.has("t") && !contains(rest.columns, "t") && !roles.time.column.empty()) {
    if (roles.time.sure()) {
      read.timeColumn = roles.time.column;
      guessed = true;
    } else {
      problems.push_back(unsure("time column", roles.time, "--t COL"));
    }
  }
  if (!problems.empty()) {
    std::string message = path + ": cannot tell which columns to take: ";
    for (std::size_t i = 0; i < problems.size(); ++i)
      message += (i ? "; " : "") + problems[i];
    return Error{message + "; the header has: " + joined(columns)};
  }
  const std::string time = !read.timeColumn.empty()      ? read.timeColumn
                           : contains(rest.columns, "t") ? std::string("t")
                                                         : std::string();
  // The model's sample time where the file gives none (neither a time column nor '# ts=').
  if (modelTs && time.empty() && !header->metadata.count("ts")) read.ts = model.data->ts;
  if (guessed || modelInputs || modelOutputs) {
    notice = path + ": using " + joined(read.inputColumns) +
             (read.inputColumns.size() == 1 ? " as input, " : " as inputs, ") +
             joined(read.outputColumns) +
             (read.outputColumns.size() == 1 ? " as output, " : " as outputs, ") +
             (time.empty() ? std::string("no time column") : time + " as time") +
             (modelInputs || modelOutputs ? " (the columns of " + model.file + ")" : "");
  }
  usage = false;
  return read;
}

Result<TimeSeries> readDataOption(const Args& args, const std::string& option,
                                  std::ostream& notices, bool& usage) {
  usage = true;
  Result<std::string> path = args.required(option);
  if (!path) return path.error();
  std::string notice;
  Result<CsvReadOptions> read = dataColumns(args, *path, notice, usage);
  if (!read) return read.error();
  if (!notice.empty()) notices << notice << '\n';
  // A .mat file (by its suffix) is read with the same column options as a CSV file.
  const QString file = QString::fromStdString(*path);
  return isMatPath(file) ? readMat(file, *read) : readCsv(file, *read);
}

Result<std::vector<std::string>> dataFiles(const Args& args, const std::string& option) {
  std::vector<std::string> files;
  for (const std::string& value : args.values(option)) {
    const QString path = QString::fromStdString(value);
    const QFileInfo info(path);
    const bool pattern = value.find_first_of("*?[") != std::string::npos;
    if (info.isDir() || (pattern && !info.exists())) {
      // The folder's data files, or those of the pattern's folder that match it.
      const QString folder = info.isDir() ? path : info.path();
      if (!info.isDir() && folder.contains(QRegularExpression(QStringLiteral("[*?\\[]"))))
        return Error{"--" + option + " '" + value +
                     "': a pattern may only stand in the file name, not in a folder's"};
      const QRegularExpression match =
          info.isDir() ? QRegularExpression()
                       : QRegularExpression::fromWildcard(info.fileName(), Qt::CaseSensitive);
      std::vector<std::string> found;
      for (const QString& name : QDir(folder).entryList(QDir::Files | QDir::Readable)) {
        if (info.isDir()) {
          const QString suffix = QFileInfo(name).suffix().toLower();
          if (suffix != "csv" && suffix != "tsv" && suffix != "mat") continue;
        } else if (!match.match(name).hasMatch()) {
          continue;
        }
        // A pattern without a folder names its files without one, as the shell would.
        const bool bare = !info.isDir() && !value.empty() && value.find('/') == std::string::npos;
        found.push_back(bare ? name.toStdString() : QDir(folder).filePath(name).toStdString());
      }
      std::sort(found.begin(), found.end());
      if (found.empty())
        return Error{"--" + option + " '" + value + "': " +
                     (info.isDir() ? "the folder holds no data file (.csv, .tsv, .mat)"
                                   : "no file matches the pattern")};
      files.insert(files.end(), found.begin(), found.end());
      continue;
    }
    files.push_back(value);
  }
  return files;
}

bool severalRecords(const Args& args) {
  for (const char* option : {"data", "validation"}) {
    Result<std::vector<std::string>> files = dataFiles(args, option);
    if (files && files->size() > 1) return true;
  }
  return false;
}

std::string recordOptionsUsage() {
  return R"(Several records: --data and --validation may be given more than once, each with one or more
files (--data run1.csv --data run2.csv, or --data run*.csv as the shell expands it), a folder
(its .csv, .tsv and .mat files in name order) or a quoted pattern ('runs/run*.csv'). They are
records of one experiment set, each with its own initial conditions: no regressor, free run,
k-step run or correlation lag crosses from one into the next, and the errors are pooled over
the scored samples of all of them. --split takes the first share of their samples laid end to
end (whole records first; the record where the cut falls is cut in two), --holdout the last
share of the estimation part the same way. Every file is read with the columns chosen on the
first; a file without them, or with other units or a sample time more than 0.1 % off, is
refused, naming it (docs/validation.md section 6).
)";
}

namespace {

// The records of the files `paths` read with `read`, each named by its path: a file after the
// first that lacks a chosen column is refused naming it, the column and the first file.
Result<RecordSet> readRecordFiles(const std::vector<std::string>& paths, const CsvReadOptions& read,
                                  const std::string& firstFile) {
  std::vector<Record> records;
  for (const std::string& name : paths) {
    const QString file = QString::fromStdString(name);
    if (name != firstFile) {
      Result<CsvHeader> header = isMatPath(file) ? readMatHeader(file) : readCsvHeader(file);
      if (!header) return header.error();
      for (const auto& [names, role] : {std::pair{&read.inputColumns, "an input"},
                                        std::pair{&read.outputColumns, "the output"}}) {
        for (const std::string& c : *names)
          if (!contains(header->columns, c))
            return Error{name + ": has no column '" + c + "', " + role + " taken on " + firstFile +
                         " (the records of one set share their columns); the header has: " +
                         joined(header->columns)};
      }
      if (!read.timeColumn.empty() && !contains(header->columns, read.timeColumn))
        return Error{name + ": has no column '" + read.timeColumn + "', the time column taken on " +
                     firstFile + " (the records of one set share their columns); the header has: " +
                     joined(header->columns)};
    }
    Result<TimeSeries> data = isMatPath(file) ? readMat(file, read) : readCsv(file, read);
    if (!data) return data.error();
    records.push_back(Record{std::move(data).value(), name, 0});
  }
  if (records.size() == 1) return RecordSet(std::move(records.front().data), paths.front());
  return RecordSet::create(std::move(records));
}

}  // namespace

Result<RecordSplit> readRecordParts(const Args& args, std::ostream& notices, bool& usage,
                                    const ModelDefaults& model) {
  usage = true;
  if (args.has("validation") && args.has("split"))
    return Error{"give --validation FILE or --split F, not both"};
  const double modelSplit =
      model.data && std::isfinite(model.data->split) ? model.data->split : 0.5;
  Result<double> split = args.number("split", modelSplit);
  if (!split || *split <= 0 || *split >= 1)
    return Error{"--split: expected a fraction between 0 and 1"};
  Result<std::string> path = args.required("data");
  if (!path) return path.error();
  Result<std::vector<std::string>> files = dataFiles(args, "data");
  if (!files) return files.error();
  for (const std::string& f : *files)
    if (f.empty()) return Error{"--data: the value is empty"};
  const std::string& first = files->front();
  std::string notice;
  Result<CsvReadOptions> read = dataColumns(args, first, notice, usage, model);
  if (!read) return read.error();
  if (!notice.empty()) notices << notice << '\n';
  Result<RecordSet> data = readRecordFiles(*files, *read, first);
  if (!data) return data.error();
  if (!args.has("validation")) return splitByFraction(*data, *split);
  Result<std::string> validation = args.required("validation");
  Result<std::vector<std::string>> tests =
      validation ? dataFiles(args, "validation")
                 : Result<std::vector<std::string>>(validation.error());
  if (!tests) {
    usage = true;
    return tests.error();
  }
  for (const std::string& f : *tests)
    if (f.empty()) {
      usage = true;
      return Error{"--validation: the value is empty"};
    }
  Result<RecordSet> test = readRecordFiles(*tests, *read, first);
  if (!test) return test.error();
  return splitByRecords(std::move(data).value(), std::move(test).value());
}

double splitShareOf(const Args& args) {
  if (args.has("validation")) return std::numeric_limits<double>::quiet_NaN();
  Result<double> split = args.number("split", 0.5);
  return split ? *split : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace airmotor::cli
