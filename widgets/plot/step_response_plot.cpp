#include "plot/step_response_plot.h"

#include "plot/plot_export.h"

#include <qcustomplot.h>
#include <QMenu>
#include <QSplitter>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

namespace airmotor {
namespace {

// Okabe-Ito: distinguishable on white, for colour-blind readers and in grey-scale print.
const QColor kRunColours[] = {QColor(0, 114, 178),   QColor(213, 94, 0),   QColor(0, 158, 115),
                              QColor(204, 121, 167), QColor(86, 180, 233), QColor(230, 159, 0),
                              QColor(0, 0, 0)};
// A gain schedule's regions, as tints behind the traces: sky blue, yellow, bluish green,
// reddish purple, vermillion (Okabe-Ito again, light enough for the traces to read over them).
const QColor kRegionColours[] = {QColor(86, 180, 233), QColor(240, 228, 66), QColor(0, 158, 115),
                                 QColor(204, 121, 167), QColor(213, 94, 0)};
constexpr int kRegionAlpha = 48;
constexpr double kInf = std::numeric_limits<double>::infinity();
const QString kBandLayer = QStringLiteral("bands");

QColor regionColour(int region) {
  QColor c = kRegionColours[std::size_t(std::max(region, 0)) % std::size(kRegionColours)];
  c.setAlpha(kRegionAlpha);
  return c;
}

// A legend entry that stands for a line style or a shading, not for one graph: the key to what
// solid, dashed, dotted and shaded mean for every run.
class KeyLegendItem : public QCPAbstractLegendItem {
 public:
  KeyLegendItem(QCPLegend* legend, const QString& text, const QPen& pen, const QBrush& brush)
      : QCPAbstractLegendItem(legend), text_(text), pen_(pen), brush_(brush) {}
  const QString& text() const { return text_; }

 protected:
  void draw(QCPPainter* painter) override {
    const QSize icon = mParentLegend->iconSize();
    painter->setFont(mFont);
    painter->setPen(QPen(mTextColor));
    const QRect textRect =
        painter->fontMetrics().boundingRect(0, 0, 0, icon.height(), Qt::TextDontClip, text_);
    const int textHeight = std::max(textRect.height(), icon.height());
    painter->drawText(mRect.x() + icon.width() + mParentLegend->iconTextPadding(), mRect.y(),
                      textRect.width(), textHeight, Qt::TextDontClip, text_);
    const QRect iconRect(mRect.topLeft(), icon);
    painter->save();
    painter->setClipRect(iconRect, Qt::IntersectClip);
    if (brush_.style() != Qt::NoBrush) painter->fillRect(iconRect, brush_);
    if (pen_.style() != Qt::NoPen) {
      painter->setPen(pen_);
      const int y = iconRect.center().y();
      painter->drawLine(QLineF(iconRect.left(), y, iconRect.right() + 1, y));
    }
    painter->restore();
  }
  QSize minimumOuterSizeHint() const override {
    const QSize icon = mParentLegend->iconSize();
    const QRect textRect =
        QFontMetrics(mFont).boundingRect(0, 0, 0, icon.height(), Qt::TextDontClip, text_);
    return {icon.width() + mParentLegend->iconTextPadding() + textRect.width() + mMargins.left() +
                mMargins.right(),
            std::max(textRect.height(), icon.height()) + mMargins.top() + mMargins.bottom()};
  }

