#include "plot/horizon_plot.h"

#include <qcustomplot.h>
#include <QMenu>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <iterator>

#include "plot/plot_export.h"

namespace airmotor {
namespace {

const QColor kHorizonColours[] = {QColor(0, 114, 178),   QColor(213, 94, 0),   QColor(0, 158, 115),
                                  QColor(204, 121, 167), QColor(86, 180, 233), QColor(230, 159, 0)};

// Where the free run sits on the horizon axis: a factor past the largest finite horizon.
double freeRunPosition(const std::vector<HorizonPlot::Curve>& curves) {
  int largest = 1;
  for (const HorizonPlot::Curve& c : curves)
    for (int h : c.horizons)
      largest = std::max(largest, h);
  return 3.0 * largest;
}

}  // namespace

HorizonPlot::HorizonPlot(QWidget* parent) : QWidget(parent), plot_(new QCustomPlot(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(plot_);
  plot_->setMinimumSize(320, 200);
  plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  plot_->setContextMenuPolicy(Qt::CustomContextMenu);
  plot_->plotLayout()->insertRow(0);
  plot_->plotLayout()->addElement(
      0, 0, new QCPTextElement(plot_, QString(), QFont(QStringLiteral("sans"), 10, QFont::Bold)));
  plot_->xAxis->setScaleType(QCPAxis::stLogarithmic);
  plot_->xAxis->setLabel(tr("Prediction horizon (samples ahead)"));
  plot_->yAxis->setLabel(tr("Fit (%)"));
  plot_->legend->setVisible(true);
  plot_->legend->setBrush(QColor(255, 255, 255, 210));
  plot_->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignBottom | Qt::AlignLeft);
  connect(plot_, &QCustomPlot::mouseDoubleClick, this, [this] {
    plot_->rescaleAxes();
    plot_->replot();
  });
  connect(plot_, &QWidget::customContextMenuRequested, this, &HorizonPlot::showContextMenu);
  clear();
}

void HorizonPlot::clear() {
  plot_->clearGraphs();
  if (auto* title = qobject_cast<QCPTextElement*>(plot_->plotLayout()->element(0, 0)))
    title->setText(QString());
  plot_->replot();
}

void HorizonPlot::setCurves(const std::vector<Curve>& curves, const QString& title) {
  plot_->clearGraphs();
  const double freeRun = freeRunPosition(curves);
  std::vector<double> ticks;
  for (const Curve& c : curves) {
    QCPGraph* g = plot_->addGraph();
    g->setName(c.name);
    const QColor colour = kHorizonColours[std::size_t(c.model) % std::size(kHorizonColours)];
    g->setPen(QPen(colour, 1.0, c.test ? Qt::SolidLine : Qt::DashLine));
    g->setScatterStyle(
        QCPScatterStyle(QCPScatterStyle::ssCircle, colour, c.test ? colour : Qt::white, 6));
    QVector<double> x, y;
    for (std::size_t i = 0; i < c.horizons.size() && i < c.fitPercent.size(); ++i) {
      x << (c.horizons[i] == 0 ? freeRun : double(c.horizons[i]));
      y << c.fitPercent[i];  // NaN: a gap
      ticks.push_back(x.back());
    }
    // Sorted by horizon: the free run last.
    std::vector<int> order(std::size_t(x.size()));
    for (std::size_t i = 0; i < order.size(); ++i)
      order[i] = int(i);
    std::sort(order.begin(), order.end(), [&x](int a, int b) { return x[a] < x[b]; });
    QVector<double> xs, ys;
    for (int i : order) {
      xs << x[i];
      ys << y[i];
    }
    g->setData(xs, ys, true);
  }
  std::sort(ticks.begin(), ticks.end());
  ticks.erase(std::unique(ticks.begin(), ticks.end()), ticks.end());
  auto ticker = QSharedPointer<QCPAxisTickerText>::create();
  for (double t : ticks)
    ticker->addTick(t, t == freeRun ? tr("free run") : QString::number(t, 'g', 6));
  plot_->xAxis->setTicker(ticker);
  if (auto* text = qobject_cast<QCPTextElement*>(plot_->plotLayout()->element(0, 0)))
    text->setText(title);
  plot_->rescaleAxes();
  // A little room around the points on the log axis.
  const QCPRange x = plot_->xAxis->range();
  plot_->xAxis->setRange(x.lower / 1.3, x.upper * 1.3);
  const QCPRange y = plot_->yAxis->range();
  const double pad = std::max(1.0, 0.05 * (y.upper - y.lower));
  plot_->yAxis->setRange(y.lower - pad, y.upper + pad);
  plot_->replot();
}

int HorizonPlot::curveCount() const {
  return plot_->graphCount();
}

std::vector<std::pair<double, double>> HorizonPlot::points(int curve) const {
  std::vector<std::pair<double, double>> out;
  if (curve < 0 || curve >= plot_->graphCount()) return out;
  for (auto it = plot_->graph(curve)->data()->constBegin();
       it != plot_->graph(curve)->data()->constEnd(); ++it)
    out.emplace_back(it->key, it->value);
  return out;
}

void HorizonPlot::showContextMenu(const QPoint& pos) {
  QMenu menu(this);
  menu.addAction(tr("Reset view"), this, [this] {
    plot_->rescaleAxes();
    plot_->replot();
  });
  menu.addSeparator();
  addExportActions(menu, plot_, this);
  menu.exec(plot_->mapToGlobal(pos));
}

}  // namespace airmotor
