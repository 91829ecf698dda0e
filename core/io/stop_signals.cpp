#include "io/stop_signals.h"

#include <atomic>
#include <cassert>
#include <chrono>
#include <csignal>

namespace airmotor {

namespace {

constexpr int kStopSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};

// What the handler may touch: a lock-free atomic, nothing else.
std::atomic<int> pendingStopSignal{0};
std::atomic<bool> stopSignalsInstalled{false};
static_assert(std::atomic<int>::is_always_lock_free);

struct sigaction stopSignalPrevious[std::size(kStopSignals)];
struct sigaction stopSignalPreviousPipe;

extern "C" void takeStopSignal(int signal) {
  int expected = 0;
  pendingStopSignal.compare_exchange_strong(expected, signal);
}

}  // namespace

std::string stopSignalName(int signal) {
  switch (signal) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    case SIGHUP:
      return "SIGHUP";
    case SIGQUIT:
      return "SIGQUIT";
    default:
      return "signal " + std::to_string(signal);
  }
}

StopSignals::StopSignals(std::function<void(int)> onSignal) : onSignal_(std::move(onSignal)) {
  [[maybe_unused]] const bool first = !stopSignalsInstalled.exchange(true);
  assert(first && "one StopSignals at a time");
  pendingStopSignal = 0;
  struct sigaction take {};
  take.sa_handler = takeStopSignal;
  sigemptyset(&take.sa_mask);
  take.sa_flags = SA_RESTART;  // blocking calls go on; the loop sees the request between samples
  for (std::size_t i = 0; i < std::size(kStopSignals); ++i)
    sigaction(kStopSignals[i], &take, &stopSignalPrevious[i]);
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGPIPE, &ignore, &stopSignalPreviousPipe);
  watcher_ = std::jthread([this](std::stop_token done) {
    while (!done.stop_requested()) {
      if (const int s = pendingStopSignal.load(); s != 0 && received_ == 0) {
        received_ = s;
        stop_.request_stop();
        if (onSignal_) onSignal_(s);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  });
}

StopSignals::~StopSignals() {
  watcher_.request_stop();
  watcher_.join();
  for (std::size_t i = 0; i < std::size(kStopSignals); ++i)
    sigaction(kStopSignals[i], &stopSignalPrevious[i], nullptr);
  sigaction(SIGPIPE, &stopSignalPreviousPipe, nullptr);
  stopSignalsInstalled = false;
}

std::string StopSignals::receivedName() const {
  return received_ == 0 ? std::string() : stopSignalName(received_);
}

}  // namespace airmotor