 private:
  QString text_;
  QPen pen_;
  QBrush brush_;
};

bool isSpeedUnit(const std::string& unit) {
  return unit == "rev/min" || unit == "rpm" || unit == "1/min" || unit == "rad/s";
}

QColor translucent(QColor c, int alpha) {
  c.setAlpha(alpha);
  return c;
}

void setUpPlot(QCustomPlot* plot) {
  plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
  plot->setContextMenuPolicy(Qt::CustomContextMenu);
  plot->setMinimumSize(320, 140);
  plot->setNoAntialiasingOnDrag(true);
  plot->setAutoAddPlottableToLegend(false);  // the legends are built by rebuildLegends()
  // The legend in a row of its own above the axes, its entries side by side: it hides no data,
  // however the traces run.
  plot->plotLayout()->insertRow(0);
  plot->plotLayout()->addElement(0, 0, plot->legend);
  plot->plotLayout()->setRowStretchFactor(0, 0.001);
  plot->plotLayout()->setRowSpacing(0);
  plot->legend->setVisible(true);
  plot->legend->setFillOrder(QCPLegend::foColumnsFirst);
  plot->legend->setBrush(Qt::NoBrush);
  plot->legend->setBorderPen(Qt::NoPen);
  plot->legend->setMargins(QMargins(8, 4, 8, 0));
  plot->legend->setColumnSpacing(16);
  plot->legend->setRowSpacing(0);
  QFont font = plot->legend->font();
  font.setPointSizeF(std::max(7.0, font.pointSizeF() - 1.0));
  plot->legend->setFont(font);
  plot->axisRect()->setRangeDrag(Qt::Horizontal | Qt::Vertical);
  plot->axisRect()->setRangeZoom(Qt::Horizontal | Qt::Vertical);
}

// A lower/upper value range with head room; a flat one gets a little height.
QCPRange padded(double lo, double hi, double share) {
  if (!(lo <= hi)) return QCPRange(0.0, 1.0);
  const double span = hi - lo;
  const double pad = span > 0.0 ? share * span : std::max(1.0, 0.05 * std::abs(lo));
  return QCPRange(lo - pad, hi + pad);
}

// As many legend entries side by side as fit `width` (0: the plot's own); the rest wrap to more
// rows.
void wrapLegend(QCustomPlot* plot, int width = 0) {
  QCPLegend* legend = plot->legend;
  int widest = 1;
  for (int i = 0; i < legend->itemCount(); ++i)
    if (QCPAbstractLegendItem* item = legend->item(i))  // the grid may hold empty cells
      widest = std::max(widest, item->minimumOuterSizeHint().width());
  const int available =
      (width > 0 ? width : plot->width()) - legend->margins().left() - legend->margins().right();
  const int columns =
      std::max(1, (available + legend->columnSpacing()) / (widest + legend->columnSpacing()));
  if (columns != legend->wrap()) {
    legend->setWrap(columns);
    legend->setFillOrder(QCPLegend::foColumnsFirst, true);
  }
}

}  // namespace

StepResponsePlot::StepResponsePlot(QWidget* parent)
    : QWidget(parent), top_(new QCustomPlot), bottom_(new QCustomPlot) {
  auto* splitter = new QSplitter(Qt::Vertical);
  splitter->addWidget(top_);
  splitter->addWidget(bottom_);
  splitter->setStretchFactor(0, 3);
  splitter->setStretchFactor(1, 2);
  splitter->setChildrenCollapsible(false);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(splitter);

  for (QCustomPlot* plot : {top_, bottom_}) {
    setUpPlot(plot);
    connect(plot, &QWidget::customContextMenuRequested, this,
            [this, plot](const QPoint& pos) { showContextMenu(plot, pos); });
    connect(plot, &QCustomPlot::mouseDoubleClick, this, [this] { resetView(); });
    // A user who zooms or pans wants that view: stop following the live run until a reset.
    connect(plot, &QCustomPlot::mouseWheel, this, [this] { follow_ = false; });
    connect(plot, &QCustomPlot::mouseMove, this, [this](QMouseEvent* event) {
      if (event->buttons() != Qt::NoButton) follow_ = false;
    });
  }
  // One time axis: the upper plot's ticks line up with the lower one's, labelled once below.
  top_->xAxis->setTickLabels(false);
  bottom_->xAxis->setLabel(tr("Time (s)"));
  connect(top_->xAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), bottom_->xAxis,
          qOverload<const QCPRange&>(&QCPAxis::setRange));
  connect(bottom_->xAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), top_->xAxis,
          qOverload<const QCPRange&>(&QCPAxis::setRange));
  // A region's name stays at the left of what is seen of its band.
  connect(top_->xAxis, qOverload<const QCPRange&>(&QCPAxis::rangeChanged), this,
          [this] { placeRegionLabels(); });
  // Both axis rects get the wider of the two left margins, so the time axes align. The group
  // belongs to this widget, not to either plot: each plot's axis rect leaves it when destroyed.
  auto* margins = new QCPMarginGroup(top_);
  margins->setParent(this);
  top_->axisRect()->setMarginGroup(QCP::msLeft | QCP::msRight, margins);
  bottom_->axisRect()->setMarginGroup(QCP::msLeft | QCP::msRight, margins);
  // The saturation shading and the schedule's regions under the traces, above the grid.
  for (QCustomPlot* plot : {top_, bottom_})
    plot->addLayer(kBandLayer, plot->layer(QStringLiteral("grid")), QCustomPlot::limAbove);

  // How many legend entries fit side by side depends on the plots' width.
  for (QCustomPlot* plot : {top_, bottom_})
    plot->installEventFilter(this);

  setSignals({}, {});
  clearRuns();
}

