#include "plot/static_map_plot.h"

#include <qcustomplot.h>
#include <QMenu>
#include <QVBoxLayout>
#include <cmath>

#include "plot/plot_export.h"

namespace airmotor {

StaticMapPlot::StaticMapPlot(QWidget* parent)
    : QWidget(parent), plot_(new QCustomPlot(this)), rising_(nullptr), falling_(nullptr) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(plot_);
  plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  plot_->setContextMenuPolicy(Qt::CustomContextMenu);
  plot_->setMinimumSize(320, 240);
  plot_->legend->setVisible(true);
  plot_->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignLeft);
  rising_ = plot_->addGraph();
  rising_->setName(tr("Command increasing"));
  rising_->setPen(QPen(QColor(0, 114, 178), 1.6));
  rising_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, 5));
  falling_ = plot_->addGraph();
  falling_->setName(tr("Command decreasing"));
  falling_->setPen(QPen(QColor(213, 94, 0), 1.6, Qt::DashLine));
  falling_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssTriangleInverted, 6));
  connect(plot_, &QWidget::customContextMenuRequested, this, &StaticMapPlot::showContextMenu);
  connect(plot_, &QCustomPlot::mouseDoubleClick, this, [this] {
    plot_->rescaleAxes();
    plot_->replot();
  });
}

void StaticMapPlot::setMap(const std::vector<StaticMapPoint>& points, const QString& inputLabel,
                           const QString& outputLabel, const std::vector<OutputRegion>& regions) {
  QVector<double> ur, yr, uf, yf;
  for (const StaticMapPoint& p : points) {
    (p.rising ? ur : uf) << std::abs(p.u);
    (p.rising ? yr : yf) << p.y;
  }
  rising_->setData(ur, yr);
  falling_->setData(uf, yf);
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

Status StaticMapPlot::exportTo(const QString& path, int width, int height) const {
  return exportPlot(plot_, path, width, height);
}

void StaticMapPlot::showContextMenu(const QPoint& pos) {
  QMenu menu(this);
  addExportActions(menu, plot_, this);
  menu.exec(plot_->mapToGlobal(pos));
}

}  // namespace airmotor
