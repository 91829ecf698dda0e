#pragma once

// Internal to airmotor_io (see csv_text.h): the data rows of a CSV file.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "common/result.h"
#include "io/csv_head.h"

namespace airmotor::csv_detail {

/// The selected columns of the data rows.
struct Table {
  std::vector<Eigen::VectorXd> columns;  ///< one per selected column, in slot order
  Eigen::Index rows = 0;
  int firstLine = 0;  ///< physical line of row 0; rows are on consecutive lines
};

/// Reads every data row after `head`; `slotOf[i]` is the Table column of header column i, or -1
/// when the column is not selected (its cells are then only counted, not parsed), and
/// `slotCount` the number of Table columns. Fails on the first row with the wrong number of
/// fields, a cell that is not a finite number, a '#' line or a blank line among the rows, and
/// when there are no rows.
Result<Table> readRows(const Head& head, const std::string& file, const std::vector<int>& slotOf,
                       int slotCount);

}  // namespace airmotor::csv_detail
