// ReportDocument (issue 9's report writer): the PDF's pagination (a tall table splits between
// rows and repeats its header, a figure never splits, page numbers), the figures as vector
// drawing, the HTML's escaping and figure files, and the number format.
#include <qcustomplot.h>
#include <QFile>
#include <QImage>
#include <QPainter>
#include <QProcess>
#include <QRegularExpression>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "report/report_document.h"
#include "test_skip.h"

using namespace airmotor;

namespace {

// A small plot with axes, labels and a legend.
void fillPlot(QCustomPlot& plot) {
  plot.addGraph();
  plot.graph(0)->setName(QStringLiteral("sine"));
  for (int i = 0; i <= 200; ++i)
    plot.graph(0)->addData(i * 0.05, std::sin(i * 0.05));
  plot.xAxis->setLabel(QStringLiteral("Time (s)"));
  plot.yAxis->setLabel(QStringLiteral("Speed (rev/min)"));
  plot.legend->setVisible(true);
  plot.rescaleAxes();
  plot.resize(800, 450);
  plot.replot();
}

ReportTable tallTable(int rows) {
  ReportTable t;
  t.caption = QStringLiteral("Table 1: many rows");
  t.header = {QStringLiteral("Row"), QStringLiteral("Value (rev/min)")};
  for (int r = 0; r < rows; ++r)
    t.rows.push_back({QStringLiteral("row %1").arg(r), ReportCell(r * 1.2345)});
  return t;
}

bool hasTool(const QString& name) {
  QProcess p;
  p.start(name, {QStringLiteral("-v")});
  return p.waitForFinished(10000) || p.error() != QProcess::FailedToStart;
}

QString run(const QString& program, const QStringList& args) {
  QProcess p;
  p.start(program, args);
  p.waitForFinished(60000);
  return QString::fromUtf8(p.readAllStandardOutput());
}

const double kA4Height = 841.89, kMargin = 56.7;

}  // namespace

class TestReportDocument : public QObject {
  Q_OBJECT

 private slots:
  void numbersAreFormattedOneWay() {
    QCOMPARE(ReportDocument::formatNumber(1.75505), QString("1.755"));
    QCOMPARE(ReportDocument::formatNumber(2388.2), QString("2388"));
    QCOMPARE(ReportDocument::formatNumber(41660.4), QString("41660"));
    QCOMPARE(ReportDocument::formatNumber(0.012345), QString("0.01235"));
    QCOMPARE(ReportDocument::formatNumber(-44.21, 3), QString("-44.2"));
    QCOMPARE(ReportDocument::formatNumber(4.1663e7), QString("4.166e+07"));
    QCOMPARE(ReportDocument::formatNumber(2.5e-5), QString("2.500e-05"));
    QCOMPARE(ReportDocument::formatNumber(0.0), QString("0"));
    QCOMPARE(ReportDocument::formatNumber(std::nan("")), QString("-"));
    QVERIFY(ReportCell(3.0).numeric);
    QVERIFY(!ReportCell("MLP").numeric);
  }

  // A table of 150 rows runs over several pages: it splits between rows only, every row lies
  // inside the page's text area, and each page it continues on starts with the header again.
  void tallTableSplitsBetweenRows() {
    ReportDocument doc({"Pagination", "test", "", QDate(2026, 1, 2)});
    doc.addHeading("Rows");
    doc.addParagraph("Before the table.");
    doc.addTable(tallTable(150));
    const QList<ReportPlacement> places = doc.layout();
    QVERIFY(doc.pageCount() >= 4);
    QCOMPARE(places.front().kind, ReportPlacement::Title);
    QCOMPARE(places.front().page, 1);
    int rows = 0, lastRow = -1, lastPage = 0, headers = 0;
    QSet<int> pagesWithRows;
    for (const ReportPlacement& p : places) {
      QVERIFY(p.page >= 1 && p.page <= doc.pageCount());
      if (p.kind == ReportPlacement::Title) continue;
      QVERIFY2(p.rect.top() >= kMargin - 1e-6 && p.rect.bottom() <= kA4Height - kMargin + 1e-6,
               qPrintable(QString("piece on page %1 at %2..%3")
                              .arg(p.page)
                              .arg(p.rect.top())
                              .arg(p.rect.bottom())));
      if (p.kind == ReportPlacement::TableHeader) {
        ++headers;
        lastPage = p.page;
      }
      if (p.kind == ReportPlacement::TableRow) {
        QCOMPARE(p.row, lastRow + 1);  // in order, each row once (a row is never cut)
        lastRow = p.row;
        ++rows;
        if (!pagesWithRows.contains(p.page)) {
          pagesWithRows.insert(p.page);
          QCOMPARE(lastPage, p.page);  // the page's rows come after its own header
        }
      }
    }
    QCOMPARE(rows, 150);
    QVERIFY(pagesWithRows.size() >= 3);
    QCOMPARE(headers, pagesWithRows.size());
  }

