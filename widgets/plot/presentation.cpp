#include "plot/presentation.h"

#include <qcustomplot.h>

#include <QPointer>
#include <QWidget>
#include <cmath>

namespace airmotor {

namespace {

constexpr const char* kScale = "airmotorPresentationScale";
constexpr const char* kHooked = "airmotorPresentationHooked";

// A font's size `scale` times its base, the base being what the object had when first seen or
// what its owner set since (a size other than the one applied last).
QFont scaledFont(QObject* holder, const char* name, const QFont& now, double scale) {
  const QByteArray baseKey = QByteArray("airmotorBase_") + name;
  const QByteArray lastKey = QByteArray("airmotorLast_") + name;
  const bool points = now.pointSizeF() > 0.0;
  const double size = points ? now.pointSizeF() : double(now.pixelSize());
  double base = holder->property(baseKey.constData()).toDouble();
  const QVariant last = holder->property(lastKey.constData());
  if (!(base > 0.0) || !last.isValid() || last.toDouble() != size) base = size;
  holder->setProperty(baseKey.constData(), base);
  QFont f = now;
  const double target = base * scale;
  if (points)
    f.setPointSizeF(target);
  else
    f.setPixelSize(std::max(1, int(std::lround(target))));
  holder->setProperty(lastKey.constData(), points ? f.pointSizeF() : double(f.pixelSize()));
  return f;
}

QPen scaledPen(QObject* holder, const QPen& now, double scale) {
  const double width = now.widthF();
  double base = holder->property("airmotorBasePen").toDouble();
  const QVariant last = holder->property("airmotorLastPen");
  if (!(base > 0.0) || !last.isValid() || last.toDouble() != width)
    base = width > 0.0 ? width : 1.0;
  holder->setProperty("airmotorBasePen", base);
  QPen p = now;
  p.setWidthF(base * scale);
  holder->setProperty("airmotorLastPen", p.widthF());
  return p;
}

void apply(QCustomPlot* plot) {
  const double scale = plotPresentation(plot);
  for (QCPAxisRect* rect : plot->axisRects())
    for (QCPAxis* axis : rect->axes()) {
      axis->setLabelFont(scaledFont(axis, "label", axis->labelFont(), scale));
      axis->setTickLabelFont(scaledFont(axis, "tick", axis->tickLabelFont(), scale));
    }
  // A legend's font is its items' too (QCPLegend::setFont sets theirs; new ones take it).
  for (QCPLegend* legend : plot->findChildren<QCPLegend*>()) {
    const QFont f = scaledFont(legend, "legend", legend->font(), scale);
    if (f != legend->font()) legend->setFont(f);
  }
  for (int i = 0; i < plot->plotLayout()->elementCount(); ++i)
    if (auto* text = qobject_cast<QCPTextElement*>(plot->plotLayout()->elementAt(i)))
      text->setFont(scaledFont(text, "title", text->font(), scale));
  for (int i = 0; i < plot->graphCount(); ++i) {
    QCPGraph* g = plot->graph(i);
    g->setPen(scaledPen(g, g->pen(), scale));
  }
}

}  // namespace

double plotPresentation(const QCustomPlot* plot) {
  const double s = plot->property(kScale).toDouble();
  return s > 0.0 ? s : 1.0;
}

void setPlotPresentation(QCustomPlot* plot, double scale) {
  if (!plot || !(scale > 0.0)) return;
  plot->setProperty(kScale, scale);
  if (!plot->property(kHooked).toBool()) {
    plot->setProperty(kHooked, true);
    QObject::connect(plot, &QCustomPlot::beforeReplot, plot, [plot] { apply(plot); });
  }
  apply(plot);
  plot->replot(QCustomPlot::rpQueuedReplot);
}

void setPresentation(QWidget* root, double scale) {
  if (!root) return;
  if (auto* self = qobject_cast<QCustomPlot*>(root)) setPlotPresentation(self, scale);
  for (QCustomPlot* plot : root->findChildren<QCustomPlot*>())
    setPlotPresentation(plot, scale);
}

}  // namespace airmotor
