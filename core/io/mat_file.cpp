// MATLAB .mat data files through matio (io/mat_file.h).
#include "io/mat_file.h"

#include <matio.h>

#include <QFile>
#include <QFileInfo>
#include <QTemporaryFile>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "io/csv_text.h"
#include "io/csv_timing.h"
#include "io/time_steps.h"
#include "plant/actuator.h"
#include "signal/resample.h"

namespace airmotor {
namespace {

using csv_detail::number;
using csv_detail::percent;

// ---------------------------------------------------------------------------------------------
// matio plumbing

// matio reports problems through a global log function that prints to stderr by default; ours
// keeps the last message of the thread instead, for the error it leads to.
thread_local std::string lastMatioMessage;

void keepMatioMessage(int /*level*/, char* message) {
  lastMatioMessage = message ? message : "";
}

void quietMatio() {
  static std::once_flag once;
  std::call_once(once, [] { Mat_LogInitFunc("airmotor", &keepMatioMessage); });
  lastMatioMessage.clear();
}

// " (what matio said)", or "" when it said nothing.
std::string matioDetail() {
  if (lastMatioMessage.empty()) return {};
  std::string out = " (";
  out.append(lastMatioMessage);
  out.append(")");
  return out;
}

struct MatCloser {
  void operator()(mat_t* mat) const { Mat_Close(mat); }
};
struct VarFreer {
  void operator()(matvar_t* var) const { Mat_VarFree(var); }
};
using MatFile = std::unique_ptr<mat_t, MatCloser>;
using MatVar = std::unique_ptr<matvar_t, VarFreer>;

// ---------------------------------------------------------------------------------------------
// Messages (appended, not chained with operator+, which GCC 12 wrongly flags with -Wrestrict)

std::string cat(std::initializer_list<std::string_view> parts) {
  std::string out;
  for (std::string_view p : parts)
    out.append(p);
  return out;
}

std::string variableList(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) {
    if (!out.empty()) out.append(", ");
    out.append(n);
  }
  return out.empty() ? std::string("no variables") : out;
}

// ---------------------------------------------------------------------------------------------
// Variables

// What the directory of a file says about one variable, before its data is read.
struct VarInfo {
  std::string name;
  matio_classes cls = MAT_C_EMPTY;
  std::vector<std::size_t> dims;
  bool complex = false;
  bool logical = false;

  std::size_t elements() const {
    std::size_t n = 1;
    for (std::size_t d : dims)
      n *= d;
    return dims.empty() ? 0 : n;
  }
  bool isVector() const {
    int big = 0;
    for (std::size_t d : dims)
      big += d != 1;
    return big <= 1;
  }
};

bool isNumericClass(matio_classes c) {
  switch (c) {
    case MAT_C_DOUBLE:
    case MAT_C_SINGLE:
    case MAT_C_INT8:
    case MAT_C_UINT8:
    case MAT_C_INT16:
    case MAT_C_UINT16:
    case MAT_C_INT32:
    case MAT_C_UINT32:
    case MAT_C_INT64:
    case MAT_C_UINT64:
      return true;
    default:
      return false;
  }
}

const char* className(matio_classes c) {
  switch (c) {
    case MAT_C_CELL:
      return "a cell array";
    case MAT_C_STRUCT:
      return "a struct";
    case MAT_C_OBJECT:
      return "an object";
    case MAT_C_CHAR:
      return "text (char)";
    case MAT_C_SPARSE:
      return "a sparse matrix";
    case MAT_C_FUNCTION:
      return "a function handle";
    case MAT_C_OPAQUE:
      return "an opaque object (string, table, ...)";
    default:
      return "not numeric";
  }
}

std::string dimsText(const std::vector<std::size_t>& dims) {
  std::string out;
  for (std::size_t d : dims) {
    if (!out.empty()) out.append("x");
    out.append(std::to_string(d));
  }
  return out;
}

// Why variable `v` cannot be a signal, or nothing. `scalar`: it must hold exactly one value.
std::optional<std::string> refusal(const VarInfo& v, bool scalar) {
  if (v.complex) return std::string("is complex; data must be real");
  if (!isNumericClass(v.cls) && v.cls != MAT_C_EMPTY)
    return cat({"is ", className(v.cls), "; data must be a real numeric vector"});
  if (v.elements() == 0) return std::string("is empty");
  if (scalar && v.elements() != 1) return cat({"is a ", dimsText(v.dims), " array, not a scalar"});
  if (!v.isVector())
    return cat(
        {"is a ", dimsText(v.dims), " matrix, not a vector; save each signal as its own variable"});
  return std::nullopt;
}

template <class T>
void convert(const void* data, Eigen::VectorXd& out) {
  const T* p = static_cast<const T*>(data);
  for (Eigen::Index k = 0; k < out.size(); ++k)
    out[k] = static_cast<double>(p[k]);
}

// An open file and the directory of its variables.
struct OpenMat {
  MatFile mat;
  std::vector<VarInfo> vars;