  // A figure that does not fit in what is left of a page moves to the next one, whole, with its
  // caption; a figure taller than a page is scaled down to fit.
  void figureNeverSplits() {
    QCustomPlot plot;
    fillPlot(plot);
    // As many rows as leave two rows' room on the first content page.
    int perPage = 0;
    {
      ReportDocument probe({"Figures", "test", "", QDate(2026, 1, 2)});
      probe.addTable(tallTable(200));
      for (const ReportPlacement& p : probe.layout())
        perPage += p.kind == ReportPlacement::TableRow && p.page == 2;
    }
    QVERIFY(perPage > 10);
    ReportDocument doc({"Figures", "test", "", QDate(2026, 1, 2)});
    doc.addTable(tallTable(perPage - 2));
    doc.addFigure({&plot}, "a sine", "fig01");
    doc.addFigure({&plot, &plot}, "a tall one", "fig02", QSize(400, 1600));
    const QList<ReportPlacement> places = doc.layout();
    QRectF lastRow;
    int lastRowPage = 0;
    QList<ReportPlacement> figures, captions;
    for (const ReportPlacement& p : places) {
      if (p.kind == ReportPlacement::TableRow) {
        lastRow = p.rect;
        lastRowPage = p.page;
      }
      if (p.kind == ReportPlacement::Figure) figures << p;
      if (p.kind == ReportPlacement::Caption) captions << p;
    }
    QCOMPARE(figures.size(), 2);
    QCOMPARE(captions.size(), 2);
    QCOMPARE(lastRowPage, 2);
    // Not enough room under the table: the figure starts the next page.
    QVERIFY2(kA4Height - kMargin - lastRow.bottom() < figures[0].rect.height(),
             "the test needs a table that leaves less room than the figure");
    QCOMPARE(figures[0].page, 3);
    QCOMPARE(figures[0].rect.top(), kMargin);
    for (int i = 0; i < 2; ++i) {
      QCOMPARE(captions[i].page, figures[i].page);
      QVERIFY(captions[i].rect.top() >= figures[i].rect.bottom());
      QVERIFY(captions[i].rect.bottom() <= kA4Height - kMargin);
      QVERIFY(figures[i].rect.bottom() <= kA4Height - kMargin);
    }
    // The tall one keeps its aspect ratio (1:4) at a page's height.
    QCOMPARE(figures[1].page, 4);
    QVERIFY(std::abs(figures[1].rect.height() / figures[1].rect.width() - 4.0) < 1e-6);
  }

