#include "io/csv.h"

#include <QFile>
#include <QSaveFile>
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <iterator>
#include <optional>
#include <utility>

#include "signal/resample.h"

namespace airmotor {
namespace {

constexpr std::string_view kBom = "\xEF\xBB\xBF";
constexpr std::array<char, 3> kSeparators = {',', ';', '\t'};
// Units recognised as the suffix of a column name after its last '_'.
constexpr std::string_view kKnownUnits[] = {
    "V",      "mV", "uV",   "kV",  "A",  "mA",  "uA",  "s",   "ms",  "us",   "\xC2\xB5s", "ns",
    "min",    "h",  "Hz",   "kHz", "Pa", "kPa", "MPa", "hPa", "bar", "mbar", "psi",       "N",
    "kN",     "Nm", "mNm",  "m",   "cm", "mm",  "um",  "rad", "deg", "rpm",  "rad/s",     "rev/min",
    "counts", "%",  "degC", "K",   "W",  "kW",  "kg",  "g",   "m/s", "mm/s", "l/min",     "L"};

// ---------------------------------------------------------------------------------------------
// Text helpers

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r';
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && isSpace(s.front()))
    s.remove_prefix(1);
  while (!s.empty() && isSpace(s.back()))
    s.remove_suffix(1);
  return s;
}

bool isBlank(std::string_view s) {
  return trim(s).empty();
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

std::string number(double v) {
  std::array<char, 32> buf{};
  auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), end);
}

std::string percent(double fraction) {
  std::array<char, 32> buf{};
  std::snprintf(buf.data(), buf.size(), "%.3g %%", 100.0 * fraction);
  return buf.data();
}

// A cell as shown in a message: quoted, and cut when it is long.
std::string shown(std::string_view cell) {
  constexpr std::size_t kMax = 40;
  if (cell.size() > kMax) return "'" + std::string(cell.substr(0, kMax)) + "...'";
  return "'" + std::string(cell) + "'";
}

std::string sepName(char sep) {
  return sep == '\t' ? "tab" : std::string("'") + sep + "'";
}

// "FILE:LINE: " or "FILE: ".
std::string at(const std::string& file, int line) {
  return line > 0 ? file + ":" + std::to_string(line) + ": " : file + ": ";
}

std::string columnRef(const std::vector<std::string>& columns, int index) {
  return "column '" + columns[static_cast<std::size_t>(index)] + "' (" + std::to_string(index + 1) +
         "): ";
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names)
    out += (out.empty() ? "" : ", ") + n;
  return out;
}

// One physical line at a time; strips the '\n' and a '\r' before it.
class LineCursor {
 public:
  explicit LineCursor(std::string_view text, int lineBefore = 0) : text_(text), line_(lineBefore) {}
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    const char* start = text_.data() + pos_;
    const std::size_t left = text_.size() - pos_;
    const void* nl = std::memchr(start, '\n', left);
    const std::size_t len =
        nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - start) : left;
    pos_ += len + 1;
    ++line_;
    line = std::string_view(start, len);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    return true;
  }
  int line() const { return line_; }
  std::string_view rest() const {
    return pos_ >= text_.size() ? std::string_view() : text_.substr(pos_);
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int line_;
};

// ---------------------------------------------------------------------------------------------
// Fields

// Splits a line at `sep`, honouring double quotes ("a,b" is one field, "" is a quote), trims
// unquoted space around fields and removes the quotes. Returns an error text on a broken quote.
std::optional<std::string> splitQuoted(std::string_view line, char sep,
                                       std::vector<std::string>& fields) {
  fields.clear();
  std::size_t i = 0;
  while (true) {
    while (i < line.size() && line[i] != sep && isSpace(line[i]))
      ++i;
    std::string field;
    if (i < line.size() && line[i] == '"') {
      ++i;
      bool closed = false;
      while (i < line.size()) {
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            field += '"';
            i += 2;
            continue;
          }
          ++i;
          closed = true;
          break;
        }
        field += line[i++];
      }
      if (!closed) return "field " + std::to_string(fields.size() + 1) + ": unterminated quote";
      while (i < line.size() && line[i] != sep && isSpace(line[i]))
        ++i;
      if (i < line.size() && line[i] != sep)
        return "field " + std::to_string(fields.size() + 1) + ": text after the closing quote";
    } else {
      const std::size_t end = std::min(line.find(sep, i), line.size());
      field = std::string(trim(line.substr(i, end - i)));
      i = end;
    }
    fields.push_back(std::move(field));
    if (i >= line.size()) break;
    ++i;  // the separator
  }
  return std::nullopt;
}

// Number of fields of a line for separator `sep`, separators inside quotes not counted.
int countFields(std::string_view line, char sep) {
  int n = 1;
  bool quoted = false;
  for (char c : line) {
    if (c == '"')
      quoted = !quoted;
    else if (c == sep && !quoted)
      ++n;
  }
  return n;
}

