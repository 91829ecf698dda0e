// The step-response view of the Control dock (issue 7): live samples appended, limit lines,
// saturation shading, kept runs overlaid with named legend entries, export.
#include <qcustomplot.h>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <vector>

#include "plot/presentation.h"
#include "plot/step_response_plot.h"

using namespace airmotor;
using Sample = StepResponsePlot::Sample;

namespace {

// A first-order step response with a controller that saturates at `lo` for its first samples.
std::vector<Sample> response(int n, double ts, double lo, int saturatedSamples) {
  std::vector<Sample> s;
  for (int k = 0; k < n; ++k) {
    const double t = k * ts;
    const double request = k < saturatedSamples ? lo - 100.0 : lo / 2.0;
    s.push_back(
        {t, 200.0, 200.0 * (1.0 - std::exp(-t)), k < saturatedSamples ? lo : request, request});
  }
  return s;
}

}  // namespace

class TestStepResponsePlot : public QObject {
  Q_OBJECT

 private slots:
  // Issue 23, presentation mode: type and lines 1.6 times, in runs drawn later too and in pens
  // their owner changes; scale 1 gives every size back exactly.
  void presentationScalesTypeAndLinesAndRestoresThem() {
    StepResponsePlot plot;
    plot.setSignals({"u", "counts", -2048, 2047}, {"y", "rev/min", 0, 750});
    const std::vector<StepResponsePlot::Sample> samples = {
        {0.0, 200, 0, -700, -700}, {0.1, 200, 50, -720, -800}, {0.2, 200, 120, -720, -760}};
    plot.beginRun("Run 1", 0.2, -720, 720);
    plot.appendSamples(samples);
    plot.finishRun();
    QCustomPlot* top = plot.outputPlot();
    const QFont label = top->yAxis->labelFont(), tick = top->xAxis->tickLabelFont();
    const QFont legend = top->legend->font();
    const double pen = plot.outputGraph(0)->pen().widthF();
    setPresentation(&plot, 1.6);
    QCOMPARE(plotPresentation(top), 1.6);
    QCOMPARE(top->yAxis->labelFont().pointSizeF(), 1.6 * label.pointSizeF());
    QCOMPARE(top->xAxis->tickLabelFont().pointSizeF(), 1.6 * tick.pointSizeF());
    QCOMPARE(top->legend->font().pointSizeF(), 1.6 * legend.pointSizeF());
    QCOMPARE(plot.outputGraph(0)->pen().widthF(), 1.6 * pen);
    QCOMPARE(plot.controlGraph(0)->pen().widthF(), 1.6 * pen);
    // A run drawn now is scaled at its replot; a legend entry made now is not scaled twice.
    plot.beginRun("Run 2", 0.2, -720, 720);
    plot.appendSamples(samples);
    plot.finishRun();
    top->replot();
    QCOMPARE(plot.outputGraph(1)->pen().widthF(), 1.6 * pen);
    QCOMPARE(top->legend->item(1)->font().pointSizeF(), 1.6 * legend.pointSizeF());
    // A pen its owner set (the preview's 2 px dash) becomes the new base.
    plot.outputGraph(1)->setPen(QPen(Qt::red, 2.0, Qt::DashLine));
    top->replot();
    QCOMPARE(plot.outputGraph(1)->pen().widthF(), 1.6 * 2.0);
    setPresentation(&plot, 1.0);
    QCOMPARE(top->yAxis->labelFont(), label);
    QCOMPARE(top->xAxis->tickLabelFont(), tick);
    QCOMPARE(top->legend->font().pointSizeF(), legend.pointSizeF());
    QCOMPARE(plot.outputGraph(0)->pen().widthF(), pen);
    QCOMPARE(plot.outputGraph(1)->pen().widthF(), 2.0);
  }

