// The ANFIS model's tables: filling them from an Anfis and reporting a typed parameter (what
// used to be inside the ANFIS dock, issue 20).
#include "anfis/anfis_tables.h"

#include <QHeaderView>
#include <QMenu>
#include <QPlainTextEdit>
#include <QTableWidget>

#include "plot/table_export.h"

namespace airmotor {

namespace {

// The name of parameter i (0 = p1) of an MF of `kind`, as MATLAB's documentation names it.
QString parameterName(MembershipKind kind, int i) {
  switch (kind) {
    case MembershipKind::GBell:
      return QStringList{AnfisTables::tr("a (half width)"), AnfisTables::tr("b (slope)"),
                         AnfisTables::tr("c (centre)")}
          .value(i);
    case MembershipKind::Gauss:
      return QStringList{AnfisTables::tr("sigma (width)"), AnfisTables::tr("c (centre)")}.value(i);
    case MembershipKind::Triangle:
      return QStringList{AnfisTables::tr("a (left foot)"), AnfisTables::tr("b (peak)"),
                         AnfisTables::tr("c (right foot)")}
          .value(i);
    case MembershipKind::Trapezoid:
      return QStringList{AnfisTables::tr("a (left foot)"), AnfisTables::tr("b (left shoulder)"),
                         AnfisTables::tr("c (right shoulder)"), AnfisTables::tr("d (right foot)")}
          .value(i);
  }
  return {};
}

}  // namespace

AnfisTables::AnfisTables(QWidget* parent)
    : QTabWidget(parent),
      memberships_(new QTableWidget),
      rules_(new QTableWidget),
      text_(new QPlainTextEdit) {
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
  text_->setReadOnly(true);
  text_->setLineWrapMode(QPlainTextEdit::NoWrap);
  text_->setToolTip(tr("The rules as sentences: each rule's premise and its linear consequent"));
  addTab(memberships_, tr("Membership functions"));
  addTab(rules_, tr("Rules"));
  addTab(text_, tr("Rules as text"));
  connect(memberships_, &QTableWidget::cellChanged, this, &AnfisTables::cellEdited);
}

void AnfisTables::setAnfis(const Anfis* anfis, const std::vector<std::string>& inputNames,
                           const std::string& output) {
  filling_ = true;
  memberships_->setRowCount(0);
  rules_->setRowCount(0);
  text_->clear();
  mfCounts_.clear();
  if (!anfis) {
    filling_ = false;
    return;
  }
  const Anfis& a = *anfis;
  const auto inputName = [&inputNames](int j) {
    return j < int(inputNames.size()) ? QString::fromStdString(inputNames[std::size_t(j)])
                                      : QString::number(j + 1);
  };
  for (int j = 0; j < a.inputCount(); ++j) {
    mfCounts_.push_back(int(a.memberships()[std::size_t(j)].size()));
    for (std::size_t k = 0; k < a.memberships()[std::size_t(j)].size(); ++k) {
      const Membership& m = a.memberships()[std::size_t(j)][k];
      const int row = memberships_->rowCount();
      memberships_->insertRow(row);
      auto* in = new QTableWidgetItem(inputName(j));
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
        v->setToolTip(parameterName(m.kind, i));
        memberships_->setItem(row, 2 + i, v);
      }
    }
  }
  const int n = a.inputCount();
  rules_->setColumnCount(2 * n + 1);
  QStringList headers;
  for (int j = 0; j < n; ++j)
    headers << tr("%1 MF").arg(inputName(j));
  for (int j = 0; j < n; ++j)
    headers << tr("× %1").arg(inputName(j));
  headers << tr("r (constant)");
  rules_->setHorizontalHeaderLabels(headers);
  for (int r = 0; r < a.ruleCount(); ++r) {
    rules_->insertRow(r);
    const Anfis::Rule& rule = a.rules()[std::size_t(r)];
    for (int j = 0; j < n; ++j)
      rules_->setItem(r, j, new QTableWidgetItem(QString::number(rule.mf[std::size_t(j)] + 1)));
    for (int i = 0; i <= n; ++i)
      rules_->setItem(r, n + i, new QTableWidgetItem(QString::number(rule.consequent(i), 'g', 5)));
  }
  std::vector<std::string> names;
  for (int j = 0; j < n; ++j)
    names.push_back(inputName(j).toStdString());
  QStringList lines;
  const std::vector<std::string> texts = a.ruleTexts(names, output);
  for (std::size_t r = 0; r < texts.size(); ++r)
    lines << tr("Rule %1: %2").arg(r + 1).arg(QString::fromStdString(texts[r]));
  text_->setPlainText(lines.join(QLatin1Char('\n')));
  filling_ = false;
}

QString AnfisTables::rulesText() const {
  return text_->toPlainText();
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
