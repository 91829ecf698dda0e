// The data rows of a CSV file (csv_rows.h): a fast path for plain numbers, a careful one that
// explains what is wrong.
#include "io/csv_rows.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>

#include "io/csv_text.h"

namespace airmotor::csv_detail {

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
  // Stores the cell's number in the current row, or returns what is wrong with it.
  auto storeCell = [&](int line, int col, std::string_view cell) -> std::optional<Error> {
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
  int lineNo = head.header.headerLine;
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
    const std::string_view line = takeLine(p, textEnd);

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
        if (auto e = storeCell(lineNo, col, quoted[static_cast<std::size_t>(col)])) return *e;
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
        if (auto e = storeCell(lineNo, col, line.substr(pos, end - pos))) return *e;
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

}  // namespace airmotor::csv_detail