bool occursOutsideQuotes(std::string_view line, char sep) {
  return countFields(line, sep) > 1;
}

// The separator that splits the header into the most fields, preferring those that split the
// first data row into as many; ',' when the header has none of them (a single column).
char detectSeparator(std::string_view header, std::string_view firstRow) {
  char best = ',';
  int bestFields = 0;
  bool bestConsistent = false;
  for (char sep : kSeparators) {
    if (!occursOutsideQuotes(header, sep)) continue;
    const int fields = countFields(header, sep);
    const bool consistent = firstRow.empty() || countFields(firstRow, sep) == fields;
    if ((consistent && !bestConsistent) || (consistent == bestConsistent && fields > bestFields)) {
      best = sep;
      bestFields = fields;
      bestConsistent = consistent;
    }
  }
  return best;
}

// Parses a clean cell: the whole text is a finite number. Anything else goes to cellProblem().
inline bool parseFast(std::string_view cell, double& value) {
  const char* end = cell.data() + cell.size();
  auto [ptr, ec] = std::from_chars(cell.data(), end, value);
  return ec == std::errc() && ptr == end && std::isfinite(value);
}

// The careful look at a cell that is not a plain number: space around it, a pair of quotes and
// a leading '+' are accepted. Returns what is wrong, or nothing when the cell is a number.
std::optional<std::string> cellProblem(std::string_view cell, char sep, double& value) {
  std::string_view s = trim(cell);
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = trim(s.substr(1, s.size() - 2));
  if (s.empty()) return std::string("empty cell, expected a number");
  std::string_view digits = s;
  if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-' && digits[1] != '+')
    digits.remove_prefix(1);
  const char* end = digits.data() + digits.size();
  auto [ptr, ec] = std::from_chars(digits.data(), end, value);
  std::string problem;
  if (ec == std::errc::result_out_of_range) {
    problem = shown(s) + " is out of the range of a double";
  } else if (ec != std::errc() || ptr != end) {
    problem = shown(s) + " is not a number";
    if (ec == std::errc())
      problem +=
          " (unexpected " + shown(std::string_view(ptr, static_cast<std::size_t>(end - ptr))) +
          " after " +
          shown(std::string_view(digits.data(), static_cast<std::size_t>(ptr - digits.data()))) +
          ")";
    if (sep != ',' && s.find(',') != std::string_view::npos)
      problem += "; decimal commas are not supported, write 1.5 rather than 1,5";
  } else if (!std::isfinite(value)) {
    problem = shown(s) + " is not a finite number (NaN and infinity are not accepted)";
  } else {
    return std::nullopt;
  }
  return problem;
}

// ---------------------------------------------------------------------------------------------
// Head of the file: metadata lines and header row

struct Head {
  CsvHeader header;
  std::map<std::string, int> metadataLine;  // key -> line of its '# key=value'
  std::optional<double> ts;                 // '# ts='
  std::optional<double> t0;                 // '# t0='
  std::string_view data;                    // the text after the header line
  int dataLineBefore = 0;                   // physical line number of the header
};

Result<double> metadataNumber(const std::string& file, int line, const std::string& key,
                              const std::string& value, bool positive, const char* meaning) {
  double v = 0.0;
  std::optional<std::string> problem = cellProblem(value, ',', v);
  if (!problem && positive && !(v > 0.0)) problem = shown(value) + " is not positive";
  if (problem)
    return Error{at(file, line) + "metadata '" + key + "': bad value in '# " + key + "=" + value +
                 "': " + *problem + " (" + meaning + ")"};
  return v;
}

Result<Head> scanHead(std::string_view text, const std::string& file) {
  if (text.substr(0, kBom.size()) == kBom) text.remove_prefix(kBom.size());
  Head head;
  LineCursor lines(text);
  std::string_view line;
  bool found = false;
  bool anyLine = false;
  while (lines.next(line)) {
    if (isBlank(line)) continue;
    anyLine = true;
    const std::string_view content = trim(line);
    if (content.front() != '#') {
      found = true;
      break;
    }
    // '# key=value'; a '#' line without '=' is a comment.
    const std::string_view body = trim(content.substr(1));
    const std::size_t eq = body.find('=');
    if (eq == std::string_view::npos) continue;
    const std::string key(trim(body.substr(0, eq)));
    const std::string value(trim(body.substr(eq + 1)));
    if (key.empty()) return Error{at(file, lines.line()) + "metadata line has no key before '='"};
    if (auto [it, inserted] = head.metadataLine.emplace(key, lines.line()); !inserted)
      return Error{at(file, lines.line()) + "metadata '" + key + "' given again (first on line " +
                   std::to_string(it->second) + ")"};
    head.header.metadata[key] = value;
    if (key == "ts") {
      Result<double> v =
          metadataNumber(file, lines.line(), key, value, true, "the sample time in seconds");
      if (!v) return v.error();
      head.ts = *v;
    } else if (key == "t0") {
      Result<double> v =
          metadataNumber(file, lines.line(), key, value, false, "the start time in seconds");
      if (!v) return v.error();
      head.t0 = *v;
    }
  }
  if (!found) {
    return Error{at(file, 0) + (anyLine ? "no header row (the file has only '#' lines)"
                                        : "empty file: expected a header row of column names")};
  }
  head.header.headerLine = lines.line();
  head.data = lines.rest();
  head.dataLineBefore = lines.line();

  std::string_view firstRow;
  LineCursor peek(head.data);
  while (peek.next(firstRow) && isBlank(firstRow)) {
  }
  if (isBlank(firstRow)) firstRow = {};
  head.header.separator = detectSeparator(line, firstRow);
  if (std::optional<std::string> bad =
          splitQuoted(line, head.header.separator, head.header.columns))
    return Error{at(file, head.header.headerLine) + "header row: " + *bad};
  return head;
}

