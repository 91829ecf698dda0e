#include "docks/data_board.h"

#include <QComboBox>
#include <QHeaderView>
#include <QLabel>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <utility>

#include "plot/value_text.h"

namespace airmotor {

namespace {

enum BoardColumn {
  kBoardName,
  kBoardRole,
  kBoardSamples,
  kBoardTs,
  kBoardLength,
  kBoardInputs,
  kBoardOutputs,
  kBoardColumns
};

QTableWidgetItem* readOnlyItem(const QString& text) {
  auto* item = new QTableWidgetItem(text);
  item->setFlags(item->flags() & ~Qt::ItemIsEditable);
  return item;
}

}  // namespace

DataBoard::DataBoard(QWidget* parent)
    : QWidget(parent), table_(new QTableWidget(0, kBoardColumns)), hint_(new QLabel) {
  table_->setHorizontalHeaderLabels({tr("Data set"), tr("Role"), tr("Samples"), tr("Ts (s)"),
                                     tr("Length (s)"), tr("Inputs"), tr("Outputs")});
  table_->horizontalHeaderItem(kBoardName)->setToolTip(tr("Edit a name to rename the data set"));
  table_->horizontalHeaderItem(kBoardRole)
      ->setToolTip(
          tr("Estimation: the data set on display, which training and validation use (its first "
             "share estimates). Estimation, too: more runs the Training dock estimates on with it, "
             "each from its own initial conditions. Test: tested on instead of the rest of the "
             "estimation records"));
  table_->verticalHeader()->setVisible(false);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  // Long record names (acquisition-20261224-081739-039.csv) are elided, not widening the table.
  table_->horizontalHeader()->setSectionResizeMode(kBoardName, QHeaderView::Interactive);
  table_->setTextElideMode(Qt::ElideMiddle);
  hint_->setWordWrap(true);
  hint_->setText(tr("No data set yet: open one (File > Open data) or record one (Acquisition)."));
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(table_, 1);
  layout->addWidget(hint_);
  connect(table_, &QTableWidget::cellChanged, this, &DataBoard::nameEdited);
  connect(table_, &QTableWidget::cellDoubleClicked, this, [this](int row, int column) {
    if (column != kBoardName && row >= 0 && row < rowCount()) emit showRequested(nameAt(row));
  });
}

void DataBoard::setRows(std::vector<Row> rows, const QString& estimation, const QString& test,
                        const QStringList& more) {
  rows_ = std::move(rows);
  estimation_ = estimation;
  test_ = test;
  more_ = more;
  filling_ = true;
  const QSignalBlocker quiet(table_);
  table_->setRowCount(int(rows_.size()));
  for (int r = 0; r < int(rows_.size()); ++r) {
    const Row& row = rows_[std::size_t(r)];
    auto* name = new QTableWidgetItem(row.name);
    name->setToolTip(row.complete
                         ? tr("Double-click a row to show it; edit the name to rename it")
                         : tr("An interrupted record: its samples up to the interruption"));
    table_->setItem(r, kBoardName, name);
    table_->setItem(r, kBoardSamples, readOnlyItem(QString::number(row.samples)));
    table_->setItem(r, kBoardTs, readOnlyItem(shortNumber(row.ts)));
    table_->setItem(r, kBoardLength, readOnlyItem(shortNumber(double(row.samples) * row.ts)));
    table_->setItem(r, kBoardInputs, readOnlyItem(row.inputs));
    table_->setItem(r, kBoardOutputs, readOnlyItem(row.outputs));
    // The Role boxes are kept from one setRows() to the next (a box's own request may be what
    // calls it), bound to their row, not to a name.
    auto* role = qobject_cast<QComboBox*>(table_->cellWidget(r, kBoardRole));
    if (!role) {
      role = new QComboBox;
      role->addItem(tr("—"), QString());
      role->addItem(tr("Estimation"), QStringLiteral("estimation"));
      role->addItem(tr("Estimation, too"), QStringLiteral("more"));
      role->addItem(tr("Test"), QStringLiteral("test"));
      connect(role, &QComboBox::currentIndexChanged, this, [this, role, r] {
        if (filling_ || r >= int(rows_.size())) return;
        const QString name = rows_[std::size_t(r)].name;
        const QString chosen = role->currentData().toString();
        if (chosen == QLatin1String("estimation"))
          emit showRequested(name);
        else if (chosen == QLatin1String("more"))
          emit moreRequested(name, true);
        else if (chosen == QLatin1String("test"))
          emit testRequested(name);
        else if (name == test_)
          emit testRequested(QString());
        else if (more_.contains(name))
          emit moreRequested(name, false);
        else if (name == estimation_)  // the data set on display always estimates
          role->setCurrentIndex(role->findData(QStringLiteral("estimation")));
      });
      table_->setCellWidget(r, kBoardRole, role);
    }
    role->setAccessibleName(tr("Role of %1").arg(row.name));
    const QString now = row.name == estimation_    ? QStringLiteral("estimation")
                        : row.name == test_        ? QStringLiteral("test")
                        : more_.contains(row.name) ? QStringLiteral("more")
                                                   : QString();
    {
      const QSignalBlocker still(role);
      role->setCurrentIndex(role->findData(now));
    }
  }
  filling_ = false;
  hint_->setVisible(rows_.empty());
  table_->resizeColumnToContents(kBoardName);
  table_->setColumnWidth(kBoardName, std::min(table_->columnWidth(kBoardName), 170));
}

int DataBoard::rowCount() const {
  return table_->rowCount();
}

QString DataBoard::nameAt(int row) const {
  return row >= 0 && row < int(rows_.size()) ? rows_[std::size_t(row)].name : QString();
}

QString DataBoard::roleAt(int row) const {
  const auto* role = qobject_cast<QComboBox*>(table_->cellWidget(row, kBoardRole));
  return role ? role->currentData().toString() : QString();
}

void DataBoard::chooseRole(int row, const QString& role) {
  if (auto* box = qobject_cast<QComboBox*>(table_->cellWidget(row, kBoardRole)))
    box->setCurrentIndex(box->findData(role));
}

void DataBoard::editName(int row, const QString& name) {
  if (QTableWidgetItem* item = table_->item(row, kBoardName)) item->setText(name);  // cellChanged
}

void DataBoard::nameEdited(int row, int column) {
  if (filling_ || column != kBoardName || row < 0 || row >= int(rows_.size())) return;
  const QString from = rows_[std::size_t(row)].name;
  const QString to = table_->item(row, kBoardName)->text().trimmed();
  if (to != from) emit renameRequested(from, to);
}

}  // namespace airmotor
