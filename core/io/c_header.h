#pragma once
// A model as a self-contained C header (C99, also valid C++): the NARX model evaluated on a
// microcontroller, with its normalisation, lags and parameters, one step ahead and in free run
// (`airmotor export --c`; docs/formats.md, "Models as C headers").

#include <QString>
#include <string>

#include "common/result.h"
#include "io/model_json.h"
#include "model/mimo.h"
#include "model/model.h"

namespace airmotor {

/// What cHeaderText() needs besides the model.
struct CHeaderOptions {
  /// Prefix of every symbol: functions and types `prefix_...`, macros `PREFIX_...` (upper case),
  /// the include guard `PREFIX_H`. A C identifier: a letter or '_' first, then letters, digits
  /// and '_', at most 64 characters.
  std::string prefix = "airmotor_model";
  /// Where the model came from (the model file's name), for the header's top comment; may be
  /// empty.
  std::string source;
  /// The model file's "data" block (sample time, plant, units), stated in the top comment when
  /// given; null when the model has none.
  const ModelData* data = nullptr;

  /// Empty when the prefix is a valid identifier, else a sentence saying why not.
  std::string validate() const;
  /// The prefix in upper case: that of the macros and the include guard.
  std::string macroPrefix() const;
};

/// The C header of `model`: `#include <math.h>` and `<stddef.h>` only, `static inline` functions,
/// parameters as `static const double` arrays printed with 17 significant digits (so they read
/// back exactly), all state in a caller-owned struct. Supports every model of core/model: NARX
/// MLP (any hidden layers, tansig, purelin or satlin output), Elman (context in the state), ANFIS
/// (first-order TSK with gbell, gauss, triangle or trapezoid MFs and input clipping) and ARX.
/// The functions reproduce Model::predictOsa (PREFIX_osa), Model::simulate and
/// ModelStepper (PREFIX_start / PREFIX_init, then PREFIX_step) to rounding. Fails, with a
/// sentence, for an invalid prefix or a parameter that is not finite.
Result<std::string> cHeaderText(const Model& model, const CHeaderOptions& options);

/// The C header of a model of several outputs (issue 22, item 3; docs/formats.md): each member's
/// header under the prefix `prefix_out0`, `prefix_out1`, ... (the member of output i reads the
/// inputs followed by every other output), then PREFIX_OUTPUTS, PREFIX_INPUTS, PREFIX_MAX_LAG,
/// a state `prefix_state` holding the members' states and the outputs y(k), `prefix_init`
/// (every output at rest at y_rest[i], the inputs at u_rest) and `prefix_step` (y(k+1) of every
/// output into y_next from u(k), the members fed each other's outputs), which reproduce
/// MimoModel::simulate from rest to rounding. Fails as cHeaderText(Model) does for a member.
Result<std::string> cHeaderText(const MimoModel& model, const CHeaderOptions& options);
Status writeCHeader(const QString& path, const MimoModel& model, const CHeaderOptions& options);

/// Writes cHeaderText() to `path` atomically (temporary file, then rename). Fails as
/// cHeaderText() does, or with a message naming the file when it cannot be written.
Status writeCHeader(const QString& path, const Model& model, const CHeaderOptions& options);

}  // namespace airmotor
