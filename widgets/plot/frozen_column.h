#pragma once
// A table's first column kept in view while the others scroll sideways (issue 23: the model
// column of a wide metrics table), as Qt's "frozen column" example does it.

class QTableView;

namespace airmotor {

/// Lays a second view over `table`'s first column: the same model and selection, only that
/// column shown, following the table's rows (scrolling, sorting, resizing) but not its sideways
/// scrolling. The overlay is a child of `table` and lives as long as it does.
void freezeFirstColumn(QTableView* table);

}  // namespace airmotor
