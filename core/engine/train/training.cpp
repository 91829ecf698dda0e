#include "train/training.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "train/training_support.h"

namespace airmotor {

const char* stopReasonName(StopReason reason) {
  switch (reason) {
    case StopReason::MaxEpochs:
      return "max_epochs";
    case StopReason::Goal:
      return "goal";
    case StopReason::MinGradient:
      return "min_gradient";
    case StopReason::MaxMu:
      return "max_mu";
    case StopReason::ValidationChecks:
      return "validation_checks";
    case StopReason::Cancelled:
      return "cancelled";
    case StopReason::NumericalFailure:
      return "numerical_failure";
    case StopReason::Solved:
      return "solved";
    case StopReason::MinStep:
      return "min_step";
    case StopReason::MaxEvaluations:
      return "max_evaluations";
    case StopReason::InvalidOptions:
      return "invalid_options";
  }
  return "unknown";
}

bool trainingFailed(StopReason reason) {
  return reason == StopReason::NumericalFailure || reason == StopReason::InvalidOptions;
}

int resolveThreads(int requested) {
  if (requested > 0) return requested;
  const int hardware = static_cast<int>(std::thread::hardware_concurrency());
  return std::clamp(hardware, 1, kMaxPartitions);
}

// ---- WorkerTeam ---------------------------------------------------------------------------------

namespace {

// How long a member polls for the next run (or the caller for the last member) before it
// sleeps on a condition variable. An epoch on a small data set is a fraction of a millisecond;
// a futex wake-up on these virtual machines costs tens of microseconds each way.
constexpr auto kSpinTime = std::chrono::microseconds(200);

inline void cpuRelax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#else
  std::this_thread::yield();
#endif
}

// How often the team looks again at whether the machine has cores to spare.
constexpr auto kLoadCheckInterval = std::chrono::milliseconds(20);

// Whether the machine has a core for each runnable thread: Linux's count of runnable threads
// (/proc/loadavg's fourth field, "running/total") against the cores, with one thread of slack
// while the team polls (its polling member is one of them), none while it does not, so that a
// single other program that runs now and then does not make it switch back and forth. Without
// a core to spare, a polling member takes the core that the member it waits for (or another
// program) needs (issue 21, item 3). True where there is no such count.
bool coresToSpare(bool polling) {
  std::FILE* f = std::fopen("/proc/loadavg", "r");
  if (!f) return true;
  double one = 0.0, five = 0.0, fifteen = 0.0;
  int running = 0, total = 0;
  const int got = std::fscanf(f, "%lf %lf %lf %d/%d", &one, &five, &fifteen, &running, &total);
  std::fclose(f);
  if (got != 5) return true;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return running <= cores + (polling ? 1 : 0);
}

// Polls `done` for up to kSpinTime (not at all when `poll` is false); whether it became true.
template <typename Predicate>
bool spinUntil(Predicate done, bool poll = true) {
  if (!poll) return done();
  const auto deadline = std::chrono::steady_clock::now() + kSpinTime;
  for (;;) {
    for (int i = 0; i < 64; ++i) {
      if (done()) return true;
      cpuRelax();
    }
    if (std::chrono::steady_clock::now() >= deadline) return done();
  }
}

}  // namespace

struct WorkerTeam::State {
  std::mutex mutex;
  std::condition_variable start;
  std::condition_variable done;
  const std::function<void(int)>* task = nullptr;
  // Written under the mutex (so that a sleeping member cannot miss a change), read lock-free
  // while polling.
  std::atomic<std::uint64_t> generation{0};
  std::atomic<int> pending{0};
  std::atomic<bool> quit{false};
  // Whether members and the caller poll before they sleep, and members take part at all: off
  // while the machine has more runnable threads than cores (coresToSpare), looked at again
  // every kLoadCheckInterval by the caller.
  std::atomic<bool> poll{true};
  std::chrono::steady_clock::time_point loadChecked{};
  std::exception_ptr error;
  std::vector<std::thread> threads;

  void keep(std::exception_ptr e) {
    std::lock_guard lock(mutex);
    if (!error) error = std::move(e);
  }

