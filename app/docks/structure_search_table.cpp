// The structure-search dialog's results table: number cells that sort by value, a row per
// candidate, the best marked.
#include "docks/structure_search_table.h"

#include <QHeaderView>
#include <QTableWidgetItem>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace airmotor {
namespace {

constexpr double kUnscored = std::numeric_limits<double>::quiet_NaN();

// A number cell: shows `text`, sorts by its value (Qt::UserRole), the unscored (NaN) last.
class ScoreItem : public QTableWidgetItem {
 public:
  ScoreItem(double value, const QString& text) : QTableWidgetItem(text) {
    setData(Qt::UserRole, value);
    setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  }
  bool operator<(const QTableWidgetItem& other) const override {
    const double a = data(Qt::UserRole).toDouble();
    const double b = other.data(Qt::UserRole).toDouble();
    if (std::isnan(a)) return false;
    return std::isnan(b) || a < b;
  }
};

}  // namespace

QString searchScoreText(double v, char format, int precision) {
  if (std::isnan(v)) return QStringLiteral("-");
  if (std::isinf(v)) return v > 0 ? QStringLiteral("inf") : QStringLiteral("-inf");
  return QString::number(v, format, precision);
}

StructureSearchTable::StructureSearchTable(QWidget* parent) : QTableWidget(0, ColumnCount, parent) {
  setEditTriggers(QAbstractItemView::NoEditTriggers);
  setSelectionBehavior(QAbstractItemView::SelectRows);
  setSelectionMode(QAbstractItemView::SingleSelection);
  verticalHeader()->hide();
  setSortingEnabled(true);
  horizontalHeader()->setSortIndicator(Index, Qt::AscendingOrder);
  horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  horizontalHeader()->setSectionResizeMode(ErrorText, QHeaderView::Stretch);
  horizontalHeader()->setDefaultAlignment(Qt::AlignCenter);
  setWordWrap(false);
}

void StructureSearchTable::reset(std::size_t candidates) {
  rows_.assign(candidates, nullptr);
  best_ = -1;
  setRowCount(0);
}

bool StructureSearchTable::hasRow(int index) const {
  return index >= 0 && std::size_t(index) < rows_.size() && rows_[std::size_t(index)];
}

int StructureSearchTable::rowsShown() const {
  return int(std::count_if(rows_.begin(), rows_.end(), [](auto* p) { return p; }));
}

void StructureSearchTable::scrollToCandidate(int index) {
  if (hasRow(index)) scrollToItem(rows_[std::size_t(index)], QAbstractItemView::PositionAtCenter);
}

void StructureSearchTable::setHeaders(const QString& unit) {
  const QString squared =
      unit.isEmpty() ? tr("(output units)²") : QStringLiteral("(%1)²").arg(unit);
  const QString mse = QStringLiteral("%1\n%2");
  setHorizontalHeaderLabels(
      {QStringLiteral("#"), QStringLiteral("ny"), QStringLiteral("nu"), QStringLiteral("nk"),
       tr("Hidden"), tr("Parameters"), mse.arg(tr("MPO MSE"), squared),
       mse.arg(tr("Held-out MPO MSE"), squared), mse.arg(tr("Held-out OSA MSE"), squared),
       QStringLiteral("AIC"), mse.arg(QStringLiteral("FPE"), squared), tr("Time\n(s)"),
       tr("Error")});
  const std::pair<Column, QString> tips[] = {
      {Index, tr("The candidate's number in the search order; ★ marks the best")},
      {Hidden, tr("Neurons in the hidden layer (MLP, Elman network)")},
      {EstimationMpo,
       tr("Free-run (MPO) MSE over the whole estimation part, training and hold-out: the score, "
          "the least is selected")},
      {HoldoutMpo, tr("Free-run (MPO) MSE on the hold-out of the estimation part alone")},
      {HoldoutOsa, tr("One-step-ahead (OSA) MSE on the hold-out")},
      {Aic, tr("Akaike's information criterion of the one-step fit on the training part, "
               "N ln V + 2p: lower is better")},
      {Fpe, tr("Akaike's final prediction error, V (N + p) / (N - p)")},
      {Seconds, tr("Time the candidate's fit took, in seconds")},
      {ErrorText, tr("Why the candidate's fit failed, or that its free run leaves the estimation "
                     "record's output range widened by its span (then it is not selected)")}};
  for (const auto& [column, tip] : tips)
    horizontalHeaderItem(column)->setToolTip(tip);
}