// ---------------------------------------------------------------------------------------------
// Column selection

enum class Role { Input, Output, Time };

struct Selection {
  std::vector<int> inputs, outputs;  // 0-based header indices
  int time = -1;
};

const char* roleName(Role role) {
  return role == Role::Input ? "input" : role == Role::Output ? "output" : "time";
}

Result<Selection> selectColumns(const Head& head, const std::string& file,
                                const CsvReadOptions& options) {
  const std::vector<std::string>& columns = head.header.columns;
  const std::string where = at(file, head.header.headerLine);
  std::vector<Role> taken(columns.size(), Role::Input);
  std::vector<bool> used(columns.size(), false);
  Selection sel;

  auto pick = [&](const std::string& name, Role role) -> Result<int> {
    if (name.empty())
      return Error{where + "an empty " + std::string(roleName(role)) + " column name was selected"};
    int index = -1;
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (columns[i] != name) continue;
      if (index >= 0)
        return Error{where + columnRef(columns, index) +
                     "the header has this name twice (columns " + std::to_string(index + 1) +
                     " and " + std::to_string(i + 1) + ")"};
      index = static_cast<int>(i);
    }
    if (index < 0) {
      std::string msg = where + "column '" + name + "': no such " + roleName(role) +
                        " column; the header has: " + joined(columns);
      double dummy = 0.0;
      if (std::all_of(columns.begin(), columns.end(),
                      [&](const std::string& c) { return parseFast(c, dummy); }))
        msg += " (this looks like a data row: the first row must name the columns)";
      return Error{msg};
    }
    const auto i = static_cast<std::size_t>(index);
    if (used[i])
      return Error{where + columnRef(columns, index) + "selected twice (as " + roleName(taken[i]) +
                   " and as " + roleName(role) + ")"};
    used[i] = true;
    taken[i] = role;
    return index;
  };

  for (const std::string& name : options.inputColumns) {
    Result<int> i = pick(name, Role::Input);
    if (!i) return i.error();
    sel.inputs.push_back(*i);
  }
  for (const std::string& name : options.outputColumns) {
    Result<int> i = pick(name, Role::Output);
    if (!i) return i.error();
    sel.outputs.push_back(*i);
  }
  if (sel.inputs.empty() && sel.outputs.empty())
    return Error{where + "no input or output column selected"};
  std::string timeName = options.timeColumn;
  if (timeName.empty()) {
    const auto t = std::find(columns.begin(), columns.end(), "t");
    if (t != columns.end() && !used[static_cast<std::size_t>(t - columns.begin())]) timeName = "t";
  }
  if (!timeName.empty()) {
    Result<int> i = pick(timeName, Role::Time);
    if (!i) return i.error();
    sel.time = *i;
  }
  return sel;
}

// ---------------------------------------------------------------------------------------------
// Units

bool isKnownUnit(std::string_view unit) {
  return std::find(std::begin(kKnownUnits), std::end(kKnownUnits), unit) != std::end(kKnownUnits);
}

