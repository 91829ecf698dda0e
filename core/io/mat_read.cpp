// Reading MATLAB .mat data files into a series (io/mat_file.h): the selection of variables,
// their timing and units, and the metadata.
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "io/csv_text.h"
#include "io/mat_detail.h"
#include "io/mat_file.h"
#include "io/time_steps.h"
#include "plant/actuator.h"
#include "signal/resample.h"

namespace airmotor {
namespace {

using csv_detail::number;
using csv_detail::percent;
using io_detail::Timing;
using mat_detail::cat;
using mat_detail::Fields;
using mat_detail::matlabName;
using mat_detail::OpenMat;
using mat_detail::openMat;
using mat_detail::readScalar;
using mat_detail::readStruct;
using mat_detail::readValues;
using mat_detail::refusal;
using mat_detail::VarInfo;

std::string variableList(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) {
    if (!out.empty()) out.append(", ");
    out.append(n);
  }
  return out.empty() ? std::string("no variables") : out;
}

// Timing, judged as the CSV reader judges a time column (io_detail::judgeSteps), with elements
// instead of lines.
Result<Timing> timingFromVector(const std::string& file, const CsvReadOptions& options,
                                const std::string& name, const std::string& unit,
                                Eigen::VectorXd& t, std::optional<double> fileTs,
                                std::optional<double> fileT0) {
  const std::string where = cat({file, ": time variable '", name, "': "});
  if (!io_detail::toSeconds(unit, t))
    return Error{cat({where, "unit '", unit, "' is not a time unit (s, ms, us, ns, min, h)"})};

  if (const Eigen::Index k = io_detail::firstNotAfter(t); k > 0)
    return Error{cat({where, "element ", std::to_string(k + 1), " (", number(t[k]),
                      " s) is not after element ", std::to_string(k), " (", number(t[k - 1]),
                      " s); time must increase strictly"})};
  double declared = 0.0;
  std::string declaredWhat;
  if (options.ts > 0.0) {
    declared = options.ts;
    declaredWhat = cat({"the given sample time ts=", number(options.ts), " s (--ts)"});
  } else if (fileTs) {
    declared = *fileTs;
    declaredWhat = cat({"the variable ts=", number(*fileTs), " s"});
  }
  const double tol = options.jitterTolerance;
  const io_detail::StepJudgement judged =
      io_detail::judgeSteps(t, declared, fileT0, tol, options.resample != Resampling::Off);
  const io_detail::TimeSteps& steps = judged.steps;
  switch (judged.problem) {
    case io_detail::StepJudgement::None:
      return judged.timing;
    case io_detail::StepJudgement::NoSampleTime:
      return Error{cat({where,
                        "a single sample gives no sample time; give one (--ts S or a "
                        "scalar variable ts)"})};
    case io_detail::StepJudgement::Irregular:
      return Error{cat({where, "irregular time steps: they range from ", number(steps.min),
                        " s to ", number(steps.max), " s around the median ", number(steps.median),
                        " s; the worst, ending at element ", std::to_string(steps.worst + 2),
                        ", deviates from the median by ", percent(steps.worstDeviation),
                        " (tolerance ", percent(tol),
                        "). To read it, resample it onto a regular grid: give --resample linear "
                        "(interpolate) or --resample zoh (hold each sample) on the command line, "
                        "or tick \"Resample to a regular grid\" in the Open dialog"})};
    case io_detail::StepJudgement::Disagrees:
      return Error{
          cat({where, declaredWhat, " disagrees with the time variable, whose step is ",
               number(steps.mean), " s (by ", percent(std::abs(declared - steps.mean) / steps.mean),
               ", tolerance ", percent(tol), ")"})};
    case io_detail::StepJudgement::FirstTimeDiffers:
      return Error{cat({where, "the variable t0=", number(*fileT0),
                        " disagrees with the first time ", number(judged.timing.t0), " s"})};
  }
  return judged.timing;
}

// The metadata key a field of the struct `metadata` stands for: the workbench's own dotted keys
// (the actuator's, issue 19) come back under their names, which matlabName() wrote as
// `actuator_min` ...; any other field is its own key.
std::string metadataKey(const std::string& field) {
  for (const char* key : {kActuatorMinKey, kActuatorMaxKey, kActuatorRestKey})
    if (field == matlabName(key)) return key;
  return field;
}

// The metadata read from a file as a map, its actuator checked (plant/actuator.h): a malformed
// one is an error naming the file and the field.
Result<std::map<std::string, std::string>> metadataMap(const Fields& fields,
                                                       const std::string& file) {
  std::map<std::string, std::string> map;
  for (const auto& [field, value] : fields) {
    const std::string key = metadataKey(field);
    if (!csv_detail::isReservedKey(key)) map[key] = value;
  }
  std::string faulty;
  if (Result<std::optional<Actuator>> a = readActuator(map, &faulty); !a)
    return Error{
        cat({file, ": variable 'metadata', field '", matlabName(faulty), "': ", a.message()})};
  return map;
}

}  // namespace

