// Plot export at a chosen size and resolution (plot/plot_export.h, StepResponsePlot::exportTo):
// the PNG's pixel size and recorded resolution, the PDF's page size as poppler's pdfinfo reads
// it, and the SVG's declared size; every plot's text inside the room its layout gave it at 96,
// 150 and 300 dpi (issue 23); the clipboard's content; the remembered export settings.
#include <qcustomplot.h>

#include <QApplication>
#include <QClipboard>
#include <QFile>
#include <QImage>
#include <QMimeData>
#include <QPainter>
#include <QProcess>
#include <QRegularExpression>
#include <QSettings>
#include <QStandardPaths>
#include <QSvgRenderer>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <functional>
#include <memory>

#include "anfis/membership_editor.h"
#include "plot/plot_export.h"
#include "plot/static_map_plot.h"
#include "plot/step_response_plot.h"
#include "plot/table_export.h"
#include "plot/time_series_plot.h"
#include "plot/training_plot.h"
#include "plot/validation_plots.h"
#include "test_skip.h"

using namespace airmotor;

namespace {

void fillPlot(QCustomPlot& plot) {
  plot.resize(640, 480);
  QCPGraph* g = plot.addGraph();
  for (int k = 0; k < 100; ++k)
    g->addData(k * 0.1, std::sin(k * 0.1));
  plot.xAxis->setLabel("t (s)");
  plot.yAxis->setLabel("y (rev/min)");
  plot.rescaleAxes();
}

// "Page size:      400 x 300 pts" from pdfinfo, or an empty size when pdfinfo is missing.
QSizeF pdfPageSize(const QString& path) {
  const QString pdfinfo = QStandardPaths::findExecutable("pdfinfo");
  if (pdfinfo.isEmpty()) return {};
  QProcess p;
  p.start(pdfinfo, {path});
  p.waitForFinished(10000);
  const QString out = QString::fromUtf8(p.readAllStandardOutput());
  const QRegularExpressionMatch m =
      QRegularExpression(QStringLiteral("Page size:\\s+([0-9.]+) x ([0-9.]+) pts")).match(out);
  return m.hasMatch() ? QSizeF(m.captured(1).toDouble(), m.captured(2).toDouble()) : QSizeF();
}

// ---- Text inside its room -------------------------------------------------------------------
// Every text of a plot is drawn in one colour no line uses; after an export, the plot's layout
// (left as the export made it) says where each text may go: a title's text rect, a legend
// entry's text beside its icon, an axis rect's margins for tick labels and axis titles. A text
// pixel elsewhere, or on the image's edge, is a cut or overflowing text.

const QColor kTextColour(0, 200, 0);

bool isTextPixel(QRgb p) {
  return qGreen(p) - std::max(qRed(p), qBlue(p)) > 90;
}

void colourText(QCPLayoutElement* element) {
  if (!element) return;
  if (auto* t = qobject_cast<QCPTextElement*>(element)) t->setTextColor(kTextColour);
  if (auto* legend = qobject_cast<QCPLegend*>(element)) {
    legend->setTextColor(kTextColour);
    for (int i = 0; i < legend->itemCount(); ++i)
      if (QCPAbstractLegendItem* item = legend->item(i))  // the grid may hold empty cells
        item->setTextColor(kTextColour);
    return;
  }
  if (auto* rect = qobject_cast<QCPAxisRect*>(element)) {
    for (QCPAxis* a : rect->axes()) {
      a->setLabelColor(kTextColour);
      a->setTickLabelColor(kTextColour);
    }
    colourText(rect->insetLayout());
  }
  if (auto* layout = qobject_cast<QCPLayout*>(element))
    for (int i = 0; i < layout->elementCount(); ++i)
      colourText(layout->elementAt(i));
}

// Where text may be drawn, in the plot's logical pixels.
void allowedTextRects(QCPLayoutElement* element, QList<QRectF>& out) {
  if (!element || !element->visible()) return;
  if (auto* t = qobject_cast<QCPTextElement*>(element)) {
    if (!t->text().isEmpty())
      out << QFontMetrics(t->font()).boundingRect(t->rect(), t->textFlags(), t->text());
    return;
  }
  if (auto* legend = qobject_cast<QCPLegend*>(element)) {
    for (int i = 0; i < legend->itemCount(); ++i) {
      QCPAbstractLegendItem* item = legend->item(i);
      if (!item || !item->visible()) continue;
      if (auto* p = qobject_cast<QCPPlottableLegendItem*>(item)) {
        // As QCPPlottableLegendItem::draw places it.
        const QSize icon = legend->iconSize();
        const QRect text = QFontMetrics(p->font()).boundingRect(
            0, 0, 0, icon.height(), Qt::TextDontClip, p->plottable()->name());
        out << QRectF(p->rect().x() + icon.width() + legend->iconTextPadding(), p->rect().y(),
                      text.width(), std::max(text.height(), icon.height()));
      } else {
        out << QRectF(item->rect());
      }
    }
    return;
  }
  if (auto* rect = qobject_cast<QCPAxisRect*>(element)) {
    const QRectF outer = rect->outerRect(), inner = rect->rect();
    out << QRectF(outer.left(), outer.top(), inner.left() - outer.left(), outer.height())
        << QRectF(inner.right(), outer.top(), outer.right() - inner.right(), outer.height())
        << QRectF(outer.left(), outer.top(), outer.width(), inner.top() - outer.top())
        << QRectF(outer.left(), inner.bottom(), outer.width(), outer.bottom() - inner.bottom());
    allowedTextRects(rect->insetLayout(), out);
    return;
  }
  if (auto* layout = qobject_cast<QCPLayout*>(element))
    for (int i = 0; i < layout->elementCount(); ++i)
      allowedTextRects(layout->elementAt(i), out);
}

// Text pixels of `image` (the figure at `scale` device pixels per logical pixel) outside the
// allowed rects (in logical pixels, 1.5 px of slack for antialiasing and glyph overhang, and
// `widthSlack` of a rect's width either side) or on the image's edge: "x,y" of the first few,
// and how many.
QString misplacedText(const QImage& image, double scale, const QList<QRectF>& allowed,
                      double widthSlack = 0.0) {
  QStringList where;
  int count = 0;
  int textPixels = 0;
  const auto inside = [&](double x, double y) {
    for (const QRectF& r : allowed)
      if (const double dx = 1.5 + widthSlack * r.width();
          r.adjusted(-dx, -1.5, dx, 1.5).contains(x, y))
        return true;
    return false;
  };
  const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
  for (int y = 0; y < rgb.height(); ++y) {
    const auto* line = reinterpret_cast<const QRgb*>(rgb.constScanLine(y));
    for (int x = 0; x < rgb.width(); ++x) {
      if (!isTextPixel(line[x])) continue;
      ++textPixels;
      const bool edge = x == 0 || y == 0 || x == rgb.width() - 1 || y == rgb.height() - 1;
      if (!edge && inside((x + 0.5) / scale, (y + 0.5) / scale)) continue;
      if (++count <= 5) where << QStringLiteral("%1,%2%3").arg(x).arg(y).arg(edge ? " (edge)" : "");
    }
  }
  if (textPixels == 0) return QStringLiteral("no text drawn at all");
  return count == 0 ? QString()
                    : QStringLiteral("%1 text pixels out of place, e.g. %2")
                          .arg(count)
                          .arg(where.join(QStringLiteral("; ")));
}

// One plot kind as the workbench fills it, with its export.
struct Figure {
  std::unique_ptr<QWidget> owner;
  QList<QCustomPlot*> plots;  // stacked top to bottom in the export
  std::function<Status(const QString& path, QSize size, double dpi)> exportTo;
};

TimeSeries record() {
  const int n = 400;
  Eigen::VectorXd u(n), p(n), y(n), q(n);
  for (int k = 0; k < n; ++k) {
    u(k) = (k / 40) % 2 ? 6.5 : 2.0;
    p(k) = 3.0 + std::sin(k * 0.03);
    y(k) = 300.0 + 250.0 * std::sin(k * 0.02);
    q(k) = 1.2 + 0.3 * std::cos(k * 0.05);
  }
  return TimeSeries::create(0.05, {{"pcv", "V", u}, {"supply", "bar", p}},
                            {{"speed", "rev/min", y}, {"flow", "l/min", q}})
      .value();
}

Figure makeFigure(const QString& kind) {
  Figure f;
  const auto plain = [&f](QCustomPlot* plot) {
    f.plots = {plot};
    f.exportTo = [plot](const QString& path, QSize size, double dpi) {
      return exportPlot(plot, path, size.width(), size.height(), dpi);
    };
  };
  if (kind == "time series") {
    auto* w = new TimeSeriesPlot;
    w->setSeries(record(), QStringLiteral("Record 3: PRBS on the valve, 20 s"));
    f.owner.reset(w);
    plain(w->customPlot());
  } else if (kind == "overlay") {
    auto* w = new OverlayPlot;
    std::vector<OverlayPlot::Line> lines;
    for (const char* name : {"measured", "mlp 6-10-1 (fit 93.4 %)", "arx 2-2-1 (fit 81.0 %)",
                             "anfis 2 MF (fit 90.2 %)"}) {
      OverlayPlot::Line l{QString::fromUtf8(name), {}, {}};
      for (int k = 0; k < 300; ++k) {
        l.t.push_back(k * 0.05);
        l.values.push_back(400.0 + 300.0 * std::sin(k * 0.03 + lines.size() * 0.1));
      }
      lines.push_back(std::move(l));
    }
    w->setLines(lines, QStringLiteral("One step ahead on record.csv"),
                QStringLiteral("Speed (rev/min)"), 7.5);
    f.owner.reset(w);
    plain(w->customPlot());
  } else if (kind == "correlation") {
    auto* w = new CorrelationPlot;
    CorrelationTest t;
    t.kind = CorrelationKind::Ue;
    for (int lag = -20; lag <= 20; ++lag) {
      t.lags.push_back(lag);
      t.values.push_back(0.3 * std::sin(lag * 0.7));
    }
    t.band = 0.1;
    t.limit = 0.15;
    t.outside = {-18, -9, 2};
    t.pass = false;
    w->setTest(t, QStringLiteral("mlp 6-10-1, test part"));
    f.owner.reset(w);
    plain(w->customPlot());
  } else if (kind == "horizon") {
    auto* w = new HorizonPlot;
    w->setCurves({{"mlp 6-10-1 test", 0, true, {1, 5, 10, 50, 0}, {99.0, 95.0, 90.0, 85.0, 80.0}},
                  {"mlp 6-10-1 estimation", 0, false, {1, 5, 10, 50, 0}, {99, 96, 92, 88, 84}},
                  {"arx 2-2-1 test", 1, true, {1, 5, 10, 50, 0}, {97, 90, 82, 70, 60}}},
                 QStringLiteral("Fit against the prediction horizon"));
    f.owner.reset(w);
    plain(w->customPlot());
  } else if (kind == "static map") {
    auto* w = new StaticMapPlot;
    std::vector<StaticMapSweep> sweeps;
    for (const char* name : {"plant sim:default", "model mlp 6-10-1", "model arx 2-2-1"}) {
      StaticMapSweep s{QString::fromUtf8(name), {}};
      for (int i = 0; i <= 20; ++i)
        s.points.push_back({i * 0.5, 60.0 * i + 10.0 * sweeps.size(), 1.0, true});
      for (int i = 20; i >= 0; --i)
        s.points.push_back({i * 0.5, 55.0 * i + 10.0 * sweeps.size(), 1.0, false});
      sweeps.push_back(std::move(s));
    }
    w->setSweeps(sweeps, QStringLiteral("Valve command (V)"), QStringLiteral("Speed (rev/min)"));
    f.owner.reset(w);
    plain(w->customPlot());
  } else if (kind == "training") {
    auto* w = new TrainingPlot;
    for (int e = 0; e < 60; ++e)
      w->addEpoch({e, 1e3 * std::exp(-0.15 * e) + 1e-2, 1.2e3 * std::exp(-0.14 * e) + 2e-2,
                   50.0 * std::exp(-0.1 * e), 1e-3 * std::pow(3.0, e % 5), 0.1 * e});
    f.owner.reset(w);
    plain(w->customPlot());
  } else if (kind == "membership") {
    auto* w = new MembershipEditor;
    w->setInputCount(1);
    MembershipInput in;
    for (int k = 0; k < 3; ++k)
      in.memberships.push_back({MembershipKind::GBell, {150.0, 2.0, 100.0 + 300.0 * k, 0.0}});
    in.low = 0.0;
    in.high = 800.0;
    in.label = QStringLiteral("y(k-1): speed (rev/min)");
    w->setInput(0, in);
    f.owner.reset(w);
    plain(w->plot(0));
  } else if (kind == "step response") {
    auto* w = new StepResponsePlot;
    w->resize(800, 600);
    w->setSignals({"u", "counts", -2048, 2047}, {"y", "rev/min", 0, 750});
    for (int run = 0; run < 3; ++run) {
      w->beginRun(QStringLiteral("Run %1: Kp -1.5, Ki -8, clamping").arg(run + 1), 10.0, -780.0,
                  780.0);
      std::vector<StepResponsePlot::Sample> s;
      for (int k = 0; k < 200; ++k) {
        const double t = k * 0.05;
        s.push_back({t, 500.0, 500.0 * (1.0 - std::exp(-t * (run + 1))), k < 30 ? -780.0 : -300.0,
                     k < 30 ? -900.0 : -300.0});
      }
      w->appendSamples(s);
      w->finishRun();
    }
    f.plots = {w->outputPlot(), w->controlPlot()};
    f.exportTo = [w](const QString& path, QSize size, double dpi) {
      return w->exportTo(path, size.width(), size.height(), dpi);
    };
    f.owner.reset(w);
  }
  for (QCustomPlot* p : f.plots)
    p->resize(640, 480);
  return f;
}

// The figure's text rects after an export, the stacked plots offset by those above them.
QList<QRectF> allowedAfterExport(const Figure& f) {
  QList<QRectF> allowed;
  double top = 0.0;
  for (QCustomPlot* p : f.plots) {
    QList<QRectF> own;
    allowedTextRects(p->plotLayout(), own);
    for (const QRectF& r : own)
      allowed << r.translated(0.0, top);
    // The layout's own rect is the plot's viewport again; its rows are where the export put them.
    double bottom = 0.0;
    for (QCPLayoutElement* e : p->plotLayout()->elements(false))
      if (e) bottom = std::max(bottom, double(e->outerRect().bottom()));
    top += bottom;
  }
  return allowed;
}

}  // namespace

