#pragma once
// The fitting options `airmotor train` and `airmotor search` share: model, algorithm, lags,
// network, ANFIS, hold-out, seeds (train's usage text describes them).

#include <QJsonValue>
#include <set>
#include <string>

#include "cli/args.h"
#include "common/result.h"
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

}  // namespace airmotor::cli
