// The membership-function editor: drawing each input's MFs with their handles, hit testing
// and dragging a handle (what used to be inside the ANFIS dock, issue 20).
#include "anfis/membership_editor.h"

#include <qcustomplot.h>
#include <QMenu>
#include <QMouseEvent>
#include <QScrollArea>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "plot/plot_export.h"

namespace airmotor {

namespace {

constexpr double kGaussHalfWidth = 1.1774100225154747;  // sqrt(2 ln 2): a Gaussian is 0.5 there
constexpr double kBellSlopeAt = 1.5;                    // the bell's slope handle sits at c + 1.5 a
constexpr double kGrabPixels = 12.0;                    // pixels within which a handle is grabbed

const QColor kMembershipColours[] = {QColor(0, 114, 178),  QColor(213, 94, 0),
                                     QColor(0, 158, 115),  QColor(204, 121, 167),
                                     QColor(86, 180, 233), QColor(230, 159, 0)};

// The handles of a membership function: (x, y) in data coordinates.
std::vector<QPointF> membershipHandles(const Membership& m) {
  switch (m.kind) {
    case MembershipKind::GBell: {
      const double a = m.p[0], c = m.p[2];
      return {{c, 1.0}, {c + a, 0.5}, {c + kBellSlopeAt * a, m.value(c + kBellSlopeAt * a)}};
    }
    case MembershipKind::Gauss:
      return {{m.p[1], 1.0}, {m.p[1] + kGaussHalfWidth * m.p[0], 0.5}};
    case MembershipKind::Triangle:
      return {{m.p[0], 0.0}, {m.p[1], 1.0}, {m.p[2], 0.0}};
    case MembershipKind::Trapezoid:
      return {{m.p[0], 0.0}, {m.p[1], 1.0}, {m.p[2], 1.0}, {m.p[3], 0.0}};
  }
  return {};
}

}  // namespace

MembershipEditor::MembershipEditor(QWidget* parent)
    : QWidget(parent), plotLayout_(new QVBoxLayout) {
  auto* plotsHost = new QWidget;
  plotsHost->setLayout(plotLayout_);
  auto* scroll = new QScrollArea;
  scroll->setWidgetResizable(true);
  scroll->setWidget(plotsHost);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(scroll);
}

void MembershipEditor::setInputCount(int count) {
  for (QCustomPlot* p : plots_)
    p->deleteLater();
  plots_.clear();
  inputs_.assign(std::size_t(std::max(count, 0)), MembershipInput{});
  drag_ = {};
  for (int j = 0; j < count; ++j) {
    auto* p = new QCustomPlot;
    p->setMinimumHeight(170);
    p->yAxis->setRange(-0.05, 1.1);
    p->yAxis->setLabel(tr("Membership (–)"));
    p->legend->setVisible(true);
    p->legend->setFont(QFont(QStringLiteral("sans"), 7));
    p->setContextMenuPolicy(Qt::CustomContextMenu);
    connect(p, &QWidget::customContextMenuRequested, this, [this, p](const QPoint& pos) {
      QMenu menu(this);
      addExportActions(menu, p, this);
      menu.exec(p->mapToGlobal(pos));
    });
    connect(p, &QCustomPlot::mousePress, this, [this, j](QMouseEvent* e) { press(j, e); });
    connect(p, &QCustomPlot::mouseMove, this, [this, j](QMouseEvent* e) { move(j, e); });
    connect(p, &QCustomPlot::mouseRelease, this, [this, j](QMouseEvent* e) { release(j, e); });
    plotLayout_->addWidget(p);
    plots_.push_back(p);
  }
}

void MembershipEditor::setInput(int input, MembershipInput in) {
  Q_ASSERT(input >= 0 && input < plotCount() && !in.memberships.empty());
  inputs_[std::size_t(input)] = std::move(in);
  draw(input);
}

QCustomPlot* MembershipEditor::plot(int input) const {
  return plots_[std::size_t(input)];
}

const std::vector<Membership>& MembershipEditor::memberships(int input) const {
  return inputs_[std::size_t(input)].memberships;
}

void MembershipEditor::draw(int input) {
  QCustomPlot* p = plots_[std::size_t(input)];
  p->clearGraphs();
  p->clearItems();
  const MembershipInput& in = inputs_[std::size_t(input)];
  const std::vector<Membership>& mfs = in.memberships;
  // The range: the input's own (the training data's), else the MFs' extent.
  double lo = in.low, hi = in.high;
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    lo = mfs.front().p[0] - 1.0;
    hi = mfs.back().p[2] + 1.0;
  }
  const double margin = 0.05 * (hi - lo);
  p->xAxis->setLabel(in.label);
  for (std::size_t k = 0; k < mfs.size(); ++k) {
    QVector<double> xs, ys;
    for (int i = 0; i <= 300; ++i) {
      const double x = lo - margin + (hi - lo + 2 * margin) * i / 300.0;
      xs << x;
      ys << mfs[k].value(x);
    }
    QCPGraph* g = p->addGraph();
    g->setName(
        QStringLiteral("MF%1 %2").arg(k + 1).arg(QLatin1String(membershipKindName(mfs[k].kind))));
    g->setData(xs, ys, true);
    const QColor colour = kMembershipColours[k % std::size(kMembershipColours)];
    g->setPen(QPen(colour, 1.8));
    for (const QPointF& h : membershipHandles(mfs[k])) {
      // A handle: a circle of fixed pixel size at data coordinates.
      auto* dot = new QCPItemTracer(p);
      dot->setStyle(QCPItemTracer::tsCircle);
      dot->setSize(10);
      dot->setPen(QPen(colour.darker(130), 1.4));
      dot->setBrush(QColor(255, 255, 255, 230));
      dot->position->setCoords(h.x(), h.y());
    }
  }
  p->xAxis->setRange(lo - margin, hi + margin);
  p->replot();
}