class TestPlotExport : public QObject {
  Q_OBJECT

 private slots:
  // Issue 23, item 8: the overlay's legend stays off the test part (right of the split).
  void theOverlayLegendLeavesTheTestPartClear() {
    OverlayPlot w;
    std::vector<OverlayPlot::Line> lines;
    for (const char* name : {"measured", "mlp 6-10-1 OSA, test fit 93.4 %"}) {
      OverlayPlot::Line l{QString::fromUtf8(name), {}, {}};
      for (int k = 0; k < 300; ++k) {
        l.t.push_back(k * 0.05);
        l.values.push_back(400.0 + 300.0 * std::sin(k * 0.03));
      }
      lines.push_back(std::move(l));
    }
    w.resize(800, 400);
    w.setLines(lines, QStringLiteral("One step ahead"), QStringLiteral("Speed (rev/min)"), 7.5);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.customPlot()->replot();
    const QRect legend = w.customPlot()->legend->outerRect();
    const double split = w.customPlot()->xAxis->coordToPixel(7.5);
    QVERIFY2(legend.right() < split,
             qPrintable(QString("legend to x %1, split at %2").arg(legend.right()).arg(split)));
  }

  void pngAtAResolution_data() {
    QTest::addColumn<double>("dpi");
    QTest::addColumn<int>("pixelsWide");
    QTest::newRow("96 dpi") << 96.0 << 400;
    QTest::newRow("192 dpi") << 192.0 << 800;
    QTest::newRow("300 dpi") << 300.0 << 1250;
  }
  void pngAtAResolution() {
    QFETCH(double, dpi);
    QFETCH(int, pixelsWide);
    QTemporaryDir dir;
    QCustomPlot plot;
    fillPlot(plot);
    const QString path = dir.filePath("p.png");
    Status st = exportPlot(&plot, path, 400, 300, dpi);
    QVERIFY2(st.ok(), st.ok() ? "" : st.message().c_str());
    QImage image(path);
    QCOMPARE(image.width(), pixelsWide);
    QCOMPARE(image.height(), int(std::lround(300 * dpi / 96.0)));
    QVERIFY(std::abs(image.dotsPerMeterX() * 0.0254 - dpi) < 0.5);

    StepResponsePlot step;
    step.resize(700, 500);
    const QString stepPath = dir.filePath("s.png");
    st = step.exportTo(stepPath, 400, 300, dpi);
    QVERIFY2(st.ok(), st.ok() ? "" : st.message().c_str());
    QImage stepImage(stepPath);
    QCOMPARE(stepImage.width(), pixelsWide);
    QVERIFY(std::abs(stepImage.dotsPerMeterX() * 0.0254 - dpi) < 0.5);
  }