  void serve(int member) {
    std::uint64_t seen = 0;
    for (;;) {
      auto ready = [&] { return quit.load() || generation.load() != seen; };
      if (!spinUntil(ready, poll.load(std::memory_order_relaxed))) {
        std::unique_lock lock(mutex);
        start.wait(lock, ready);
      }
      const std::function<void(int)>* f = nullptr;
      {
        std::lock_guard lock(mutex);
        if (quit) return;
        seen = generation;
        f = task;
      }
      try {
        (*f)(member);
      } catch (...) {
        keep(std::current_exception());
      }
      if (pending.fetch_sub(1) == 1) {
        std::lock_guard lock(mutex);
        done.notify_one();
      }
    }
  }
};

WorkerTeam::WorkerTeam(int threads, TeamSharing sharing)
    : size_(std::max(1, threads)), sharing_(sharing), state_(std::make_unique<State>()) {
  for (int member = 1; member < size_; ++member)
    state_->threads.emplace_back([this, member] { state_->serve(member); });
}

WorkerTeam::~WorkerTeam() {
  {
    std::lock_guard lock(state_->mutex);
    state_->quit = true;
  }
  state_->start.notify_all();
  for (std::thread& t : state_->threads)
    t.join();
}

void WorkerTeam::run(const std::function<void(int)>& task) {
  if (size_ > 1 && sharing_ == TeamSharing::Adaptive) {
    const auto now = std::chrono::steady_clock::now();
    if (now - state_->loadChecked >= kLoadCheckInterval) {
      state_->poll.store(coresToSpare(state_->poll.load(std::memory_order_relaxed)),
                         std::memory_order_relaxed);
      state_->loadChecked = now;
    }
    // No core to spare: the caller does every member's part itself, in turn, rather than wake
    // members that would wait for a core (the parts are independent, and the sums are reduced
    // in partition order afterwards, so the result is the same bit for bit).
    if (!state_->poll.load(std::memory_order_relaxed)) {
      for (int member = 0; member < size_; ++member)
        task(member);
      return;
    }
  }
  {
    std::lock_guard lock(state_->mutex);
    state_->task = &task;
    state_->pending = size_ - 1;
    state_->error = nullptr;
    ++state_->generation;
  }
  state_->start.notify_all();
  try {
    task(0);
  } catch (...) {
    state_->keep(std::current_exception());
  }
  auto finished = [&] { return state_->pending.load() == 0; };
  if (!spinUntil(finished, state_->poll.load(std::memory_order_relaxed))) {
    std::unique_lock lock(state_->mutex);
    state_->done.wait(lock, finished);
  }
  std::lock_guard lock(state_->mutex);
  if (std::exception_ptr e = std::exchange(state_->error, nullptr)) std::rethrow_exception(e);
}

// ---- Blocked accumulation -----------------------------------------------------------------------

bool Accumulation::finite() const {
  return std::isfinite(sse) && jtr.allFinite() && jtj.allFinite();
}

namespace {

constexpr double kPartitionBytes = 64.0 * 1024 * 1024;
// Eigen's rank-k update packs its operands into buffers that it puts on the stack up to
// EIGEN_STACK_ALLOCATION_LIMIT (128 KiB) and else mallocs on every call; glibc then maps and
// unmaps them each time, and the page faults cost more than the arithmetic (3-4x on a VM).
// Updating J'J in chunks of rows that keep those buffers below the limit avoids that.
constexpr double kStackBytes = 96.0 * 1024;

// A power of two (so that 2 or 4 threads share the partitions evenly), each partition at least
// 128 rows (1024 for residuals only, which are cheap), and at most 64 MiB of J'J copies.
Eigen::Index partitionCount(Eigen::Index rows, Eigen::Index params, Accumulate what) {
  const Eigen::Index minRows = what == Accumulate::Sse ? 1024 : 128;
  Eigen::Index k = 1;
  while (k < kMaxPartitions && rows >= 2 * k * minRows)
    k *= 2;
  const double bytes = 8.0 * static_cast<double>(params) * static_cast<double>(params);
  while (what == Accumulate::NormalEquations && k > 1 &&
         static_cast<double>(k) * bytes > kPartitionBytes)
    k /= 2;
  return k;
}

void resetSums(Accumulation& a, Accumulate what, Eigen::Index params) {
  a.sse = 0.0;
  a.cancelled = false;
  if (what == Accumulate::Sse)
    a.jtr.resize(0);
  else
    a.jtr.setZero(params);
  if (what == Accumulate::NormalEquations)
    a.jtj.setZero(params, params);
  else
    a.jtj.resize(0, 0);
}

// A partition's sums, zeroed for `what` without giving up the buffers that another kind of
// sums needs (a residuals-only call between two of J'J would else free and reallocate each
// partition's P x P matrix); only the sums of `what` are read from it.
void resetPart(Accumulation& a, Accumulate what, Eigen::Index params) {
  a.sse = 0.0;
  a.cancelled = false;
  if (what != Accumulate::Sse) a.jtr.setZero(params);
  if (what == Accumulate::NormalEquations) a.jtj.setZero(params, params);
}

}  // namespace