// Seconds per unit as (factor, divide): dividing by 1000 is exact where multiplying by 0.001
// is not.
std::optional<std::pair<double, bool>> timeScale(const std::string& unit) {
  if (unit.empty() || unit == "s") return std::pair{1.0, false};
  if (unit == "ms") return std::pair{1e3, true};
  if (unit == "us" || unit == "\xC2\xB5s") return std::pair{1e6, true};
  if (unit == "ns") return std::pair{1e9, true};
  if (unit == "min") return std::pair{60.0, false};
  if (unit == "h") return std::pair{3600.0, false};
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------------
// Data rows

struct Table {
  std::vector<Eigen::VectorXd> columns;  // one per selected column, in `slotCount` order
  Eigen::Index rows = 0;
  int firstLine = 0;  // physical line of row 0; rows are on consecutive lines
};

// Reads every data row; `slotOf[i]` is the Table column of header column i, or -1 when the
// column is not selected (its cells are then only counted, not parsed).
Result<Table> readRows(const Head& head, const std::string& file, const std::vector<int>& slotOf,
                       int slotCount) {
  const std::vector<std::string>& names = head.header.columns;
  const char sep = head.header.separator;
  const int ncols = static_cast<int>(names.size());
  Table table;
  // Room for the rows, estimated from the first 64 KiB (counting the line breaks of the whole
  // text first would cost a pass over it); grown by half when the estimate was short.
  const std::size_t sample = std::min<std::size_t>(head.data.size(), 1 << 16);
  const auto sampleRows =
      static_cast<double>(std::count(head.data.data(), head.data.data() + sample, '\n') + 1);
  Eigen::Index capacity = 16;
  if (sample > 0)
    capacity += static_cast<Eigen::Index>(static_cast<double>(head.data.size()) /
                                          static_cast<double>(sample) * sampleRows * 1.05);
  // One allocation per column, never a copy: fresh pages are what costs here.
  table.columns.reserve(static_cast<std::size_t>(slotCount));
  for (int i = 0; i < slotCount; ++i)
    table.columns.emplace_back(capacity);
  std::vector<double*> out(static_cast<std::size_t>(ncols), nullptr);
  auto pointColumns = [&] {
    for (int i = 0; i < ncols; ++i)
      if (slotOf[static_cast<std::size_t>(i)] >= 0)
        out[static_cast<std::size_t>(i)] =
            table.columns[static_cast<std::size_t>(slotOf[static_cast<std::size_t>(i)])].data();
  };
  pointColumns();
  auto makeRoom = [&] {
    if (table.rows < capacity) return;
    capacity += capacity / 2 + 16;
    for (Eigen::VectorXd& c : table.columns)
      c.conservativeResize(capacity);
    pointColumns();
  };

  auto fieldCountError = [&](int line, int found, std::string_view text) {
    const int shownCol = found < ncols ? found : ncols - 1;
    std::string msg = at(file, line) + columnRef(names, shownCol) + "the row has " +
                      std::to_string(found) + (found == 1 ? " field" : " fields") +
                      ", the header " + std::to_string(ncols) +
                      (found < ncols ? " (this and later columns are missing)"
                                     : " (extra fields after the last column)");
    for (char other : kSeparators)
      if (other != sep && countFields(text, other) == ncols)
        msg += "; this row seems to be separated by " + sepName(other) + ", the header by " +
               sepName(sep);
    return Error{msg};
  };
  auto cellError = [&](int line, int col, std::string_view cell) -> std::optional<Error> {
    double v = 0.0;
    std::optional<std::string> problem = cellProblem(cell, sep, v);
    if (!problem) {
      out[static_cast<std::size_t>(col)][table.rows] = v;
      return std::nullopt;
    }
    return Error{at(file, line) + columnRef(names, col) + *problem};
  };

  const char* const textEnd = head.data.data() + head.data.size();
  // The common row: cells that are plain numbers, no quotes, no space. One pass: from_chars
  // stops at the separator, and the rest of the loop only checks what follows. Returns where
  // the next row starts, or nullptr to leave the row to the careful line-wise path below, which
  // accepts exactly the same rows (and more) and explains the others.
  auto fastRow = [&](const char* p) -> const char* {
    if (*p == '#') return nullptr;
    for (int col = 0; col < ncols; ++col) {
      if (double* dst = out[static_cast<std::size_t>(col)]) {
        double v = 0.0;
        auto [next, ec] = std::from_chars(p, textEnd, v);
        if (ec != std::errc() || !std::isfinite(v)) return nullptr;
        dst[table.rows] = v;
        p = next;
      } else {
        while (p < textEnd && *p != sep && *p != '\n' && *p != '"')
          ++p;
        if (p < textEnd && *p == '"') return nullptr;
      }
      if (col + 1 < ncols) {
        if (p == textEnd || *p != sep) return nullptr;
        ++p;
      } else {
        if (p == textEnd) return p;
        if (*p == '\n') return p + 1;
        if (*p == '\r' && p + 1 == textEnd) return textEnd;
        if (*p == '\r' && p[1] == '\n') return p + 2;
        return nullptr;
      }
    }
    return nullptr;
  };

  const char* p = head.data.data();
  int lineNo = head.dataLineBefore;
  int blankLine = 0;
  std::vector<std::string> quoted;
  while (p < textEnd) {
    ++lineNo;
    makeRoom();
    if (blankLine == 0) {
      if (const char* next = fastRow(p)) {
        if (table.rows == 0) table.firstLine = lineNo;
        ++table.rows;
        p = next;
        continue;
      }
    }
    const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(textEnd - p));
    const char* lineEnd = nl ? static_cast<const char*>(nl) : textEnd;
    std::string_view line(p, static_cast<std::size_t>(lineEnd - p));
    p = nl ? lineEnd + 1 : textEnd;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);

    if (isBlank(line)) {
      if (blankLine == 0) blankLine = lineNo;
      continue;
    }
    if (blankLine != 0)
      return Error{at(file, blankLine) +
                   "blank line among the data rows (only trailing blank lines are allowed)"};
    if (table.rows == 0) table.firstLine = lineNo;
    if (line.front() == '#')
      return Error{at(file, lineNo) + "'#' lines are only allowed before the header row"};

    if (line.find('"') != std::string_view::npos) {
      // Quoted cells, possibly with separators inside: split properly.
      if (std::optional<std::string> bad = splitQuoted(line, sep, quoted))
        return Error{at(file, lineNo) + *bad};
      if (static_cast<int>(quoted.size()) != ncols)
        return fieldCountError(lineNo, static_cast<int>(quoted.size()), line);
      for (int col = 0; col < ncols; ++col) {
        if (!out[static_cast<std::size_t>(col)]) continue;
        if (auto e = cellError(lineNo, col, quoted[static_cast<std::size_t>(col)])) return *e;
      }
      ++table.rows;
      continue;
    }

    std::size_t pos = 0;
    for (int col = 0; col < ncols; ++col) {
      std::size_t end = line.find(sep, pos);
      const bool last = end == std::string_view::npos;
      if (last) end = line.size();
      // The row's shape first: a row split by another separator is reported as such.
      if (col + 1 < ncols && last) return fieldCountError(lineNo, col + 1, line);
      if (col + 1 == ncols && !last) return fieldCountError(lineNo, countFields(line, sep), line);
      if (out[static_cast<std::size_t>(col)]) {
        if (auto e = cellError(lineNo, col, line.substr(pos, end - pos))) return *e;
      }
      pos = end + 1;
    }
    ++table.rows;
  }
  if (table.rows == 0)
    return Error{at(file, head.header.headerLine) + "no data rows after the header row"};
  for (Eigen::VectorXd& c : table.columns)
    c.conservativeResize(table.rows);
  return table;
}