bool StepResponsePlot::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::Resize) {
    QMetaObject::invokeMethod(
        this,
        [this] {
          wrapLegend(top_);
          wrapLegend(bottom_);
          replotBoth();
        },
        Qt::QueuedConnection);
  }
  return QWidget::eventFilter(watched, event);
}

StepResponsePlot::~StepResponsePlot() = default;

QString StepResponsePlot::outputAxisLabel() const {
  const QString unit = QString::fromStdString(output_.unit);
  if (isSpeedUnit(output_.unit)) return tr("Speed (%1)").arg(unit);
  const QString name = QString::fromStdString(output_.name.empty() ? "y" : output_.name);
  return unit.isEmpty() ? tr("Output %1").arg(name) : tr("Output %1 (%2)").arg(name, unit);
}

QString StepResponsePlot::inputAxisLabel() const {
  const QString unit = QString::fromStdString(input_.unit);
  return unit.isEmpty() ? tr("Control signal %1")
                              .arg(QString::fromStdString(input_.name.empty() ? "u" : input_.name))
                        : tr("Control signal (%1)").arg(unit);
}

void StepResponsePlot::setSignals(const SignalInfo& input, const SignalInfo& output) {
  input_ = input;
  output_ = output;
  top_->yAxis->setLabel(outputAxisLabel());
  bottom_->yAxis->setLabel(inputAxisLabel());
  replotBoth();
}

int StepResponsePlot::beginRun(const QString& name, double duration, double uMin, double uMax,
                               const QStringList& regions) {
  if (live_) finishRun();
  clearPreview();  // a preview never outlives the next run
  Run run;
  run.name = name;
  run.regions = regions;
  run.colour = kRunColours[std::size_t(nextColour_++) % std::size(kRunColours)];
  run.duration = duration;
  run.yMin = run.uMin = run.wMin = kInf;
  run.yMax = run.uMax = run.wMax = -kInf;
  run.y = top_->addGraph();
  run.y->setPen(QPen(run.colour, 1.0));
  run.y->setName(name);
  run.r = top_->addGraph();
  run.r->setPen(QPen(run.colour.darker(130), 1.0, Qt::DashLine));
  run.r->setName(tr("Setpoint, %1").arg(name));
  run.r->setLineStyle(QCPGraph::lsStepLeft);
  run.uUnsat = bottom_->addGraph();
  run.uUnsat->setPen(QPen(run.colour, 1.0, Qt::DotLine));
  run.uUnsat->setName(tr("Before the limit, %1").arg(name));
  run.uUnsat->setLineStyle(QCPGraph::lsStepLeft);
  run.uUnsat->setVisible(showUnlimited_);
  run.u = bottom_->addGraph();
  run.u->setPen(QPen(run.colour, 1.0));
  run.u->setName(tr("Applied u, %1").arg(name));
  run.u->setLineStyle(QCPGraph::lsStepLeft);  // held for a sample (zero-order hold)
  for (auto [graph, level] : {std::pair{&run.lower, uMin}, {&run.upper, uMax}}) {
    if (!std::isfinite(level)) continue;
    *graph = bottom_->addGraph();
    (*graph)->setPen(QPen(run.colour, 1.0, Qt::DashDotLine));
    (*graph)->setName(tr("Limit %1, %2").arg(level).arg(name));
    (*graph)->setProperty("level", level);
  }
  runs_.push_back(run);
  live_ = true;
  follow_ = true;
  showRegionsOfNewest();
  rebuildLegends();
  extendLimits(runs_.back());
  fitAxes();
  return int(runs_.size()) - 1;
}

