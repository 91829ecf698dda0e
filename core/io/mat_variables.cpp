// The variables of a MATLAB .mat file through matio: the directory, and values as doubles
// (mat_detail.h).
#include <QFile>
#include <algorithm>
#include <cmath>

#include "io/csv_text.h"
#include "io/mat_detail.h"
#include "io/message_text.h"

namespace airmotor::mat_detail {
namespace {

using csv_detail::number;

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

template <class T>
void convert(const void* data, Eigen::VectorXd& out) {
  const T* p = static_cast<const T*>(data);
  for (Eigen::Index k = 0; k < out.size(); ++k)
    out[k] = static_cast<double>(p[k]);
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

}  // namespace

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

Result<OpenMat> openMat(const QString& path, const std::string& file) {
  Result<MatFormat> version = checkMatStructure(path, file);
  if (!version) return version.error();
  OpenMat open;
  QString readFrom = path;
  if (*version == MatFormat::V73) {
    open.scratch = std::make_unique<QTemporaryDir>();
    if (!open.scratch->isValid())
      return Error{cat({file, ": cannot read a MATLAB 7.3 file: no temporary directory"})};
    readFrom = open.scratch->filePath(QStringLiteral("v5.mat"));
    if (Status st = convertV73(path, file, readFrom); !st) return Error{st.message()};
    // The copy is checked as any version 5 file is (a child gone astray may write anything).
    if (Result<MatFormat> copy = checkMatStructure(readFrom, file); !copy) return copy.error();
  }
  quietMatio();
  open.mat.reset(Mat_Open(QFile::encodeName(readFrom).constData(), MAT_ACC_RDONLY));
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

Result<Eigen::VectorXd> readValues(OpenMat& open, const VarInfo& v, const std::string& file) {
  const std::string where = cat({file, ": variable '", printableText(v.name, 80), "'"});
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

}  // namespace airmotor::mat_detail
