// The ANFIS model's tables: filling them from an Anfis and reporting a typed parameter (what
// used to be inside the ANFIS dock, issue 20).
#include "anfis/anfis_tables.h"

#include <QHeaderView>
#include <QMenu>
#include <QTableWidget>

#include "plot/table_export.h"

namespace airmotor {

AnfisTables::AnfisTables(QWidget* parent)
    : QTabWidget(parent), memberships_(new QTableWidget), rules_(new QTableWidget) {
  memberships_->setColumnCount(6);
  memberships_->setHorizontalHeaderLabels(
      {tr("Input"), tr("MF"), tr("p1"), tr("p2"), tr("p3"), tr("p4")});
  memberships_->setToolTip(
      tr("gbellmf: a (width), b (slope), c (centre); gaussmf: sigma, c; "
         "trimf: a, b, c; trapmf: a, b, c, d. Type to edit."));
  memberships_->verticalHeader()->setVisible(false);
  rules_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  rules_->verticalHeader()->setVisible(false);
  rules_->setToolTip(tr("If input 1 is MF i1 and ... then y = p . [x, 1]"));
  // Both tables save as CSV from their context menu.
  for (QTableWidget* table : {memberships_, rules_}) {
    table->setContextMenuPolicy(Qt::CustomContextMenu);
    connect(table, &QWidget::customContextMenuRequested, this, [this, table](const QPoint& pos) {
      QMenu menu(this);
      menu.addAction(tr("Save table as CSV..."), this, [this, table] {
        saveTableInteractively(*table,
                               table == memberships_ ? QStringLiteral("anfis-mfs.csv")
                                                     : QStringLiteral("anfis-rules.csv"),
                               this);
      });
      menu.exec(table->viewport()->mapToGlobal(pos));
    });
  }
  addTab(memberships_, tr("Membership functions"));
  addTab(rules_, tr("Rules"));
  connect(memberships_, &QTableWidget::cellChanged, this, &AnfisTables::cellEdited);
}

void AnfisTables::setAnfis(const Anfis* anfis) {
  filling_ = true;
  memberships_->setRowCount(0);
  rules_->setRowCount(0);
  mfCounts_.clear();
  if (!anfis) {
    filling_ = false;
    return;
  }
  const Anfis& a = *anfis;
  for (int j = 0; j < a.inputCount(); ++j) {
    mfCounts_.push_back(int(a.memberships()[std::size_t(j)].size()));
    for (std::size_t k = 0; k < a.memberships()[std::size_t(j)].size(); ++k) {
      const Membership& m = a.memberships()[std::size_t(j)][k];
      const int row = memberships_->rowCount();
      memberships_->insertRow(row);
      auto* in = new QTableWidgetItem(QString::number(j + 1));
      auto* kind =
          new QTableWidgetItem(QStringLiteral("%1 %2").arg(k + 1).arg(membershipKindName(m.kind)));
      for (QTableWidgetItem* it : {in, kind})
        it->setFlags(it->flags() & ~Qt::ItemIsEditable);
      memberships_->setItem(row, 0, in);
      memberships_->setItem(row, 1, kind);
      for (int i = 0; i < 4; ++i) {
        auto* v = new QTableWidgetItem(
            i < m.parameterCount() ? QString::number(m.p[std::size_t(i)], 'g', 6) : QString());
        if (i >= m.parameterCount()) v->setFlags(v->flags() & ~Qt::ItemIsEditable);
        memberships_->setItem(row, 2 + i, v);
      }
    }
  }
  const int n = a.inputCount();
  rules_->setColumnCount(2 * n + 1);
  QStringList headers;
  for (int j = 0; j < n; ++j)
    headers << tr("in%1 MF").arg(j + 1);
  for (int j = 0; j < n; ++j)
    headers << tr("p%1").arg(j + 1);
  headers << tr("r");
  rules_->setHorizontalHeaderLabels(headers);
  for (int r = 0; r < a.ruleCount(); ++r) {
    rules_->insertRow(r);
    const Anfis::Rule& rule = a.rules()[std::size_t(r)];
    for (int j = 0; j < n; ++j)
      rules_->setItem(r, j, new QTableWidgetItem(QString::number(rule.mf[std::size_t(j)] + 1)));
    for (int i = 0; i <= n; ++i)
      rules_->setItem(r, n + i, new QTableWidgetItem(QString::number(rule.consequent(i), 'g', 5)));
  }
  filling_ = false;
}

void AnfisTables::cellEdited(int row, int column) {
  if (filling_ || column < 2) return;
  // The row's input j and MF k: the rows run input by input.
  int j = 0, k = row;
  while (j < int(mfCounts_.size()) && k >= mfCounts_[std::size_t(j)])
    k -= mfCounts_[std::size_t(j++)];
  if (j >= int(mfCounts_.size())) return;
  emit parameterTyped(j, k, column - 2, memberships_->item(row, column)->text());
}

}  // namespace airmotor
