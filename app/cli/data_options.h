#pragma once

#include <set>
#include <string>

#include "cli/args.h"
#include "common/result.h"
#include "signal/time_series.h"

namespace airmotor::cli {

/// The column options of every command that reads a data file (DESIGN.md section 6): --u
/// COL[,COL...] (inputs, default u), --y COL (output, default y), --t COL (time column) and
/// --ts S (sample time when the file has neither a time column nor a '# ts=' line).
const std::set<std::string>& dataOptionNames();

/// Reads the file named by option `option` ("data", "validation") with those column options.
/// Errors are the reader's (file, line, column) or name the option.
Result<TimeSeries> readDataOption(const Args& args, const std::string& option);

}  // namespace airmotor::cli
