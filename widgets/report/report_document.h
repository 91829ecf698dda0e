#pragma once
// A report as a PDF (A4, vector figures, page numbers) and as HTML (a folder with the page and
// its figure files): a title page, then headings, paragraphs, tables and figures in order. Used
// by `airmotor paper` and by the workbench's report export; it knows plots, not the app.

#include <QDate>
#include <QList>
#include <QPicture>
#include <QRectF>
#include <QSize>
#include <QString>
#include <QStringList>
#include <vector>

#include "common/result.h"

class QCustomPlot;

namespace airmotor {

/// What the title page shows.
struct ReportTitlePage {
  QString title;     ///< e.g. "Modelling and PI control of a pneumatic motor"
  QString project;   ///< project or study name
  QString subtitle;  ///< one line under the title (may be empty)
  QDate date;        ///< invalid = today
};

/// One table cell: text as given, or a number formatted by ReportDocument::formatNumber. A
/// column whose cells are all numbers is right-aligned in both outputs, header included.
struct ReportCell {
  ReportCell(const QString& t) : text(t) {}  // NOLINT: cells are written as literals in tables
  ReportCell(const char* t) : text(QString::fromUtf8(t)) {}  // NOLINT
  ReportCell(double value, int significant = 4);             // NOLINT
  QString text;
  bool numeric = false;
};

struct ReportTable {
  QString caption;     ///< drawn above the table ("Table 2: ...")
  QStringList header;  ///< one name per column (with units)
  std::vector<std::vector<ReportCell>> rows;
};

/// Where the PDF layout put one piece of the report (page from 1; rect in points of the A4 page,
/// origin top left). For tests and for anyone checking the pagination.
struct ReportPlacement {
  enum Kind { Title, Heading, Paragraph, TableCaption, TableHeader, TableRow, Figure, Caption };
  Kind kind = Paragraph;
  int block = 0;  ///< index of the block (heading, paragraph, table or figure) in adding order
  int row = -1;   ///< table row (TableRow), else -1
  int page = 1;
  QRectF rect;
};

class ReportDocument {
 public:
  explicit ReportDocument(ReportTitlePage title);

  /// A heading; level 1 (section) or 2 (subsection). Kept on a page with what follows it.
  void addHeading(const QString& text, int level = 1);
  /// A paragraph of plain text (no markup: '<' and '&' are shown as they are). May run on to the
  /// next page between lines.
  void addParagraph(const QString& text);
  /// A table; it splits across pages only between rows, repeating its header. Every row must have
  /// as many cells as the header (programmer error otherwise).
  void addTable(const ReportTable& table);
  /// A figure of `plots` stacked top to bottom (each its share of `size`, in layout pixels),
  /// rendered now as vector drawing commands: the plots may change or go away afterwards. `name`
  /// is the stem of its file in the HTML folder ("fig04"); the figures are numbered in adding
  /// order and "Figure N: caption" is drawn under it (the caption without a number). A figure
  /// never splits; one taller than a page is scaled down to fit. Returns N, from 1.
  int addFigure(const QList<QCustomPlot*>& plots, const QString& caption, const QString& name,
                QSize size = QSize(800, 450));
  /// Figures added so far.
  int figureCount() const { return figures_; }

  int blockCount() const { return int(blocks_.size()); }

  /// The PDF layout: one entry per placed piece, in reading order.
  QList<ReportPlacement> layout() const;
  /// Pages the PDF has (the title page included).
  int pageCount() const;

  /// Writes the PDF (A4 portrait, 20 mm margins, "page n of N" in the footer). Fails naming the
  /// file when it cannot be written.
  Status writePdf(const QString& path) const;
  /// Writes the HTML5 page to `path` and its figures as SVG files into the folder
  /// "<stem>_files" beside it (report.html -> report_files/fig04.svg), which the page
  /// references relatively. Fails naming the file that cannot be written.
  Status writeHtml(const QString& path) const;
  /// The page's text, figures referenced under `filesFolder` (relative to the page).
  QString html(const QString& filesFolder) const;

  /// v with `significant` digits: fixed point for 1e-3 <= |v| < 1e6 (whole numbers without
  /// decimals: "500", "41660"), else scientific ("4.166e+06"); "-" for NaN, "inf"/"-inf" for
  /// infinities.
  static QString formatNumber(double v, int significant = 4);

 private:
  struct Block {
    enum Kind { Heading, Paragraph, Table, Figure } kind = Paragraph;
    int level = 1;
    QString text;  // heading, paragraph, figure caption
    ReportTable table;
    QPicture picture;
    QSize size;
    QString name;
    int number = 0;  // figure number, from 1
    // What is drawn under a figure: "Figure N: caption".
    QString label() const;
  };
  class Layout;

  ReportTitlePage title_;
  std::vector<Block> blocks_;
  int figures_ = 0;
};

}  // namespace airmotor