QPointF MembershipEditor::handlePosition(int input, int mf, int handle) const {
  const QCustomPlot* p = plots_[std::size_t(input)];
  const QPointF h = membershipHandles(
      inputs_[std::size_t(input)].memberships[std::size_t(mf)])[std::size_t(handle)];
  return {p->xAxis->coordToPixel(h.x()), p->yAxis->coordToPixel(h.y())};
}

void MembershipEditor::press(int input, QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return;
  const std::vector<Membership>& mfs = memberships(input);
  double best = kGrabPixels;
  drag_ = {};
  for (std::size_t k = 0; k < mfs.size(); ++k) {
    const std::vector<QPointF> hs = membershipHandles(mfs[k]);
    for (std::size_t h = 0; h < hs.size(); ++h) {
      const QPointF at = handlePosition(input, int(k), int(h));
      const double d = std::hypot(at.x() - event->position().x(), at.y() - event->position().y());
      if (d < best) {
        best = d;
        drag_ = {input, int(k), int(h)};
      }
    }
  }
  // While a handle is held the plot must not pan.
  plots_[std::size_t(input)]->setInteractions(drag_.input >= 0 ? QCP::Interactions()
                                                               : QCP::iRangeDrag);
  if (drag_.input >= 0) emit dragStarted(drag_.input, drag_.mf);
}

void MembershipEditor::move(int input, QMouseEvent* event) {
  if (drag_.input != input) return;
  const QCustomPlot* p = plots_[std::size_t(input)];
  const double x = p->xAxis->pixelToCoord(event->position().x());
  const double y = p->yAxis->pixelToCoord(event->position().y());
  Membership& m = inputs_[std::size_t(input)].memberships[std::size_t(drag_.mf)];
  switch (m.kind) {
    case MembershipKind::GBell:
      if (drag_.handle == 0) m.p[2] = x;
      if (drag_.handle == 1) m.p[0] = std::abs(x - m.p[2]);
      if (drag_.handle == 2) {
        // The value at c + 1.5 a follows the pointer: 1 / (1 + 1.5^(2b)) = y.
        const double v = std::clamp(y, 0.01, 0.99);
        m.p[1] = std::log(1.0 / v - 1.0) / (2.0 * std::log(kBellSlopeAt));
      }
      break;
    case MembershipKind::Gauss:
      if (drag_.handle == 0) m.p[1] = x;
      if (drag_.handle == 1) m.p[0] = std::abs(x - m.p[1]) / kGaussHalfWidth;
      break;
    case MembershipKind::Triangle:
    case MembershipKind::Trapezoid:
      m.p[std::size_t(drag_.handle)] = x;
      break;
  }
  m.constrain(1e-9 * std::max(1.0, std::abs(m.p[2])));
  draw(input);
  // A copy: a receiver may replace this input (setInput) while it looks at the MF.
  const Membership edited = m;
  emit membershipEdited(input, drag_.mf, edited);
}

void MembershipEditor::release(int input, QMouseEvent*) {
  if (drag_.input != input) return;
  plots_[std::size_t(input)]->setInteractions(QCP::iRangeDrag);
  const Drag ended = drag_;
  drag_ = {};
  emit dragFinished(ended.input, ended.mf);
}

}  // namespace airmotor
