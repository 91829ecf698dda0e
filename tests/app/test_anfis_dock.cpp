// The ANFIS dock (issue 6): a handle dragged with the mouse changes the membership function,
// undo restores it, the fit follows every edit, refit consequents is undoable.
#include <qcustomplot.h>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableWidget>
#include <QUndoStack>
#include <QtTest>

#include "anfis/anfis_surface.h"
#include "anfis/anfis_tables.h"
#include "docks/anfis_dock.h"
#include "simulator_record.h"
#include "train/fit.h"

using namespace airmotor;
using airmotor::test::simulatorRecord;

namespace {

void mouse(QWidget* w, QEvent::Type type, QPointF at, Qt::MouseButtons buttons) {
  QMouseEvent e(type, at, w->mapToGlobal(at), Qt::LeftButton, buttons, Qt::NoModifier);
  QApplication::sendEvent(w, &e);
}

}  // namespace

class TestAnfisDock : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void dragUndoAndRefit() {
    const TimeSeries data = simulatorRecord(600);
    FitOptions o;
    o.model = ModelKind::Anfis;
    o.algorithm = Algorithm::Hybrid;
    o.epochs = 10;
    Result<FitResult> fit = fitModel(data.slice(0, 300), nullptr, o);
    QVERIFY(fit.ok());
    AnfisDock dock;
    dock.resize(700, 1400);
    dock.setData(data, 0.5);
    dock.addModel("anfis", std::shared_ptr<const Model>(std::move(fit->model)));
    dock.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dock));
    QCOMPARE(dock.plotCount(), 4);
    QCOMPARE(dock.parameterTable()->rowCount(), 8);  // 2 MFs on each of 4 regressors
    // Issue 23: the regressors by name, each parameter named, the rules as sentences.
    QCOMPARE(dock.parameterTable()->item(0, 0)->text(), QStringLiteral("y(k-1)"));
    QCOMPARE(dock.parameterTable()->item(0, 2)->toolTip(), QStringLiteral("a (half width)"));
    auto* tables = dock.findChild<AnfisTables*>();
    QVERIFY(tables);
    const QStringList rules = tables->rulesText().split('\n');
    QCOMPARE(rules.size(), 16);
    QVERIFY2(rules[0].startsWith("Rule 1: If y(k-1) is MF1 and y(k-2) is MF1 and u(k-1) is MF1 "
                                 "and u(k-2) is MF1 then y(k) = "),
             qPrintable(rules[0]));
    QCOMPARE(tables->ruleTable()->horizontalHeaderItem(4)->text(), QStringLiteral("× y(k-1)"));
    // The surface (issue 23): the output over y(k-1) and y(k-2), u(k-1) and u(k-2) at the middle
    // of their ranges, cell by cell the model's own evaluate().
    auto* surface = dock.findChild<AnfisSurface*>();
    QVERIFY(surface);
    QCOMPARE(surface->across(), 0);
    QCOMPARE(surface->up(), 1);
    QVERIFY(surface->plot()->xAxis->label().startsWith("y(k-1)"));
    QCOMPARE(surface->map()->data()->keySize(), AnfisSurface::kGrid);
    {
      const Anfis& a = dock.model()->anfis();
      double x[4];
      for (int k = 0; k < 4; ++k)
        x[k] = 0.5 * (a.rangeLow()(k) + a.rangeHigh()(k));
      surface->setInputs(2, 0);  // u(k-1) across, y(k-1) up
      QVERIFY2(surface->heldText().contains("y(k-2)") && surface->heldText().contains("u(k-2)") &&
                   !surface->heldText().contains("u(k-1)"),
               qPrintable(surface->heldText()));
      QVERIFY(surface->plot()->yAxis->label().startsWith("y(k-1)"));
      x[2] =
          a.rangeLow()(2) + 10.0 / (AnfisSurface::kGrid - 1) * (a.rangeHigh()(2) - a.rangeLow()(2));
      x[0] =
          a.rangeLow()(0) + 50.0 / (AnfisSurface::kGrid - 1) * (a.rangeHigh()(0) - a.rangeLow()(0));
      QVERIFY(std::abs(surface->map()->data()->cell(10, 50) - a.evaluate(x)) <=
              1e-9 * (1.0 + std::abs(a.evaluate(x))));
      QVERIFY(surface->map()->data()->cell(10, 50) != surface->map()->data()->cell(50, 10));
    }
    QVERIFY(dock.plot(0)->graphCount() == 2 && !dock.plot(0)->xAxis->label().isEmpty());
    QVERIFY(dock.fitText().contains("one step ahead"));
    const QString fitBefore = dock.fitText();

    // Drag the centre of input 1's first bell 40 pixels to the right.
    QCustomPlot* plot = dock.plot(0);
    // The plot laid out with the handle on it (issue 20, item 6: a state, not a sleep).
    QTRY_VERIFY(plot->axisRect()->rect().contains(dock.handlePosition(0, 0, 0).toPoint()));
    const double c0 = dock.model()->anfis().memberships()[0][0].p[2];
    const QPointF from = dock.handlePosition(0, 0, 0);
    const QPointF to = from + QPointF(40, 0);
    mouse(plot, QEvent::MouseButtonPress, from, Qt::LeftButton);
    mouse(plot, QEvent::MouseMove, from + QPointF(20, 0), Qt::LeftButton);
    mouse(plot, QEvent::MouseMove, to, Qt::LeftButton);
    mouse(plot, QEvent::MouseButtonRelease, to, Qt::NoButton);
    const double c1 = dock.model()->anfis().memberships()[0][0].p[2];
    const double expected = plot->xAxis->pixelToCoord(to.x());
    QVERIFY2(std::abs(c1 - expected) < 1e-9 * std::max(1.0, std::abs(expected)),
             qPrintable(QString("%1 -> %2, expected %3").arg(c0).arg(c1).arg(expected)));
    QVERIFY(c1 > c0);
    QCOMPARE(dock.undoStack()->count(), 1);
    QVERIFY(dock.fitText() != fitBefore);
    // The table shows the new centre.
    QCOMPARE(dock.parameterTable()->item(0, 4)->text().toDouble(),
             QString::number(c1, 'g', 6).toDouble());

    dock.undoStack()->undo();
    QCOMPARE(dock.model()->anfis().memberships()[0][0].p[2], c0);
    QCOMPARE(dock.fitText(), fitBefore);
    dock.undoStack()->redo();
    QCOMPARE(dock.model()->anfis().memberships()[0][0].p[2], c1);

    // Typing a width into the table, then refitting the consequents: both undoable.
    const QString fitBeforeTyping = dock.fitText();
    dock.parameterTable()->item(1, 2)->setText("5");
    QCOMPARE(dock.model()->anfis().memberships()[0][1].p[0], 5.0);
    QCOMPARE(dock.undoStack()->count(), 2);
    // The fit follows the typed width (the dock refreshes on its next event-loop turn).
    QTRY_VERIFY(dock.fitText() != fitBeforeTyping);
    const Eigen::VectorXd consequents = dock.model()->anfis().consequentParameters();
    QVERIFY(dock.refitConsequents());
    QVERIFY(dock.model()->anfis().consequentParameters() != consequents);
    QCOMPARE(dock.undoStack()->count(), 3);
    dock.undoStack()->undo();
    QVERIFY(dock.model()->anfis().consequentParameters() == consequents);
    // An invalid width is refused and changes nothing.
    dock.parameterTable()->item(1, 2)->setText("-1");
    QCOMPARE(dock.model()->anfis().memberships()[0][1].p[0], 5.0);
    QCOMPARE(dock.undoStack()->index(), 2);  // no edit pushed: the undone refit is still redoable
    QCOMPARE(dock.undoStack()->count(), 3);
    QVERIFY2(dock.fitText().startsWith("Not a valid value"), qPrintable(dock.fitText()));
    // The table takes the refused text back on the next event-loop turn.
    QTRY_COMPARE(dock.parameterTable()->item(1, 2)->text().toDouble(), 5.0);

    // Continue hybrid training on a worker thread: the GUI stays live, the result is one edit.
    const Eigen::VectorXd beforeTraining = dock.model()->parameters();
    const int edits = dock.undoStack()->index();
    QSignalSpy finished(&dock, &AnfisDock::trainingFinished);
    QVERIFY(dock.continueTraining(30));
    QVERIFY(dock.isTraining());
    QVERIFY(!dock.continueTraining(30));  // one at a time
    QVERIFY(finished.wait(60000));
    QCOMPARE(finished.first().first().toBool(), true);
    QVERIFY(dock.model()->parameters() != beforeTraining);
    QCOMPARE(dock.undoStack()->index(), edits + 1);
    QVERIFY(dock.fitText().contains("best checking epoch"));
    dock.undoStack()->undo();
    QVERIFY(dock.model()->parameters() == beforeTraining);
  }
};

QTEST_MAIN(TestAnfisDock)
#include "test_anfis_dock.moc"
