// Plot export at a chosen size and resolution (plot/plot_export.h, StepResponsePlot::exportTo):
// the PNG's pixel size and recorded resolution, the PDF's page size as poppler's pdfinfo reads
// it, and the SVG's declared size.
#include <qcustomplot.h>

#include <QFile>
#include <QImage>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "plot/plot_export.h"
#include "plot/step_response_plot.h"
#include "plot/table_export.h"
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

}  // namespace

class TestPlotExport : public QObject {
  Q_OBJECT

 private slots:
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

QTEST_MAIN(TestPlotExport)
#include "test_plot_export.moc"