Eigen::MatrixXd& RowAccumulator::Scratch::jacobian(Eigen::Index rows, Eigen::Index cols) {
  for (Eigen::MatrixXd& j : jacobians)
    if (j.rows() == rows && j.cols() == cols) return j;
  Eigen::MatrixXd& j = jacobians[next];
  next = (next + 1) % jacobians.size();
  j.resize(rows, cols);
  return j;
}

RowAccumulator::RowAccumulator(Eigen::Index blockRows, int threads, TeamSharing sharing)
    : blockRows_(std::max<Eigen::Index>(1, blockRows)),
      team_(threads, sharing),
      scratch_(static_cast<std::size_t>(team_.size())) {}

void RowAccumulator::addRows(const LeastSquaresProblem& problem, Accumulate what,
                             Eigen::Index begin, Eigen::Index end, Scratch& scratch,
                             Accumulation& sums, Eigen::MatrixXd* keep) {
  const Eigen::Index n = end - begin;
  Eigen::VectorXd& r = scratch.residuals;
  r.resize(n);
  if (what == Accumulate::Sse) {
    problem.evaluate(begin, end, r, nullptr);
  } else {
    const Eigen::Index params = problem.parameterCount();
    Eigen::MatrixXd& j = keep ? *keep : scratch.jacobian(n, params);
    if (keep) j.resize(n, params);
    problem.evaluate(begin, end, r, &j);
    sums.jtr.noalias() += j.transpose() * r;
    if (what == Accumulate::NormalEquations) {
      // Only the lower triangle: the symmetric rank-k update costs half a general product.
      const auto chunk = std::clamp<Eigen::Index>(
          static_cast<Eigen::Index>(kStackBytes / (8.0 * static_cast<double>(params))), 16, 1024);
      for (Eigen::Index c = 0; c < n; c += chunk)
        sums.jtj.selfadjointView<Eigen::Lower>().rankUpdate(
            j.middleRows(c, std::min(chunk, n - c)).transpose());
    }
  }
  sums.sse += r.squaredNorm();
}

void RowAccumulator::forPartitions(
    Eigen::Index count, const std::function<void(int member, Eigen::Index partition)>& work) {
  const int members = std::min<int>(team_.size(), static_cast<int>(count));
  auto task = [&](int member) {
    if (member >= members) return;
    for (Eigen::Index p = member; p < count; p += members)
      work(member, p);
  };
  if (members > 1)
    team_.run(task);
  else
    task(0);
}

Eigen::Index RowAccumulator::blocksIn(Eigen::Index rows, Eigen::Index count, Eigen::Index p) const {
  const Eigen::Index first = rows * p / count, last = rows * (p + 1) / count;
  return (last - first + blockRows_ - 1) / blockRows_;
}

Accumulation RowAccumulator::accumulate(const LeastSquaresProblem& problem, Accumulate what,
                                        std::stop_token stop) {
  Accumulation total;
  accumulate(problem, what, total, stop);
  return total;
}