// Sample by sample: the band of the region in force grows, or a new one begins.
void StepResponsePlot::addRegionSample(Run& run, int region, double from, double to) {
  if (run.regions.isEmpty() || region < 0) return;
  if (!run.marks.empty() && run.marks.back().band.region == region) {
    run.marks.back().band.to = to;
    return;
  }
  auto* rect = new QCPItemRect(top_);
  rect->setLayer(kBandLayer);
  rect->setPen(Qt::NoPen);
  rect->setBrush(regionColour(region));
  rect->setClipToAxisRect(true);
  rect->topLeft->setTypeY(QCPItemPosition::ptAxisRectRatio);
  rect->bottomRight->setTypeY(QCPItemPosition::ptAxisRectRatio);
  auto* label = new QCPItemText(top_);
  label->setLayer(kBandLayer);
  label->setClipToAxisRect(true);
  label->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
  label->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
  label->setPadding(QMargins(4, 2, 4, 2));
  label->setColor(QColor(60, 60, 60));
  QFont font = label->font();
  font.setPointSizeF(std::max(7.0, font.pointSizeF() - 1.0));
  label->setFont(font);
  label->setText(region < run.regions.size() ? run.regions[region] : QString::number(region));
  run.marks.push_back({rect, label, {from, to, region}});
}

int StepResponsePlot::regionRun() const {
  for (int i = int(runs_.size()) - 1; i >= 0; --i)
    if (!runs_[std::size_t(i)].regions.isEmpty()) return i;
  return -1;
}

void StepResponsePlot::showRegionsOfNewest() {
  const int shown = regionRun();
  for (int i = 0; i < int(runs_.size()); ++i)
    for (const RegionMark& m : runs_[std::size_t(i)].marks) {
      m.rect->setVisible(i == shown);
      m.label->setVisible(i == shown);
    }
}

// Each band from its start to its end, its name at its top left where the band is wide enough
// for it (a measurement that chatters at a boundary makes slivers).
void StepResponsePlot::placeRegionLabels() {
  const int shown = regionRun();
  if (shown < 0) return;
  QCPAxis* x = top_->xAxis;
  for (const RegionMark& m : runs_[std::size_t(shown)].marks) {
    m.rect->topLeft->setCoords(m.band.from, 0.0);
    m.rect->bottomRight->setCoords(m.band.to, 1.0);
    const double from = std::max(m.band.from, x->range().lower);
    m.label->position->setCoords(from, 0.0);
    const double width = x->coordToPixel(m.band.to) - x->coordToPixel(from);
    const double needed = QFontMetrics(m.label->font()).horizontalAdvance(m.label->text()) + 8.0;
    m.label->setVisible(width >= needed);
  }
}

// The limit lines span the run so far (at least its planned duration while it is live).
void StepResponsePlot::extendLimits(Run& run) {
  const double end = std::max(run.tEnd, run.duration);
  for (QCPGraph* g : {run.lower, run.upper}) {
    if (!g) continue;
    const double level = g->property("level").toDouble();
    g->setData(QVector<double>{0.0, end}, QVector<double>{level, level}, true);
  }
}

