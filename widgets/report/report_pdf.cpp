// A report as a PDF (report_document.h): the pieces ReportDocument::Layout placed, drawn page
// by page with the footer.
#include <QColor>
#include <QFontMetricsF>
#include <QLocale>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>
#include <algorithm>

#include "report/report_layout.h"

namespace airmotor {
namespace {

using report_detail::a4Points;
using report_detail::bodyFont;
using report_detail::captionFont;
using report_detail::drawPicture;
using report_detail::font;
using report_detail::headingFont;
using report_detail::kCellPad;
using report_detail::kFooter;
using report_detail::kMargin;
using report_detail::numericColumn;
using report_detail::tableFont;
using report_detail::tableHeaderFont;
using report_detail::wrap;
using report_detail::wrappedHeight;
using report_detail::WrappedText;

void drawWrapped(QPainter& p, const QString& text, const QFont& f, const QRectF& rect,
                 Qt::Alignment align, int first = 0, int count = -1) {
  const WrappedText w = wrap(text, f, rect.width(), p.device());
  p.setFont(f);
  const int end = count < 0 ? int(w.lines.size()) : std::min(int(w.lines.size()), first + count);
  double y = rect.top() + w.ascent;
  const QFontMetricsF fm(f, p.device());
  for (int l = first; l < end; ++l) {
    const QString line =
        text.mid(w.lines[std::size_t(l)].first, w.lines[std::size_t(l)].second).trimmed();
    double x = rect.left();
    if (align & Qt::AlignRight) x = rect.right() - fm.horizontalAdvance(line);
    if (align & Qt::AlignHCenter) x = rect.center().x() - fm.horizontalAdvance(line) / 2;
    p.drawText(QPointF(x, y), line);
    y += w.lineHeight;
  }
}

}  // namespace

Status ReportDocument::writePdf(const QString& path) const {
  const auto fail = [&path] {
    return Error{QStringLiteral("%1: cannot be written").arg(path).toStdString()};
  };
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) return fail();
  {
    QPdfWriter writer(&file);
    writer.setPageSize(QPageSize(QPageSize::A4));
    writer.setPageMargins(QMarginsF(0, 0, 0, 0));
    writer.setResolution(72);
    writer.setCreator(QStringLiteral("Air Motor Workbench"));
    writer.setTitle(title_.title);
    const Layout layout(*this, &writer);
    QPainter p;
    if (!p.begin(&writer)) return fail();
    p.setRenderHint(QPainter::Antialiasing);
    int page = 1;
    const QRectF content = layout.content();
    const QSizeF a4 = a4Points();
    const auto footer = [&](int n) {
      if (n == 1) return;  // the title page has none
      p.setPen(QPen(QColor(150, 150, 150), 0.5));
      const double y = content.bottom() + kFooter;
      p.drawLine(QPointF(content.left(), y - 10), QPointF(content.right(), y - 10));
      p.setPen(QColor(90, 90, 90));
      const QFont f = font(8);
      drawWrapped(p, title_.title, f, QRectF(content.left(), y - 7, content.width() * 0.7, 12),
                  Qt::AlignLeft);
      drawWrapped(p, QStringLiteral("Page %1 of %2").arg(n).arg(layout.pages()), f,
                  QRectF(content.left(), y - 7, content.width(), 12), Qt::AlignRight);
    };
    for (const Layout::Piece& piece : layout.pieces()) {
      while (piece.place.page > page) {
        footer(page);
        writer.newPage();
        ++page;
      }
      const QRectF& r = piece.place.rect;
      p.setPen(Qt::black);
      switch (piece.place.kind) {
        case ReportPlacement::Title: {
          const QRectF box(kMargin, a4.height() * 0.28, a4.width() - 2 * kMargin, 400);
          double y = box.top();
          const auto line = [&](const QString& text, const QFont& f, const QColor& colour) {
            if (text.isEmpty()) return;
            p.setPen(colour);
            const double h = wrappedHeight(text, f, box.width(), &writer);
            drawWrapped(p, text, f, QRectF(box.left(), y, box.width(), h), Qt::AlignHCenter);
            y += h + 12;
          };
          line(title_.title, font(22, true), Qt::black);
          line(title_.subtitle, font(13), QColor(60, 60, 60));
          y += 24;
          line(title_.project, font(12, true), QColor(30, 30, 30));
          line(QLocale::c().toString(title_.date, QStringLiteral("d MMMM yyyy")), font(11),
               QColor(60, 60, 60));
          y = a4.height() - kMargin - 30;
          line(QStringLiteral("Air Motor Workbench"), font(9), QColor(120, 120, 120));
          break;
        }
        case ReportPlacement::Heading: {
          const Block& b = blocks_[std::size_t(piece.place.block)];
          drawWrapped(p, b.text, headingFont(b.level), r, Qt::AlignLeft);
          break;
        }
        case ReportPlacement::Paragraph: {
          const Block& b = blocks_[std::size_t(piece.place.block)];
          drawWrapped(p, b.text, bodyFont(), r, Qt::AlignLeft, piece.firstLine, piece.lineCount);
          break;
        }
        case ReportPlacement::TableCaption: {
          const Block& b = blocks_[std::size_t(piece.place.block)];
          drawWrapped(p, b.table.caption, captionFont(), r, Qt::AlignLeft);
          break;
        }
        case ReportPlacement::TableHeader:
        case ReportPlacement::TableRow: {
          const ReportTable& t = blocks_[std::size_t(piece.place.block)].table;
          const bool header = piece.place.kind == ReportPlacement::TableHeader;
          const std::vector<double> widths = layout.columnWidths(t);
          if (header)
            p.fillRect(r, QColor(230, 236, 242));
          else if (piece.place.row % 2 == 1)
            p.fillRect(r, QColor(246, 246, 246));
          double x = r.left();
          for (std::size_t c = 0; c < widths.size(); ++c) {
            const QRectF cell(x + kCellPad, r.top() + kCellPad, widths[c] - 2 * kCellPad,
                              r.height() - 2 * kCellPad);
            if (header) {
              drawWrapped(p, t.header[int(c)], tableHeaderFont(), cell,
                          numericColumn(t, c) ? Qt::AlignRight : Qt::AlignLeft);
            } else {
              const ReportCell& v = t.rows[std::size_t(piece.place.row)][c];
              drawWrapped(p, v.text, tableFont(), cell, v.numeric ? Qt::AlignRight : Qt::AlignLeft);
            }
            x += widths[c];
          }
          p.setPen(QPen(QColor(120, 120, 120), header ? 0.8 : 0.3));
          p.drawLine(r.bottomLeft(), r.bottomRight());
          if (header) p.drawLine(r.topLeft(), r.topRight());
          break;
        }
        case ReportPlacement::Figure: {
          const Block& b = blocks_[std::size_t(piece.place.block)];
          p.save();
          p.translate(r.topLeft());
          p.scale(r.width() / b.size.width(), r.height() / b.size.height());
          drawPicture(p, b.picture);
          p.restore();
          break;
        }
        case ReportPlacement::Caption: {
          const Block& b = blocks_[std::size_t(piece.place.block)];
          p.setPen(QColor(40, 40, 40));
          drawWrapped(p, b.label(), captionFont(), r, Qt::AlignLeft);
          break;
        }
      }
    }
    footer(page);
    if (!p.end()) return fail();
  }
  if (!file.commit()) return fail();
  return {};
}

}  // namespace airmotor