void StructureSearchTable::showCandidate(int index, const SearchCandidate& c) {
  // Cells are set with sorting off, else the row moves under the next setItem.
  setSortingEnabled(false);
  QTableWidgetItem*& first = rows_[std::size_t(index)];
  int row = first ? first->row() : rowCount();
  if (!first) insertRow(row);
  const auto set = [this, row](Column column, QTableWidgetItem* item) {
    item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    setItem(row, column, item);
  };
  first = new ScoreItem(index, QString::number(index + 1));
  set(Index, first);
  set(Ny, new ScoreItem(c.structure.ny, QString::number(c.structure.ny)));
  set(Nu, new ScoreItem(c.structure.nu, QString::number(c.structure.nu)));
  set(Nk, new ScoreItem(c.structure.nk, QString::number(c.structure.nk)));
  set(Hidden,
      new ScoreItem(c.hidden, c.hidden > 0 ? QString::number(c.hidden) : QStringLiteral("-")));
  const bool fitted = c.error.empty();
  set(Parameters, new ScoreItem(fitted ? double(c.parameters) : kUnscored,
                                fitted ? QString::number(c.parameters) : QStringLiteral("-")));
  set(EstimationMpo, new ScoreItem(c.estimationMpoMse, searchScoreText(c.estimationMpoMse)));
  set(HoldoutMpo, new ScoreItem(c.holdoutMpoMse, searchScoreText(c.holdoutMpoMse)));
  set(HoldoutOsa, new ScoreItem(c.holdoutOsaMse, searchScoreText(c.holdoutOsaMse)));
  set(Aic, new ScoreItem(c.aic, searchScoreText(c.aic, 'f', 1)));
  set(Fpe, new ScoreItem(c.fpe, searchScoreText(c.fpe)));
  set(Seconds, new ScoreItem(c.seconds, searchScoreText(c.seconds, 'f', 2)));
  const QString error =
      c.error == "cancelled"  ? tr("cancelled")
      : !c.error.empty()      ? QString::fromStdString(c.error)
      : !c.stableOnEstimation ? tr("diverges in free run on the estimation record: not selected")
      : !c.linearPartStable ? tr("its linear part has a pole outside the unit circle: it diverges "
                                 "outside its training data, not selected")
                            : QString();
  auto* errorItem = new QTableWidgetItem(error);
  errorItem->setToolTip(error);
  set(ErrorText, errorItem);
  setSortingEnabled(true);
}

void StructureSearchTable::markBest(int index, bool final) {
  setSortingEnabled(false);
  const auto style = [this](int candidate, bool best, bool final) {
    QTableWidgetItem* first = rows_[std::size_t(candidate)];
    if (!first) return;
    const int row = first->row();
    // The dialog's highlight colour (an item view may have a palette of its own).
    QColor tint = window()->palette().color(QPalette::Highlight);
    tint.setAlpha(60);
    for (int column = 0; column < ColumnCount; ++column) {
      QTableWidgetItem* cell = item(row, column);
      if (!cell) continue;
      QFont font = cell->font();
      font.setBold(best);
      cell->setFont(font);
      cell->setBackground(best && final ? QBrush(tint) : QBrush());
    }
    first->setText(best ? QStringLiteral("★ %1").arg(candidate + 1)
                        : QString::number(candidate + 1));
    first->setToolTip(best
                          ? (final ? tr("Selected: the least free-run MSE over the estimation part")
                                   : tr("The least free-run MSE over the estimation part so far"))
                          : QString());
  };
  if (best_ >= 0 && best_ != index) style(best_, false, false);
  best_ = index;
  if (index >= 0) style(index, true, final);
  setSortingEnabled(true);
}

void StructureSearchTable::markCombined(const std::vector<int>& members) {
  for (int candidate : members) {
    if (candidate == best_ || !hasRow(candidate)) continue;
    QTableWidgetItem* first = rows_[std::size_t(candidate)];
    first->setText(QStringLiteral("+ %1").arg(candidate + 1));
    first->setToolTip(tr("Combined: the model is the mean of the best (★) and these (+)"));
  }
}

}  // namespace airmotor