  void vectorFormatsTakeTheSize() {
    QTemporaryDir dir;
    QCustomPlot plot;
    fillPlot(plot);
    QVERIFY(exportPlot(&plot, dir.filePath("p.pdf"), 500, 250, 300).ok());
    const QSizeF page = pdfPageSize(dir.filePath("p.pdf"));
    if (page.isEmpty()) AIRMOTOR_SKIP("pdfinfo (poppler-utils) is not installed");
    QCOMPARE(page.width(), 500.0);
    QCOMPARE(page.height(), 250.0);
    QVERIFY(exportPlot(&plot, dir.filePath("p.svg"), 500, 250).ok());
    QFile svg(dir.filePath("p.svg"));
    QVERIFY(svg.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(svg.readAll());
    QVERIFY2(text.contains(QStringLiteral("viewBox=\"0 0 500 250\"")), qPrintable(text.left(400)));
  }

  // Tables as CSV: the quoting rules, checked by Python's csv module reading the file back.
  void tablesAsCsv() {
    QTableWidget table(2, 3);
    table.setHorizontalHeaderLabels({"model", "MSE (rev/min)^2", "note"});
    const char* cells[2][3] = {{"mlp #1", "3.5e-4", "a,b"}, {"arx", "12", "say \"hi\"\nthen go"}};
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 3; ++c)
        table.setItem(r, c, new QTableWidgetItem(QString::fromUtf8(cells[r][c])));
    QCOMPARE(tableToText(table, ','),
             QStringLiteral("model,MSE (rev/min)^2,note\nmlp #1,3.5e-4,\"a,b\"\n"
                            "arx,12,\"say \"\"hi\"\"\nthen go\"\n"));
    QCOMPARE(tableToText(table, '\t'),
             QStringLiteral("model\tMSE (rev/min)^2\tnote\nmlp #1\t3.5e-4\ta,b\n"
                            "arx\t12\tsay \"hi\" then go\n"));
    QTemporaryDir dir;
    const QString path = dir.filePath("t.csv");
    QVERIFY(saveTableCsv(table, path).ok());
    if (!QFile::exists("/usr/bin/python3")) AIRMOTOR_SKIP("no /usr/bin/python3");
    QProcess p;
    p.start(
        "/usr/bin/python3",
        {"-c",
         "import csv,sys,json; print(json.dumps(list(csv.reader(open(sys.argv[1], newline='')))))",
         path});
    QVERIFY(p.waitForFinished(10000));
    QCOMPARE(
        QString::fromUtf8(p.readAllStandardOutput()).trimmed(),
        QStringLiteral("[[\"model\", \"MSE (rev/min)^2\", \"note\"], [\"mlp #1\", "
                       "\"3.5e-4\", \"a,b\"], [\"arx\", \"12\", \"say \\\"hi\\\"\\nthen go\"]]"));
    QCOMPARE(saveTableCsv(table, "/nonexistent/t.csv").message().substr(0, 29),
             std::string("/nonexistent/t.csv: cannot be"));
  }

