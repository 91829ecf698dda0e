#pragma once
// The structure-search dialog's Candidates group: the ny, nu and nk ranges and the hidden sizes
// to try, read into a search's grid.

#include <QGroupBox>
#include <QString>

#include "common/result.h"
#include "train/structure_search.h"

class QLabel;
class QLineEdit;
class QSpinBox;

namespace airmotor {

/// Whether a search of `kind` tries hidden layer sizes (the MLP and the Elman network).
bool searchesHiddenSizes(ModelKind kind);
/// Whether a search of `kind` can combine its best candidates (SearchOptions::combine: the MLP).
bool combinesCandidates(ModelKind kind);

/// The candidates a structure search tries: ny, nu and nk each from..to, and for the networks a
/// list (5,10,15) or a range (5..20) of hidden sizes; a line under them that the dialog fills
/// (the candidate count, or what is wrong).
class StructureSearchForm : public QGroupBox {
  Q_OBJECT

 public:
  explicit StructureSearchForm(QWidget* parent = nullptr);

  /// Sets the ranges from the smallest to the largest of `grid`'s ny, nu, nk (an empty list
  /// leaves its range), and the hidden sizes to its list (empty: the Training dock's).
  void setGrid(const SearchOptions& grid);
  /// Writes the ranges into `o.ny`, `o.nu`, `o.nk` and, when searchesHiddenSizes(o.fit.model),
  /// the hidden sizes into `o.hidden` (else it is emptied), and the candidates to combine into
  /// `o.combine` (1 unless combinesCandidates(o.fit.model)); fails with a sentence naming the
  /// field, `o` then partly written.
  Status readGrid(SearchOptions& o) const;
  void setCountText(const QString& text);
  /// The ranges, and the hidden sizes, editable or not.
  void setRangesEnabled(bool enabled);
  void setHiddenEnabled(bool enabled);
  /// The "Combine the best" box (kDefaultSearchCombine at first) editable or not.
  void setCombineEnabled(bool enabled);

 signals:
  /// A range or the hidden sizes were edited.
  void changed();

 private:
  QSpinBox* nyFrom_;
  QSpinBox* nyTo_;
  QSpinBox* nuFrom_;
  QSpinBox* nuTo_;
  QSpinBox* nkFrom_;
  QSpinBox* nkTo_;
  QLineEdit* hidden_;
  QSpinBox* combine_;
  QLabel* count_;
};

}  // namespace airmotor