  const VarInfo* find(const std::string& name) const {
    const auto it =
        std::find_if(vars.begin(), vars.end(), [&](const VarInfo& v) { return v.name == name; });
    return it == vars.end() ? nullptr : &*it;
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const VarInfo& v : vars)
      out.push_back(v.name);
    return out;
  }
};

Result<OpenMat> openMat(const QString& path, const std::string& file) {
  {
    QFile probe(path);
    if (!probe.open(QIODevice::ReadOnly))
      return csv_detail::fileError(path, "open", probe.errorString());
    if (probe.size() == 0) return Error{cat({file, ": the file is empty, not a MATLAB .mat file"})};
  }
  quietMatio();
  OpenMat open;
  open.mat.reset(Mat_Open(QFile::encodeName(path).constData(), MAT_ACC_RDONLY));
  if (!open.mat) return Error{cat({file, ": not a MATLAB .mat file (v4, v5/v7 or v7.3)"})};
  while (MatVar var{Mat_VarReadNextInfo(open.mat.get())}) {
    VarInfo info;
    info.name = var->name ? var->name : "";
    info.cls = var->class_type;
    info.dims.assign(var->dims, var->dims + std::max(var->rank, 0));
    info.complex = var->isComplex != 0;
    info.logical = var->isLogical != 0;
    if (!info.name.empty()) open.vars.push_back(std::move(info));
  }
  return open;
}

// The values of a numeric variable as doubles (`out` sized by the caller); false for another
// class.
bool toDoubles(const matvar_t* var, Eigen::VectorXd& out) {
  switch (var->class_type) {
    case MAT_C_DOUBLE:
      convert<double>(var->data, out);
      return true;
    case MAT_C_SINGLE:
      convert<float>(var->data, out);
      return true;
    case MAT_C_INT8:
      convert<mat_int8_t>(var->data, out);
      return true;
    case MAT_C_UINT8:
      convert<mat_uint8_t>(var->data, out);
      return true;
    case MAT_C_INT16:
      convert<mat_int16_t>(var->data, out);
      return true;
    case MAT_C_UINT16:
      convert<mat_uint16_t>(var->data, out);
      return true;
    case MAT_C_INT32:
      convert<mat_int32_t>(var->data, out);
      return true;
    case MAT_C_UINT32:
      convert<mat_uint32_t>(var->data, out);
      return true;
    case MAT_C_INT64:
      convert<mat_int64_t>(var->data, out);
      return true;
    case MAT_C_UINT64:
      convert<mat_uint64_t>(var->data, out);
      return true;
    default:
      return false;
  }
}

