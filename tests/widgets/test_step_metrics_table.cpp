// The step-metrics table of the Control dock (widgets/plot/step_metrics_table.h): headers in the
// plant's units, exact values behind the shown digits, a never-reached time as a dash, gains
// changed during a run as start→end, and the tab-separated copy.
#include <QApplication>
#include <QScrollBar>
#include <QtTest>
#include <cmath>
#include <limits>

#include "plot/step_metrics_table.h"

using namespace airmotor;

class TestStepMetricsTable : public QObject {
  Q_OBJECT

 private slots:
  // Issue 23: the run's name stays in view while the metrics scroll sideways: a view over the
  // first column, the same rows and selection, its width the column's.
  void theFirstColumnStaysInViewWhenScrolledSideways() {
    StepMetricsTable table;
    table.setUnits({"u", "counts", -2048, 2047}, {"y", "rev/min", 0, 750});
    for (int i = 1; i <= 30; ++i) {
      StepMetricsRow row;
      row.name = QString("Run %1").arg(i);
      row.plant = "sim:low";
      row.end = "completed";
      table.addRun(row);
    }
    table.resize(360, 200);
    table.show();
    QVERIFY(QTest::qWaitForWindowExposed(&table));
    auto* frozen = table.findChild<QTableView*>(QStringLiteral("frozenColumn"));
    QVERIFY(frozen);
    QVERIFY(frozen->isVisible());
    QCOMPARE(frozen->model(), table.model());
    QCOMPARE(frozen->selectionModel(), table.selectionModel());
    QCOMPARE(frozen->width(), table.columnWidth(0));
    for (int c = 1; c < table.columnCount(); ++c)
      QVERIFY(frozen->isColumnHidden(c));
    // Scrolled to the far right and down: the overlay still shows the first column, at the
    // table's rows.
    table.horizontalScrollBar()->setValue(table.horizontalScrollBar()->maximum());
    table.verticalScrollBar()->setValue(table.verticalScrollBar()->maximum());
    QVERIFY(table.horizontalScrollBar()->value() > 0);
    QCOMPARE(frozen->verticalScrollBar()->value(), table.verticalScrollBar()->value());
    QCOMPARE(frozen->geometry().left(), table.frameWidth());
    const QModelIndex last = table.model()->index(29, 0);
    QCOMPARE(frozen->visualRect(last).top(), table.visualRect(last).top());
    QVERIFY(frozen->viewport()->rect().intersects(frozen->visualRect(last)));
    table.selectRow(3);
    QVERIFY(frozen->selectionModel()->isRowSelected(3, {}));
  }

  void rowsAndText() {
    StepMetricsTable table;
    table.setUnits({"u", "counts", -2048, 2047}, {"y", "rev/min", 0, 750});
    StepMetricsRow row;
    row.name = "Run 1";
    row.plant = "sim:low";
    row.kp = -0.5;
    row.kpEnd = -1.5;
    row.ki = -3.0;
    row.kiEnd = -3.0;
    row.antiWindup = "none";
    row.limits = {-716.0, -650.0};
    row.setpoint = 200.0;
    row.metrics.overshootPercent = 44.2123456;
    row.metrics.settlingTime = std::numeric_limits<double>::quiet_NaN();
    row.metrics.itae = 47.03;
    row.end = "completed";
    table.addRun(row);
    row.name = "Run 2";
    row.kpEnd = row.kp;
    table.addRun(row);
    QCOMPARE(table.rowCount(), 2);

    const auto column = [&](const QString& start) {
      for (int c = 0; c < table.columnCount(); ++c)
        if (table.horizontalHeaderItem(c)->text().startsWith(start)) return c;
      return -1;
    };
    QVERIFY(column("Setpoint (rev/min)") >= 0);
    QVERIFY(column("Limits (counts)") >= 0);
    QVERIFY(column("ITAE (rev/min") >= 0);
    const int overshoot = column("Overshoot");
    QVERIFY(overshoot >= 0);
    QCOMPARE(table.item(0, overshoot)->data(Qt::UserRole).toDouble(), 44.2123456);
    QCOMPARE(table.item(0, overshoot)->text(), QString("44.212"));
    QCOMPARE(table.item(0, column("Settling"))->text(), QString("—"));
    QCOMPARE(table.item(0, column("Kp"))->text(), QString("-0.5→-1.5"));
    QCOMPARE(table.item(1, column("Kp"))->text(), QString("-0.5"));
    QCOMPARE(table.item(0, column("Limits"))->text(), QString("-716 .. -650"));

    // The Warning column (issue 23): empty for these rows; a run that never moved and one that
    // oscillates say so.
    const int warning = column("Warning");
    QVERIFY(warning >= 0);
    QCOMPARE(table.item(0, warning)->text(), QString());
    row.name = "Run 3";
    row.metrics.peakResponsePercent = 0.4;
    row.metrics.oscillationAmplitude = 48.5;
    row.metrics.oscillationPeriod = 1.25;
    table.addRun(row);
    QCOMPARE(table.item(2, warning)->text(),
             QString("never reached 10 % of the step (at most 0.4 %); sustained oscillation of "
                     "±48.5 rev/min, period 1.25 s"));
    table.removeRow(2);

    const QStringList lines = table.text().split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 3);
    QCOMPARE(lines[0].split('\t').size(), table.columnCount());
    QVERIFY(lines[1].startsWith("Run 1\tsim:low\t-0.5→-1.5"));
    table.clearRuns();
    QCOMPARE(table.rowCount(), 0);
    QVERIFY(table.horizontalHeaderItem(overshoot) != nullptr);
  }
};

QTEST_MAIN(TestStepMetricsTable)
#include "test_step_metrics_table.moc"
