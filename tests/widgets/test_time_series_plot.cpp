#include <qcustomplot.h>
#include <QFile>
#include <QImage>
#include <QTemporaryDir>
#include <QtTest>

#include "plot/time_series_plot.h"

using namespace airmotor;

namespace {

TimeSeries twoInputsOneOutput(Eigen::Index n) {
  Eigen::VectorXd u1 = Eigen::VectorXd::LinSpaced(n, -1, 1);
  Eigen::VectorXd u2 = Eigen::VectorXd::Constant(n, 0.5);
  Eigen::VectorXd y = u1.array().square();
  return TimeSeries::create(0.1, {{"pcv", "V", u1}, {"bridge", "", u2}}, {{"speed", "rev/min", y}})
      .value();
}

}  // namespace

class TestTimeSeriesPlot : public QObject {
  Q_OBJECT

 private slots:
  void showsOutputsAboveInputsWithUnits() {
    TimeSeriesPlot plot;
    plot.setSeries(twoInputsOneOutput(50), QStringLiteral("record.csv"));
    QCOMPARE(plot.panelCount(), 2);
    QCOMPARE(plot.graphCount(), 3);
    QCustomPlot* p = plot.customPlot();
    QCPAxisRect* top = p->axisRect(0);
    QCPAxisRect* bottom = p->axisRect(1);
    QCOMPARE(top->axis(QCPAxis::atLeft)->label(), QStringLiteral("speed (rev/min)"));
    QCOMPARE(bottom->axis(QCPAxis::atLeft)->label(), QStringLiteral("Inputs"));
    QCOMPARE(bottom->axis(QCPAxis::atBottom)->label(), QStringLiteral("Time (s)"));
    QVERIFY(!top->axis(QCPAxis::atBottom)->tickLabels());
    QCOMPARE(plot.graph("pcv")->name(), QStringLiteral("pcv (V)"));
    QCOMPARE(plot.graph("bridge")->name(), QStringLiteral("bridge"));
    QCOMPARE(plot.graph("speed")->data()->size(), 50);
    QCOMPARE(plot.graph("pcv")->data()->at(49)->key, 4.9);
    QCOMPARE(plot.graph("pcv")->data()->at(49)->value, 1.0);
    QVERIFY(plot.graph("nothing") == nullptr);
    // Each panel has a legend holding its own graphs.
    auto* legend = qobject_cast<QCPLegend*>(bottom->insetLayout()->elementAt(0));
    QVERIFY(legend);
    QCOMPARE(legend->itemCount(), 2);
  }

  void panelsShareTheTimeAxis() {
    TimeSeriesPlot plot;
    plot.setSeries(twoInputsOneOutput(100));
    QCustomPlot* p = plot.customPlot();
    p->axisRect(0)->axis(QCPAxis::atBottom)->setRange(2.0, 3.0);
    QCOMPARE(p->axisRect(1)->axis(QCPAxis::atBottom)->range().lower, 2.0);
    QCOMPARE(p->axisRect(1)->axis(QCPAxis::atBottom)->range().upper, 3.0);
    plot.resetView();
    QCOMPARE(p->axisRect(1)->axis(QCPAxis::atBottom)->range().upper, 9.9);
  }

  void inputOnlySeriesHasOnePanel() {
    TimeSeries s = TimeSeries::create(1.0, {{"u", "counts", Eigen::VectorXd::Ones(5)}}, {}).value();
    TimeSeriesPlot plot;
    plot.setSeries(s);
    QCOMPARE(plot.panelCount(), 1);
    QCOMPARE(plot.customPlot()->axisRect(0)->axis(QCPAxis::atBottom)->label(),
             QStringLiteral("Time (s)"));
    plot.clear();
    QCOMPARE(plot.graphCount(), 0);
    QCOMPARE(plot.panelCount(), 0);
  }

  // A live record grows: the same graphs get the new data, the time axis spans the whole run.
  void updatesALiveRecordInPlace() {
    TimeSeriesPlot plot;
    plot.updateSeries(twoInputsOneOutput(10), "live", 30.0);
    QCPGraph* speed = plot.graph("speed");
    QVERIFY(speed);
    plot.updateSeries(twoInputsOneOutput(50), "live", 30.0);
    QCOMPARE(plot.graph("speed"), speed);
    QCOMPARE(speed->data()->size(), 50);
    QCOMPARE(plot.customPlot()->axisRect(1)->axis(QCPAxis::atBottom)->range().upper, 30.0);
    TimeSeries other = TimeSeries::create(0.1, {{"v", "", Eigen::VectorXd::Ones(3)}}, {}).value();
    plot.updateSeries(other);
    QCOMPARE(plot.graphCount(), 1);
    QCOMPARE(plot.graph("v")->data()->size(), 3);
  }

  void exportsPngPdfSvg() {
    QTemporaryDir dir;
    TimeSeriesPlot plot;
    plot.resize(800, 500);
    plot.setSeries(twoInputsOneOutput(200));
    const QString png = dir.filePath("plot.png");
    QVERIFY2(plot.exportTo(png, 640, 400).ok(), "png");
    QImage image(png);
    QCOMPARE(image.size(), QSize(640, 400));

    const QString pdf = dir.filePath("plot.pdf");
    QVERIFY(plot.exportTo(pdf, 640, 400).ok());
    QFile pdfFile(pdf);
    QVERIFY(pdfFile.open(QIODevice::ReadOnly));
    QVERIFY(pdfFile.read(5) == "%PDF-");

    const QString svg = dir.filePath("plot.svg");
    QVERIFY(plot.exportTo(svg, 640, 400).ok());
    QFile svgFile(svg);
    QVERIFY(svgFile.open(QIODevice::ReadOnly));
    const QByteArray text = svgFile.readAll();
    QVERIFY(text.contains("<svg"));
    QVERIFY(text.contains("Time (s)"));  // text stays text: a vector export
  }

  void exportFailuresNameTheFile() {
    TimeSeriesPlot plot;
    plot.setSeries(twoInputsOneOutput(10));
    Status bad = plot.exportTo("/tmp/plot.bmpx");
    QVERIFY(!bad.ok());
    QVERIFY(bad.message().find("/tmp/plot.bmpx") != std::string::npos);
    QVERIFY(bad.message().find(".svg") != std::string::npos);
    Status unwritable = plot.exportTo("/nonexistent-dir/plot.png");
    QVERIFY(!unwritable.ok());
    QVERIFY(unwritable.message().find("/nonexistent-dir/plot.png") != std::string::npos);
  }
};

QTEST_MAIN(TestTimeSeriesPlot)
#include "test_time_series_plot.moc"
