#include <qcustomplot.h>
#include <QtTest>

#include "plot/training_plot.h"

using namespace airmotor;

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
};

QTEST_MAIN(TestTrainingPlot)
#include "test_training_plot.moc"
