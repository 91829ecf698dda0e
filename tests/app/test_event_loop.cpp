// The window never freezes (issue 21, item 4): while it trains, validates, acquires and runs the
// control loop, at 1600x1000 with a 10,000-sample record on display, the longest gap between the
// ticks of a 5 ms timer on the GUI thread stays under 50 ms. Other processes on the machine only
// lengthen gaps, so each phase runs three times and the shortest of the three longest gaps is
// the window's own; all three are in the message.
#include <QSignalSpy>
#include <QtTest>
#include <functional>

#include "docks/acquisition_dock.h"
#include "docks/control_dock.h"
#include "docks/training_dock.h"
#include "docks/validation_dock.h"
#include "simulator_record.h"
#include "stall_meter.h"
#include "workbench/main_window.h"

using namespace airmotor;

namespace {

constexpr double kLongestGapMs = 50.0;
constexpr int kSamples = 10000;

}  // namespace

class TestEventLoop : public QObject {
  Q_OBJECT

  // Runs `phase` (which starts the work and returns the spy its end signals on) three times
  // and fails when even the best of the three let the event loop stall for kLongestGapMs.
  void bound(const char* what, const std::function<QSignalSpy*()>& phase) {
    test::StallMeter meter;
    QStringList gaps;
    double best = 1e9;
    for (int i = 0; i < 3; ++i) {
      meter.start();
      std::unique_ptr<QSignalSpy> ended(phase());
      QVERIFY2(ended, what);
      QTRY_VERIFY_WITH_TIMEOUT(ended->count() > 0, 120000);
      meter.stop();
      best = std::min(best, meter.worstMs());
      gaps << QString::number(meter.worstMs(), 'f', 1);
    }
    QVERIFY2(best < kLongestGapMs, qPrintable(QStringLiteral("%1: the longest gaps were %2 ms")
                                                  .arg(QLatin1String(what), gaps.join(", "))));
    qInfo("%s: longest gaps %s ms", what, qPrintable(gaps.join(", ")));
  }

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    window_ = std::make_unique<MainWindow>();
    window_->resize(1600, 1000);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    window_->showDataSet(test::simulatorRecord(kSamples), QStringLiteral("sim 10k.csv"));
    window_->controlDock()->setRunFolder(dir_.path());
    window_->acquisitionDock()->setRecordFolder(dir_.path());
  }
  void cleanupTestCase() { window_.reset(); }

  void training() {
    TrainingDock* training = window_->trainingDock();
    FitOptions o = training->options();
    o.hidden = {15};
    o.epochs = 60;
    o.holdout = 0.0;  // every epoch, no early stop
    training->setOptions(o);
    bound("training", [training]() -> QSignalSpy* {
      auto* spy = new QSignalSpy(training, &TrainingDock::trainingFinished);
      return training->train() ? spy : (delete spy, nullptr);
    });
  }

  void validation() {
    ValidationDock* validation = window_->validationDock();
    QVERIFY(validation->modelCount() > 0);
    bound("validation", [validation]() -> QSignalSpy* {
      auto* spy = new QSignalSpy(validation, &ValidationDock::validationFinished);
      return validation->validate() ? spy : (delete spy, nullptr);
    });
  }

  void acquisition() {
    AcquisitionDock* acquisition = window_->acquisitionDock();
    acquisition->setPlant(QStringLiteral("sim:low"));
    acquisition->setTiming(0.055, 0.055 * kSamples, false);
    bound("acquisition", [acquisition]() -> QSignalSpy* {
      auto* spy = new QSignalSpy(acquisition, &AcquisitionDock::recordFinished);
      return acquisition->start() ? spy : (delete spy, nullptr);
    });
  }

  void control() {
    ControlDock* control = window_->controlDock();
    QVERIFY(control->setPlant(QStringLiteral("sim:low")));
    control->setPaced(false);
    control->setGains(-1.5, -8.0);
    control->setSetpoint(200.0);
    control->setLimit(QStringLiteral("780"));
    control->setDuration(60.0);
    bound("control", [control]() -> QSignalSpy* {
      auto* spy = new QSignalSpy(control, &ControlDock::runFinished);
      return control->start() ? spy : (delete spy, nullptr);
    });
  }

 private:
  QTemporaryDir dir_;
  std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(TestEventLoop)
#include "test_event_loop.moc"
