// The training plot; and the ANFIS widgets (issue 20: out of the ANFIS dock) on their own, as
// the ANFIS dock's training and editing show them.
#include <qcustomplot.h>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTableWidget>
#include <QtTest>

#include "anfis/anfis_tables.h"
#include "anfis/membership_editor.h"
#include "plot/training_plot.h"

using namespace airmotor;

namespace {

void sendMouse(QWidget* w, QEvent::Type type, QPointF at, Qt::MouseButtons buttons) {
  QMouseEvent e(type, at, w->mapToGlobal(at), Qt::LeftButton, buttons, Qt::NoModifier);
  QApplication::sendEvent(w, &e);
}

Membership membershipOf(MembershipKind kind, std::array<double, 4> p) {
  Membership m;
  m.kind = kind;
  m.p = p;
  return m;
}

}  // namespace

class TestTrainingPlot : public QObject {
  Q_OBJECT

 private slots:
  void onePointPerEpochOnLogAxes() {
    TrainingPlot plot;
    for (int epoch = 1; epoch <= 25; ++epoch) {
      EpochRecord e;
      e.epoch = epoch;
      e.trainMse = 1.0 / epoch;
      e.validationMse = epoch <= 20 ? 2.0 / epoch : -1.0;  // validation stops reporting
      e.mu = 1e-3 * std::pow(10.0, epoch % 3);
      e.gradientNorm = 0.0;  // a log axis cannot show 0: floored, not dropped
      plot.addEpoch(e);
    }
    QCOMPARE(plot.trainGraph()->data()->size(), 25);
    QCOMPARE(plot.validationGraph()->data()->size(), 20);
    QCOMPARE(plot.stepGraph()->data()->size(), 25);
    QCOMPARE(plot.gradientGraph()->data()->size(), 25);
    QVERIFY(plot.gradientGraph()->data()->at(0)->value > 0);
    QCustomPlot* p = plot.customPlot();
    QCOMPARE(p->axisRect(0)->axis(QCPAxis::atLeft)->scaleType(), QCPAxis::stLogarithmic);
    QCOMPARE(p->axisRect(1)->axis(QCPAxis::atBottom)->label(), QString("Epoch"));
    QVERIFY(p->axisRect(0)->axis(QCPAxis::atBottom)->range().upper >= 25);
    plot.setStepLabel("learning rate");
    QCOMPARE(plot.stepGraph()->name(), QString("learning rate"));
    plot.clear();
    QCOMPARE(plot.trainGraph()->data()->size(), 0);
  }

  // Dragging a Gaussian's centre handle moves its centre by the pointer's offset in data
  // coordinates and leaves its width and the other MFs alone; the drag is reported as one start,
  // the MF at each move and one end. A press away from every handle grabs nothing.
  void membershipEditorDragsAGaussiansCentre() {
    MembershipEditor editor;
    editor.resize(500, 320);
    editor.setInputCount(1);
    const Membership gauss = membershipOf(MembershipKind::Gauss, {0.5, 1.0, 0.0, 0.0});
    const Membership triangle = membershipOf(MembershipKind::Triangle, {2.0, 3.0, 4.0, 0.0});
    editor.setInput(0, {{gauss, triangle}, 0.0, 5.0, QStringLiteral("x (V)")});
    editor.show();
    QVERIFY(QTest::qWaitForWindowExposed(&editor));
    QCustomPlot* plot = editor.plot(0);
    QCOMPARE(editor.plotCount(), 1);
    QCOMPARE(plot->graphCount(), 2);
    QCOMPARE(plot->xAxis->label(), QString("x (V)"));
    QCOMPARE(plot->itemCount(), 5);  // the Gaussian's 2 handles and the triangle's 3

    QSignalSpy started(&editor, &MembershipEditor::dragStarted);
    QSignalSpy edited(&editor, &MembershipEditor::membershipEdited);
    QSignalSpy finished(&editor, &MembershipEditor::dragFinished);
    const QPointF from = editor.handlePosition(0, 0, 0);
    const QPointF to = from + QPointF(30, -10);
    sendMouse(plot, QEvent::MouseButtonPress, from, Qt::LeftButton);
    sendMouse(plot, QEvent::MouseMove, to, Qt::LeftButton);
    sendMouse(plot, QEvent::MouseButtonRelease, to, Qt::NoButton);
    const double dx = plot->xAxis->pixelToCoord(to.x()) - plot->xAxis->pixelToCoord(from.x());
    const Membership& moved = editor.memberships(0)[0];
    QVERIFY2(std::abs(moved.p[1] - (1.0 + dx)) < 1e-9,
             qPrintable(QString("centre %1, expected %2").arg(moved.p[1]).arg(1.0 + dx)));
    QVERIFY(dx > 0.0);
    QCOMPARE(moved.p[0], 0.5);
    QCOMPARE(editor.memberships(0)[1].p, triangle.p);
    QCOMPARE(started.size(), 1);
    QCOMPARE(started.first(), QVariantList({0, 0}));
    QCOMPARE(edited.size(), 1);
    QCOMPARE(edited.first().at(2).value<Membership>().p, moved.p);
    QCOMPARE(finished.size(), 1);
    QCOMPARE(finished.first(), QVariantList({0, 0}));
    // The handle follows the MF.
    QVERIFY(std::abs(editor.handlePosition(0, 0, 0).x() - to.x()) < 1e-6);

    const QPointF nowhere(plot->xAxis->coordToPixel(4.8), plot->yAxis->coordToPixel(0.9));
    sendMouse(plot, QEvent::MouseButtonPress, nowhere, Qt::LeftButton);
    sendMouse(plot, QEvent::MouseMove, nowhere + QPointF(20, 0), Qt::LeftButton);
    sendMouse(plot, QEvent::MouseButtonRelease, nowhere + QPointF(20, 0), Qt::NoButton);
    QCOMPARE(started.size(), 1);
    QCOMPARE(edited.size(), 1);
    QCOMPARE(finished.size(), 1);
  }

  // The tables show every MF and rule; a typed parameter is reported by input and MF, not row.
  void anfisTablesReportATypedParameterByInputAndMf() {
    Result<Anfis> grid = Anfis::grid({2, 2}, MembershipKind::GBell, Eigen::Vector2d(0.0, -1.0),
                                     Eigen::Vector2d(1.0, 1.0));
    QVERIFY(grid.ok());
    const Anfis& anfis = *grid;
    AnfisTables tables;
    tables.setAnfis(&anfis);
    QCOMPARE(tables.membershipTable()->rowCount(), 4);
    QCOMPARE(tables.ruleTable()->rowCount(), anfis.ruleCount());
    QCOMPARE(tables.ruleTable()->columnCount(), 5);  // 2 MFs, 2 coefficients and r
    QSignalSpy typed(&tables, &AnfisTables::parameterTyped);
    tables.membershipTable()->item(3, 4)->setText("0.25");  // input 2's second MF, its c
    QCOMPARE(typed.size(), 1);
    QCOMPARE(typed.first(), QVariantList({1, 1, 2, QString("0.25")}));
    tables.setAnfis(nullptr);
    QCOMPARE(tables.membershipTable()->rowCount(), 0);
    QCOMPARE(typed.size(), 1);
  }
};

QTEST_MAIN(TestTrainingPlot)
#include "test_training_plot.moc"