void StepResponsePlot::appendSamples(std::span<const Sample> samples) {
  if (!live_ || samples.empty()) return;
  Run& run = runs_.back();
  const auto n = qsizetype(samples.size());
  QVector<double> t(n), r(n), y(n), u(n), w(n);
  for (qsizetype i = 0; i < n; ++i) {
    const Sample& s = samples[std::size_t(i)];
    t[i] = s.t;
    r[i] = s.r;
    y[i] = s.y;
    u[i] = s.u;
    w[i] = s.uUnsat;
    run.yMin = std::min({run.yMin, s.y, s.r});
    run.yMax = std::max({run.yMax, s.y, s.r});
    run.uMin = std::min(run.uMin, s.u);
    run.uMax = std::max(run.uMax, s.u);
    run.wMin = std::min(run.wMin, s.uUnsat);
    run.wMax = std::max(run.wMax, s.uUnsat);
    // Saturation as stepMetrics counts it: the limit stage changed u at this sample.
    const bool saturated = std::abs(s.u - s.uUnsat) > 1e-12 * std::max(1.0, std::abs(s.uUnsat));
    if (run.ts <= 0.0 && run.u->dataCount() + i > 0) run.ts = s.t - run.tEnd;
    const double next = s.t + std::max(run.ts, 0.0);  // u is held until the next sample
    if (saturated && run.saturated && !run.bands.empty()) {
      run.bands.back().to = next;
    } else if (saturated) {
      auto* rect = new QCPItemRect(bottom_);
      rect->setLayer(kBandLayer);
      rect->setPen(Qt::NoPen);
      rect->setBrush(translucent(run.colour, 32));
      rect->setClipToAxisRect(true);
      rect->topLeft->setTypeY(QCPItemPosition::ptAxisRectRatio);
      rect->bottomRight->setTypeY(QCPItemPosition::ptAxisRectRatio);
      run.bands.push_back({rect, s.t, next});
    }
    run.saturated = saturated;
    addRegionSample(run, s.region, s.t, next);
    run.tEnd = s.t;
  }
  for (const Band& b : run.bands) {
    b.rect->topLeft->setCoords(b.from, 0.0);
    b.rect->bottomRight->setCoords(b.to, 1.0);
  }
  run.y->addData(t, y, true);
  run.r->addData(t, r, true);
  run.u->addData(t, u, true);
  run.uUnsat->addData(t, w, true);
  extendLimits(run);
  fitAxes();
}

void StepResponsePlot::finishRun(const QString& name) {
  if (!live_) return;
  live_ = false;
  Run& run = runs_.back();
  if (!name.isEmpty()) {
    run.name = name;
    run.y->setName(name);
    run.r->setName(tr("Setpoint, %1").arg(name));
  }
  run.duration = 0.0;  // the limit lines end with the data now
  extendLimits(run);
  rebuildLegends();
  fitAxes();
}

void StepResponsePlot::finishRunAsPreview(const QString& name) {
  if (!live_) return;
  finishRun(name);
  preview_ = true;
}

void StepResponsePlot::discardLiveRun() {
  if (!live_) return;
  live_ = false;
  removeLastRun();
}

void StepResponsePlot::removeLastRun() {
  Run& run = runs_.back();
  for (QCPGraph* g : {run.y, run.r})
    top_->removeGraph(g);
  for (QCPGraph* g : {run.u, run.uUnsat, run.lower, run.upper})
    if (g) bottom_->removeGraph(g);
  for (const Band& b : run.bands)
    bottom_->removeItem(b.rect);
  for (const RegionMark& m : run.marks) {
    top_->removeItem(m.rect);
    top_->removeItem(m.label);
  }
  runs_.pop_back();
  nextColour_ = std::max(0, nextColour_ - 1);
  showRegionsOfNewest();
  rebuildLegends();
  fitAxes();
}

void StepResponsePlot::setPreview(const QString& name, std::span<const Sample> samples, double uMin,
                                  double uMax) {
  if (live_) return;
  clearPreview();
  beginRun(name, 0.0, uMin, uMax);
  appendSamples(samples);
  finishRun(name);
  Run& run = runs_.back();
  run.y->setPen(QPen(run.colour, 2.0, Qt::DashLine));
  run.u->setPen(QPen(run.colour, 1.0, Qt::DashLine));
  preview_ = true;
  replotBoth();
}

void StepResponsePlot::clearPreview() {
  if (!preview_) return;
  preview_ = false;
  removeLastRun();
}

void StepResponsePlot::clearRuns() {
  top_->clearGraphs();
  bottom_->clearGraphs();
  top_->clearItems();
  bottom_->clearItems();
  runs_.clear();
  live_ = false;
  preview_ = false;
  follow_ = true;
  nextColour_ = 0;
  rebuildLegends();
  top_->xAxis->setRange(0.0, 10.0);
  top_->yAxis->setRange(0.0, 1.0);
  bottom_->yAxis->setRange(0.0, 1.0);
  replotBoth();
}

const StepResponsePlot::Run* StepResponsePlot::run(int index) const {
  return index >= 0 && index < int(runs_.size()) ? &runs_[std::size_t(index)] : nullptr;
}