// The text of a char row vector (stored as UTF-8 or UTF-16), or nothing when `var` is not one.
std::optional<std::string> charText(const matvar_t* var) {
  if (!var || var->class_type != MAT_C_CHAR || var->isComplex || var->rank != 2) return {};
  if (var->dims[0] == 0 || var->dims[1] == 0) return std::string();
  if (var->dims[0] != 1 || !var->data) return {};
  const std::size_t n = var->dims[1];
  switch (var->data_type) {
    case MAT_T_UTF8:
    case MAT_T_UINT8:
    case MAT_T_INT8:
      return std::string(static_cast<const char*>(var->data), var->nbytes);
    case MAT_T_UINT16:
    case MAT_T_UTF16:
    case MAT_T_INT16:
      return QString::fromUtf16(static_cast<const char16_t*>(var->data), static_cast<qsizetype>(n))
          .toStdString();
    case MAT_T_UTF32:
    case MAT_T_UINT32:
    case MAT_T_INT32:
      return QString::fromUcs4(static_cast<const char32_t*>(var->data), static_cast<qsizetype>(n))
          .toStdString();
    default:
      return {};
  }
}

// Reads the data of variable `v` as doubles; checks that every value is finite.
Result<Eigen::VectorXd> readValues(OpenMat& open, const VarInfo& v, const std::string& file) {
  const std::string where = cat({file, ": variable '", v.name, "'"});
  MatVar var{Mat_VarRead(open.mat.get(), v.name.c_str())};
  if (!var || (!var->data && v.elements() > 0))
    return Error{cat({where, " cannot be read", matioDetail(), "; the file may be damaged"})};
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.elements()));
  if (!toDoubles(var.get(), out)) return Error{cat({where, " is ", className(var->class_type)})};
  for (Eigen::Index k = 0; k < out.size(); ++k) {
    if (!std::isfinite(out[k]))
      return Error{cat({where, ": element ", std::to_string(k + 1), " is ",
                        std::isnan(out[k]) ? "NaN"
                        : out[k] > 0       ? "Inf"
                                           : "-Inf",
                        "; every value must be a finite number"})};
  }
  return out;
}

// A scalar variable (ts, t0), or nothing when the file has none.
Result<std::optional<double>> readScalar(OpenMat& open, const std::string& name,
                                         const std::string& file, bool positive) {
  const VarInfo* v = open.find(name);
  if (!v) return std::optional<double>();
  if (std::optional<std::string> why = refusal(*v, true))
    return Error{cat({file, ": variable '", name, "' ", *why, " (it must hold the ",
                      name == "ts" ? "sample time" : "time of the first sample", " in s)"})};
  Result<Eigen::VectorXd> value = readValues(open, *v, file);
  if (!value) return value.error();
  const double x = (*value)[0];
  if (positive && !(x > 0.0))
    return Error{cat({file, ": variable '", name, "' is ", number(x),
                      "; the sample time must be a positive number of seconds"})};
  return std::optional<double>(x);
}

// The fields of the 1x1 struct variable `name` (units, metadata) as text, in file order; empty
// when the file has no struct of that name (a variable of another class is the user's own data).
// A field must be text or a real scalar (written as its shortest round-trip number).
using Fields = std::vector<std::pair<std::string, std::string>>;
Result<Fields> readStruct(OpenMat& open, const char* name, const std::string& file) {
  const VarInfo* v = open.find(name);
  if (!v || v->cls != MAT_C_STRUCT) return Fields();
  const std::string where = cat({file, ": variable '", name, "'"});
  if (v->elements() != 1)
    return Error{cat({where, " is a ", dimsText(v->dims), " struct array; expected a 1x1 struct"})};
  MatVar var{Mat_VarRead(open.mat.get(), name)};
  if (!var) return Error{cat({where, " cannot be read", matioDetail()})};
  Fields fields;
  const unsigned count = Mat_VarGetNumberOfFields(var.get());
  char* const* names = Mat_VarGetStructFieldnames(var.get());
  for (unsigned i = 0; i < count; ++i) {
    const matvar_t* f = Mat_VarGetStructFieldByIndex(var.get(), i, 0);
    const std::string field = names && names[i] ? names[i] : "";
    if (std::optional<std::string> text = charText(f)) {
      fields.emplace_back(field, *text);
      continue;
    }
    if (!f || std::any_of(f->dims, f->dims + std::max(f->rank, 0),
                          [](std::size_t d) { return d == 0; })) {
      fields.emplace_back(field, std::string());  // [] in MATLAB: a field never set
      continue;
    }
    Eigen::VectorXd x(1);
    const bool scalar = f && !f->isComplex && f->rank == 2 && f->dims[0] == 1 && f->dims[1] == 1 &&
                        f->data && toDoubles(f, x) && std::isfinite(x[0]);
    if (!scalar) return Error{cat({where, ": field '", field, "' is not text or a real scalar"})};
    fields.emplace_back(field, number(x[0]));
  }
  return fields;
}

