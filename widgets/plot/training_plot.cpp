#include "plot/training_plot.h"

#include <qcustomplot.h>
#include <QMenu>
#include <QVBoxLayout>
#include <algorithm>
#include <limits>

#include "plot/plot_export.h"

namespace airmotor {
namespace {

void makeLog(QCPAxis* axis) {
  axis->setScaleType(QCPAxis::stLogarithmic);
  axis->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
  axis->setNumberFormat(QStringLiteral("eb"));
  axis->setNumberPrecision(0);
}

QCPLegend* legendIn(QCPAxisRect* rect) {
  auto* legend = new QCPLegend;
  rect->insetLayout()->addElement(legend, Qt::AlignTop | Qt::AlignRight);
  legend->setLayer(QStringLiteral("legend"));
  legend->setBrush(QColor(255, 255, 255, 210));
  return legend;
}

QCPGraph* graph(QCustomPlot* plot, QCPAxisRect* rect, QCPLegend* legend, const QString& name,
                const QColor& color, Qt::PenStyle style = Qt::SolidLine) {
  QCPGraph* g = plot->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
  g->setName(name);
  g->setPen(QPen(color, 1.5, style));
  g->removeFromLegend();
  g->addToLegend(legend);
  return g;
}

}  // namespace

TrainingPlot::TrainingPlot(QWidget* parent) : QWidget(parent), plot_(new QCustomPlot(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(plot_);
  plot_->setMinimumSize(300, 260);
  plot_->setContextMenuPolicy(Qt::CustomContextMenu);
  plot_->plotLayout()->clear();
  auto* top = new QCPAxisRect(plot_);
  auto* bottom = new QCPAxisRect(plot_);
  plot_->plotLayout()->addElement(0, 0, top);
  plot_->plotLayout()->addElement(1, 0, bottom);
  auto* margins = new QCPMarginGroup(plot_);
  for (QCPAxisRect* r : {top, bottom}) {
    r->setMarginGroup(QCP::msLeft | QCP::msRight, margins);
    makeLog(r->axis(QCPAxis::atLeft));
  }
  top->axis(QCPAxis::atLeft)->setLabel(tr("MSE (%1)").arg(tr("normalised")));
  top->axis(QCPAxis::atBottom)->setTickLabels(false);
  bottom->axis(QCPAxis::atLeft)->setLabel(tr("mu, gradient"));
  bottom->axis(QCPAxis::atBottom)->setLabel(tr("Epoch"));
  connect(top->axis(QCPAxis::atBottom), qOverload<const QCPRange&>(&QCPAxis::rangeChanged),
          bottom->axis(QCPAxis::atBottom), qOverload<const QCPRange&>(&QCPAxis::setRange));
  QCPLegend* upper = legendIn(top);
  QCPLegend* lower = legendIn(bottom);
  train_ = graph(plot_, top, upper, tr("Training"), QColor(0, 114, 178));
  validation_ = graph(plot_, top, upper, tr("Validation"), QColor(0, 158, 115), Qt::DashLine);
  step_ = graph(plot_, bottom, lower, tr("mu"), QColor(213, 94, 0));
  gradient_ = graph(plot_, bottom, lower, tr("Gradient norm"), QColor(86, 180, 233));
  connect(plot_, &QWidget::customContextMenuRequested, this, &TrainingPlot::showContextMenu);
  clear();
}

void TrainingPlot::clear() {
  for (QCPGraph* g : {train_, validation_, step_, gradient_})
    g->data()->clear();
  for (QCPAxisRect* r : plot_->axisRects()) {
    r->axis(QCPAxis::atBottom)->setRange(0, 10);
    r->axis(QCPAxis::atLeft)->setRange(1e-6, 1);
  }
  plot_->replot();
}

void TrainingPlot::setErrorUnit(const QString& unit) {
  train_->keyAxis()->axisRect()->axis(QCPAxis::atLeft)->setLabel(tr("MSE (%1)").arg(unit));
  plot_->replot();
}

void TrainingPlot::setStepLabel(const QString& label) {
  step_->setName(label);
  plot_->replot();
}

void TrainingPlot::addEpoch(const EpochRecord& e) {
  // A log axis cannot show zero: values are floored at a tiny positive number.
  const auto positive = [](double v) { return std::max(v, 1e-300); };
  train_->addData(e.epoch, positive(e.trainMse));
  if (e.validationMse >= 0) validation_->addData(e.epoch, positive(e.validationMse));
  step_->addData(e.epoch, positive(e.mu));
  gradient_->addData(e.epoch, positive(e.gradientNorm));
  for (QCPAxisRect* r : plot_->axisRects()) {
    r->axis(QCPAxis::atBottom)->setRange(0, std::max(10, e.epoch + 1));
    double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
    for (QCPGraph* g : r->graphs()) {
      bool found = false;
      const QCPRange gr = g->getValueRange(found, QCP::sdBoth);
      if (!found) continue;
      lo = std::min(lo, gr.lower);
      hi = std::max(hi, gr.upper);
    }
    if (lo > 0 && hi >= lo) r->axis(QCPAxis::atLeft)->setRange(lo / 2, hi * 2);
  }
  plot_->replot(QCustomPlot::rpQueuedReplot);
}

void TrainingPlot::showContextMenu(const QPoint& pos) {
  QMenu menu(this);
  addExportActions(menu, plot_, this);
  menu.exec(plot_->mapToGlobal(pos));
}

}  // namespace airmotor
