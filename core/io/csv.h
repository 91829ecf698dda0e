#pragma once

#include <QString>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "common/result.h"
#include "signal/time_series.h"

namespace airmotor {

/// How a CSV data file becomes a TimeSeries (docs/formats.md describes the format).
struct CsvReadOptions {
  /// Time column (seconds, or the unit its name or a '# unit.COL=' line gives: ms, us, min, h).
  /// Empty: the column "t" when the file has one, else none (then ts or a '# ts=' line is needed).
  std::string timeColumn;
  std::vector<std::string> inputColumns = {"u"};
  std::vector<std::string> outputColumns = {"y"};
  /// Sample time in s when there is no time column and no '# ts=' line; 0 = not given.
  double ts = 0.0;
  /// Largest accepted deviation of a time step from the sample time, as a fraction of it.
  double jitterTolerance = 0.01;
  /// Irregular time column: interpolate linearly onto a regular grid (at `ts` if given, else the
  /// median step) instead of failing.
  bool resample = false;
};

/// What the head of a CSV file declares, for choosing columns before reading (import dialogs).
struct CsvHeader {
  std::vector<std::string> columns;
  std::map<std::string, std::string> metadata;  ///< the '# key=value' lines
  char separator = ',';
  int headerLine = 1;  ///< 1-based line number of the header row
};

/// Best guesses of time, input and output columns for a header whose names are not t, u, y:
/// exact names first (t/time, u, y), then prefixes ("t_s", "u_V", "y_V"), else the first,
/// second and last columns.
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

/// Writes `# ts=`, `# t0=`, `# unit.COL=`, the series' metadata as `# key=value`, then the header
/// t,<inputs>,<outputs> and one row per sample with shortest round-trip numbers, atomically
/// (write to a temporary file, then rename): on failure the old file is untouched.
Status writeCsv(const QString& path, const TimeSeries& series);
/// The text writeCsv writes.
std::string formatCsv(const TimeSeries& series);

}  // namespace airmotor