  // Issue 23: PNG export at 150 dpi cut axis titles and legends. Every plot kind, filled as the
  // workbench fills it, at its default export size and a small one, at 96, 150 and 300 dpi and
  // as SVG and PDF: no text pixel outside the room its layout gave it, none on the image's edge.
  void textStaysInItsRoom_data() {
    QTest::addColumn<QString>("kind");
    QTest::addColumn<QString>("format");
    QTest::addColumn<double>("dpi");
    QTest::addColumn<QSize>("size");
    for (const char* kind : {"time series", "overlay", "correlation", "horizon", "static map",
                             "training", "membership", "step response"}) {
      for (double dpi : {96.0, 150.0, 300.0})
        QTest::addRow("%s, png %g dpi", kind, dpi) << kind << "png" << dpi << QSize();
      QTest::addRow("%s, png 150 dpi, 420 x 300", kind)
          << kind << "png" << 150.0 << QSize(420, 300);
      QTest::addRow("%s, svg", kind) << kind << "svg" << 150.0 << QSize();
      QTest::addRow("%s, pdf", kind) << kind << "pdf" << 150.0 << QSize();
    }
  }
  void textStaysInItsRoom() {
    QFETCH(QString, kind);
    QFETCH(QString, format);
    QFETCH(double, dpi);
    QFETCH(QSize, size);
    Figure f = makeFigure(kind);
    for (QCustomPlot* p : f.plots) {
      colourText(p->plotLayout());
      p->replot();
    }
    QTemporaryDir dir;
    const QString path = dir.filePath("figure." + format);
    const Status st = f.exportTo(path, size, dpi);
    QVERIFY2(st.ok(), st.ok() ? "" : st.message().c_str());
    // Read before anything lays the plots out again (the export leaves its layout in place).
    const QList<QRectF> allowed = allowedAfterExport(f);
    QVERIFY(!allowed.isEmpty());
    const double scale = dpi / 96.0;
    QImage image;
    if (format == "png") {
      image.load(path);
    } else if (format == "svg") {
      QSvgRenderer svg(path);
      QVERIFY(svg.isValid());
      const QSize logical = svg.viewBox().size();
      image = QImage(int(std::lround(logical.width() * scale)),
                     int(std::lround(logical.height() * scale)), QImage::Format_ARGB32);
      image.fill(Qt::white);
      QPainter painter(&image);
      svg.render(&painter);
    } else {
      const QString pdftoppm = QStandardPaths::findExecutable("pdftoppm");
      if (pdftoppm.isEmpty()) AIRMOTOR_SKIP("pdftoppm (poppler-utils) is not installed");
      QProcess p;
      p.start(pdftoppm, {"-png", "-singlefile", "-r", QString::number(72.0 * scale), path,
                         dir.filePath("page")});
      QVERIFY(p.waitForFinished(60000));
      image.load(dir.filePath("page.png"));
    }
    QVERIFY(!image.isNull());
    // An SVG's text is set by the viewer's own engine, unhinted: a few percent wider or narrower
    // than the layout measured, and nothing clips it.
    const QString problem = misplacedText(image, scale, allowed, format == "svg" ? 0.03 : 0.0);
    if (qEnvironmentVariableIsSet("AIRMOTOR_DEBUG_TEXT"))
      for (const QRectF& r : allowed)
        qInfo() << r;
    if (!problem.isEmpty()) image.save(QDir::temp().filePath("airmotor-cut-text.png"));
    QVERIFY2(problem.isEmpty(), qPrintable(problem + " (image in the temp folder, "
                                                     "airmotor-cut-text.png)"));
  }