void RowAccumulator::accumulate(const LeastSquaresProblem& problem, Accumulate what,
                                Accumulation& total, std::stop_token stop) {
  const Eigen::Index rows = problem.residualCount();
  const Eigen::Index params = problem.parameterCount();
  resetSums(total, what, params);
  // The Jacobian of normal equations is kept when it fits (the blocks keep their buffers from
  // call to call, so keeping costs no allocation after the first).
  const bool keep =
      what == Accumulate::NormalEquations &&
      8.0 * static_cast<double>(rows) * static_cast<double>(params) <= kKeptJacobianBytes;
  if (what == Accumulate::NormalEquations) {
    kept_.valid = false;
    if (keep) {
      kept_.problem = &problem;
      kept_.parameters = problem.parameters();
    }
  }

  if (!problem.rowsIndependent()) {
    if (keep && (kept_.blocks.size() != 1 || kept_.blocks[0].size() != 1))
      kept_.blocks.assign(1, std::vector<Eigen::MatrixXd>(1));
    if (stop.stop_requested())
      total.cancelled = true;
    else if (rows > 0)
      addRows(problem, what, 0, rows, scratch_[0], total, keep ? &kept_.blocks[0][0] : nullptr);
  } else if (rows > 0) {
    const Eigen::Index count = partitionCount(rows, params, what);
    if (parts_.size() < static_cast<std::size_t>(count))
      parts_.resize(static_cast<std::size_t>(count));
    if (keep) {
      kept_.blocks.resize(static_cast<std::size_t>(count));
      for (Eigen::Index p = 0; p < count; ++p)
        kept_.blocks[static_cast<std::size_t>(p)].resize(
            static_cast<std::size_t>(blocksIn(rows, count, p)));
    }
    // Each partition has its own sums, whichever member computes it.
    forPartitions(count, [&](int member, Eigen::Index p) {
      Accumulation& sums = parts_[static_cast<std::size_t>(p)];
      resetPart(sums, what, params);
      const Eigen::Index first = rows * p / count, last = rows * (p + 1) / count;
      std::size_t block = 0;
      for (Eigen::Index b = first; b < last; b += blockRows_, ++block) {
        if (stop.stop_requested()) {
          sums.cancelled = true;
          break;
        }
        Eigen::MatrixXd* target =
            keep ? &kept_.blocks[static_cast<std::size_t>(p)][block] : nullptr;
        addRows(problem, what, b, std::min(b + blockRows_, last),
                scratch_[static_cast<std::size_t>(member)], sums, target);
      }
    });
    // Added in partition order, whichever member computed them: the same bits for any team.
    for (Eigen::Index p = 0; p < count; ++p) {
      const Accumulation& part = parts_[static_cast<std::size_t>(p)];
      total.cancelled = total.cancelled || part.cancelled;
      total.sse += part.sse;
      if (what != Accumulate::Sse) total.jtr += part.jtr;
      if (what == Accumulate::NormalEquations) total.jtj += part.jtj;
    }
  }
  if (what == Accumulate::NormalEquations) {
    kept_.valid = keep && !total.cancelled && rows > 0;
    for (Eigen::Index c = 1; c < params; ++c)
      for (Eigen::Index i = 0; i < c; ++i)
        total.jtj(i, c) = total.jtj(c, i);
  }
}

Eigen::VectorXd RowAccumulator::normalProduct(const LeastSquaresProblem& problem,
                                              const Eigen::VectorXd& d) {
  const Eigen::Index rows = problem.residualCount();
  const Eigen::Index params = problem.parameterCount();
  const bool useKept = kept_.valid && kept_.problem == &problem &&
                       kept_.parameters.size() == params &&
                       kept_.parameters == problem.parameters();
  // J d and then J'(J d) for rows [begin, end): the kept block, or the block evaluated again.
  auto addBlock = [&](Eigen::Index begin, Eigen::Index end, const Eigen::MatrixXd* block,
                      Scratch& scratch, Eigen::VectorXd& sum) {
    const Eigen::MatrixXd* j = block;
    if (!j) {
      const Eigen::Index n = end - begin;
      scratch.residuals.resize(n);
      Eigen::MatrixXd& buffer = scratch.jacobian(n, params);
      problem.evaluate(begin, end, scratch.residuals, &buffer);
      j = &buffer;
    }
    scratch.product.noalias() = *j * d;
    sum.noalias() += j->transpose() * scratch.product;
  };

  Eigen::VectorXd total = Eigen::VectorXd::Zero(params);
  if (rows == 0) return total;
  if (!problem.rowsIndependent()) {
    addBlock(0, rows, useKept ? &kept_.blocks[0][0] : nullptr, scratch_[0], total);
    return total;
  }
  const Eigen::Index count = partitionCount(rows, params, Accumulate::NormalEquations);
  if (products_.size() < static_cast<std::size_t>(count))
    products_.resize(static_cast<std::size_t>(count));
  forPartitions(count, [&](int member, Eigen::Index p) {
    Eigen::VectorXd& sum = products_[static_cast<std::size_t>(p)];
    sum.setZero(params);
    const Eigen::Index first = rows * p / count, last = rows * (p + 1) / count;
    std::size_t block = 0;
    for (Eigen::Index b = first; b < last; b += blockRows_, ++block)
      addBlock(b, std::min(b + blockRows_, last),
               useKept ? &kept_.blocks[static_cast<std::size_t>(p)][block] : nullptr,
               scratch_[static_cast<std::size_t>(member)], sum);
  });
  for (Eigen::Index p = 0; p < count; ++p)
    total += products_[static_cast<std::size_t>(p)];
  return total;
}

