// The workbench's window as a user loads it (issue 21, item 4): at 1600x1000, with a 10,000-sample
// record on display and ten control runs overlaid, how long each centre view takes to come up
// (View > Data plot ... Control runs) and to redraw after a resize, and the longest gap between
// the ticks of a 5 ms timer on the GUI thread while the window trains, validates, acquires and
// runs the control loop. One JSON line per case; `--quick` for a shorter run.
#include <QApplication>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QThread>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <functional>
#include <vector>

#include "../app/simulator_record.h"
#include "../app/stall_meter.h"
#include "docks/acquisition_dock.h"
#include "docks/control_dock.h"
#include "docks/training_dock.h"
#include "docks/validation_dock.h"
#include "workbench/main_window.h"

using namespace airmotor;
using airmotor::test::StallMeter;

namespace {

// Times every event the GUI thread delivers, so that a stall can be told by its event: the one
// whose own handler (its time less that of the events delivered inside it) took longest since
// the last reset, with its receiver's class and the event's type (QEvent::Type).
class TimedApplication : public QApplication {
 public:
  using QApplication::QApplication;
  bool notify(QObject* receiver, QEvent* event) override {
    if (QThread::currentThread() != thread()) return QApplication::notify(receiver, event);
    const int type = int(event->type());
    const char* cls = receiver->metaObject()->className();
    QElapsedTimer t;
    t.start();
    inner_.push_back(0);
    const bool result = QApplication::notify(receiver, event);
    const qint64 ns = t.nsecsElapsed();
    const qint64 own = ns - inner_.back();
    inner_.pop_back();
    if (!inner_.empty()) inner_.back() += ns;
    if (own > longest_) {
      longest_ = own;
      what_ = QStringLiteral("%1/%2").arg(QLatin1String(cls)).arg(type);
    }
    return result;
  }
  void resetLongest() {
    longest_ = 0;
    what_.clear();
  }
  double longestMs() const { return double(longest_) / 1e6; }
  const QString& longestWhat() const { return what_; }

