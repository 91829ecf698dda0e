#include "anfis/anfis_surface.h"

#include <qcustomplot.h>

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QVBoxLayout>
#include <cmath>
#include <vector>

namespace airmotor {

AnfisSurface::AnfisSurface(QWidget* parent)
    : QWidget(parent),
      across_(new QComboBox),
      up_(new QComboBox),
      held_(new QLabel),
      plot_(new QCustomPlot),
      map_(new QCPColorMap(plot_->xAxis, plot_->yAxis)),
      scale_(new QCPColorScale(plot_)) {
  across_->setToolTip(tr("The input along the horizontal axis"));
  up_->setToolTip(tr("The input along the vertical axis"));
  auto* choose = new QHBoxLayout;
  choose->addWidget(new QLabel(tr("Across")));
  choose->addWidget(across_, 1);
  choose->addWidget(new QLabel(tr("Up")));
  choose->addWidget(up_, 1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  held_->setWordWrap(true);
  layout->addLayout(choose);
  layout->addWidget(held_);
  layout->addWidget(plot_, 1);

  plot_->plotLayout()->addElement(0, 1, scale_);
  scale_->setType(QCPAxis::atRight);
  map_->setColorScale(scale_);
  map_->setGradient(QCPColorGradient::gpThermal);
  map_->setInterpolate(false);
  // The map and its scale share the axis rect's height.
  auto* group = new QCPMarginGroup(plot_);
  plot_->axisRect()->setMarginGroup(QCP::msBottom | QCP::msTop, group);
  scale_->setMarginGroup(QCP::msBottom | QCP::msTop, group);
  setToolTip(tr("The model's output over two inputs, the others at the middle of their ranges"));
  for (QComboBox* box : {across_, up_})
    connect(box, &QComboBox::currentIndexChanged, this, &AnfisSurface::redraw);
  redraw();
}

void AnfisSurface::setAnfis(const Anfis* anfis, const QStringList& inputLabels,
                            const QString& outputLabel) {
  const int across = this->across(), up = this->up();
  shown_ = anfis != nullptr;
  if (anfis) anfis_ = *anfis;
  labels_.clear();
  const int n = shown_ ? anfis_.inputCount() : 0;
  for (int j = 0; j < n; ++j)
    labels_ << (j < inputLabels.size() ? inputLabels[j] : tr("input %1").arg(j + 1));
  output_ = outputLabel;
  {
    const QSignalBlocker a(across_), b(up_);
    across_->clear();
    up_->clear();
    across_->addItems(labels_);
    up_->addItems(labels_);
  }
  if (across >= 0 && up >= 0 && across < n && up < n && across != up)
    setInputs(across, up);
  else
    setInputs(0, n > 1 ? 1 : 0);
}

void AnfisSurface::setInputs(int across, int up) {
  {
    const QSignalBlocker a(across_), b(up_);
    across_->setCurrentIndex(across);
    up_->setCurrentIndex(up);
  }
  redraw();
}

int AnfisSurface::across() const {
  return across_->currentIndex();
}

int AnfisSurface::up() const {
  return up_->currentIndex();
}

QString AnfisSurface::heldText() const {
  return held_->text();
}

void AnfisSurface::redraw() {
  const int n = shown_ ? anfis_.inputCount() : 0;
  const int i = across(), j = up();
  if (n < 2 || i < 0 || j < 0 || i == j || i >= n || j >= n) {
    map_->data()->clear();
    held_->clear();
    map_->setVisible(false);
    scale_->setVisible(false);
    plot_->xAxis->setLabel(n == 1 ? labels_.value(0) : QString());
    plot_->yAxis->setLabel(n == 1 ? tr("one input: its membership functions tell it all")
                                  : tr("choose two different inputs"));
    plot_->replot();
    return;
  }
  // Every input at the middle of its range (finite ends; an unbounded one at 0).
  std::vector<double> x(static_cast<std::size_t>(n), 0.0);
  const auto middle = [this](int k) {
    const double lo = anfis_.rangeLow()(k), hi = anfis_.rangeHigh()(k);
    return std::isfinite(lo) && std::isfinite(hi) ? 0.5 * (lo + hi) : 0.0;
  };
  const auto span = [this](int k) {
    double lo = anfis_.rangeLow()(k), hi = anfis_.rangeHigh()(k);
    if (!std::isfinite(lo) || !std::isfinite(hi)) {
      lo = -1.0;
      hi = 1.0;
    }
    return QCPRange(lo, hi);
  };
  for (int k = 0; k < n; ++k)
    x[std::size_t(k)] = middle(k);
  const QCPRange keys = span(i), values = span(j);
  map_->data()->setSize(kGrid, kGrid);
  map_->data()->setRange(keys, values);
  for (int a = 0; a < kGrid; ++a) {
    for (int b = 0; b < kGrid; ++b) {
      map_->data()->cellToCoord(a, b, &x[std::size_t(i)], &x[std::size_t(j)]);
      map_->data()->setCell(a, b, anfis_.evaluate(x.data()));
    }
  }
  QStringList held;
  for (int k = 0; k < n; ++k)
    if (k != i && k != j)
      held << QStringLiteral("%1 = %2").arg(labels_.value(k)).arg(x[std::size_t(k)], 0, 'g', 4);
  held_->setText(held.isEmpty() ? QString()
                                : tr("Other inputs held at the middle of their ranges: %1")
                                      .arg(held.join(QStringLiteral(", "))));
  map_->setVisible(true);
  scale_->setVisible(true);
  map_->rescaleDataRange(true);
  scale_->axis()->setLabel(output_);
  plot_->xAxis->setLabel(labels_.value(i));
  plot_->yAxis->setLabel(labels_.value(j));
  plot_->rescaleAxes();
  plot_->replot();
}

}  // namespace airmotor
