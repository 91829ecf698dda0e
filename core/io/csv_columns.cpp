// Choosing columns: the internal selectColumns (csv_columns.h), and the public guessColumns and
// columnUnit (io/csv.h).
#include "io/csv_columns.h"

#include "io/message_text.h"

#include <algorithm>
#include <functional>
#include <initializer_list>
#include <iterator>
#include <string_view>

#include "io/csv_text.h"

namespace airmotor {
namespace {

// Units recognised as the suffix of a column name after its last '_'.
constexpr std::string_view kKnownUnits[] = {
    "V",      "mV", "uV",   "kV",  "A",  "mA",  "uA",  "s",   "ms",  "us",   "\xC2\xB5s", "ns",
    "min",    "h",  "Hz",   "kHz", "Pa", "kPa", "MPa", "hPa", "bar", "mbar", "psi",       "N",
    "kN",     "Nm", "mNm",  "m",   "cm", "mm",  "um",  "rad", "deg", "rpm",  "rad/s",     "rev/min",
    "counts", "%",  "degC", "K",   "W",  "kW",  "kg",  "g",   "m/s", "mm/s", "l/min",     "L"};

bool isKnownUnit(std::string_view unit) {
  return std::find(std::begin(kKnownUnits), std::end(kKnownUnits), unit) != std::end(kKnownUnits);
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) {
    if (!out.empty()) out += ", ";
    out += printableText(n, 80);  // a damaged header's bytes shown, not echoed
  }
  return out;
}

enum class Role { Input, Output, Time };

const char* roleName(Role role) {
  return role == Role::Input ? "input" : role == Role::Output ? "output" : "time";
}

}  // namespace

namespace csv_detail {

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
  std::string_view timeName = options.timeColumn;
  if (timeName.empty()) {
    const auto t = std::find(columns.begin(), columns.end(), "t");
    if (t != columns.end() && !used[static_cast<std::size_t>(t - columns.begin())]) timeName = "t";
  }
  if (!timeName.empty()) {
    Result<int> i = pick(std::string(timeName), Role::Time);
    if (!i) return i.error();
    sel.time = *i;
  }
  return sel;
}

}  // namespace csv_detail

ColumnRoles guessColumnRoles(const CsvHeader& header) {
  const std::vector<std::string>& cols = header.columns;
  std::vector<bool> used(cols.size(), false);
  ColumnRoles roles;
  // Gives `guess` the first (or last) unused column satisfying `match`, with every unused column
  // satisfying it as a candidate; false, `guess` untouched, when none does.
  auto take = [&](ColumnGuess& guess, const std::function<bool(const std::string&)>& match,
                  bool fromBack = false) {
    std::vector<std::size_t> fits;
    for (std::size_t i = 0; i < cols.size(); ++i)
      if (!used[i] && match(cols[i])) fits.push_back(i);
    if (fits.empty()) return false;
    const std::size_t chosen = fromBack ? fits.back() : fits.front();
    used[chosen] = true;
    guess.column = cols[chosen];
    for (std::size_t i : fits)
      guess.candidates.push_back(cols[i]);
    return true;
  };
  auto exact = [](std::initializer_list<const char*> names) {
    return [names](const std::string& c) {
      const std::string l = lower(c);
      return std::any_of(names.begin(), names.end(), [&](const char* n) { return l == n; });
    };
  };
  auto prefix = [](std::initializer_list<const char*> prefixes) {
    return [prefixes](const std::string& c) {
      const std::string l = lower(c);
      return std::any_of(prefixes.begin(), prefixes.end(),
                         [&](const char* p) { return l.rfind(p, 0) == 0; });
    };
  };
  auto containing = [](const char* word) {
    return [word](const std::string& c) { return lower(c).find(word) != std::string::npos; };
  };
  auto isIndex = [](const std::string& name) {
    const std::string l = lower(name);
    return l == "k" || l == "n" || l == "i" || l == "idx" || l == "index" || l == "sample";
  };

  ColumnGuess& t = roles.time;
  ColumnGuess& u = roles.input;
  ColumnGuess& y = roles.output;
  const bool tByName = take(t, exact({"t", "time"}));
  bool uByName = take(u, exact({"u"}));
  bool yByName = take(y, exact({"y"}));
  if (!tByName) take(t, prefix({"t_", "time"}));
  if (!uByName) uByName = take(u, prefix({"u"}));
  if (!yByName) yByName = take(y, prefix({"y"}));
  if (!uByName) uByName = take(u, containing("input"));
  if (!yByName) yByName = take(y, containing("output"));
  // Positional fallbacks, skipping index columns (k, n, ...): input the first column left,
  // output the last one. Time is never guessed from position alone: a wrong guess would fail.
  auto notIndex = [&](const std::string& c) { return !isIndex(c); };
  if (!uByName && !yByName) {
    // Neither named: the columns left are candidates for both, and no better one than another.
    std::vector<std::size_t> left;
    for (std::size_t i = 0; i < cols.size(); ++i)
      if (!used[i] && notIndex(cols[i])) left.push_back(i);
    for (std::size_t i : left) {
      u.candidates.push_back(cols[i]);
      if (left.size() >= 2) y.candidates.push_back(cols[i]);
    }
    if (!left.empty()) u.column = cols[left.front()];
    if (left.size() >= 2) y.column = cols[left.back()];
    u.byPosition = !left.empty();
    y.byPosition = left.size() >= 2;
  } else if (!uByName) {
    u.byPosition = take(u, notIndex);
  } else if (!yByName) {
    y.byPosition = take(y, notIndex, true);
  }
  return roles;
}

CsvReadOptions guessColumns(const CsvHeader& header) {
  const ColumnRoles roles = guessColumnRoles(header);
  CsvReadOptions options;
  options.timeColumn = roles.time.column;
  options.inputColumns.clear();
  options.outputColumns.clear();
  if (!roles.input.column.empty()) options.inputColumns.push_back(roles.input.column);
  if (!roles.output.column.empty()) options.outputColumns.push_back(roles.output.column);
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

}  // namespace airmotor