// ---------------------------------------------------------------------------------------------
// Time column

struct Timing {
  double ts = 0.0;
  double t0 = 0.0;
  bool resample = false;  // interpolate onto the grid t0 + k ts
};

Result<Timing> timingFromColumn(const Head& head, const std::string& file,
                                const CsvReadOptions& options, int col, Eigen::VectorXd& t,
                                int firstLine) {
  const std::vector<std::string>& names = head.header.columns;
  const std::string& name = names[static_cast<std::size_t>(col)];
  const std::string ref = columnRef(names, col);
  auto lineOf = [&](Eigen::Index k) { return firstLine + static_cast<int>(k); };

  // Units: seconds unless the metadata or the name's suffix says otherwise.
  const std::string unit = columnUnit(head.header, name);
  const std::optional<std::pair<double, bool>> scale = timeScale(unit);
  if (!scale) {
    const auto meta = head.metadataLine.find("unit." + name);
    const int line = meta != head.metadataLine.end() ? meta->second : head.header.headerLine;
    return Error{at(file, line) + ref + "unit '" + unit +
                 "' is not a time unit (s, ms, us, ns, min, h)"};
  }
  if (scale->first != 1.0) {
    if (scale->second)
      t /= scale->first;
    else
      t *= scale->first;
  }

  const Eigen::Index n = t.size();
  for (Eigen::Index k = 1; k < n; ++k) {
    if (!(t[k] > t[k - 1]))
      return Error{at(file, lineOf(k)) + ref + "time " + number(t[k]) +
                   " s is not after the previous row's " + number(t[k - 1]) + " s (line " +
                   std::to_string(lineOf(k - 1)) + "); time must increase strictly"};
  }

  Timing timing;
  timing.t0 = t[0];
  // The sample time a caller or the file declares; checked against the column below.
  double declared = 0.0;
  std::string declaredWhere, declaredWhat;
  if (options.ts > 0.0) {
    declared = options.ts;
    declaredWhere = at(file, head.header.headerLine);
    declaredWhat =
        "the given sample time ts=" + number(options.ts) + " s (--ts / CsvReadOptions::ts)";
  } else if (head.ts) {
    declared = *head.ts;
    declaredWhere = at(file, head.metadataLine.at("ts"));
    declaredWhat = "'# ts=" + head.header.metadata.at("ts") + "'";
  }
  if (n < 2) {
    if (declared <= 0.0)
      return Error{at(file, firstLine) + ref +
                   "a single data row: the time column gives no sample time; give one (--ts S "
                   "on the command line or a '# ts=' line)"};
    timing.ts = declared;
    return timing;
  }

  auto step = [&t](Eigen::Index k) { return t[k + 1] - t[k]; };  // step k ends at row k + 1
  std::vector<double> sorted(static_cast<std::size_t>(n - 1));
  for (Eigen::Index k = 0; k + 1 < n; ++k)
    sorted[static_cast<std::size_t>(k)] = step(k);
  const auto mid = sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2);
  std::nth_element(sorted.begin(), mid, sorted.end());
  double median = *mid;
  if (sorted.size() % 2 == 0) median = 0.5 * (median + *std::max_element(sorted.begin(), mid));
  const double tol = options.jitterTolerance;

  Eigen::Index worst = 0;
  double minStep = step(0), maxStep = step(0);
  for (Eigen::Index k = 1; k + 1 < n; ++k) {
    const double s = step(k);
    if (std::abs(s - median) > std::abs(step(worst) - median)) worst = k;
    minStep = std::min(minStep, s);
    maxStep = std::max(maxStep, s);
  }
  const double worstDeviation = std::abs(step(worst) - median) / median;
  // On a regular grid the mean step equals the median step, but the mean is not biased by the
  // rounding of printed times (it only sees the first and last), so it is the sample time.
  const double mean = (t[n - 1] - t[0]) / static_cast<double>(n - 1);
  const bool disagrees = declared > 0.0 && std::abs(declared - mean) > tol * mean;

  if (options.resample && (worstDeviation > tol || disagrees)) {
    timing.ts = declared > 0.0 ? declared : median;
    timing.resample = true;
    return timing;
  }
  if (worstDeviation > tol) {
    return Error{at(file, lineOf(worst + 1)) + ref + "irregular time steps: they range from " +
                 number(minStep) + " s to " + number(maxStep) + " s around the median " +
                 number(median) + " s; the worst, on line " + std::to_string(lineOf(worst + 1)) +
                 ", deviates from the median by " + percent(worstDeviation) + " (tolerance " +
                 percent(tol) +
                 "). To read it, resample onto a regular grid: set CsvReadOptions::resample, or "
                 "tick \"Resample to a regular grid\" in the Open dialog"};
  }
  if (disagrees)
    return Error{declaredWhere + ref + declaredWhat +
                 " disagrees with the time column, whose step is " + number(mean) + " s (by " +
                 percent(std::abs(declared - mean) / mean) + ", tolerance " + percent(tol) + ")"};
  timing.ts = declared > 0.0 ? declared : mean;
  if (head.t0) {
    if (std::abs(*head.t0 - timing.t0) > tol * timing.ts)
      return Error{at(file, head.metadataLine.at("t0")) + ref +
                   "'# t0=" + head.header.metadata.at("t0") + "' disagrees with the first time " +
                   number(timing.t0) + " s"};
    timing.t0 = *head.t0;
  }
  return timing;
}