 private:
  std::vector<qint64> inner_;
  qint64 longest_ = 0;
  QString what_;
};

// Waits (running the event loop) until `spy` has `count` signals; false after `ms`.
bool waitFor(QSignalSpy& spy, int count, int ms = 600000) {
  QElapsedTimer t;
  t.start();
  while (spy.count() < count && t.elapsed() < ms)
    spy.wait(std::max<qint64>(1, std::min<qint64>(1000, ms - t.elapsed())));
  return spy.count() >= count;
}

// Runs the event loop until nothing is pending, then paints the whole window now.
void settle(MainWindow& window) {
  QApplication::processEvents();
  QApplication::sendPostedEvents();
  QApplication::processEvents();
  window.repaint();
}

double msOf(const std::function<void()>& f) {
  QElapsedTimer t;
  t.start();
  f();
  return double(t.nsecsElapsed()) / 1e6;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void stallCase(const char* during, const StallMeter& meter, double seconds, TimedApplication& app) {
  std::printf(
      "{\"bench\":\"gui\",\"case\":\"stall\",\"during\":\"%s\",\"max_gap_ms\":%.1f,"
      "\"max_gap_at_s\":%.2f,\"ticks\":%ld,\"seconds\":%.2f,\"longest_event_ms\":%.1f,"
      "\"longest_event\":\"%s\"}\n",
      during, meter.worstMs(), meter.worstAt(), meter.ticks(), seconds, app.longestMs(),
      qPrintable(app.longestWhat()));
  app.resetLongest();
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  TimedApplication app(argc, argv);
  const bool quick = app.arguments().contains(QStringLiteral("--quick"));
  const int samples = 10000, runs = quick ? 3 : 10, repeats = quick ? 3 : 5;

  MainWindow window;
  window.resize(1600, 1000);
  window.show();
  settle(window);
  window.showDataSet(test::simulatorRecord(samples), QStringLiteral("sim 10k.csv"));
  settle(window);
  StallMeter meter;
  QElapsedTimer phase;

  // Ten control runs (unpaced, 5 s each) overlaid in the Control dock's plot.
  ControlDock* control = window.controlDock();
  control->setPlant(QStringLiteral("sim:low"));
  control->setPaced(false);
  control->setGains(-1.5, -8.0);
  control->setSetpoint(200.0);
  control->setLimit(QStringLiteral("780"));
  control->setDuration(5.0);
  QSignalSpy ran(control, &ControlDock::runFinished);
  app.resetLongest();
  meter.start();
  phase.start();
  for (int i = 0; i < runs; ++i) {
    if (!control->start() || !waitFor(ran, i + 1)) return 1;
  }
  meter.stop();
  stallCase("control", meter, double(phase.elapsed()) / 1e3, app);

  // Training: a 4-15-1 NARX MLP on the 10,000 samples (the Training dock's job).
  TrainingDock* training = window.trainingDock();
  FitOptions o = training->options();
  o.hidden = {15};
  o.epochs = quick ? 30 : 100;
  o.holdout = 0.0;  // every epoch, no early stop
  training->setOptions(o);
  QSignalSpy trained(training, &TrainingDock::trainingFinished);
  window.showCentre(MainWindow::Centre::Data);
  app.resetLongest();
  meter.start();
  phase.start();
  if (!training->train() || !waitFor(trained, 1)) return 1;
  meter.stop();
  stallCase("training", meter, double(phase.elapsed()) / 1e3, app);
  std::printf("{\"bench\":\"gui\",\"case\":\"trained\",\"epochs\":%d}\n",
              training->models().back().summary.epochs);

  // Validation of that model on the record: OSA, free run, the five correlation tests, plots.
  ValidationDock* validation = window.validationDock();
  QSignalSpy validated(validation, &ValidationDock::validationFinished);
  app.resetLongest();
  meter.start();
  phase.start();
  if (!validation->validate() || !waitFor(validated, 1)) return 1;
  meter.stop();
  stallCase("validation", meter, double(phase.elapsed()) / 1e3, app);

  // Acquisition: 10,000 samples of the simulator, unpaced, drawn live as they arrive.
  AcquisitionDock* acquisition = window.acquisitionDock();
  acquisition->setPlant(QStringLiteral("sim:low"));
  acquisition->setTiming(0.055, 0.055 * samples, false);
  QSignalSpy acquired(acquisition, &AcquisitionDock::recordFinished);
  app.resetLongest();
  meter.start();
  phase.start();
  if (!acquisition->start() || !waitFor(acquired, 1)) return 1;
  meter.stop();
  stallCase("acquisition", meter, double(phase.elapsed()) / 1e3, app);
  window.showDataSet(test::simulatorRecord(samples), QStringLiteral("sim 10k.csv"));
  settle(window);

  // Each centre view: coming up (a View menu switch) and redrawing after a window resize.
  const std::pair<const char*, MainWindow::Centre> views[] = {
      {"data", MainWindow::Centre::Data},
      {"validation", MainWindow::Centre::Validation},
      {"anfis", MainWindow::Centre::Anfis},
      {"control", MainWindow::Centre::Control},
  };
  for (const auto& [name, centre] : views) {
    std::vector<double> show, resize;
    for (int r = 0; r < repeats; ++r) {
      window.showCentre(MainWindow::Centre(
          (int(centre) + 1) % 4));  // from another view, so that the switch does something
      settle(window);
      show.push_back(msOf([&] {
        window.showCentre(centre);
        settle(window);
      }));
      resize.push_back(msOf([&] {
        window.resize(r % 2 ? 1600 : 1500, r % 2 ? 1000 : 940);
        settle(window);
      }));
    }
    std::printf(
        "{\"bench\":\"gui\",\"case\":\"redraw\",\"view\":\"%s\",\"width\":1600,\"height\":1000,"
        "\"samples\":%d,\"control_runs\":%d,\"switch_ms\":%.1f,\"resize_ms\":%.1f}\n",
        name, samples, control->runCount(), median(show), median(resize));
    std::fflush(stdout);
  }
  window.resize(1600, 1000);
  settle(window);
  return 0;
}
