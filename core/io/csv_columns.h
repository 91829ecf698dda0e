#pragma once

// Internal to airmotor_io (see csv_text.h): which header columns a read takes.

#include <string>
#include <vector>

#include "common/result.h"
#include "io/csv.h"
#include "io/csv_head.h"

namespace airmotor::csv_detail {

/// The columns a read takes, as 0-based header indices.
struct Selection {
  std::vector<int> inputs, outputs;
  int time = -1;  ///< -1: no time column
};

/// Finds the columns `options` names in the header; the time column defaults to "t" when the
/// header has it and it is not otherwise selected. Fails on an empty, missing, ambiguous (a name
/// the header has twice) or twice-selected name, and when neither input nor output is selected.
Result<Selection> selectColumns(const Head& head, const std::string& file,
                                const CsvReadOptions& options);

}  // namespace airmotor::csv_detail