  // Copy figure: the clipboard holds the image at the remembered size and resolution, the same
  // as PNG and the vector drawing as SVG.
  void copyToClipboard() {
    QSettings().remove("PlotExport");
    Figure f = makeFigure("overlay");
    rememberExportSize({500, 320, 192.0});
    copyFigureToClipboard(plotPainter(f.plots.front()), QSize(640, 480), "overlay");
    const QMimeData* mime = QApplication::clipboard()->mimeData();
    QVERIFY(mime);
    QVERIFY(mime->hasImage());
    const QImage image = qvariant_cast<QImage>(mime->imageData());
    QCOMPARE(image.size(), QSize(1000, 640));
    QImage png;
    QVERIFY(png.loadFromData(mime->data("image/png"), "PNG"));
    QCOMPARE(png.size(), QSize(1000, 640));
    const QByteArray svg = mime->data("image/svg+xml");
    QVERIFY2(svg.contains("viewBox=\"0 0 500 320\""), svg.left(400).constData());
    QVERIFY(QSvgRenderer(svg).isValid());
  }

  // The export settings outlive the export: size and resolution, and the format.
  void settingsAreRemembered() {
    QSettings().remove("PlotExport");
    PlotExportSize s = rememberedExportSize(QSize(640, 480));
    QCOMPARE(s.width, 640);
    QCOMPARE(s.height, 480);
    QCOMPARE(s.dpi, 150.0);  // the default
    QCOMPARE(rememberedExportFormat(), QString("png"));
    rememberExportSize({900, 500, 300.0});
    s = rememberedExportSize(QSize(640, 480));
    QCOMPARE(s.width, 900);
    QCOMPARE(s.height, 500);
    QCOMPARE(s.dpi, 300.0);
    QSettings().remove("PlotExport");
  }

  void badResolution() {
    QTemporaryDir dir;
    QCustomPlot plot;
    fillPlot(plot);
    const QString path = dir.filePath("p.png");
    Status st = exportPlot(&plot, path, 400, 300, 5.0);
    QVERIFY(!st.ok());
    QCOMPARE(st.message(), (path + ": a resolution of 5 dpi is outside 24..2400").toStdString());
    QVERIFY(!QFile::exists(path));
  }
};

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QCoreApplication::setOrganizationName("AirMotorWorkbenchTest");
  QCoreApplication::setApplicationName("test_plot_export");
  TestPlotExport test;
  return QTest::qExec(&test, argc, argv);
}
#include "test_plot_export.moc"