// ---------------------------------------------------------------------------------------------
// Timing, as the CSV reader derives it from a time column (csv_timing.cpp, whose Timing it
// returns), with elements instead of lines.
using csv_detail::Timing;

Result<Timing> timingFromVector(const std::string& file, const CsvReadOptions& options,
                                const std::string& name, const std::string& unit,
                                Eigen::VectorXd& t, std::optional<double> fileTs,
                                std::optional<double> fileT0) {
  const std::string where = cat({file, ": time variable '", name, "': "});
  if (unit == "ms")
    t /= 1e3;
  else if (unit == "us" || unit == "\xC2\xB5s")
    t /= 1e6;
  else if (unit == "ns")
    t /= 1e9;
  else if (unit == "min")
    t *= 60.0;
  else if (unit == "h")
    t *= 3600.0;
  else if (!unit.empty() && unit != "s")
    return Error{cat({where, "unit '", unit, "' is not a time unit (s, ms, us, ns, min, h)"})};

  const Eigen::Index n = t.size();
  for (Eigen::Index k = 1; k < n; ++k) {
    if (!(t[k] > t[k - 1]))
      return Error{cat({where, "element ", std::to_string(k + 1), " (", number(t[k]),
                        " s) is not after element ", std::to_string(k), " (", number(t[k - 1]),
                        " s); time must increase strictly"})};
  }
  Timing timing;
  timing.t0 = t[0];
  double declared = 0.0;
  std::string declaredWhat;
  if (options.ts > 0.0) {
    declared = options.ts;
    declaredWhat = cat({"the given sample time ts=", number(options.ts), " s (--ts)"});
  } else if (fileTs) {
    declared = *fileTs;
    declaredWhat = cat({"the variable ts=", number(*fileTs), " s"});
  }
  if (n < 2) {
    if (declared <= 0.0)
      return Error{cat({where,
                        "a single sample gives no sample time; give one (--ts S or a "
                        "scalar variable ts)"})};
    timing.ts = declared;
    return timing;
  }
  // The same judgement of the steps as the CSV reader's (csv_timing.cpp).
  const io_detail::TimeSteps steps = io_detail::timeSteps(t);
  const double median = steps.median, minStep = steps.min, maxStep = steps.max;
  const Eigen::Index worst = steps.worst;
  const double worstDeviation = steps.worstDeviation;
  const double tol = options.jitterTolerance;
  const double mean = steps.mean;
  const bool disagrees = declared > 0.0 && std::abs(declared - mean) > tol * mean;
  if (options.resample && (worstDeviation > tol || disagrees)) {
    timing.ts = declared > 0.0 ? declared : median;
    timing.resample = true;
    return timing;
  }
  if (worstDeviation > tol)
    return Error{cat({where, "irregular time steps: they range from ", number(minStep), " s to ",
                      number(maxStep), " s around the median ", number(median),
                      " s; the worst, ending at element ", std::to_string(worst + 2),
                      ", deviates from the median by ", percent(worstDeviation), " (tolerance ",
                      percent(tol),
                      "). To read it, resample onto a regular grid (CsvReadOptions::resample, "
                      "or \"Resample to a regular grid\" in the Open dialog)"})};
  if (disagrees)
    return Error{cat({where, declaredWhat, " disagrees with the time variable, whose step is ",
                      number(mean), " s (by ", percent(std::abs(declared - mean) / mean),
                      ", tolerance ", percent(tol), ")"})};
  timing.ts = declared > 0.0 ? declared : mean;
  if (fileT0) {
    if (std::abs(*fileT0 - timing.t0) > tol * timing.ts)
      return Error{cat({where, "the variable t0=", number(*fileT0),
                        " disagrees with the first time ", number(timing.t0), " s"})};
    timing.t0 = *fileT0;
  }
  return timing;
}