int usefulThreads(int requested, const LeastSquaresProblem& problem) {
  if (!problem.rowsIndependent()) return 1;
  const auto parts =
      partitionCount(problem.residualCount(), problem.parameterCount(), Accumulate::Gradient);
  return std::min(resolveThreads(requested), static_cast<int>(parts));
}

int usefulThreads(int requested, const LeastSquaresProblem& train,
                  const LeastSquaresProblem* validation) {
  const int members = usefulThreads(requested, train);
  return validation ? std::max(members, usefulThreads(requested, *validation)) : members;
}

std::string formatValue(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

// ---- Validation checks and bookkeeping ----------------------------------------------------------

void ValidationTracker::observe(int epoch, double mse, const Eigen::VectorXd& w) {
  const bool first = bestEpoch_ < 0;
  // !(mse >= best) rather than mse < best: a finite error replaces a non-finite first best.
  if (first || (std::isfinite(mse) && !(mse >= bestMse_))) {
    bestEpoch_ = epoch;
    bestMse_ = mse;
    best_ = w;
    failures_ = 0;
  } else if (!std::isfinite(mse) || mse > bestMse_) {
    ++failures_;
  }
}

EpochLog::EpochLog(const ProgressCallback& progress)
    : progress_(progress), start_(std::chrono::steady_clock::now()) {}

double EpochLog::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void EpochLog::add(EpochRecord record) {
  record.elapsed = elapsed();
  history_.push_back(record);
  if (progress_) progress_(record);
}

TrainingSummary EpochLog::finish(StopReason reason, std::string message, int bestEpoch) {
  TrainingSummary s;
  s.reason = reason;
  s.message = std::move(message);
  s.epochs = history_.empty() ? 0 : history_.back().epoch;
  s.bestEpoch = bestEpoch;
  s.seconds = elapsed();
  s.history = std::move(history_);
  return s;
}

// ---- Segmented training -------------------------------------------------------------------------

void appendTraining(TrainingSummary& merged, TrainingSummary next) {
  const int offset = merged.epochs;
  const bool first = merged.history.empty();
  for (EpochRecord record : next.history) {
    if (!first && record.epoch == 0) continue;
    record.epoch += offset;
    record.elapsed += merged.seconds;
    merged.history.push_back(record);
  }
  merged.epochs += next.epochs;
  merged.bestEpoch = offset + next.bestEpoch;
  merged.seconds += next.seconds;
  merged.reason = next.reason;
  merged.message = std::move(next.message);
  if (next.effectiveParameters >= 0.0) {  // the last part's regularisation holds
    merged.effectiveParameters = next.effectiveParameters;
    merged.alpha = next.alpha;
    merged.beta = next.beta;
  }
}

TrainingSummary trainInSegments(
    int segments, int epochsPerSegment,
    const std::function<TrainingSummary(int segment, int epochs)>& trainSegment) {
  TrainingSummary merged;
  for (int segment = 0; segment < segments; ++segment) {
    appendTraining(merged, trainSegment(segment, epochsPerSegment));
    if (merged.reason == StopReason::Cancelled || trainingFailed(merged.reason)) break;
  }
  return merged;
}

}  // namespace airmotor