QString StepResponsePlot::runName(int index) const {
  return run(index) ? run(index)->name : QString();
}
QColor StepResponsePlot::runColour(int index) const {
  return run(index) ? run(index)->colour : QColor();
}
int StepResponsePlot::pointCount(int index) const {
  return run(index) ? run(index)->y->dataCount() : 0;
}
QCPGraph* StepResponsePlot::outputGraph(int index) const {
  return run(index) ? run(index)->y : nullptr;
}
QCPGraph* StepResponsePlot::setpointGraph(int index) const {
  return run(index) ? run(index)->r : nullptr;
}
QCPGraph* StepResponsePlot::controlGraph(int index) const {
  return run(index) ? run(index)->u : nullptr;
}
QCPGraph* StepResponsePlot::unlimitedGraph(int index) const {
  return run(index) ? run(index)->uUnsat : nullptr;
}
QCPGraph* StepResponsePlot::lowerLimitGraph(int index) const {
  return run(index) ? run(index)->lower : nullptr;
}
QCPGraph* StepResponsePlot::upperLimitGraph(int index) const {
  return run(index) ? run(index)->upper : nullptr;
}
QStringList StepResponsePlot::regionNames(int index) const {
  return run(index) ? run(index)->regions : QStringList();
}
std::vector<StepResponsePlot::RegionBand> StepResponsePlot::regionBands(int index) const {
  std::vector<RegionBand> bands;
  if (const Run* r = run(index))
    for (const RegionMark& m : r->marks)
      bands.push_back(m.band);
  return bands;
}
bool StepResponsePlot::showsRegions(int index) const {
  return run(index) && index == regionRun() && !run(index)->marks.empty();
}
int StepResponsePlot::saturationBandCount(int index) const {
  return run(index) ? int(run(index)->bands.size()) : 0;
}
double StepResponsePlot::saturatedTime(int index) const {
  double total = 0.0;
  if (const Run* r = run(index))
    for (const Band& b : r->bands)
      total += b.to - b.from;
  return total;
}
int StepResponsePlot::graphCount() const {
  return top_->graphCount() + bottom_->graphCount();
}

QStringList StepResponsePlot::legendNames() const {
  QStringList names;
  for (QCustomPlot* plot : {top_, bottom_}) {
    for (int i = 0; i < plot->legend->itemCount(); ++i) {
      QCPAbstractLegendItem* item = plot->legend->item(i);
      if (auto* p = qobject_cast<QCPPlottableLegendItem*>(item))
        names << p->plottable()->name();
      else if (auto* k = dynamic_cast<KeyLegendItem*>(item))
        names << k->text();
    }
  }
  return names;
}

void StepResponsePlot::setShowUnlimited(bool show) {
  showUnlimited_ = show;
  for (const Run& r : runs_)
    r.uUnsat->setVisible(show);
  rebuildLegends();
  fitAxes();
}

// Upper legend: one entry per run, then the key to the dashed setpoint. Lower legend: the key to
// the line styles and the shading, the same for every run (the colours are the upper legend's).
void StepResponsePlot::rebuildLegends() {
  for (QCustomPlot* plot : {top_, bottom_})
    plot->legend->clearItems();
  for (const Run& r : runs_)
    r.y->addToLegend(top_->legend);
  const QColor grey(90, 90, 90);
  const auto key = [](QCustomPlot* plot, const QString& text, const QPen& pen,
                      const QBrush& brush = Qt::NoBrush) {
    plot->legend->addItem(new KeyLegendItem(plot->legend, text, pen, brush));
  };
  if (!runs_.empty()) {
    key(top_, tr("Setpoint r (dashed)"), QPen(grey, 1.0, Qt::DashLine));
    // The regions of the run whose bands are shown.
    if (const int shown = regionRun(); shown >= 0) {
      const QStringList& names = runs_[std::size_t(shown)].regions;
      for (int i = 0; i < names.size(); ++i)
        key(top_, tr("Region %1 (shaded)").arg(names[i]), Qt::NoPen, regionColour(i));
    }
    key(bottom_, tr("Applied u"), QPen(grey, 1.0));
    if (showUnlimited_)
      key(bottom_, tr("Controller output before the limit (dotted)"), QPen(grey, 1.0, Qt::DotLine));
    key(bottom_, tr("Limits (dash-dot)"), QPen(grey, 1.0, Qt::DashDotLine));
    key(bottom_, tr("Saturated (shaded)"), Qt::NoPen, translucent(grey, 70));
  }
  for (QCustomPlot* plot : {top_, bottom_}) {
    plot->legend->simplify();
    wrapLegend(plot);
  }
}

