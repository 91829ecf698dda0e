#pragma once
// Internal to airmotor_io (the MAT-file reader and writer, mat_*.cpp; the public API is
// io/mat_file.h): matio's plumbing, messages, and the directory and values of a file's
// variables. Do not include it elsewhere.

#include <matio.h>

#include <Eigen/Core>
#include <QString>
#include <QTemporaryDir>
#include <cstddef>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/result.h"

namespace airmotor::mat_detail {

// ---------------------------------------------------------------------------------------------
// matio plumbing (mat_file.cpp)

/// Routes matio's log into a per-thread message instead of stderr, and clears it: call before
/// the matio calls whose failure matioDetail() then explains.
void quietMatio();
/// " (what matio said)", or "" when it said nothing.
std::string matioDetail();
/// `text` on one line: every run of white space (HDF5's error stacks span lines) one space,
/// none at either end. An error is one line on stderr (the command line's contract).
std::string oneLine(std::string_view text);

struct MatCloser {
  void operator()(mat_t* mat) const { Mat_Close(mat); }
};
struct VarFreer {
  void operator()(matvar_t* var) const { Mat_VarFree(var); }
};
using MatFile = std::unique_ptr<mat_t, MatCloser>;
using MatVar = std::unique_ptr<matvar_t, VarFreer>;

/// The parts appended in order (not chained with operator+, which GCC 12 wrongly flags with
/// -Wrestrict).
std::string cat(std::initializer_list<std::string_view> parts);

/// `key` as a MATLAB name: other characters become '_', a name not starting with a letter gets
/// an 'x' in front, and it is cut at 63 characters.
std::string matlabName(const std::string& key);

/// Name-value pairs of a struct variable's fields (units, metadata), in file order.
using Fields = std::vector<std::pair<std::string, std::string>>;

// ---------------------------------------------------------------------------------------------
// Variables (mat_variables.cpp)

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

// An open file and the directory of its variables.
struct OpenMat {
  /// Where a version 7.3 file's version 5 copy is (convertV73); removed after `mat` closes.
  std::unique_ptr<QTemporaryDir> scratch;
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

/// Opens `path` (named `file` in messages) and reads the directory of its variables: a v4 or
/// v5 file after checkMatStructure(), a v7.3 file through its version 5 copy (convertV73).
Result<OpenMat> openMat(const QString& path, const std::string& file);

// ---------------------------------------------------------------------------------------------
// Files matio is not given unchecked (issue 17)

/// The file formats matio reads (io/mat_file.h's MatVersion is what the writer writes).
enum class MatFormat { V4, V5, V73 };

/// The file's version, after checking, for v4 and v5, that every size its tags and headers
/// declare (names, dimensions, data, fields, elements of cells and structs, compressed
/// variables inflated as a stream) fits in what holds it, so that matio allocates no more than
/// the file holds (mat_check.cpp). Fails naming the file, the variable and the part ("rec.mat:
/// variable 2 ('u'): its name says 3229896704 bytes, where 2400 are left; the file is damaged").
/// A v7.3 file's HDF5 structure is not checked: see convertV73.
Result<MatFormat> checkMatStructure(const QString& path, const std::string& file);

/// Converts the v7.3 (HDF5) file `path` to a version 5 file `out` in a forked child process
/// limited to 0.25 s + 1 s per 2 MB of processor time and (not under AddressSanitizer) 512 MB +
/// 32 x the file's size of memory beyond the caller's, and ended after 10 s plus ten times its
/// processor time (mat_sandbox.cpp). A crash, a runaway loop or an allocation libhdf5 makes on a
/// damaged file ends the child, not the caller: fails naming the file and what happened.
Status convertV73(const QString& path, const std::string& file, const QString& out);

/// Why variable `v` cannot be a signal, or nothing. `scalar`: it must hold exactly one value.
std::optional<std::string> refusal(const VarInfo& v, bool scalar);

/// Reads the data of variable `v` as doubles; checks that every value is finite.
Result<Eigen::VectorXd> readValues(OpenMat& open, const VarInfo& v, const std::string& file);

/// A scalar variable (ts, t0), or nothing when the file has none; `positive`: it must be > 0.
Result<std::optional<double>> readScalar(OpenMat& open, const std::string& name,
                                         const std::string& file, bool positive);

/// The fields of the 1x1 struct variable `name` (units, metadata) as text, in file order; empty
/// when the file has no struct of that name (a variable of another class is the user's own
/// data). A field must be text or a real scalar (written as its shortest round-trip number).
Result<Fields> readStruct(OpenMat& open, const char* name, const std::string& file);

}  // namespace airmotor::mat_detail
