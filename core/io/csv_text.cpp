#include "io/csv_text.h"

#include "io/message_text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <utility>

namespace airmotor::csv_detail {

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

char detectSeparator(std::string_view header, std::string_view firstRow) {
  char best = ',';
  int bestFields = 0;
  bool bestConsistent = false;
  for (char sep : kSeparators) {
    const int fields = countFields(header, sep);
    if (fields < 2) continue;  // not in the header (outside quotes)
    const bool consistent = firstRow.empty() || countFields(firstRow, sep) == fields;
    if ((consistent && !bestConsistent) || (consistent == bestConsistent && fields > bestFields)) {
      best = sep;
      bestFields = fields;
      bestConsistent = consistent;
    }
  }
  return best;
}

bool parseFast(std::string_view cell, double& value) {
  const char* end = cell.data() + cell.size();
  auto [ptr, ec] = std::from_chars(cell.data(), end, value);
  return ec == std::errc() && ptr == end && std::isfinite(value);
}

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

bool isReservedKey(const std::string& key) {
  return key == "ts" || key == "t0" || key.rfind("unit.", 0) == 0;
}

void appendNumber(std::string& out, double v) {
  std::array<char, 32> buf{};
  auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  out.append(buf.data(), end);
}

std::string number(double v) {
  std::string out;
  appendNumber(out, v);
  return out;
}

std::string percent(double fraction) {
  std::array<char, 32> buf{};
  std::snprintf(buf.data(), buf.size(), "%.3g %%", 100.0 * fraction);
  return buf.data();
}

std::string shown(std::string_view cell) {
  std::string out = "'";  // a damaged file's bytes shown, not echoed
  out += printableText(cell, 40);
  out += '\'';
  return out;
}

std::string sepName(char sep) {
  return sep == '\t' ? "tab" : std::string("'") + sep + "'";
}

std::string at(const std::string& file, int line) {
  return line > 0 ? file + ":" + std::to_string(line) + ": " : file + ": ";
}

std::string columnRef(const std::vector<std::string>& columns, int index) {
  return "column '" + printableText(columns[static_cast<std::size_t>(index)], 80) + "' (" +
         std::to_string(index + 1) + "): ";
}

Error fileError(const QString& path, std::string_view action, const QString& why) {
  return Error{path.toStdString() + ": cannot " + std::string(action) + ": " + why.toStdString()};
}

}  // namespace airmotor::csv_detail
