#pragma once
// The structure-search dialog's live results table: one row per candidate as it is reported,
// the best so far in bold with a star, sortable by every column.

#include <QString>
#include <QTableWidget>
#include <cstddef>
#include <vector>

#include "train/structure_search.h"

class QTableWidgetItem;

namespace airmotor {

/// `v` as a table cell or a status line shows it: "-" when not scored (NaN), "inf" or "-inf",
/// else QString::number(v, format, precision).
QString searchScoreText(double v, char format = 'g', int precision = 4);

/// The candidates of one search (docks/structure_search_dialog.h), in rows that fill as they
/// are reported; the cells are not editable.
class StructureSearchTable : public QTableWidget {
  Q_OBJECT

 public:
  /// The table's columns. Number cells hold their value in Qt::UserRole (NaN when not scored),
  /// which is also what they sort by; the Index cell holds the candidate's 0-based index in
  /// SearchResult::candidates.
  enum Column {
    Index,
    Ny,
    Nu,
    Nk,
    Hidden,
    Parameters,
    EstimationMpo,
    HoldoutMpo,
    HoldoutOsa,
    Aic,
    Fpe,
    Seconds,
    ErrorText,
    ColumnCount
  };

  explicit StructureSearchTable(QWidget* parent = nullptr);

  /// Empties the table for a search of `candidates` candidates; none is the best.
  void reset(std::size_t candidates);
  /// Column titles, the errors' in `unit` squared ("" for unknown).
  void setHeaders(const QString& unit);
  /// Shows candidate `index` (0-based, < reset's count) in its row, a new one the first time;
  /// its cells are made anew, so markBest() it again if it is the best.
  void showCandidate(int index, const SearchCandidate& c);
  /// Makes candidate `index` the best (-1: none): bold with a star, and tinted when `final` (the
  /// search's selection); the previous best is shown plainly again.
  void markBest(int index, bool final);
  /// Marks the other candidates combined with the best (SearchResult::combined) with a plus,
  /// once a search's rows are final (reset() clears them with the rows).
  void markCombined(const std::vector<int>& members);
  /// The best candidate so far, -1 for none.
  int best() const { return best_; }
  /// Whether candidate `index` has a row, and how many have.
  bool hasRow(int index) const;
  int rowsShown() const;
  /// Scrolls candidate `index`'s row to the centre; nothing when it has none.
  void scrollToCandidate(int index);

 private:
  std::vector<QTableWidgetItem*> rows_;  // each candidate's Index cell, null until shown
  int best_ = -1;
};

}  // namespace airmotor