  void axesCarryTheUnits() {
    StepResponsePlot plot;
    plot.setSignals({"u", "counts", -2048, 2047}, {"y", "rev/min", 0, 750});
    QCOMPARE(plot.outputPlot()->yAxis->label(), QString("Speed (rev/min)"));
    QCOMPARE(plot.controlPlot()->yAxis->label(), QString("Control signal (counts)"));
    QCOMPARE(plot.controlPlot()->xAxis->label(), QString("Time (s)"));
    plot.setSignals({"valve", "V", 0, 10}, {"level", "m", 0, 1});
    QCOMPARE(plot.outputPlot()->yAxis->label(), QString("Output level (m)"));
    QCOMPARE(plot.controlPlot()->yAxis->label(), QString("Control signal (V)"));
  }

  // Samples arrive in chunks, as the dock's poll timer hands them over; every one is plotted.
  void appendsLiveSamplesAndDrawsTheLimits() {
    StepResponsePlot plot;
    plot.resize(800, 600);
    plot.show();
    QCOMPARE(plot.beginRun("Run 1: Kp -1.5, Ki -8, none", 20.0, -780.0, 780.0), 0);
    QVERIFY(plot.hasLiveRun());
    const std::vector<Sample> s = response(364, 0.055, -780.0, 40);
    for (std::size_t from = 0; from < s.size(); from += 37) {
      const std::size_t n = std::min<std::size_t>(37, s.size() - from);
      plot.appendSamples(std::span(s).subspan(from, n));
      QCOMPARE(plot.pointCount(0), int(from + n));
      // While it runs, the time axis spans the planned duration.
      QCOMPARE(plot.outputPlot()->xAxis->range().upper, 20.0);
      QCOMPARE(plot.controlPlot()->xAxis->range().upper, 20.0);
    }
    for (QCPGraph* g :
         {plot.outputGraph(0), plot.setpointGraph(0), plot.controlGraph(0), plot.unlimitedGraph(0)})
      QCOMPARE(g->dataCount(), 364);
    QCOMPARE(plot.controlGraph(0)->data()->at(10)->value, -780.0);
    QCOMPARE(plot.unlimitedGraph(0)->data()->at(10)->value, -880.0);
    QCOMPARE(plot.setpointGraph(0)->pen().style(), Qt::DashLine);
    QCOMPARE(plot.unlimitedGraph(0)->pen().style(), Qt::DotLine);
    // The limits: horizontal lines at -780 and 780 over the run.
    QCPGraph* lower = plot.lowerLimitGraph(0);
    QCPGraph* upper = plot.upperLimitGraph(0);
    QVERIFY(lower && upper);
    for (QCPGraph* g : {lower, upper}) {
      QCOMPARE(g->dataCount(), 2);
      QCOMPARE(g->data()->at(0)->key, 0.0);
      QVERIFY(g->data()->at(1)->key >= 19.9);
      QCOMPARE(g->data()->at(0)->value, g->data()->at(1)->value);
    }
    QCOMPARE(lower->data()->at(0)->value, -780.0);
    QCOMPARE(upper->data()->at(0)->value, 780.0);
    // Both limits and u are in view.
    QVERIFY(plot.controlPlot()->yAxis->range().contains(-780.0));
    QVERIFY(plot.controlPlot()->yAxis->range().contains(780.0));
    // The first 40 samples saturated: one shaded band of 40 sample times.
    QCOMPARE(plot.saturationBandCount(0), 1);
    QVERIFY(std::abs(plot.saturatedTime(0) - 40 * 0.055) < 1e-9);
    QCOMPARE(plot.graphCount(), 6);
  }

