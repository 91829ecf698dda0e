#pragma once
// Fitting a model of several outputs (issue 22, item 3): one fit per output.

#include <memory>
#include <stop_token>
#include <vector>

#include "common/result.h"
#include "model/mimo.h"
#include "signal/records.h"
#include "train/fit.h"

namespace airmotor {

/// A trained model of several outputs and each member's fit (its model moved into `model`).
struct MimoFitResult {
  std::unique_ptr<MimoModel> model;
  std::vector<FitResult> members;  ///< per output, in order; their `model` is null
  double seconds = 0.0;            ///< all the fits
};

/// Fits a MimoModel to records of two or more outputs: for each output in turn fitModel on
/// mimoMemberRecords (model/mimo.h; its own normalisation, hold-out and restarts as `options` say),
/// the validation set likewise. Fails when the records have fewer than two outputs, options' nk is
/// 0, or a member's fit fails (the message naming the output). Progress reports the epochs of the
/// first output's fit.
Result<MimoFitResult> fitMimo(const RecordSet& estimation, const RecordSet* validation,
                              const FitOptions& options, const ProgressCallback& progress = {},
                              std::stop_token stop = {});

}  // namespace airmotor
