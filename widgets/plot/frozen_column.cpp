#include "plot/frozen_column.h"

#include <QEvent>
#include <QHeaderView>
#include <QPointer>
#include <QScrollBar>
#include <QTableView>

namespace airmotor {

namespace {

// The overlay: follows the table's first column's geometry, rows and selection.
class FrozenColumn : public QTableView {
 public:
  explicit FrozenColumn(QTableView* table)
      : QTableView(table),
        table_(table),
        across_(table->horizontalHeader()),
        down_(table->verticalHeader()),
        viewport_(table->viewport()) {
    setObjectName(QStringLiteral("frozenColumn"));
    setModel(table->model());
    setSelectionModel(table->selectionModel());
    setFocusPolicy(Qt::NoFocus);
    setEditTriggers(table->editTriggers());
    setSelectionBehavior(table->selectionBehavior());
    setSelectionMode(table->selectionMode());
    verticalHeader()->hide();
    horizontalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setHorizontalScrollMode(ScrollPerPixel);
    setVerticalScrollMode(table->verticalScrollMode());
    setStyleSheet(QStringLiteral("QTableView#frozenColumn { border: none; }"));
    viewport()->stackUnder(table->viewport());  // under the table's own scrollbars
    table->viewport()->stackUnder(this);
    connect(table->horizontalHeader(), &QHeaderView::sectionResized, this,
            [this](int column, int, int size) {
              if (column == 0) setColumnWidth(0, size);
              place();
            });
    connect(table->verticalHeader(), &QHeaderView::sectionResized, this,
            [this](int row, int, int size) { setRowHeight(row, size); });
    connect(verticalScrollBar(), &QScrollBar::valueChanged, table->verticalScrollBar(),
            &QScrollBar::setValue);
    connect(table->verticalScrollBar(), &QScrollBar::valueChanged, verticalScrollBar(),
            &QScrollBar::setValue);
    connect(table->model(), &QAbstractItemModel::modelReset, this, [this] { columns(); });
    connect(table->model(), &QAbstractItemModel::columnsInserted, this, [this] { columns(); });
    connect(table->model(), &QAbstractItemModel::layoutChanged, this, [this] { rows(); });
    connect(table->model(), &QAbstractItemModel::rowsInserted, this, [this] { rows(); });
    connect(table->horizontalHeader(), &QHeaderView::sortIndicatorChanged, this,
            [this](int column, Qt::SortOrder order) {
              horizontalHeader()->setSortIndicatorShown(column == 0);
              horizontalHeader()->setSortIndicator(column, order);
            });
    // A click on the overlay's header sorts the table as a click on the table's would.
    connect(horizontalHeader(), &QHeaderView::sectionClicked, this, [this](int column) {
      if (!table_->isSortingEnabled()) return;
      const QHeaderView* h = table_->horizontalHeader();
      const bool ascending =
          h->sortIndicatorSection() == column && h->sortIndicatorOrder() == Qt::AscendingOrder;
      table_->sortByColumn(column, ascending ? Qt::DescendingOrder : Qt::AscendingOrder);
    });
    table->installEventFilter(this);
    columns();
    show();
  }

  // Shown over the table's first column, below its header's top edge.
  void place() {
    if (gone()) return;
    const int left = table_->verticalHeader()->isVisible() ? table_->verticalHeader()->width() : 0;
    setGeometry(table_->frameWidth() + left, table_->frameWidth(), table_->columnWidth(0),
                table_->viewport()->height() + table_->horizontalHeader()->height());
    setColumnWidth(0, table_->columnWidth(0));
    horizontalHeader()->setFixedHeight(table_->horizontalHeader()->height());
    setVisible(table_->model()->columnCount() > 1 && !table_->isColumnHidden(0));
  }

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (watched == table_ && (event->type() == QEvent::Resize || event->type() == QEvent::Show))
      place();
    return QTableView::eventFilter(watched, event);
  }

 private:
  // While the table is being destroyed, its children go one by one (its model's reset comes
  // after its headers have gone): then there is nothing to follow.
  bool gone() const { return !across_ || !down_ || !viewport_; }
  void columns() {
    if (gone()) return;
    for (int c = 1; c < model()->columnCount(); ++c)
      setColumnHidden(c, true);
    rows();
  }
  void rows() {
    if (gone()) return;
    for (int r = 0; r < model()->rowCount(); ++r)
      setRowHeight(r, table_->rowHeight(r));
    place();
  }

  QTableView* table_;
  QPointer<QHeaderView> across_;
  QPointer<QHeaderView> down_;
  QPointer<QWidget> viewport_;
};

}  // namespace

void freezeFirstColumn(QTableView* table) {
  if (table &&
      !table->findChild<QTableView*>(QStringLiteral("frozenColumn"), Qt::FindDirectChildrenOnly))
    new FrozenColumn(table);
}

}  // namespace airmotor