  // The PDF: as many pages as the layout says, page numbers in the text, the plot's labels as
  // text and its lines as paths (no raster image anywhere).
  void pdfHasVectorFiguresAndPageNumbers() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    QCustomPlot plot;
    fillPlot(plot);
    ReportDocument doc({"Vector report", "test project", "a subtitle", QDate(2026, 1, 2)});
    doc.addHeading("Results");
    doc.addParagraph("Some text & <symbols>.");
    doc.addFigure({&plot}, "a sine", "fig01");
    doc.addTable(tallTable(80));
    const QString pdf = dir.filePath("report.pdf");
    QVERIFY2(doc.writePdf(pdf).ok(), "writePdf");
    QFile f(pdf);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray bytes = f.readAll();
    QVERIFY(bytes.startsWith("%PDF-"));
    QVERIFY(!bytes.contains("/Subtype /Image"));  // nothing rasterised
    if (!hasTool("pdftotext") || !hasTool("pdfimages"))
      AIRMOTOR_SKIP("poppler-utils is not installed");
    const QString info = run("pdfinfo", {pdf});
    QVERIFY2(info.contains(QRegularExpression(QString("Pages:\\s+%1\\b").arg(doc.pageCount()))),
             qPrintable(info));
    const QString text = run("pdftotext", {"-layout", pdf, "-"});
    QVERIFY(text.contains("Vector report"));
    QVERIFY(text.contains("Some text & <symbols>."));
    QVERIFY(text.contains("Time (s)"));         // the plot's axis label, as text
    QVERIFY(text.contains("Speed (rev/min)"));  // its other axis
    QVERIFY(text.contains(QString("Page 2 of %1").arg(doc.pageCount())));
    QVERIFY(text.contains(QString("Page %1 of %1").arg(doc.pageCount())));
    // pdfimages lists a header of two lines and then one line per image: none here.
    const QStringList images = run("pdfimages", {"-list", pdf}).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(images.size(), 2);
    // The figure page renders.
    QVERIFY(QProcess::execute("pdftoppm", {"-r", "30", "-png", "-f", "2", "-l", "2", pdf,
                                           dir.filePath("page")}) == 0);
    QVERIFY(!QDir(dir.path()).entryList({"page*.png"}).isEmpty());
  }

  // Issue 23: the figures are numbered in order, in the HTML and in the PDF's text.
  void figuresAreNumberedInOrder() {
    QCustomPlot plot;
    fillPlot(plot);
    ReportDocument doc({"Numbers", "test", "", QDate(2026, 1, 2)});
    doc.addHeading("Data");
    QCOMPARE(doc.addFigure({&plot}, "the record", "a"), 1);
    doc.addParagraph("Between the figures.");
    QCOMPARE(doc.addFigure({&plot}, "the model", "b"), 2);
    QCOMPARE(doc.addFigure({&plot}, QString(), "c"), 3);
    QCOMPARE(doc.figureCount(), 3);
    const QString html = doc.html("files");
    const QRegularExpression caption("<figcaption>Figure (\\d+)(: [^<]*)?</figcaption>");
    QStringList numbers;
    for (auto it = caption.globalMatch(html); it.hasNext();)
      numbers << it.next().captured(1);
    QCOMPARE(numbers, QStringList({"1", "2", "3"}));
    QVERIFY(html.contains("<figcaption>Figure 1: the record</figcaption>"));
    QVERIFY(html.contains("<figure id=\"figure-2\">"));
    QVERIFY(html.contains("<figcaption>Figure 3</figcaption>"));
    if (!hasTool("pdftotext")) AIRMOTOR_SKIP("pdftotext (poppler-utils) is not installed");
    QTemporaryDir dir;
    QVERIFY(doc.writePdf(dir.filePath("r.pdf")).ok());
    const QString text = run("pdftotext", {dir.filePath("r.pdf"), "-"});
    const int one = text.indexOf("Figure 1: the record"), two = text.indexOf("Figure 2: the model");
    QVERIFY2(one >= 0 && two > one && text.indexOf("Figure 3", two) > two, qPrintable(text));
  }

  // Issue 23: "3.<newline>916": a table too wide for the page breaks its text, never a number.
  // Every row of numbers stays one line high in the PDF layout, and the HTML keeps them whole.
  void numbersDoNotBreak() {
    ReportTable t;
    t.caption = "Table 1: a wide table";
    for (int c = 0; c < 14; ++c)
      t.header << QString("MSE%1 (rev/min)^2").arg(c);
    for (int r = 0; r < 4; ++r) {
      std::vector<ReportCell> row;
      for (int c = 0; c < 14; ++c)
        row.push_back(ReportCell(3.916123 * std::pow(10.0, (c % 7) - 3) + r));
      t.rows.push_back(row);
    }
    ReportDocument doc({"Wide", "test", "", QDate(2026, 1, 2)});
    doc.addTable(t);
    ReportDocument one({"Wide", "test", "", QDate(2026, 1, 2)});
    ReportTable single;
    single.header = {"x"};
    single.rows.push_back({ReportCell(3.916)});
    one.addTable(single);
    double lineRow = 0.0;
    for (const ReportPlacement& p : one.layout())
      if (p.kind == ReportPlacement::TableRow) lineRow = p.rect.height();
    QVERIFY(lineRow > 0.0);
    int rows = 0;
    for (const ReportPlacement& p : doc.layout()) {
      if (p.kind != ReportPlacement::TableRow) continue;
      ++rows;
      QVERIFY2(p.rect.height() < 1.5 * lineRow,
               qPrintable(QString("row %1 is %2 pt high, one line is %3 pt")
                              .arg(p.row)
                              .arg(p.rect.height())
                              .arg(lineRow)));
    }
    QCOMPARE(rows, 4);
    QVERIFY(doc.html("files").contains("td.num { white-space: nowrap; }"));
  }

  // HTML: text is escaped, tables are <table>s, figures are SVG files in the folder beside it.
  void htmlEscapesAndReferencesFigures() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    QCustomPlot plot;
    fillPlot(plot);
    ReportDocument doc({"A <b>bold</b> & title", "p\"q", "", QDate(2026, 1, 2)});
    doc.addHeading("Section <1>");
    doc.addParagraph("x < y && y > z");
    ReportTable t = tallTable(3);
    t.header[0] = "<th>";
    doc.addTable(t);
    doc.addFigure({&plot}, "Figure \"1\" <caption>", "fig01");
    const QString path = dir.filePath("report.html");
    QVERIFY(doc.writeHtml(path).ok());
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QString html = QString::fromUtf8(f.readAll());
    QVERIFY(html.startsWith("<!DOCTYPE html>"));
    QVERIFY(html.contains("<meta charset=\"utf-8\">"));
    QVERIFY(html.contains("A &lt;b&gt;bold&lt;/b&gt; &amp; title"));
    QVERIFY(html.contains("p&quot;q"));
    QVERIFY(html.contains("<h2>Section &lt;1&gt;</h2>"));
    QVERIFY(html.contains("<p>x &lt; y &amp;&amp; y &gt; z</p>"));
    QVERIFY(html.contains("<th>&lt;th&gt;</th>"));
    QVERIFY(!html.contains("<b>"));
    QCOMPARE(html.count("<table>"), 1);
    QCOMPARE(html.count("<tr>"), 4);
    QVERIFY(html.contains("<td class=\"num\">2.469</td>"));
    QVERIFY(html.contains("Figure 1: Figure &quot;1&quot; &lt;caption&gt;"));
    // Every referenced file exists and is an SVG with the plot's labels in it.
    const QRegularExpression src("src=\"([^\"]+)\"");
    int refs = 0;
    for (auto it = src.globalMatch(html); it.hasNext(); ++refs) {
      const QString file = dir.filePath(it.next().captured(1));
      QVERIFY2(QFile::exists(file), qPrintable(file));
      QFile svg(file);
      QVERIFY(svg.open(QIODevice::ReadOnly));
      const QByteArray content = svg.readAll();
      QVERIFY(content.contains("<svg"));
      QVERIFY(content.contains("Time (s)"));
    }
    QCOMPARE(refs, 1);
    QVERIFY(QFile::exists(dir.filePath("report_files/fig01.svg")));
    // The SVG fills its box: the plot's frame reaches near every edge (a picture replayed at the
    // wrong resolution would cover only part of it).
    QSvgRenderer renderer(dir.filePath("report_files/fig01.svg"));
    QVERIFY2(renderer.isValid(), qPrintable(dir.filePath("report_files/fig01.svg")));
    QCOMPARE(renderer.viewBox(), QRect(0, 0, 800, 450));
    QImage image(800, 450, QImage::Format_ARGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    renderer.render(&painter);
    painter.end();
    int right = 0, bottom = 0;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x)
        if (image.pixel(x, y) != qRgb(255, 255, 255)) {
          right = std::max(right, x);
          bottom = std::max(bottom, y);
        }
    QVERIFY2(right > 0.95 * 800 && bottom > 0.93 * 450,
             qPrintable(QString("drawn up to %1, %2").arg(right).arg(bottom)));
  }
};

QTEST_MAIN(TestReportDocument)
#include "test_report_document.moc"
