#pragma once
// The fitting options `airmotor train` and `airmotor search` share: model, algorithm, lags,
// network, ANFIS, hold-out, seeds (train's usage text describes them).

#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>
#include <set>
#include <string>
#include <vector>

#include "cli/args.h"
#include "common/result.h"
#include "signal/split.h"
#include "train/fit.h"

namespace airmotor::cli {

/// The value options and the flags readFitOptions reads.
const std::set<std::string>& fitOptionNames();
const std::set<std::string>& fitFlagNames();

/// FitOptions from the parsed options into `o` (whose other fields stay). `structure` false
/// leaves ny, nu, nk and hidden to the caller (the search's ranges). Fails with a sentence
/// naming the option: a usage error.
Status readFitOptions(const Args& args, FitOptions& o, bool structure = true);

/// A number for the JSON output: null when there is none (NaN) or it is not finite.
QJsonValue finiteOrNull(double value);
/// Indices (restarts, members) as a JSON array of numbers.
QJsonArray indexArray(const std::vector<int>& indices);

/// What `train --json` and `search --json` add with several records (issue 22): {"estimation":
/// [R...], "test": [R...]}, R = {"name", "first", "samples", "osa_mse", "mpo_mse"} for each
/// record (or piece of one) of the part, the model's one-step-ahead and free-run MSE on it from
/// its max lag on (output units^2; null when it has no sample there).
QJsonObject recordsToJson(const Model& model, const RecordSplit& parts);

/// "estimation A.csv [0, 500), B.csv [0, 250); test B.csv [250, 500)": the records of each part
/// with the samples they took of their files, for the text output.
std::string recordsLine(const RecordSplit& parts);

}  // namespace airmotor::cli
