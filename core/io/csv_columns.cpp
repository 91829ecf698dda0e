// Choosing columns: the internal selectColumns (csv_columns.h), and the public guessColumns and
// columnUnit (io/csv.h).
#include "io/csv_columns.h"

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
  for (const std::string& n : names)
    out += (out.empty() ? "" : ", ") + n;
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

}  // namespace airmotor