void StepResponsePlot::resetView() {
  follow_ = true;
  fitAxes();
}

// Time: from 0 to the end of the longest run (the live one's planned duration included). Values:
// every run's output and setpoint above; below, u and the limits, with room for the unlimited
// output of at most one more span on either side (a wound-up integrator would else flatten u).
void StepResponsePlot::fitAxes() {
  if (!follow_ || runs_.empty()) {
    replotBoth();
    return;
  }
  double tEnd = 0.0, yLo = kInf, yHi = -kInf, uLo = kInf, uHi = -kInf, wLo = kInf, wHi = -kInf;
  for (const Run& r : runs_) {
    tEnd = std::max({tEnd, r.tEnd, r.duration});
    yLo = std::min(yLo, r.yMin);
    yHi = std::max(yHi, r.yMax);
    uLo = std::min(uLo, r.uMin);
    uHi = std::max(uHi, r.uMax);
    for (QCPGraph* g : {r.lower, r.upper}) {
      if (!g) continue;
      uLo = std::min(uLo, g->property("level").toDouble());
      uHi = std::max(uHi, g->property("level").toDouble());
    }
    wLo = std::min(wLo, r.wMin);
    wHi = std::max(wHi, r.wMax);
  }
  top_->xAxis->setRange(0.0, tEnd > 0.0 ? tEnd : 10.0);
  if (showUnlimited_ && uLo <= uHi) {
    const double span = std::max(uHi - uLo, 1.0);
    if (wLo <= wHi) {
      uLo = std::min(uLo, std::max(wLo, uLo - span));
      uHi = std::max(uHi, std::min(wHi, uHi + span));
    }
  }
  top_->yAxis->setRange(padded(yLo, yHi, 0.06));
  bottom_->yAxis->setRange(padded(uLo, uHi, 0.06));
  replotBoth();
}

void StepResponsePlot::replotBoth() {
  placeRegionLabels();
  top_->replot(QCustomPlot::rpQueuedReplot);
  bottom_->replot(QCustomPlot::rpQueuedReplot);
}

FigurePainter StepResponsePlot::figurePainter() const {
  return [this](QCPPainter& painter, QSize size) {
    // The plots keep their share of the height; each legend wraps for the export's width.
    const int shown = std::max(1, top_->height() + bottom_->height());
    const int height = size.height();
    const int topHeight = std::clamp(height * top_->height() / shown, height / 5, height * 4 / 5);
    for (QCustomPlot* plot : {top_, bottom_})
      wrapLegend(plot, size.width());
    top_->toPainter(&painter, size.width(), topHeight);
    painter.save();
    painter.translate(0, topHeight);
    bottom_->toPainter(&painter, size.width(), height - topHeight);
    painter.restore();
    // The screen's layout again.
    for (QCustomPlot* plot : {top_, bottom_})
      wrapLegend(plot);
    top_->replot(QCustomPlot::rpQueuedReplot);
    bottom_->replot(QCustomPlot::rpQueuedReplot);
  };
}

QSize StepResponsePlot::exportSize() const {
  return {std::max(width(), 320), std::max(height(), 280)};
}

Status StepResponsePlot::exportTo(const QString& path, int width, int height, double dpi) const {
  const QSize natural = exportSize();
  return exportFigure(
      figurePainter(), path,
      QSize(width > 0 ? width : natural.width(), height > 0 ? height : natural.height()), dpi,
      tr("Step response"));
}

void StepResponsePlot::showContextMenu(QCustomPlot* plot, const QPoint& pos) {
  QMenu menu(this);
  menu.addAction(tr("Reset view"), this, &StepResponsePlot::resetView);
  QAction* unlimited = menu.addAction(tr("Show the controller output before the limit"));
  unlimited->setCheckable(true);
  unlimited->setChecked(showUnlimited_);
  connect(unlimited, &QAction::toggled, this, &StepResponsePlot::setShowUnlimited);
  menu.addSeparator();
  addFigureActions(menu, figurePainter(), exportSize(), QStringLiteral("step-response"), this);
  menu.exec(plot->mapToGlobal(pos));
}

}  // namespace airmotor
