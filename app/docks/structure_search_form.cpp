// The structure-search dialog's Candidates group: the lag ranges and hidden sizes, and their
// reading into SearchOptions.
#include "docks/structure_search_form.h"

#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <QStringList>
#include <algorithm>
#include <vector>

namespace airmotor {
namespace {

QSpinBox* searchLagBox(int min, int value, const QString& tip) {
  auto* b = new QSpinBox;
  b->setRange(min, 100);
  b->setValue(value);
  b->setToolTip(tip);
  return b;
}

}  // namespace

bool searchesHiddenSizes(ModelKind kind) {
  return kind == ModelKind::Mlp || kind == ModelKind::Elman;
}

bool combinesCandidates(ModelKind kind) {
  return kind == ModelKind::Mlp;
}

StructureSearchForm::StructureSearchForm(QWidget* parent)
    : QGroupBox(tr("Candidates"), parent),
      nyFrom_(searchLagBox(0, 1, tr("Smallest number of past outputs in the regressor"))),
      nyTo_(searchLagBox(0, 4, tr("Largest number of past outputs in the regressor"))),
      nuFrom_(searchLagBox(1, 1, tr("Smallest number of past inputs in the regressor"))),
      nuTo_(searchLagBox(1, 4, tr("Largest number of past inputs in the regressor"))),
      nkFrom_(searchLagBox(0, 1, tr("Smallest input delay, in samples"))),
      nkTo_(searchLagBox(0, 1, tr("Largest input delay, in samples"))),
      hidden_(new QLineEdit(QStringLiteral("5,10,15"))),
      combine_(new QSpinBox),
      count_(new QLabel) {
  combine_->setObjectName(QStringLiteral("combineBest"));
  combine_->setRange(1, 100);
  combine_->setValue(kDefaultSearchCombine);
  combine_->setToolTip(
      tr("MLP: the model handed back is the mean of this many best-scored candidates (within "
         "10x the least score), one network of their widest lags; 1: the best candidate alone"));
  hidden_->setObjectName(QStringLiteral("hiddenSizes"));
  hidden_->setPlaceholderText(tr("the Training dock's"));
  hidden_->setToolTip(
      tr("MLP and Elman network: the hidden layer sizes to try, a list (5,10,15) or a range "
         "(5..20); empty: the Training dock's"));
  count_->setWordWrap(true);
  const auto range = [this](QSpinBox* from, QSpinBox* to) {
    auto* row = new QHBoxLayout;
    row->addWidget(from);
    row->addWidget(new QLabel(tr("to")));
    row->addWidget(to);
    row->addStretch(1);
    return row;
  };
  auto* grid = new QFormLayout(this);
  grid->addRow(tr("ny (output lags)"), range(nyFrom_, nyTo_));
  grid->addRow(tr("nu (input lags)"), range(nuFrom_, nuTo_));
  grid->addRow(tr("nk (input delay)"), range(nkFrom_, nkTo_));
  grid->addRow(tr("Hidden sizes"), hidden_);
  grid->addRow(tr("Combine the best"), combine_);
  grid->addRow(count_);
  for (QSpinBox* b : {nyFrom_, nyTo_, nuFrom_, nuTo_, nkFrom_, nkTo_})
    connect(b, &QSpinBox::valueChanged, this, &StructureSearchForm::changed);
  connect(hidden_, &QLineEdit::textChanged, this, &StructureSearchForm::changed);
  connect(combine_, &QSpinBox::valueChanged, this, &StructureSearchForm::changed);
}

void StructureSearchForm::setGrid(const SearchOptions& grid) {
  const auto set = [](const std::vector<int>& values, QSpinBox* from, QSpinBox* to) {
    if (values.empty()) return;
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    from->setValue(*lo);
    to->setValue(*hi);
  };
  set(grid.ny, nyFrom_, nyTo_);
  set(grid.nu, nuFrom_, nuTo_);
  set(grid.nk, nkFrom_, nkTo_);
  QStringList sizes;
  for (int h : grid.hidden)
    sizes << QString::number(h);
  hidden_->setText(sizes.join(QLatin1Char(',')));
}

Status StructureSearchForm::readGrid(SearchOptions& o) const {
  const auto range = [this](QSpinBox* from, QSpinBox* to, const QString& name,
                            std::vector<int>& values) -> Status {
    if (from->value() > to->value())
      return Error{tr("%1: the range's start is above its end").arg(name).toStdString()};
    values.clear();
    for (int v = from->value(); v <= to->value(); ++v)
      values.push_back(v);
    return {};
  };
  for (Status s : {range(nyFrom_, nyTo_, QStringLiteral("ny"), o.ny),
                   range(nuFrom_, nuTo_, QStringLiteral("nu"), o.nu),
                   range(nkFrom_, nkTo_, QStringLiteral("nk"), o.nk)})
    if (!s) return s;
  o.combine = combinesCandidates(o.fit.model) ? combine_->value() : 1;
  o.hidden.clear();
  if (searchesHiddenSizes(o.fit.model)) {
    for (const QString& part : hidden_->text().split(QLatin1Char(','), Qt::SkipEmptyParts)) {
      const QString token = part.trimmed();
      const QStringList ends = token.split(QStringLiteral(".."));
      bool ok = ends.size() <= 2;
      int lo = ok ? ends.front().trimmed().toInt(&ok) : 0;
      int hi = lo;
      if (ok && ends.size() == 2) hi = ends.back().trimmed().toInt(&ok);
      if (!ok || lo < 0 || hi < lo || hi > 10000)
        return Error{tr("Hidden sizes: expected a list like 5,10,15 or a range like 5..20 "
                        "(0 to 10000), got \"%1\"")
                         .arg(token)
                         .toStdString()};
      for (int h = lo; h <= hi; ++h)
        if (std::find(o.hidden.begin(), o.hidden.end(), h) == o.hidden.end()) o.hidden.push_back(h);
    }
  }
  return {};
}

void StructureSearchForm::setCountText(const QString& text) {
  count_->setText(text);
}

void StructureSearchForm::setRangesEnabled(bool enabled) {
  for (QSpinBox* b : {nyFrom_, nyTo_, nuFrom_, nuTo_, nkFrom_, nkTo_})
    b->setEnabled(enabled);
}

void StructureSearchForm::setHiddenEnabled(bool enabled) {
  hidden_->setEnabled(enabled);
}

void StructureSearchForm::setCombineEnabled(bool enabled) {
  combine_->setEnabled(enabled);
}

}  // namespace airmotor