// ---------------------------------------------------------------------------------------------
// Writing

bool isReservedKey(const std::string& key) {
  return key == "ts" || key == "t0" || key.rfind("unit.", 0) == 0;
}

std::string oneLine(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  std::replace(s.begin(), s.end(), '\r', ' ');
  return s;
}

// A header name as written: quoted when it holds a separator, a quote, surrounding space or a
// leading '#' (which would make the header a metadata line).
std::string headerName(const std::string& raw) {
  const std::string name = oneLine(raw);
  const bool quote =
      name.find_first_of(",;\t\"") != std::string::npos ||
      (!name.empty() && (name.front() == '#' || isSpace(name.front()) || isSpace(name.back())));
  if (!quote) return name;
  std::string out = "\"";
  for (char c : name)
    out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

void appendNumber(std::string& out, double v) {
  std::array<char, 32> buf{};
  auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  out.append(buf.data(), end);
}

// Produces the file text in pieces: `flush(buffer)` is called whenever the buffer passes
// `chunk` bytes and once at the end; it returns false to stop.
bool produceCsv(const TimeSeries& series, std::size_t chunk,
                const std::function<bool(std::string&)>& flush) {
  std::vector<const Channel*> channels;
  for (const Channel& c : series.inputs())
    channels.push_back(&c);
  for (const Channel& c : series.outputs())
    channels.push_back(&c);

  std::string out;
  out += "# ts=";
  appendNumber(out, series.ts());
  out += '\n';
  if (series.t0() != 0.0 || std::signbit(series.t0())) {
    out += "# t0=";
    appendNumber(out, series.t0());
    out += '\n';
  }
  for (const Channel* c : channels)
    if (!c->unit.empty()) out += "# unit." + oneLine(c->name) + "=" + oneLine(c->unit) + "\n";
  for (const auto& [rawKey, value] : series.metadata()) {
    std::string key = oneLine(rawKey);
    std::replace(key.begin(), key.end(), '=', '_');
    if (trim(key).empty() || isReservedKey(std::string(trim(key)))) continue;
    out += "# " + key + "=" + oneLine(value) + "\n";
  }
  // The time column is "t" unless a channel has that name; the reader then finds ts and t0 in
  // the metadata lines instead.
  std::string timeName = "t";
  while (series.find(timeName))
    timeName += "_s";
  out += timeName;
  for (const Channel* c : channels) {
    out += ',';
    out += headerName(c->name);
  }
  out += '\n';

  for (Eigen::Index k = 0; k < series.size(); ++k) {
    appendNumber(out, series.time(k));
    for (const Channel* c : channels) {
      out += ',';
      appendNumber(out, c->values[k]);
    }
    out += '\n';
    if (out.size() >= chunk) {
      if (!flush(out)) return false;
      out.clear();
    }
  }
  return flush(out);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Public API

CsvReadOptions guessColumns(const CsvHeader& header) {
  const std::vector<std::string>& cols = header.columns;
  std::vector<bool> used(cols.size(), false);
  auto isIndex = [](const std::string& name) {
    const std::string l = lower(name);
    return l == "k" || l == "n" || l == "i" || l == "idx" || l == "index" || l == "sample";
  };
  // The first unused column satisfying `match`, or -1.
  auto find = [&](const std::function<bool(const std::string&)>& match, bool fromBack = false) {
    for (std::size_t j = 0; j < cols.size(); ++j) {
      const std::size_t i = fromBack ? cols.size() - 1 - j : j;
      if (!used[i] && match(cols[i])) {
        used[i] = true;
        return static_cast<int>(i);
      }
    }
    return -1;
  };
  auto exact = [&](std::initializer_list<const char*> names) {
    return find([names](const std::string& c) {
      const std::string l = lower(c);
      return std::any_of(names.begin(), names.end(), [&](const char* n) { return l == n; });
    });
  };
  auto prefix = [&](std::initializer_list<const char*> prefixes) {
    return find([prefixes](const std::string& c) {
      const std::string l = lower(c);
      return std::any_of(prefixes.begin(), prefixes.end(),
                         [&](const char* p) { return l.rfind(p, 0) == 0; });
    });
  };
  auto containing = [&](const char* word) {
    return find([word](const std::string& c) { return lower(c).find(word) != std::string::npos; });
  };

  int t = exact({"t", "time"});
  int u = exact({"u"});
  int y = exact({"y"});
  if (t < 0) t = prefix({"t_", "time"});
  if (u < 0) u = prefix({"u"});
  if (y < 0) y = prefix({"y"});
  if (u < 0) u = containing("input");
  if (y < 0) y = containing("output");
  // Positional fallbacks, skipping index columns (k, n, ...): input the first column left,
  // output the last one. Time is never guessed from position alone: a wrong guess would fail.
  auto notIndex = [&](const std::string& c) { return !isIndex(c); };
  if (u < 0) u = find(notIndex);
  if (y < 0) y = find(notIndex, true);

  CsvReadOptions options;
  options.timeColumn = t >= 0 ? cols[static_cast<std::size_t>(t)] : std::string();
  options.inputColumns.clear();
  options.outputColumns.clear();
  if (u >= 0) options.inputColumns.push_back(cols[static_cast<std::size_t>(u)]);
  if (y >= 0) options.outputColumns.push_back(cols[static_cast<std::size_t>(y)]);
  return options;
}

std::string columnUnit(const CsvHeader& header, const std::string& column) {
  if (auto it = header.metadata.find("unit." + column); it != header.metadata.end())
    return it->second;
  const std::size_t underscore = column.rfind('_');
  if (underscore == std::string::npos) return {};
  const std::string suffix = column.substr(underscore + 1);
  return isKnownUnit(suffix) ? suffix : std::string();
}

Result<CsvHeader> parseCsvHeader(std::string_view text, const std::string& fileName) {
  Result<Head> head = scanHead(text, fileName);
  if (!head) return head.error();
  return std::move(head->header);
}

Result<TimeSeries> parseCsv(std::string_view text, const std::string& fileName,
                            const CsvReadOptions& options) {
  if (!std::isfinite(options.ts) || options.ts < 0.0)
    return Error{fileName +
                 ": CsvReadOptions::ts must be 0 (not given) or a positive number of "
                 "seconds, got " +
                 number(options.ts)};
  if (!std::isfinite(options.jitterTolerance) || options.jitterTolerance < 0.0)
    return Error{fileName +
                 ": CsvReadOptions::jitterTolerance must be a non-negative fraction, got " +
                 number(options.jitterTolerance)};

  Result<Head> scanned = scanHead(text, fileName);
  if (!scanned) return scanned.error();
  const Head& head = *scanned;
  Result<Selection> sel = selectColumns(head, fileName, options);
  if (!sel) return sel.error();

  // Table slotCount: inputs, outputs, then the time column.
  std::vector<int> slotOf(head.header.columns.size(), -1);
  int slotCount = 0;
  for (int i : sel->inputs)
    slotOf[static_cast<std::size_t>(i)] = slotCount++;
  for (int i : sel->outputs)
    slotOf[static_cast<std::size_t>(i)] = slotCount++;
  if (sel->time >= 0) slotOf[static_cast<std::size_t>(sel->time)] = slotCount++;
  Result<Table> table = readRows(head, fileName, slotOf, slotCount);
  if (!table) return table.error();
  std::vector<Eigen::VectorXd>& data = table->columns;

  Timing timing;
  if (sel->time >= 0) {
    Result<Timing> fromColumn =
        timingFromColumn(head, fileName, options, sel->time, data.back(), table->firstLine);
    if (!fromColumn) return fromColumn.error();
    timing = *fromColumn;
  } else {
    timing.ts = options.ts > 0.0 ? options.ts : head.ts.value_or(0.0);
    timing.t0 = head.t0.value_or(0.0);
    if (timing.ts <= 0.0)
      return Error{at(fileName, head.header.headerLine) +
                   "no time column ('t' is not in the header and none was selected) and no "
                   "sample time: give one (--ts S on the command line or a '# ts=' line), or "
                   "select the time column"};
  }

  if (timing.resample) {
    Eigen::MatrixXd values(table->rows, slotCount - 1);
    for (int j = 0; j + 1 < slotCount; ++j)
      values.col(j) = data[static_cast<std::size_t>(j)];
    Result<Eigen::MatrixXd> grid = interpolateOnGrid(data.back(), values, timing.ts);
    if (!grid)
      return Error{at(fileName, head.header.headerLine) + "cannot resample: " + grid.message()};
    for (int j = 0; j + 1 < slotCount; ++j)
      data[static_cast<std::size_t>(j)] = grid->col(j);
  }

  auto channel = [&](int col) {
    const std::string& name = head.header.columns[static_cast<std::size_t>(col)];
    return Channel{
        name, columnUnit(head.header, name),
        std::move(data[static_cast<std::size_t>(slotOf[static_cast<std::size_t>(col)])])};
  };
  std::vector<Channel> inputs, outputs;
  for (int i : sel->inputs)
    inputs.push_back(channel(i));
  for (int i : sel->outputs)
    outputs.push_back(channel(i));

  // Metadata first on an empty series, so that each withMetadata copies no samples.
  Result<TimeSeries> base = TimeSeries::create(timing.ts, {}, {}, timing.t0);
  if (!base) return Error{at(fileName, 0) + base.message()};
  TimeSeries series = std::move(*base);
  for (const auto& [key, value] : head.header.metadata)
    if (!isReservedKey(key)) series = series.withMetadata(key, value);
  Result<TimeSeries> made = series.withChannels(std::move(inputs), std::move(outputs));
  if (!made) return Error{at(fileName, 0) + made.message()};
  return made;
}

Result<TimeSeries> readCsv(const QString& path, const CsvReadOptions& options) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    return Error{path.toStdString() + ": cannot open: " + file.errorString().toStdString()};
  const qint64 size = file.size();
  if (size > 0) {
    // Mapping avoids a copy of the whole file; fall back to reading where it is not possible.
    if (const uchar* mapped = file.map(0, size)) {
      Result<TimeSeries> r = parseCsv(
          std::string_view(reinterpret_cast<const char*>(mapped), static_cast<std::size_t>(size)),
          path.toStdString(), options);
      file.unmap(const_cast<uchar*>(mapped));
      return r;
    }
  }
  const QByteArray bytes = file.readAll();
  if (file.error() != QFileDevice::NoError)
    return Error{path.toStdString() + ": cannot read: " + file.errorString().toStdString()};
  return parseCsv(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())),
                  path.toStdString(), options);
}

