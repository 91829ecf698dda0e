#include "plot/time_series_plot.h"

#include <qcustomplot.h>
#include <QMenu>
#include <QVBoxLayout>

#include "plot/plot_export.h"

namespace airmotor {
namespace {

// Distinguishable on white and in grey-scale print (Okabe-Ito palette).
const QColor kPalette[] = {QColor(0, 114, 178),   QColor(213, 94, 0),   QColor(0, 158, 115),
                           QColor(204, 121, 167), QColor(86, 180, 233), QColor(230, 159, 0),
                           QColor(0, 0, 0)};

QString axisLabel(const std::vector<Channel>& channels, const QString& role) {
  if (channels.size() == 1) return channelLabel(channels.front());
  const std::string& unit = channels.front().unit;
  bool sameUnit = true;
  for (const Channel& c : channels)
    sameUnit = sameUnit && c.unit == unit;
  if (sameUnit && !unit.empty())
    return QStringLiteral("%1 (%2)").arg(role, QString::fromStdString(unit));
  return role;
}

}  // namespace

QString channelLabel(const Channel& channel) {
  const QString name = QString::fromStdString(channel.name);
  if (channel.unit.empty()) return name;
  return QStringLiteral("%1 (%2)").arg(name, QString::fromStdString(channel.unit));
}

TimeSeriesPlot::TimeSeriesPlot(QWidget* parent) : QWidget(parent), plot_(new QCustomPlot(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(plot_);
  plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  plot_->setContextMenuPolicy(Qt::CustomContextMenu);
  plot_->setMinimumSize(320, 200);
  connect(plot_, &QWidget::customContextMenuRequested, this, &TimeSeriesPlot::showContextMenu);
  connect(plot_, &QCustomPlot::mouseDoubleClick, this, [this] { resetView(); });
  clear();
}

void TimeSeriesPlot::clear() {
  plot_->clearGraphs();
  plot_->plotLayout()->clear();
  plot_->replot();
}

int TimeSeriesPlot::graphCount() const {
  return plot_->graphCount();
}

int TimeSeriesPlot::panelCount() const {
  return plot_->axisRectCount();
}

QCPGraph* TimeSeriesPlot::graph(const QString& channelName) const {
  for (int i = 0; i < plot_->graphCount(); ++i)
    if (plot_->graph(i)->property("channel").toString() == channelName) return plot_->graph(i);
  return nullptr;
}

QCPAxisRect* TimeSeriesPlot::addPanel(const std::vector<Channel>& channels, const QString& role,
                                      const Eigen::VectorXd& time, int& colorIndex) {
  auto* rect = new QCPAxisRect(plot_);
  plot_->plotLayout()->addElement(plot_->plotLayout()->rowCount(), 0, rect);
  rect->setRangeDrag(Qt::Horizontal | Qt::Vertical);
  rect->setRangeZoom(Qt::Horizontal | Qt::Vertical);
  rect->axis(QCPAxis::atLeft)->setLabel(axisLabel(channels, role));

  auto* legend = new QCPLegend;
  rect->insetLayout()->addElement(legend, Qt::AlignTop | Qt::AlignRight);
  legend->setLayer(QStringLiteral("legend"));
  legend->setVisible(true);
  legend->setBrush(QColor(255, 255, 255, 210));

  const QVector<double> keys(time.data(), time.data() + time.size());
  for (const Channel& c : channels) {
    QCPGraph* g = plot_->addGraph(rect->axis(QCPAxis::atBottom), rect->axis(QCPAxis::atLeft));
    g->setName(channelLabel(c));
    g->setProperty("channel", QString::fromStdString(c.name));
    // 1 px: the raster engine's fast path (a 1.2 px pen took 2.7 s to redraw 10,000 samples).
    g->setPen(QPen(kPalette[colorIndex++ % std::size(kPalette)], 1.0));
    g->setData(keys, QVector<double>(c.values.data(), c.values.data() + c.values.size()), true);
    g->removeFromLegend();
    g->addToLegend(legend);
  }
  return rect;
}

void TimeSeriesPlot::setSeries(const TimeSeries& series, const QString& title) {
  plot_->clearGraphs();
  plot_->plotLayout()->clear();
  if (!title.isEmpty()) {
    plot_->plotLayout()->addElement(
        0, 0, new QCPTextElement(plot_, title, QFont(font().family(), 10, QFont::Bold)));
  }
  const Eigen::VectorXd time = series.timeVector();
  int colorIndex = 0;
  QList<QCPAxisRect*> rects;
  if (!series.outputs().empty())
    rects << addPanel(series.outputs(), tr("Outputs"), time, colorIndex);
  if (!series.inputs().empty()) rects << addPanel(series.inputs(), tr("Inputs"), time, colorIndex);

  // Shared time axis: one label at the bottom, ranges kept together, left margins aligned.
  auto* margins = new QCPMarginGroup(plot_);
  for (int i = 0; i < rects.size(); ++i) {
    QCPAxis* x = rects[i]->axis(QCPAxis::atBottom);
    rects[i]->setMarginGroup(QCP::msLeft | QCP::msRight, margins);
    const bool last = i == rects.size() - 1;
    x->setLabel(last ? tr("Time (s)") : QString());
    x->setTickLabels(last);
    for (QCPAxisRect* other : rects) {
      if (other == rects[i]) continue;
      connect(x, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), other->axis(QCPAxis::atBottom),
              qOverload<const QCPRange&>(&QCPAxis::setRange));
    }
  }
  resetView();
}

bool TimeSeriesPlot::showsChannelsOf(const TimeSeries& series) const {
  const std::size_t n = series.inputs().size() + series.outputs().size();
  if (static_cast<std::size_t>(plot_->graphCount()) != n) return false;
  for (const auto* group : {&series.inputs(), &series.outputs()})
    for (const Channel& c : *group)
      if (!graph(QString::fromStdString(c.name))) return false;
  return true;
}

void TimeSeriesPlot::updateSeries(const TimeSeries& series, const QString& title, double timeSpan) {
  if (!showsChannelsOf(series)) setSeries(series, title);
  const Eigen::VectorXd time = series.timeVector();
  const QVector<double> keys(time.data(), time.data() + time.size());
  for (const auto* group : {&series.inputs(), &series.outputs()}) {
    for (const Channel& c : *group) {
      graph(QString::fromStdString(c.name))
          ->setData(keys, QVector<double>(c.values.data(), c.values.data() + c.values.size()),
                    true);
    }
  }
  fitAxes(timeSpan > 0.0 ? QCPRange(series.t0(), series.t0() + timeSpan) : QCPRange());
}

void TimeSeriesPlot::resetView() {
  fitAxes(QCPRange());
}

void TimeSeriesPlot::fitAxes(const QCPRange& time) {
  plot_->rescaleAxes();
  if (time.size() > 0.0)
    for (QCPAxisRect* rect : plot_->axisRects())
      rect->axis(QCPAxis::atBottom)->setRange(time);
  // A little head room so that traces at the limits (PRBS levels) are not drawn on the frame.
  for (QCPAxisRect* rect : plot_->axisRects()) {
    QCPAxis* y = rect->axis(QCPAxis::atLeft);
    const QCPRange r = y->range();
    const double pad = r.size() > 0 ? 0.05 * r.size() : std::max(1.0, std::abs(r.center()) * 0.05);
    y->setRange(r.lower - pad, r.upper + pad);
  }
  plot_->replot();
}

Status TimeSeriesPlot::exportTo(const QString& path, int width, int height) const {
  return exportPlot(plot_, path, width, height);
}

void TimeSeriesPlot::showContextMenu(const QPoint& pos) {
  QMenu menu(this);
  menu.addAction(tr("Reset view"), this, &TimeSeriesPlot::resetView);
  menu.addSeparator();
  addExportActions(menu, plot_, this);
  menu.exec(plot_->mapToGlobal(pos));
}

}  // namespace airmotor
