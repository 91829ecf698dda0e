#pragma once

#include <ostream>
#include <set>
#include <string>

#include "cli/args.h"
#include "common/result.h"
#include "io/csv.h"
#include "io/model_json.h"
#include "signal/split.h"
#include "signal/time_series.h"

namespace airmotor::cli {

/// The column options of every command that reads a data file (DESIGN.md section 6): --u
/// COL[,COL...] (inputs), --y COL (output), --t COL (time column), --ts S (sample time when the
/// file has neither a time column nor a '# ts=' line) and --resample linear|zoh (an irregular
/// time column put onto a regular grid at --ts, else the median step).
const std::set<std::string>& dataOptionNames();

/// The paragraph of a command's usage text that explains those options and the guessing.
std::string dataOptionsUsage();

/// What a model file says about the data it was trained on (issue 22), as defaults of the data
/// options of the commands that take --model: its input and output columns for --u and --y
/// (refused, naming the file, the column and the model, when the data has no such column), its
/// sample time for --ts when the file gives none (no time column, no '# ts=' line), and its
/// --split for validate.
struct ModelDefaults {
  const ModelData* data = nullptr;
  std::string file;  ///< the model file, named in messages
};

/// The read options for the data file `path` (CSV, or MATLAB when its name ends in .mat, the
/// columns being variables): the column options as given; for a role they leave open, the
/// literal default (u, y, and t for time) when the file has it, else the sure guess of
/// guessColumnRoles on the file's header (the import dialog's rules). `notice` becomes one line
/// "FILE: using A as input, B as output, C as time" when a role was guessed, else is emptied.
/// Fails, `usage` set (exit 2), on a bad option value or when a guess is not sure: the message
/// names the file, the candidate columns of each such role and the option to give; `usage`
/// clear (exit 1) when the header cannot be read.
Result<CsvReadOptions> dataColumns(const Args& args, const std::string& path, std::string& notice,
                                   bool& usage, const ModelDefaults& model = {});

/// Reads the file named by option `option` ("data", "validation") with dataColumns' options,
/// writing its notice (when there is one) on `notices` before anything else. On failure `usage`
/// says whether an option is at fault (exit 2) or the file (exit 1); errors are the reader's
/// (file, line, column or variable) or name the option.
Result<TimeSeries> readDataOption(const Args& args, const std::string& option,
                                  std::ostream& notices, bool& usage);

/// The data files a list option (--data, --validation) names, in order (issue 22): a value that
/// is a file, as it is; a folder, the .csv, .tsv and .mat files in it in name order (byte order,
/// as the shell sorts in the C locale); a value with *, ? or [ in its last part that is no file,
/// the files of its folder whose names match it, in name order (a quoted pattern: the shell
/// expands an unquoted one itself, and Args takes the words it gives). Fails (a usage error),
/// naming the option and the value, when a folder or a pattern gives no file, or a pattern
/// stands in a folder's name.
Result<std::vector<std::string>> dataFiles(const Args& args, const std::string& option);

/// The estimation and test records of the commands that take --data [--validation FILE |
/// --split F], each option repeatable (dataFiles; issue 22): every --validation file is a test
/// record (all of --data estimates), else the first --split (default 0.5) of the --data records'
/// samples laid end to end estimates and the rest tests (splitByFraction(RecordSet)). The
/// columns are chosen on the first --data file (dataColumns, its notice on `notices`) and every
/// other file is read with them: a file without one of them is refused, naming it, the column
/// and the first file; records whose units or sample times (by more than 0.1 %) differ too
/// (RecordSet::create). Each record is named by its file as given. On one --data file (and at
/// most one --validation file) exactly what one record always gave. On failure `usage` says
/// whether an option is at fault (exit 2: both given, a bad fraction, a bad column option, a
/// guess that is not sure, a folder or pattern without files) or a file (exit 1).
Result<RecordSplit> readRecordParts(const Args& args, std::ostream& notices, bool& usage,
                                    const ModelDefaults& model = {});

/// Whether the command was given several records: more than one --data file, or more than one
/// --validation file (then its outputs add what concerns each record; with one of each they are
/// what they always were).
bool severalRecords(const Args& args);

/// The paragraph of a command's usage text on several --data / --validation records.
std::string recordOptionsUsage();

/// The share of --data that readDataParts() took as the estimation part (--split, default 0.5);
/// NaN with --validation (a model file records it: ModelData::split).
double splitShareOf(const Args& args);

}  // namespace airmotor::cli
