#include "plot/validation_plots.h"

#include <qcustomplot.h>
#include <QMenu>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <iterator>

#include "plot/plot_export.h"

namespace airmotor {

namespace {

const QColor kPredictionColours[] = {QColor(0, 114, 178),  QColor(213, 94, 0),
                                     QColor(0, 158, 115),  QColor(204, 121, 167),
                                     QColor(86, 180, 233), QColor(230, 159, 0)};

QCPTextElement* titleOf(QCustomPlot* plot) {
  if (plot->plotLayout()->rowCount() > 0)
    if (auto* t = qobject_cast<QCPTextElement*>(plot->plotLayout()->element(0, 0))) return t;
  plot->plotLayout()->insertRow(0);
  auto* title = new QCPTextElement(plot, QString(), QFont(QStringLiteral("sans"), 10, QFont::Bold));
  plot->plotLayout()->addElement(0, 0, title);
  return title;
}

void setUp(QCustomPlot* plot, QWidget* owner) {
  auto* layout = new QVBoxLayout(owner);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(plot);
  plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  plot->setContextMenuPolicy(Qt::CustomContextMenu);
  titleOf(plot);
}

// A double-click shows all of the plot's data again (after a zoom or a drag).
void rescaleOnDoubleClick(QCustomPlot* plot) {
  QObject::connect(plot, &QCustomPlot::mouseDoubleClick, plot, [plot] {
    plot->rescaleAxes();
    plot->replot();
  });
}

// Where the free run sits on the horizon axis: a factor past the largest finite horizon.
double freeRunPosition(const std::vector<HorizonPlot::Curve>& curves) {
  int largest = 1;
  for (const HorizonPlot::Curve& c : curves)
    for (int h : c.horizons)
      largest = std::max(largest, h);
  return 3.0 * largest;
}

}  // namespace

// ---- OverlayPlot ----------------------------------------------------------------------------

OverlayPlot::OverlayPlot(QWidget* parent) : QWidget(parent), plot_(new QCustomPlot(this)) {
  setUp(plot_, this);
  plot_->setMinimumSize(320, 200);
  plot_->xAxis->setLabel(tr("Time (s)"));
  plot_->legend->setVisible(true);
  plot_->legend->setBrush(QColor(255, 255, 255, 210));
  plot_->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
  // The measured line on a layer of its own above the predictions, below the legend.
  plot_->addLayer(QStringLiteral("measured"), plot_->layer(QStringLiteral("main")),
                  QCustomPlot::limAbove);
  split_ = new QCPItemStraightLine(plot_);
  split_->setPen(QPen(QColor(90, 90, 90), 1.2, Qt::DashLine));
  split_->setVisible(false);
  splitLabel_ = new QCPItemText(plot_);
  splitLabel_->setText(tr("estimation | test"));
  splitLabel_->setPositionAlignment(Qt::AlignHCenter | Qt::AlignBottom);  // clear of the legend
  splitLabel_->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
  splitLabel_->setColor(QColor(70, 70, 70));
  splitLabel_->setBrush(QColor(255, 255, 255, 200));
  splitLabel_->setVisible(false);
  rescaleOnDoubleClick(plot_);
  connect(plot_, &QWidget::customContextMenuRequested, this, &OverlayPlot::showContextMenu);
  clear();
}

void OverlayPlot::clear() {
  plot_->clearGraphs();
  split_->setVisible(false);
  splitLabel_->setVisible(false);
  titleOf(plot_)->setText(QString());
  plot_->replot();
}

void OverlayPlot::setLines(const std::vector<Line>& lines, const QString& title,
                           const QString& yLabel, double splitTime) {
  plot_->clearGraphs();
  for (std::size_t i = 0; i < lines.size(); ++i) {
    QCPGraph* g = plot_->addGraph();
    g->setName(lines[i].name);
    // The predictions coloured, the measured output black on top of them. Both 1 px wide: the
    // raster engine draws a 1 px antialiased line on its fast path, and a wider one through its
    // stroker, 10-20x slower on a 10,000-sample record (tests/bench/bench_gui.cpp).
    const QColor colour =
        i == 0 ? QColor(Qt::black) : kPredictionColours[(i - 1) % std::size(kPredictionColours)];
    g->setPen(QPen(colour, 1.0));
    QVector<double> t(lines[i].t.begin(), lines[i].t.end());
    QVector<double> v(lines[i].values.begin(), lines[i].values.end());
    g->setData(t, v, true);
  }
  if (plot_->graphCount() > 1) plot_->graph(0)->setLayer(QStringLiteral("measured"));
  plot_->yAxis->setLabel(yLabel);
  titleOf(plot_)->setText(title);
  plot_->rescaleAxes();
  split_->setVisible(std::isfinite(splitTime));
  if (std::isfinite(splitTime)) {
    split_->point1->setCoords(splitTime, 0.0);
    split_->point2->setCoords(splitTime, 1.0);
    splitLabel_->position->setCoords(splitTime, 0.98);
  }
  splitLabel_->setVisible(std::isfinite(splitTime));
  // The legend over the estimation part (top left), leaving the test part, which is what a
  // student judges the model on, in view; top right without a split.
  plot_->axisRect()->insetLayout()->setInsetAlignment(
      0, Qt::AlignTop | (std::isfinite(splitTime) ? Qt::AlignLeft : Qt::AlignRight));
  plot_->replot();
}

int OverlayPlot::lineCount() const {
  return plot_->graphCount();
}

int OverlayPlot::pointCount(int line) const {
  return line < plot_->graphCount() ? plot_->graph(line)->dataCount() : 0;
}

void OverlayPlot::showContextMenu(const QPoint& pos) {
  QMenu menu(this);
  menu.addAction(tr("Reset view"), this, [this] {
    plot_->rescaleAxes();
    plot_->replot();
  });
  menu.addSeparator();
  addExportActions(menu, plot_, this);
  menu.exec(plot_->mapToGlobal(pos));
}

// ---- CorrelationPlot ------------------------------------------------------------------------

QString CorrelationPlot::testLabel(CorrelationKind kind) {
  switch (kind) {
    case CorrelationKind::Ee:
      return QStringLiteral("φ_ee(τ)");
    case CorrelationKind::Ue:
      return QStringLiteral("φ_ue(τ)");
    case CorrelationKind::U2e:
      return QStringLiteral("φ_u²'e(τ)");
    case CorrelationKind::U2e2:
      return QStringLiteral("φ_u²'e²(τ)");
    case CorrelationKind::Eeu:
      return QStringLiteral("φ_e(eu)(τ)");
  }
  return {};
}

CorrelationPlot::CorrelationPlot(QWidget* parent) : QWidget(parent), plot_(new QCustomPlot(this)) {
  setUp(plot_, this);
  plot_->setMinimumSize(220, 170);
  plot_->xAxis->setLabel(tr("Lag τ (samples)"));
  plot_->yAxis->setLabel(tr("Correlation (–)"));
  // The legend in a row under the axes, one line wide, so that it hides no stem.
  plot_->legend->setVisible(true);
  plot_->legend->setFont(QFont(QStringLiteral("sans"), 7));
  plot_->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
  plot_->legend->setBorderPen(Qt::NoPen);
  plot_->legend->setIconSize(14, 8);
  plot_->axisRect()->insetLayout()->take(plot_->legend);
  plot_->plotLayout()->addElement(plot_->plotLayout()->rowCount(), 0, plot_->legend);
  plot_->plotLayout()->setRowStretchFactor(plot_->plotLayout()->rowCount() - 1, 0.001);
  connect(plot_, &QWidget::customContextMenuRequested, this, &CorrelationPlot::showContextMenu);
  clear();
}

void CorrelationPlot::clear() {
  plot_->clearGraphs();
  verdict_.clear();
  titleOf(plot_)->setText(QString());
  plot_->replot();
}

void CorrelationPlot::setTest(const CorrelationTest& test, const QString& subtitle) {
  plot_->clearGraphs();
  const double first = test.lags.empty() ? 0.0 : test.lags.front() - 0.5;
  const double last = test.lags.empty() ? 1.0 : test.lags.back() + 0.5;
  // The band: upper edge filled down to the lower edge.
  QCPGraph* upper = plot_->addGraph();
  QCPGraph* lower = plot_->addGraph();
  upper->setName(tr("95 % band ±%1").arg(test.band, 0, 'g', 2));
  upper->setData({first, last}, {test.band, test.band});
  lower->setData({first, last}, {-test.band, -test.band});
  const QColor band(0, 114, 178);
  upper->setPen(QPen(band, 1.0, Qt::DashLine));
  lower->setPen(QPen(band, 1.0, Qt::DashLine));
  upper->setBrush(QColor(0, 114, 178, 40));
  upper->setChannelFillGraph(lower);
  lower->removeFromLegend();
  // The single-lag limit of the verdict, dotted.
  QCPGraph* limitUp = plot_->addGraph();
  QCPGraph* limitDown = plot_->addGraph();
  limitUp->setName(tr("limit ±%1").arg(test.limit, 0, 'g', 2));
  limitUp->setData({first, last}, {test.limit, test.limit});
  limitDown->setData({first, last}, {-test.limit, -test.limit});
  for (QCPGraph* g : {limitUp, limitDown})
    g->setPen(QPen(QColor(120, 120, 120), 1.0, Qt::DotLine));
  limitDown->removeFromLegend();
  // Stems: inside the band in grey-blue, outside in red (the lags the verdict names).
  QCPGraph* inside = plot_->addGraph();
  QCPGraph* outside = plot_->addGraph();
  inside->setName(tr("correlation"));
  outside->setName(tr("outside the band"));
  for (QCPGraph* g : {inside, outside}) {
    g->setLineStyle(QCPGraph::lsImpulse);
    g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 4));
  }
  inside->setPen(QPen(QColor(60, 60, 60), 1.4));
  outside->setPen(QPen(QColor(200, 30, 30), 1.6));
  const bool excludeZero = test.kind == CorrelationKind::Ee;
  for (std::size_t i = 0; i < test.lags.size(); ++i) {
    const bool out =
        std::find(test.outside.begin(), test.outside.end(), test.lags[i]) != test.outside.end();
    (out && !(excludeZero && test.lags[i] == 0) ? outside : inside)
        ->addData(test.lags[i], test.values[i]);
  }
  if (outside->dataCount() == 0) outside->removeFromLegend();
  plot_->xAxis->setRange(first, last);
  plot_->yAxis->setRange(-1.05, 1.05);
  if (!test.failedBecause.empty())
    verdict_ = QStringLiteral("FAIL");  // whatever the values: e.g. the free run diverged
  else if (!test.notApplicable.empty())
    verdict_ = QStringLiteral("n/a");
  else
    verdict_ = test.pass ? QStringLiteral("PASS") : QStringLiteral("FAIL");
  QString title = testLabel(test.kind) + QStringLiteral("  ") + verdict_;
  if (!test.outside.empty()) title += tr(": %n lag(s) out", nullptr, int(test.outside.size()));
  if (!subtitle.isEmpty()) title += QStringLiteral(" — ") + subtitle;
  QCPTextElement* t = titleOf(plot_);
  t->setText(title);
  t->setTextColor(verdict_ == QStringLiteral("FAIL")   ? QColor(190, 20, 20)
                  : verdict_ == QStringLiteral("PASS") ? QColor(0, 120, 60)
                                                       : QColor(90, 90, 90));
  setToolTip(QString::fromStdString(!test.failedBecause.empty() ? test.failedBecause
                                                                : test.notApplicable));
  plot_->replot();
}

