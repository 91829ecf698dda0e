#pragma once

// Internal to airmotor_io: the lexing and message helpers shared by the CSV reader and writer
// (csv_*.cpp). Not part of the public API, which is io/csv.h; do not include it elsewhere.

#include <QString>
#include <array>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/result.h"
#include "signal/time_series.h"

namespace airmotor::csv_detail {

/// The separators a file may use; the header row decides which (detectSeparator).
inline constexpr std::array<char, 3> kSeparators = {',', ';', '\t'};

// ---------------------------------------------------------------------------------------------
// Lexing

inline bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r';
}

/// `s` without the spaces, tabs and carriage returns around it.
inline std::string_view trim(std::string_view s) {
  while (!s.empty() && isSpace(s.front()))
    s.remove_prefix(1);
  while (!s.empty() && isSpace(s.back()))
    s.remove_suffix(1);
  return s;
}

inline bool isBlank(std::string_view s) {
  return trim(s).empty();
}

/// The physical line that starts at `p`, without its '\n' and a '\r' before it; `p` moves to
/// the start of the next line (to `end` after the last). Requires p < end.
inline std::string_view takeLine(const char*& p, const char* end) {
  const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(end - p));
  const char* lineEnd = nl ? static_cast<const char*>(nl) : end;
  std::string_view line(p, static_cast<std::size_t>(lineEnd - p));
  p = nl ? lineEnd + 1 : end;
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  return line;
}

/// Splits a line at `sep` into `fields`, honouring double quotes ("a,b" is one field, "" is a
/// quote), trims unquoted space around fields and removes the quotes. Returns what is wrong
/// ("field N: ...") on a broken quote, else nothing.
std::optional<std::string> splitQuoted(std::string_view line, char sep,
                                       std::vector<std::string>& fields);

/// Number of fields of a line for separator `sep`, separators inside quotes not counted.
int countFields(std::string_view line, char sep);

/// The separator (of kSeparators) that splits the header into the most fields, preferring those
/// that split the first data row (empty: none) into as many; ',' when the header has none of
/// them (a single column).
char detectSeparator(std::string_view header, std::string_view firstRow);

/// True when the whole of `cell` is a finite number, stored in `value`. The fast path: anything
/// else goes to cellProblem().
bool parseFast(std::string_view cell, double& value);

/// The careful look at a cell that is not a plain number: space around it, a pair of quotes and
/// a leading '+' are accepted. Stores the number in `value` and returns nothing, or returns what
/// is wrong (mentioning decimal commas when `sep` is not ',').
std::optional<std::string> cellProblem(std::string_view cell, char sep, double& value);

/// Metadata keys the format itself defines ("ts", "t0", "unit.*"), not kept as series metadata.
bool isReservedKey(const std::string& key);

// ---------------------------------------------------------------------------------------------
// Numbers and messages

/// Appends `v` as the shortest text that reads back as the same double.
void appendNumber(std::string& out, double v);
/// `v` as appendNumber writes it.
std::string number(double v);
/// A fraction as a percentage with three significant digits, "1.5 %".
std::string percent(double fraction);

/// A cell as shown in a message: quoted, and cut when it is long.
std::string shown(std::string_view cell);

/// "tab" or the separator in quotes.
std::string sepName(char sep);

/// A header name as written: on one line, quoted when it holds a separator, a quote, surrounding
/// space or a leading '#' (which would make the header a metadata line) (csv_write.cpp).
std::string headerName(const std::string& raw);

/// "FILE:LINE: ", or "FILE: " when `line` is 0.
std::string at(const std::string& file, int line);

/// "column 'NAME' (N): " for the 0-based header index `index`.
std::string columnRef(const std::vector<std::string>& columns, int index);

/// "PATH: cannot ACTION: WHY" for a file operation that failed, WHY being Qt's errorString().
Error fileError(const QString& path, std::string_view action, const QString& why);

/// Appends the head of a data file for `series` -- '# ts=', '# t0=', '# unit.COL=' and metadata
/// lines, then the header row (time column, inputs, outputs) -- as writeCsv writes it; the
/// series' samples are not used (csv_write.cpp).
void appendCsvHead(std::string& out, const TimeSeries& series);

}  // namespace airmotor::csv_detail