Result<TimeSeries> readMat(const QString& path, const CsvReadOptions& options) {
  const std::string file = path.toStdString();
  if (!std::isfinite(options.ts) || options.ts < 0.0)
    return Error{cat({file,
                      ": CsvReadOptions::ts must be 0 (not given) or a positive number of "
                      "seconds, got ",
                      number(options.ts)})};
  if (!std::isfinite(options.jitterTolerance) || options.jitterTolerance < 0.0)
    return Error{cat({file, ": CsvReadOptions::jitterTolerance must be a non-negative fraction"})};
  Result<OpenMat> opened = openMat(path, file);
  if (!opened) return opened.error();
  OpenMat& open = *opened;

  // The selection, with the CSV reader's rules (csv_columns.cpp): inputs, outputs, then time.
  enum Role { Input, Output, Time };
  const char* roleNames[] = {"input", "output", "time"};
  std::vector<std::pair<std::string, Role>> chosen;
  auto pick = [&](const std::string& name, Role role) -> Status {
    if (name.empty())
      return Error{cat({file, ": an empty ", roleNames[role], " variable name was selected"})};
    for (const auto& [other, otherRole] : chosen)
      if (other == name)
        return Error{cat({file, ": variable '", name, "' selected twice (as ", roleNames[otherRole],
                          " and as ", roleNames[role], ")"})};
    if (!open.find(name))
      return Error{
          cat({file, ": no variable '", name, "' (it has: ", variableList(open.names()), ")"})};
    chosen.emplace_back(name, role);
    return {};
  };
  for (const std::string& name : options.inputColumns)
    if (Status st = pick(name, Input); !st) return Error{st.message()};
  for (const std::string& name : options.outputColumns)
    if (Status st = pick(name, Output); !st) return Error{st.message()};
  if (chosen.empty()) return Error{cat({file, ": no input or output variable selected"})};
  std::string timeName = options.timeColumn;
  if (timeName.empty() && open.find("t") &&
      std::none_of(chosen.begin(), chosen.end(), [](const auto& c) { return c.first == "t"; }))
    timeName.push_back('t');  // (not `= "t"`: a false -Wrestrict in GCC 12)
  if (!timeName.empty())
    if (Status st = pick(timeName, Time); !st) return Error{st.message()};

  // Shapes and lengths first, from the directory, so that nothing is read from a file that
  // would fail anyway.
  const VarInfo* first = nullptr;
  for (const auto& [name, role] : chosen) {
    const VarInfo& v = *open.find(name);
    if (std::optional<std::string> why = refusal(v, false))
      return Error{cat({file, ": variable '", name, "' ", *why})};
    if (!first)
      first = &v;
    else if (v.elements() != first->elements())
      return Error{cat({file, ": variable '", name, "' has ", std::to_string(v.elements()),
                        " elements, '", first->name, "' has ", std::to_string(first->elements())})};
  }
  // ts and t0 are the file's sample time and first time unless they are selected as signals.
  const auto selected = [&](const char* name) {
    return std::any_of(chosen.begin(), chosen.end(),
                       [&](const auto& c) { return c.first == name; });
  };
  std::optional<double> fileTs, fileT0;
  if (!selected("ts")) {
    Result<std::optional<double>> ts = readScalar(open, "ts", file, true);
    if (!ts) return ts.error();
    fileTs = *ts;
  }
  if (!selected("t0")) {
    Result<std::optional<double>> t0 = readScalar(open, "t0", file, false);
    if (!t0) return t0.error();
    fileT0 = *t0;
  }

  // Units: a struct `units` (as a CSV file's '# unit.NAME=' lines), else the names' suffixes.
  Result<Fields> units = readStruct(open, "units", file);
  if (!units) return units.error();
  Result<Fields> metadata = readStruct(open, "metadata", file);
  if (!metadata) return metadata.error();
  CsvHeader names;  // for columnUnit
  for (const auto& c : chosen)
    names.columns.push_back(c.first);
  for (const auto& [key, value] : *units)
    names.metadata[cat({"unit.", key})] = value;
  std::vector<Channel> inputs, outputs;
  Eigen::VectorXd time;
  for (const auto& [name, role] : chosen) {
    Result<Eigen::VectorXd> values = readValues(open, *open.find(name), file);
    if (!values) return values.error();
    if (role == Time) {
      time = std::move(*values);
      continue;
    }
    Channel c{name, columnUnit(names, name), std::move(*values)};
    (role == Input ? inputs : outputs).push_back(std::move(c));
  }

  Timing timing;
  if (!timeName.empty()) {
    Result<Timing> t = timingFromVector(file, options, timeName, columnUnit(names, timeName), time,
                                        fileTs, fileT0);
    if (!t) return t.error();
    timing = *t;
  } else {
    timing.ts = options.ts > 0.0 ? options.ts : fileTs.value_or(0.0);
    timing.t0 = fileT0.value_or(0.0);
    if (timing.ts <= 0.0)
      return Error{cat({file,
                        ": no time variable ('t' is not in the file and none was selected) and "
                        "no sample time: give one (--ts S on the command line or a scalar "
                        "variable ts in the file), or select the time variable"})};
  }
  if (timing.resample) {
    std::vector<Channel*> all;
    for (Channel& c : inputs)
      all.push_back(&c);
    for (Channel& c : outputs)
      all.push_back(&c);
    Eigen::MatrixXd values(time.size(), static_cast<Eigen::Index>(all.size()));
    for (std::size_t j = 0; j < all.size(); ++j)
      values.col(static_cast<Eigen::Index>(j)) = all[j]->values;
    Result<Eigen::MatrixXd> grid = options.resample == Resampling::ZeroOrderHold
                                       ? holdOnGrid(time, values, timing.ts)
                                       : interpolateOnGrid(time, values, timing.ts);
    if (!grid) return Error{cat({file, ": cannot resample: ", grid.message()})};
    for (std::size_t j = 0; j < all.size(); ++j)
      all[j]->values = grid->col(static_cast<Eigen::Index>(j));
  }
  // Metadata first on an empty series, so that each withMetadata copies no samples.
  Result<TimeSeries> base = TimeSeries::create(timing.ts, {}, {}, timing.t0);
  if (!base) return Error{cat({file, ": ", base.message()})};
  TimeSeries series = std::move(*base);
  Result<std::map<std::string, std::string>> keys = metadataMap(*metadata, file);
  if (!keys) return keys.error();
  for (const auto& [key, value] : *keys)
    series = series.withMetadata(key, value);
  Result<TimeSeries> made = series.withChannels(std::move(inputs), std::move(outputs));
  if (!made) return Error{cat({file, ": ", made.message()})};
  return made;
}

Result<CsvHeader> readMatHeader(const QString& path) {
  const std::string file = path.toStdString();
  Result<OpenMat> opened = openMat(path, file);
  if (!opened) return opened.error();
  CsvHeader header;
  header.headerLine = 0;
  Result<Fields> units = readStruct(*opened, "units", file);
  if (!units) return units.error();
  for (const auto& [key, value] : *units)
    header.metadata[cat({"unit.", key})] = value;
  Result<Fields> metadata = readStruct(*opened, "metadata", file);
  if (!metadata) return metadata.error();
  Result<std::map<std::string, std::string>> keys = metadataMap(*metadata, file);
  if (!keys) return keys.error();
  for (const auto& [key, value] : *keys)
    header.metadata[key] = value;
  for (const VarInfo& v : opened->vars) {
    if (refusal(v, false)) continue;
    if (v.elements() >= 2) {
      header.columns.push_back(v.name);
    } else if (v.name == "ts" || v.name == "t0") {
      Result<std::optional<double>> x = readScalar(*opened, v.name, file, v.name == "ts");
      if (!x) return x.error();
      header.metadata[v.name] = number(**x);
    }
  }
  return header;
}

}  // namespace airmotor
