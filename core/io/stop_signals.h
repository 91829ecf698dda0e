#pragma once

#include <atomic>
#include <functional>
#include <stop_token>
#include <string>
#include <thread>

namespace airmotor {

/// Turns the signals that end a program from outside -- SIGINT (Ctrl-C), SIGTERM (kill, a
/// shutdown), SIGHUP (the terminal or the SSH session went away) and SIGQUIT (Ctrl-\) -- into a
/// stop request for as long as it lives, so that a loop on a rig ends the way a Stop button ends
/// it: after the current sample, with the safe value written (DESIGN.md section 7). SIGPIPE is
/// ignored meanwhile (a failed write is an error, not a death). The previous handlers come back
/// when it is destroyed. One at a time in a process.
///
/// The handler only stores the signal's number; a watcher thread turns it into the stop request
/// (std::stop_source is not async-signal-safe) and calls `onSignal`, on that thread, within
/// about 10 ms. Every further signal is taken the same way (nothing dies half-way through the
/// safe write); the blocking calls of a safe stop are bounded by the device's timeouts.
class StopSignals {
 public:
  explicit StopSignals(std::function<void(int signal)> onSignal = {});
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  std::stop_token token() const { return stop_.get_token(); }
  /// The number of the first signal taken, 0 while none.
  int received() const { return received_; }
  /// "SIGTERM" for the first signal taken; empty while none.
  std::string receivedName() const;

 private:
  std::stop_source stop_;
  std::function<void(int)> onSignal_;
  std::atomic<int> received_{0};
  std::jthread watcher_;
};

/// "SIGINT", "SIGTERM", "SIGHUP", "SIGQUIT"; "signal N" for another.
std::string stopSignalName(int signal);

}  // namespace airmotor
