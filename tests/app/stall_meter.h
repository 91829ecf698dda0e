#pragma once
// What a user feels as the window freezing: the longest gap between the ticks of a 5 ms timer on
// the GUI thread (issue 21, item 4). tests/app/test_event_loop.cpp bounds it, tests/bench/
// bench_gui.cpp reports it.

#include <QElapsedTimer>
#include <QTimer>
#include <algorithm>

namespace airmotor::test {

// The longest gap between two ticks of a 5 ms timer while `work` runs: what a user feels as
// the window freezing.
class StallMeter {
 public:
  StallMeter() {
    timer_.setTimerType(Qt::PreciseTimer);
    timer_.setInterval(5);
    QObject::connect(&timer_, &QTimer::timeout, [this] {
      const qint64 now = clock_.nsecsElapsed();
      if (now - last_ > worst_) {
        worst_ = now - last_;
        worstAt_ = last_;
      }
      last_ = now;
      ++ticks_;
    });
  }
  void start() {
    worst_ = 0;
    ticks_ = 0;
    clock_.start();
    last_ = 0;
    timer_.start();
  }
  /// Ends the measurement: the time since the last tick counts as a gap too.
  void stop() {
    timer_.stop();
    const qint64 now = clock_.nsecsElapsed();
    if (now - last_ > worst_) {
      worst_ = now - last_;
      worstAt_ = last_;
    }
  }
  double worstMs() const { return double(worst_) / 1e6; }
  /// When the longest gap began, s after start().
  double worstAt() const { return double(worstAt_) / 1e9; }
  long ticks() const { return ticks_; }

 private:
  QTimer timer_;
  QElapsedTimer clock_;
  qint64 last_ = 0, worst_ = 0, worstAt_ = 0;
  long ticks_ = 0;
};

}  // namespace airmotor::test
