#pragma once

#include <set>
#include <string>

#include "cli/args.h"
#include "common/result.h"
#include "signal/split.h"
#include "signal/time_series.h"

namespace airmotor::cli {

/// The column options of every command that reads a data file (DESIGN.md section 6): --u
/// COL[,COL...] (inputs, default u), --y COL (output, default y), --t COL (time column) and
/// --ts S (sample time when the file has neither a time column nor a '# ts=' line).
const std::set<std::string>& dataOptionNames();

/// Reads the file named by option `option` ("data", "validation") with those column options: a
/// MATLAB file when its name ends in .mat (readMat, the columns being variables), else CSV.
/// Errors are the reader's (file, line, column or variable) or name the option.
Result<TimeSeries> readDataOption(const Args& args, const std::string& option);

/// The estimation and test parts of the commands that take --data [--validation FILE |
/// --split F]: --validation's file is the test part (all of --data estimates), else the first
/// --split (default 0.5) of --data. On failure `usage` says whether an option is at fault (exit
/// 2: both given, a bad fraction, a bad column option) or a file (exit 1).
Result<DataSplit> readDataParts(const Args& args, bool& usage);

/// The share of --data that readDataParts() took as the estimation part (--split, default 0.5);
/// NaN with --validation (a model file records it: ModelData::split).
double splitShareOf(const Args& args);

}  // namespace airmotor::cli