  // Kept runs stay, each with its colour and its name in the legend; a new live run joins them.
  void keepsRunsOverlaidWithNamedLegendEntries() {
    StepResponsePlot plot;
    plot.beginRun("Run 1", 20.0, -780.0, 780.0);
    const std::vector<Sample> a = response(364, 0.055, -780.0, 40);
    plot.appendSamples(a);
    plot.finishRun("Run 1: Kp -1.5, Ki -8, none");
    QVERIFY(!plot.hasLiveRun());
    plot.beginRun("Run 2: Kp -1.5, Ki -8, clamp", 10.0, -700.0, 0.0);
    const std::vector<Sample> b = response(182, 0.055, -700.0, 5);
    plot.appendSamples(b);
    plot.finishRun();
    QCOMPARE(plot.runCount(), 2);
    QCOMPARE(plot.pointCount(0), 364);
    QCOMPARE(plot.pointCount(1), 182);
    QCOMPARE(plot.graphCount(), 12);
    QVERIFY(plot.runColour(0) != plot.runColour(1));
    QCOMPARE(plot.outputGraph(1)->pen().color(), plot.runColour(1));
    QCOMPARE(plot.lowerLimitGraph(1)->data()->at(0)->value, -700.0);
    QCOMPARE(plot.upperLimitGraph(1)->data()->at(0)->value, 0.0);
    const QStringList names = plot.legendNames();
    QVERIFY2(names.contains("Run 1: Kp -1.5, Ki -8, none"), qPrintable(names.join(" | ")));
    QVERIFY(names.contains("Run 2: Kp -1.5, Ki -8, clamp"));
    QVERIFY(names.contains("Setpoint r (dashed)"));
    QVERIFY(names.contains("Limits (dash-dot)"));
    QVERIFY(names.contains("Saturated (shaded)"));
    QCOMPARE(plot.outputPlot()->legend->itemCount(), 3);  // two runs and the setpoint key
    // The time axis now spans the longest kept run.
    QVERIFY(std::abs(plot.outputPlot()->xAxis->range().upper - 363 * 0.055) < 1e-9);

    // Hiding the unlimited output drops it and its legend key.
    plot.setShowUnlimited(false);
    QVERIFY(!plot.unlimitedGraph(0)->visible());
    QVERIFY(!plot.legendNames().contains("Controller output before the limit (dotted)"));
    plot.setShowUnlimited(true);
    QVERIFY(plot.legendNames().contains("Controller output before the limit (dotted)"));

    // A run that recorded nothing is discarded; clearing removes everything.
    plot.beginRun("Run 3", 10.0, -700.0, 700.0);
    plot.discardLiveRun();
    QCOMPARE(plot.runCount(), 2);
    QCOMPARE(plot.graphCount(), 12);
    plot.clearRuns();
    QCOMPARE(plot.runCount(), 0);
    QCOMPARE(plot.graphCount(), 0);
    QVERIFY(plot.legendNames().isEmpty());
  }

  void noLinesForAnInfiniteLimit() {
    StepResponsePlot plot;
    plot.beginRun("free", 5.0, -INFINITY, INFINITY);
    QVERIFY(!plot.lowerLimitGraph(0));
    QVERIFY(!plot.upperLimitGraph(0));
    QCOMPARE(plot.graphCount(), 4);
  }

  void exportsPngPdfSvg() {
    QTemporaryDir dir;
    StepResponsePlot plot;
    plot.resize(700, 500);
    plot.beginRun("Run 1", 20.0, -780.0, 780.0);
    const std::vector<Sample> s = response(100, 0.055, -780.0, 10);
    plot.appendSamples(s);
    plot.finishRun();
    for (const char* suffix : {"png", "pdf", "svg"}) {
      const QString path = dir.filePath(QStringLiteral("step.") + suffix);
      const Status st = plot.exportTo(path, 700, 500);
      QVERIFY2(st.ok(), st.message().c_str());
      QVERIFY(QFileInfo(path).size() > 1000);
    }
    QImage image(dir.filePath("step.png"));
    QCOMPARE(image.size(), QSize(700, 500));
    QVERIFY(!plot.exportTo(dir.filePath("step.bmp")).ok());
  }
};

QTEST_MAIN(TestStepResponsePlot)
#include "test_step_response_plot.moc"