// ---------------------------------------------------------------------------------------------
// Writing

bool isMatlabName(const std::string& name) {
  if (name.empty() || name.size() > 63) return false;
  const auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
  if (!letter(name.front())) return false;
  return std::all_of(name.begin(), name.end(),
                     [&](char c) { return letter(c) || (c >= '0' && c <= '9') || c == '_'; });
}

Status writeVector(mat_t* mat, const std::string& name, const double* data, std::size_t n,
                   matio_compression compression) {
  std::array<std::size_t, 2> dims = {n, 1};
  // matio takes a non-const pointer but, with MAT_F_DONT_COPY_DATA, neither changes nor frees it.
  MatVar var{Mat_VarCreate(name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims.data(),
                           const_cast<double*>(data), MAT_F_DONT_COPY_DATA)};
  if (!var || Mat_VarWrite(mat, var.get(), compression) != 0)
    return Error{cat({"cannot write variable '", name, "'", matioDetail()})};
  return {};
}

// A 1x1 struct of char fields.
Status writeStruct(mat_t* mat, const char* name, const Fields& fields,
                   matio_compression compression) {
  std::vector<const char*> names;
  for (const auto& f : fields)
    names.push_back(f.first.c_str());
  names.push_back(nullptr);
  std::array<std::size_t, 2> one = {1, 1};
  MatVar var{Mat_VarCreateStruct2(name, 2, one.data(), names.data())};
  if (!var) return Error{cat({"cannot make the struct '", name, "'", matioDetail()})};
  for (std::size_t i = 0; i < fields.size(); ++i) {
    // UTF-8, as scipy.io.savemat writes text (matio turns it into UTF-16 in a v7.3 file); the
    // dimension counts characters, not bytes.
    std::string text = fields[i].second;
    const auto chars = static_cast<std::size_t>(QString::fromStdString(text).toUcs4().size());
    std::array<std::size_t, 2> dims = {chars == 0 ? 0u : 1u, chars};
    // Without MAT_F_DONT_COPY_DATA matio copies the characters; the struct then owns the field.
    matvar_t* field = Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UTF8, 2, dims.data(),
                                    chars == 0 ? nullptr : text.data(), 0);
    if (!field)
      return Error{cat({"cannot make the field '", fields[i].first, "' of '", name, "'"})};
    Mat_VarSetStructFieldByIndex(var.get(), i, 0, field);
  }
  if (Mat_VarWrite(mat, var.get(), compression) != 0)
    return Error{cat({"cannot write variable '", name, "'", matioDetail()})};
  return {};
}

