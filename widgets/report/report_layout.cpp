// The PDF layout of a report (report_layout.h): fonts and wrapping in points, the placing of
// every block on A4 pages, and ReportDocument::layout() and pageCount().
#include <QBuffer>
#include <QFontMetricsF>
#include <QPageSize>
#include <QPdfWriter>
#include <QTextLayout>
#include <algorithm>
#include <cmath>

#include "report/report_layout.h"

namespace airmotor {

namespace report_detail {
namespace {

const QString kFamily = QStringLiteral("DejaVu Sans");

}  // namespace

QFont font(double points, bool bold, bool italic) {
  QFont f(kFamily);
  f.setPointSizeF(points);
  f.setBold(bold);
  f.setItalic(italic);
  f.setHintingPreference(QFont::PreferNoHinting);  // design metrics: the same layout everywhere
  return f;
}
QFont bodyFont() {
  return font(10);
}
QFont headingFont(int level) {
  return font(level <= 1 ? 15 : 12, true);
}
QFont captionFont() {
  return font(9, false, true);
}
QFont tableFont() {
  return font(9);
}
QFont tableHeaderFont() {
  return font(9, true);
}

QSizeF a4Points() {
  return QPageSize(QPageSize::A4).size(QPageSize::Point);
}

WrappedText wrap(const QString& text, const QFont& f, double width, QPaintDevice* device) {
  WrappedText w;
  QTextLayout layout(text, f, device);
  QTextOption option;
  option.setWrapMode(QTextOption::WrapAtWordBoundaryOrAnywhere);
  layout.setTextOption(option);
  layout.beginLayout();
  for (QTextLine line = layout.createLine(); line.isValid(); line = layout.createLine()) {
    line.setLineWidth(width);
    w.lines.emplace_back(line.textStart(), line.textLength());
  }
  layout.endLayout();
  const QFontMetricsF fm(f, device);
  w.lineHeight = fm.lineSpacing();
  w.ascent = fm.ascent();
  return w;
}

double wrappedHeight(const QString& text, const QFont& f, double width, QPaintDevice* device) {
  const WrappedText w = wrap(text, f, width, device);
  return double(std::max<std::size_t>(1, w.lines.size())) * w.lineHeight;
}

}  // namespace report_detail

namespace {

using report_detail::a4Points;
using report_detail::bodyFont;
using report_detail::captionFont;
using report_detail::headingFont;
using report_detail::kCellPad;
using report_detail::kFooter;
using report_detail::kGap;
using report_detail::kMargin;
using report_detail::tableFont;
using report_detail::tableHeaderFont;
using report_detail::wrap;
using report_detail::wrappedHeight;
using report_detail::WrappedText;

// A PDF device for measuring: A4 at 72 dpi, writing to a buffer nobody reads.
struct MeasuringDevice {
  QBuffer buffer;
  QPdfWriter writer{&buffer};
  MeasuringDevice() {
    writer.setPageSize(QPageSize(QPageSize::A4));
    writer.setPageMargins(QMarginsF(0, 0, 0, 0));
    writer.setResolution(72);
  }
};

}  // namespace

ReportDocument::Layout::Layout(const ReportDocument& doc, QPaintDevice* device)
    : doc_(doc), device_(device) {
  const QSizeF page = a4Points();
  content_ =
      QRectF(kMargin, kMargin, page.width() - 2 * kMargin, page.height() - 2 * kMargin - kFooter);
  pieces_.push_back({{ReportPlacement::Title, -1, -1, 1, QRectF(QPointF(0, 0), page)}});
  page_ = 2;
  y_ = content_.top();
  for (int i = 0; i < int(doc_.blocks_.size()); ++i)
    place(i);
}

std::vector<double> ReportDocument::Layout::columnWidths(const ReportTable& t) const {
  const std::size_t columns = std::size_t(t.header.size());
  // natural: the longest cell on one line; minimal: the longest word, or the whole cell for a
  // number, which never breaks (issue 23: "3.<newline>916"); fixed: the widest number.
  std::vector<double> natural(columns, 0.0), minimal(columns, 0.0), fixed(columns, 0.0);
  const QFontMetricsF header(tableHeaderFont(), device_), body(tableFont(), device_);
  const auto measure = [&](std::size_t c, const QString& text, bool number,
                           const QFontMetricsF& fm) {
    const double whole = fm.horizontalAdvance(text);
    natural[c] = std::max(natural[c], whole);
    if (number) {
      fixed[c] = std::max(fixed[c], whole);
      minimal[c] = std::max(minimal[c], whole);
      return;
    }
    for (const QString& word : text.split(QLatin1Char(' '), Qt::SkipEmptyParts))
      minimal[c] = std::max(minimal[c], fm.horizontalAdvance(word));
  };
  for (std::size_t c = 0; c < columns; ++c) {
    measure(c, t.header[int(c)], false, header);
    for (const auto& row : t.rows)
      measure(c, row[c].text, row[c].numeric, body);
  }
  const double slack = 2 * kCellPad + 3.0;  // padding, and room for rounding in the layout
  double naturalTotal = 0.0, minimalTotal = 0.0, fixedTotal = 0.0;
  for (std::size_t c = 0; c < columns; ++c) {
    natural[c] += slack;
    minimal[c] = std::min(minimal[c] + slack, natural[c]);
    if (fixed[c] > 0.0) fixed[c] += slack;
    naturalTotal += natural[c];
    minimalTotal += minimal[c];
    fixedTotal += fixed[c];
  }
  if (naturalTotal <= content_.width()) return natural;
  std::vector<double> widths = minimal;
  const double extra = content_.width() - minimalTotal;
  if (extra <= 0.0) {
    // Not even the words fit: the numbers keep their width, the rest shrinks alike (its text
    // breaks inside words).
    const double room = std::max(0.0, content_.width() - fixedTotal);
    const double shrinkable = minimalTotal - fixedTotal;
    for (std::size_t c = 0; c < columns; ++c)
      if (fixed[c] <= 0.0 && shrinkable > 0.0) widths[c] *= room / shrinkable;
    return widths;
  }
  for (std::size_t c = 0; c < columns; ++c)
    widths[c] += extra * (natural[c] - minimal[c]) / (naturalTotal - minimalTotal);
  return widths;
}

double ReportDocument::Layout::rowHeight(const std::vector<QString>& cells,
                                         const std::vector<double>& widths, const QFont& f) const {
  double h = 0.0;
  for (std::size_t c = 0; c < cells.size(); ++c)
    h = std::max(h, wrappedHeight(cells[c], f, widths[c] - 2 * kCellPad, device_));
  return h + 2 * kCellPad;
}

std::vector<QString> ReportDocument::Layout::texts(const std::vector<ReportCell>& row) {
  std::vector<QString> t;
  for (const ReportCell& c : row)
    t.push_back(c.text);
  return t;
}

std::vector<QString> ReportDocument::Layout::texts(const QStringList& header) {
  return {header.begin(), header.end()};
}

QSizeF ReportDocument::Layout::figureSize(const Block& b, double& captionHeight) const {
  captionHeight = wrappedHeight(b.label(), captionFont(), content_.width(), device_) + 4.0;
  const double aspect = double(b.size.height()) / std::max(1, b.size.width());
  double w = content_.width();
  double h = w * aspect;
  const double room = content_.height() - captionHeight;
  if (h > room) {
    h = room;
    w = h / aspect;
  }
  return {w, h};
}

void ReportDocument::Layout::newPage() {
  ++page_;
  y_ = content_.top();
}

void ReportDocument::Layout::add(ReportPlacement::Kind kind, int block, int row, const QRectF& rect,
                                 int first, int count) {
  pieces_.push_back({{kind, block, row, page_, rect}, first, count});
}

double ReportDocument::Layout::nextStart(int i) const {
  if (i + 1 >= int(doc_.blocks_.size())) return 0.0;
  const Block& next = doc_.blocks_[std::size_t(i + 1)];
  switch (next.kind) {
    case Block::Figure: {
      double caption = 0.0;
      const QSizeF s = figureSize(next, caption);
      return s.height() + caption;
    }
    case Block::Table: {
      const std::vector<double> w = columnWidths(next.table);
      double h = rowHeight(texts(next.table.header), w, tableHeaderFont());
      if (!next.table.rows.empty()) h += rowHeight(texts(next.table.rows[0]), w, tableFont());
      return h + wrappedHeight(next.table.caption, captionFont(), content_.width(), device_);
    }
    default:
      return 3 * QFontMetricsF(bodyFont(), device_).lineSpacing();
  }
}

void ReportDocument::Layout::place(int i) {
  const Block& b = doc_.blocks_[std::size_t(i)];
  if (!atTop()) y_ += kGap;
  switch (b.kind) {
    case Block::Heading: {
      const double h = wrappedHeight(b.text, headingFont(b.level), content_.width(), device_);
      const double space = b.level <= 1 ? 6.0 : 2.0;  // above, unless at the top of a page
      if (!atTop() && remaining() < space + h + 4.0 + nextStart(i)) newPage();
      if (!atTop()) y_ += space;
      add(ReportPlacement::Heading, i, -1, QRectF(content_.left(), y_, content_.width(), h));
      y_ += h + 4.0;
      break;
    }
    case Block::Paragraph: {
      const WrappedText w = wrap(b.text, bodyFont(), content_.width(), device_);
      const int lines = int(w.lines.size());
      int first = 0;
      while (first < lines) {
        int fit = int(std::floor((remaining() + 1e-6) / w.lineHeight));
        if (fit <= 0 && !atTop()) {
          newPage();
          continue;
        }
        fit = std::clamp(fit, 1, lines - first);
        add(ReportPlacement::Paragraph, i, -1,
            QRectF(content_.left(), y_, content_.width(), fit * w.lineHeight), first, fit);
        y_ += fit * w.lineHeight;
        first += fit;
      }
      break;
    }
    case Block::Table: {
      const ReportTable& t = b.table;
      const std::vector<double> widths = columnWidths(t);
      double tableWidth = 0.0;
      for (double w : widths)
        tableWidth += w;
      const double caption =
          t.caption.isEmpty()
              ? 0.0
              : wrappedHeight(t.caption, captionFont(), content_.width(), device_) + 2.0;
      const double header = rowHeight(texts(t.header), widths, tableHeaderFont());
      const double first = t.rows.empty() ? 0.0 : rowHeight(texts(t.rows[0]), widths, tableFont());
      if (!atTop() && remaining() < caption + header + first) newPage();
      if (caption > 0)
        add(ReportPlacement::TableCaption, i, -1,
            QRectF(content_.left(), y_, content_.width(), caption));
      y_ += caption;
      add(ReportPlacement::TableHeader, i, -1, QRectF(content_.left(), y_, tableWidth, header));
      y_ += header;
      for (int r = 0; r < int(t.rows.size()); ++r) {
        const double h = rowHeight(texts(t.rows[std::size_t(r)]), widths, tableFont());
        if (remaining() < h && y_ > content_.top() + header + 1e-9) {  // a row taller than a page
          newPage();                                                   // stays where it is
          add(ReportPlacement::TableHeader, i, -1, QRectF(content_.left(), y_, tableWidth, header));
          y_ += header;
        }
        add(ReportPlacement::TableRow, i, r, QRectF(content_.left(), y_, tableWidth, h));
        y_ += h;
      }
      break;
    }
    case Block::Figure: {
      double caption = 0.0;
      const QSizeF s = figureSize(b, caption);
      if (!atTop() && remaining() < s.height() + caption) newPage();
      const double x = content_.left() + (content_.width() - s.width()) / 2;
      add(ReportPlacement::Figure, i, -1, QRectF(QPointF(x, y_), s));
      y_ += s.height() + 4.0;
      add(ReportPlacement::Caption, i, -1,
          QRectF(content_.left(), y_, content_.width(), caption - 4.0));
      y_ += caption - 4.0;
      break;
    }
  }
}

QList<ReportPlacement> ReportDocument::layout() const {
  MeasuringDevice device;
  const Layout l(*this, &device.writer);
  QList<ReportPlacement> out;
  for (const Layout::Piece& p : l.pieces())
    out.push_back(p.place);
  return out;
}

int ReportDocument::pageCount() const {
  MeasuringDevice device;
  return Layout(*this, &device.writer).pages();
}

}  // namespace airmotor
