#pragma once

#include <QString>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "common/result.h"
#include "signal/time_series.h"

namespace airmotor {

/// How an irregular time column becomes a regular series (CsvReadOptions::resample).
enum class Resampling {
  Off,           ///< refuse it (the error names the line and the flag that resamples)
  Linear,        ///< interpolate linearly between samples (interpolateOnGrid)
  ZeroOrderHold  ///< hold each sample until the next (holdOnGrid): steps stay steps
};

/// How a CSV data file becomes a TimeSeries (docs/formats.md describes the format).
struct CsvReadOptions {
  /// Time column (seconds, or the unit its name or a '# unit.COL=' line gives: ms, us, min, h).
  /// Empty: the column "t" when the file has one, else none (then ts or a '# ts=' line is needed).
  std::string timeColumn;
  std::vector<std::string> inputColumns = {"u"};
  std::vector<std::string> outputColumns = {"y"};
  /// Sample time in s; 0 = not given. Without a time column it is the sample time (it wins over
  /// a '# ts=' line); with one it must agree with the column's step within jitterTolerance (then
  /// it is used as it is), and with `resample` it is the step of the grid.
  double ts = 0.0;
  /// Largest accepted deviation of a time step from the sample time, as a fraction of it.
  double jitterTolerance = 0.01;
  /// Irregular time column (or one disagreeing with `ts`): put the channels onto a regular grid
  /// (at `ts` if given, else a '# ts=' line's, else the median step) by this rule instead of
  /// failing. Time must still increase. A regular column is read unchanged whatever the rule.
  Resampling resample = Resampling::Off;
};

/// What the head of a CSV file declares, for choosing columns before reading (import dialogs).
struct CsvHeader {
  std::vector<std::string> columns;
  std::map<std::string, std::string> metadata;  ///< the '# key=value' lines
  char separator = ',';
  int headerLine = 1;  ///< 1-based line number of the header row
};

/// How a guess of one role's column (time, input, output) came about.
struct ColumnGuess {
  std::string column;  ///< the guess; empty: no column fits the role
  /// Every column that fits the role as well as the guess does, the guess among them, in header
  /// order: one when the guess is sure, several when it is only the first (or last) of equals.
  std::vector<std::string> candidates;
  /// The guess came from the column's position alone, not from its name.
  bool byPosition = false;
  /// Exactly one column fits the role: a caller without a human to ask may take it.
  bool sure() const { return candidates.size() == 1; }
};

/// The guesses for the three roles of a header (guessColumnRoles).
struct ColumnRoles {
  ColumnGuess time, input, output;
};

/// Best guesses of time, input and output columns for a header whose names are not t, u, y
/// (case-insensitive): exact names first (t/time, u, y), then prefixes ("t_s", "time_ms", "u_V",
/// "y_V"), then names containing "input" / "output"; else the input is the first and the output
/// the last column left, index columns (k, n, i, idx, index, sample) skipped. The time column is
/// only guessed by name: none found leaves its guess empty. Each role takes its guess at the
/// first of those rules that any column not yet taken satisfies, and records every column that
/// satisfies it as a candidate: two columns u1 and u2 make the input's guess u1, not sure; so do
/// three columns left for position alone (the output's candidates then include the input's
/// guess, which was no better than they).
ColumnRoles guessColumnRoles(const CsvHeader& header);

/// guessColumnRoles' guesses as read options (one input, one output; the time column empty when
/// none was guessed), for a dialog that shows them to the user to correct.
CsvReadOptions guessColumns(const CsvHeader& header);

/// Unit of a column: its '# unit.NAME=' metadata, else a known unit suffix of the name after
/// its last '_' ("u_V" -> "V", "time_ms" -> "ms"), else "".
std::string columnUnit(const CsvHeader& header, const std::string& column);

/// Parses CSV text. `fileName` is used in messages only. Every problem is an Error of the form
/// "FILE:LINE: column 'NAME' (N): what is wrong" (or "FILE: ..." when no line applies), and no
/// partial series is ever returned.
Result<TimeSeries> parseCsv(std::string_view text, const std::string& fileName,
                            const CsvReadOptions& options = {});
Result<CsvHeader> parseCsvHeader(std::string_view text, const std::string& fileName);

/// Reads a file: parseCsv on its contents; a file that cannot be opened is an Error naming it.
Result<TimeSeries> readCsv(const QString& path, const CsvReadOptions& options = {});
Result<CsvHeader> readCsvHeader(const QString& path);

/// Writes `# ts=`, `# t0=` (when not 0), `# unit.COL=` (non-empty units), the series' metadata as
/// `# key=value` (except keys ts, t0 and unit.*; line breaks become spaces), then the header
/// t,<inputs>,<outputs> and one row per sample with shortest round-trip numbers, atomically
/// (write to a temporary file, then rename): on failure the old file is untouched and the Error
/// names the path. readCsv gives back the same bits.
Status writeCsv(const QString& path, const TimeSeries& series);
/// The text writeCsv writes.
std::string formatCsv(const TimeSeries& series);

}  // namespace airmotor
