#pragma once

// Internal to airmotor_io (see csv_text.h): the first step of reading a CSV file.

#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "common/result.h"
#include "io/csv.h"

namespace airmotor::csv_detail {

/// The head of a CSV file: its '#' metadata lines and header row, and where the data starts.
struct Head {
  CsvHeader header;
  std::map<std::string, int> metadataLine;  ///< key -> line of its '# key=value'
  std::optional<double> ts;                 ///< '# ts='
  std::optional<double> t0;                 ///< '# t0='
  std::string_view data;  ///< the text after the header row (a view into the scanned text)
};

/// Reads the head of `text` (a leading UTF-8 BOM skipped): metadata lines, checked for repeated
/// keys and bad ts / t0 values, then the header row, whose separator is detected against the
/// first data row. `file` is used in messages only.
Result<Head> scanHead(std::string_view text, const std::string& file);

}  // namespace airmotor::csv_detail
