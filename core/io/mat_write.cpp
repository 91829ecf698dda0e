// Writing a series as a MATLAB .mat file, v5 or v7.3 (io/mat_file.h).
#include <QFile>
#include <QTemporaryFile>
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <system_error>
#include <vector>

#include "io/csv_text.h"
#include "io/mat_detail.h"
#include "io/mat_file.h"

namespace airmotor {
namespace {

using mat_detail::cat;
using mat_detail::Fields;
using mat_detail::MatFile;
using mat_detail::matioDetail;
using mat_detail::matlabName;
using mat_detail::MatVar;
using mat_detail::quietMatio;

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

}  // namespace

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