Result<CsvHeader> readCsvHeader(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    return Error{path.toStdString() + ": cannot open: " + file.errorString().toStdString()};
  // The head of a file is small: read a first piece, ending at a line break, and all of it only
  // when the header row is not in that piece.
  constexpr qint64 kPiece = 1 << 20;
  QByteArray bytes = file.read(kPiece);
  if (!file.atEnd()) {
    const qsizetype lastBreak = bytes.lastIndexOf('\n');
    Result<CsvHeader> head = parseCsvHeader(
        std::string_view(bytes.constData(),
                         static_cast<std::size_t>(std::max<qsizetype>(lastBreak, 0))),
        path.toStdString());
    if (head) return head;
    bytes += file.readAll();
  }
  if (file.error() != QFileDevice::NoError)
    return Error{path.toStdString() + ": cannot read: " + file.errorString().toStdString()};
  return parseCsvHeader(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())),
                        path.toStdString());
}

Status writeCsv(const QString& path, const TimeSeries& series) {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly))
    return Error{path.toStdString() + ": cannot write: " + file.errorString().toStdString()};
  const bool written = produceCsv(series, std::size_t{1} << 20, [&file](std::string& chunk) {
    return file.write(chunk.data(), static_cast<qint64>(chunk.size())) ==
           static_cast<qint64>(chunk.size());
  });
  if (!written) {
    const std::string why = file.errorString().toStdString();
    file.cancelWriting();
    return Error{path.toStdString() + ": cannot write: " + why};
  }
  if (!file.commit())
    return Error{path.toStdString() + ": cannot write: " + file.errorString().toStdString()};
  return {};
}

std::string formatCsv(const TimeSeries& series) {
  std::string text;
  (void)produceCsv(series, std::string::npos, [&text](std::string& chunk) {
    text = std::move(chunk);
    return true;
  });
  return text;
}

}  // namespace airmotor