// `key` as a MATLAB name: other characters become '_', a name not starting with a letter gets
// an 'x' in front, and it is cut at 63 characters.
std::string matlabName(const std::string& key) {
  std::string out;
  for (char c : key)
    out.push_back((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ? c
                                                                                             : '_');
  if (out.empty() || !((out[0] >= 'a' && out[0] <= 'z') || (out[0] >= 'A' && out[0] <= 'Z')))
    out.insert(out.begin(), 'x');
  if (out.size() > 63) out.resize(63);
  return out;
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

bool isMatPath(const QString& path) {
  return path.endsWith(QLatin1String(".mat"), Qt::CaseInsensitive);
}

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
    Result<Eigen::MatrixXd> grid = interpolateOnGrid(time, values, timing.ts);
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

Status writeMat(const QString& path, const TimeSeries& series, const MatWriteOptions& options) {
  const std::string file = path.toStdString();
  std::vector<const Channel*> channels;
  for (const Channel& c : series.inputs())
    channels.push_back(&c);
  for (const Channel& c : series.outputs())
    channels.push_back(&c);
  for (const Channel* c : channels) {
    if (c->name == "ts" || c->name == "t0" || c->name == "units" || c->name == "metadata")
      return Error{cat({file, ": channel '", c->name,
                        "' has the name of a variable the file keeps its timing, units or "
                        "metadata in (ts, t0, units, metadata); rename the channel"})};
    if (!isMatlabName(c->name))
      return Error{cat({file, ": channel '", c->name,
                        "' is not a MATLAB variable name (a letter, then letters, digits or "
                        "'_', at most 63); rename the channel"})};
  }
  // As in a CSV file, the time vector is "t" unless a channel has that name.
  std::string timeName = "t";
  while (series.find(timeName))
    timeName.append("_s");

  // Written beside the target, then renamed over it: a failure leaves an existing file alone.
  QTemporaryFile temp(path + QStringLiteral(".XXXXXX"));
  if (!temp.open()) return csv_detail::fileError(path, "create", temp.errorString());
  const QString tempPath = temp.fileName();
  temp.close();
  quietMatio();
  const mat_ft version = options.version == MatVersion::V7_3 ? MAT_FT_MAT73 : MAT_FT_MAT5;
  const matio_compression compression =
      options.compress ? MAT_COMPRESSION_ZLIB : MAT_COMPRESSION_NONE;
  {
    MatFile mat{Mat_CreateVer(QFile::encodeName(tempPath).constData(), nullptr, version)};
    if (!mat) {
      if (options.version == MatVersion::V7_3)
        return Error{cat({file,
                          ": cannot create a MATLAB v7.3 file: this matio cannot write HDF5 "
                          "(write v5, the default, instead)"})};
      return Error{cat({file, ": cannot create the file", matioDetail()})};
    }
    const Eigen::VectorXd t = series.timeVector();
    const auto n = static_cast<std::size_t>(series.size());
    Status st = writeVector(mat.get(), timeName, t.data(), n, compression);
    for (std::size_t i = 0; st && i < channels.size(); ++i)
      st = writeVector(mat.get(), channels[i]->name, channels[i]->values.data(), n, compression);
    const double ts = series.ts(), t0 = series.t0();
    if (st) st = writeVector(mat.get(), "ts", &ts, 1, compression);
    if (st && timeName != "t" && (t0 != 0.0 || std::signbit(t0)))
      st = writeVector(mat.get(), "t0", &t0, 1, compression);
    Fields units, metadata;
    for (const Channel* c : channels)
      if (!c->unit.empty()) units.emplace_back(c->name, c->unit);
    for (const auto& [key, value] : series.metadata()) {
      const std::string name = matlabName(key);
      if (csv_detail::isReservedKey(key) ||
          std::any_of(metadata.begin(), metadata.end(),
                      [&](const auto& m) { return m.first == name; }))
        continue;
      metadata.emplace_back(name, value);
    }
    if (st && !units.empty()) st = writeStruct(mat.get(), "units", units, compression);
    if (st && !metadata.empty()) st = writeStruct(mat.get(), "metadata", metadata, compression);
    if (!st) return Error{cat({file, ": ", st.message()})};
    if (Mat_Close(mat.release()) != 0)
      return Error{cat({file, ": cannot finish writing the file", matioDetail()})};
  }
  // QTemporaryFile makes the file private (0600); the result gets a data file's usual rights.
  QFile::setPermissions(tempPath, QFileDevice::ReadOwner | QFileDevice::WriteOwner |
                                      QFileDevice::ReadGroup | QFileDevice::ReadOther);
  std::error_code ec;
  std::filesystem::rename(std::filesystem::path(QFile::encodeName(tempPath).toStdString()),
                          std::filesystem::path(QFile::encodeName(path).toStdString()), ec);
  if (ec) return Error{cat({file, ": cannot replace the file: ", ec.message()})};
  return {};
}

}  // namespace airmotor
