#include "plot/static_map_plot.h"

#include <qcustomplot.h>
#include <QMenu>
#include <QVBoxLayout>
#include <cmath>

#include "plot/plot_export.h"

namespace airmotor {
namespace {

// Colour-blind-safe (Okabe-Ito), one per sweep; setMap()'s rising and falling take the first two.
const QColor kSweepColours[] = {QColor(0, 114, 178), QColor(213, 94, 0), QColor(0, 158, 115),
                                QColor(204, 121, 167)};

// The points of one sweep into its rising and falling curves, against |u| or u.
void setCurves(const std::array<QCPGraph*, 2>& curves, const std::vector<StaticMapPoint>& points,
               bool magnitude) {
  QVector<double> ur, yr, uf, yf;
  for (const StaticMapPoint& p : points) {
    (p.rising ? ur : uf) << (magnitude ? std::abs(p.u) : p.u);
    (p.rising ? yr : yf) << p.y;
  }
  curves[0]->setData(ur, yr);
  curves[1]->setData(uf, yf);
}

// `range` widened by 5 % of its size on either side (by 1 when it is a point).
QCPRange withMargin(const QCPRange& range) {
  const double margin = range.size() > 0.0 ? 0.05 * range.size() : 1.0;
  return {range.lower - margin, range.upper + margin};
}

}  // namespace

StaticMapPlot::StaticMapPlot(QWidget* parent) : QWidget(parent), plot_(new QCustomPlot(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(plot_);
  plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  plot_->setContextMenuPolicy(Qt::CustomContextMenu);
  plot_->setMinimumSize(320, 240);
  plot_->legend->setVisible(true);
  plot_->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignLeft);
  sweeps_.push_back({addCurve(tr("Command increasing"), kSweepColours[0], true),
                     addCurve(tr("Command decreasing"), kSweepColours[1], false)});
  connect(plot_, &QWidget::customContextMenuRequested, this, &StaticMapPlot::showContextMenu);
  connect(plot_, &QCustomPlot::mouseDoubleClick, this, [this] {
    plot_->rescaleAxes();
    plot_->replot();
  });
}

QCPGraph* StaticMapPlot::addCurve(const QString& name, const QColor& colour, bool rising) {
  QCPGraph* g = plot_->addGraph();
  g->setName(name);
  g->setPen(QPen(colour, 1.6, rising ? Qt::SolidLine : Qt::DashLine));
  g->setScatterStyle(rising ? QCPScatterStyle(QCPScatterStyle::ssCircle, 5)
                            : QCPScatterStyle(QCPScatterStyle::ssTriangleInverted, 6));
  return g;
}

QCPGraph* StaticMapPlot::sweepGraph(int sweep, bool rising) const {
  if (sweep < 0 || sweep >= sweepCount()) return nullptr;
  return sweeps_[std::size_t(sweep)][rising ? 0 : 1];
}

void StaticMapPlot::setMap(const std::vector<StaticMapPoint>& points, const QString& inputLabel,
                           const QString& outputLabel, const std::vector<OutputRegion>& regions) {
  plot_->clearGraphs();
  sweeps_.assign(1, {addCurve(tr("Command increasing"), kSweepColours[0], true),
                     addCurve(tr("Command decreasing"), kSweepColours[1], false)});
  setCurves(sweeps_.front(), points, true);
  placeLegend(false, 0);
  plot_->xAxis->setLabel(inputLabel);
  plot_->yAxis->setLabel(outputLabel);
  plot_->clearItems();
  plot_->rescaleAxes();
  const QCPRange y = plot_->yAxis->range();
  const double upper = y.upper + 0.05 * std::max(y.size(), 1.0);
  plot_->yAxis->setRange(std::min(0.0, y.lower), upper);
  plot_->xAxis->setRange(std::min(0.0, plot_->xAxis->range().lower), plot_->xAxis->range().upper);
  // Operating regions as shaded bands, each named at its top right corner.
  const QColor shades[] = {QColor(0, 158, 115, 30), QColor(230, 159, 0, 30),
                           QColor(204, 121, 167, 30)};
  int i = 0;
  for (const OutputRegion& r : regions) {
    if (r.from >= upper) continue;
    const double top = std::min(r.to, upper);
    auto* band = new QCPItemRect(plot_);
    band->topLeft->setTypeX(QCPItemPosition::ptAxisRectRatio);
    band->bottomRight->setTypeX(QCPItemPosition::ptAxisRectRatio);
    band->topLeft->setCoords(0, top);
    band->bottomRight->setCoords(1, r.from);
    band->setPen(Qt::NoPen);
    band->setBrush(shades[i++ % 3]);
    band->setLayer(QStringLiteral("background"));
    auto* label = new QCPItemText(plot_);
    label->position->setTypeX(QCPItemPosition::ptAxisRectRatio);
    label->position->setCoords(0.99, top);
    label->setPositionAlignment(Qt::AlignRight | Qt::AlignTop);
    label->setText(r.name);
    label->setColor(QColor(80, 80, 80));
  }
  plot_->replot();
}

void StaticMapPlot::setSweeps(const std::vector<StaticMapSweep>& sweeps, const QString& inputLabel,
                              const QString& outputLabel) {
  plot_->clearGraphs();
  plot_->clearItems();
  sweeps_.clear();
  for (std::size_t i = 0; i < sweeps.size(); ++i) {
    const QColor& colour = kSweepColours[i % std::size(kSweepColours)];
    sweeps_.push_back({addCurve(sweeps[i].name, colour, true), addCurve(QString(), colour, false)});
    sweeps_.back()[1]->removeFromLegend();  // the key below says which curve is which
    setCurves(sweeps_.back(), sweeps[i].points, false);
  }
  // The key: empty grey curves whose legend icons show the rising and falling line styles.
  const QColor grey(90, 90, 90);
  addCurve(tr("Command increasing"), grey, true);
  addCurve(tr("Command decreasing"), grey, false);
  // Above the axes, the sweeps in the first row and the key in the next: it hides no data however
  // the maps run (a lone sweep shares its row with the key).
  placeLegend(true, sweeps.size() >= 2 ? int(sweeps.size()) : 3);
  plot_->xAxis->setLabel(inputLabel);
  plot_->yAxis->setLabel(outputLabel);
  plot_->rescaleAxes();
  plot_->xAxis->setRange(withMargin(plot_->xAxis->range()));
  plot_->yAxis->setRange(withMargin(plot_->yAxis->range()));
  plot_->replot();
}

void StaticMapPlot::placeLegend(bool above, int columns) {
  QCPLegend* legend = plot_->legend;
  QCPLayoutGrid* layout = plot_->plotLayout();
  QCPLayoutInset* inset = plot_->axisRect()->insetLayout();
  const bool isAbove = layout->hasElement(0, 0) && layout->element(0, 0) == legend;
  if (above && !isAbove) {
    inset->take(legend);
    layout->insertRow(0);
    layout->addElement(0, 0, legend);
    layout->setRowStretchFactor(0, 0.001);
    legend->setBorderPen(Qt::NoPen);
    legend->setBrush(Qt::NoBrush);
  } else if (!above && isAbove) {
    layout->take(legend);
    layout->simplify();  // drops the legend's empty row
    inset->addElement(legend, Qt::AlignTop | Qt::AlignLeft);
    legend->setBorderPen(QPen(Qt::black, 0));
    legend->setBrush(Qt::white);
  }
  legend->setWrap(columns);
  legend->setFillOrder(above ? QCPLegend::foColumnsFirst : QCPLegend::foRowsFirst, true);
}

Status StaticMapPlot::exportTo(const QString& path, int width, int height) const {
  return exportPlot(plot_, path, width, height);
}

void StaticMapPlot::showContextMenu(const QPoint& pos) {
  QMenu menu(this);
  addExportActions(menu, plot_, this);
  menu.exec(plot_->mapToGlobal(pos));
}

}  // namespace airmotor
