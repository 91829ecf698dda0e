#pragma once
// Internal to the report writer (report_*.cpp), not for use elsewhere: the A4 page in points,
// the fonts and the wrapping of text the layout and the PDF share, and ReportDocument::Layout,
// which places the blocks on pages (report_layout.cpp) for layout() and writePdf().

#include <QFont>
#include <QRectF>
#include <QSizeF>
#include <QString>
#include <QStringList>
#include <cstddef>
#include <utility>
#include <vector>

#include "report/report_document.h"

class QPaintDevice;
class QPainter;
class QPicture;

namespace airmotor {
namespace report_detail {

// The page in points (the PDF writer runs at 72 dpi: one layout unit is one point).
inline constexpr double kMargin = 56.7;  // 20 mm
inline constexpr double kFooter = 24.0;  // footer band inside the bottom margin area
inline constexpr double kCellPad = 4.0;
inline constexpr double kGap = 8.0;  // between blocks

QFont font(double points, bool bold = false, bool italic = false);
QFont bodyFont();
QFont headingFont(int level);
QFont captionFont();
QFont tableFont();
QFont tableHeaderFont();

QSizeF a4Points();

// Lines of `text` wrapped to `width` with `f` on `device`: (start, length) pairs and the height
// of one line.
struct WrappedText {
  std::vector<std::pair<int, int>> lines;
  double lineHeight = 0.0;
  double ascent = 0.0;
};

WrappedText wrap(const QString& text, const QFont& f, double width, QPaintDevice* device);
double wrappedHeight(const QString& text, const QFont& f, double width, QPaintDevice* device);

// A column of numbers (every cell numeric) is right-aligned, its header too (report_document.cpp).
bool numericColumn(const ReportTable& t, std::size_t column);

// QPicture replays its commands scaled by the target's resolution over its own; undone here,
// so that a picture recorded at w x h layout pixels covers w x h units of the painter
// (report_document.cpp).
void drawPicture(QPainter& p, const QPicture& picture);

}  // namespace report_detail

// The PDF layout: places every block on A4 pages, in points. The same code measures (layout())
// and draws (writePdf()), so what the tests see is what the PDF shows.
class ReportDocument::Layout {
 public:
  struct Piece {
    ReportPlacement place;
    int firstLine = 0;  // paragraph: lines [firstLine, firstLine + lineCount)
    int lineCount = 0;
  };

  Layout(const ReportDocument& doc, QPaintDevice* device);

  const std::vector<Piece>& pieces() const { return pieces_; }
  int pages() const { return page_; }
  QRectF content() const { return content_; }

  // Column widths of a table: natural widths (the longest cell on one line) when they fit the
  // page; else every column gets its longest word and the rest of the width goes to the columns
  // in proportion to how much more they would need on one line.
  std::vector<double> columnWidths(const ReportTable& t) const;

  double rowHeight(const std::vector<QString>& cells, const std::vector<double>& widths,
                   const QFont& f) const;

  static std::vector<QString> texts(const std::vector<ReportCell>& row);
  static std::vector<QString> texts(const QStringList& header);

  // The figure's box (its size scaled to the content width, and down to fit a page with its
  // caption) and the caption's height.
  QSizeF figureSize(const Block& b, double& captionHeight) const;

 private:
  double remaining() const { return content_.bottom() - y_; }
  void newPage();
  void add(ReportPlacement::Kind kind, int block, int row, const QRectF& rect, int first = 0,
           int count = 0);
  bool atTop() const { return y_ <= content_.top() + 1e-9; }

  // Height of what a heading must keep on its page: the start of the next block.
  double nextStart(int i) const;

  void place(int i);

  const ReportDocument& doc_;
  QPaintDevice* device_;
  QRectF content_;
  std::vector<Piece> pieces_;
  int page_ = 1;
  double y_ = 0.0;
};

}  // namespace airmotor