int CorrelationPlot::stemCount() const {
  // Graphs: band up/down, limit up/down, stems inside, stems outside.
  return plot_->graphCount() < 6 ? 0 : plot_->graph(4)->dataCount() + plot_->graph(5)->dataCount();
}

void CorrelationPlot::showContextMenu(const QPoint& pos) {
  QMenu menu(this);
  addExportActions(menu, plot_, this);
  menu.exec(plot_->mapToGlobal(pos));
}

// ---- HorizonPlot ---------------------------------------------------------------------------

HorizonPlot::HorizonPlot(QWidget* parent) : QWidget(parent), plot_(new QCustomPlot(this)) {
  setUp(plot_, this);
  plot_->setMinimumSize(320, 200);
  plot_->xAxis->setScaleType(QCPAxis::stLogarithmic);
  plot_->xAxis->setLabel(tr("Prediction horizon (samples ahead)"));
  plot_->yAxis->setLabel(tr("Fit (%)"));
  plot_->legend->setVisible(true);
  plot_->legend->setBrush(QColor(255, 255, 255, 210));
  plot_->axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignBottom | Qt::AlignLeft);
  rescaleOnDoubleClick(plot_);
  connect(plot_, &QWidget::customContextMenuRequested, this, &HorizonPlot::showContextMenu);
  clear();
}

void HorizonPlot::clear() {
  plot_->clearGraphs();
  titleOf(plot_)->setText(QString());
  plot_->replot();
}

void HorizonPlot::setCurves(const std::vector<Curve>& curves, const QString& title) {
  plot_->clearGraphs();
  const double freeRun = freeRunPosition(curves);
  std::vector<double> ticks;
  for (const Curve& c : curves) {
    QCPGraph* g = plot_->addGraph();
    g->setName(c.name);
    const QColor colour = kPredictionColours[std::size_t(c.model) % std::size(kPredictionColours)];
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
  titleOf(plot_)->setText(title);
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
