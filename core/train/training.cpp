#include "train/training.h"

#include <algorithm>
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
  }
  return "unknown";
}

int resolveThreads(int requested) {
  if (requested > 0) return requested;
  const int hardware = static_cast<int>(std::thread::hardware_concurrency());
  return std::clamp(hardware, 1, kMaxPartitions);
}

// ---- WorkerTeam ---------------------------------------------------------------------------------

struct WorkerTeam::State {
  std::mutex mutex;
  std::condition_variable start;
  std::condition_variable done;
  const std::function<void(int)>* task = nullptr;
  std::uint64_t generation = 0;
  int pending = 0;
  bool quit = false;
  std::exception_ptr error;
  std::vector<std::thread> threads;

  void keep(std::exception_ptr e) {
    std::lock_guard lock(mutex);
    if (!error) error = std::move(e);
  }

  void serve(int member) {
    std::uint64_t seen = 0;
    for (;;) {
      std::unique_lock lock(mutex);
      start.wait(lock, [&] { return quit || generation != seen; });
      if (quit) return;
      seen = generation;
      const std::function<void(int)>* f = task;
      lock.unlock();
      try {
        (*f)(member);
      } catch (...) {
        keep(std::current_exception());
      }
      lock.lock();
      if (--pending == 0) done.notify_one();
    }
  }
};

WorkerTeam::WorkerTeam(int threads)
    : size_(std::max(1, threads)), state_(std::make_unique<State>()) {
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
  std::unique_lock lock(state_->mutex);
  state_->done.wait(lock, [&] { return state_->pending == 0; });
  if (std::exception_ptr e = std::exchange(state_->error, nullptr)) std::rethrow_exception(e);
}

// ---- Blocked accumulation -----------------------------------------------------------------------

bool Accumulation::finite() const {
  return std::isfinite(sse) && jtr.allFinite() && jtj.allFinite();
}

namespace {

constexpr Eigen::Index kMinPartitionRows = 256;
constexpr double kPartitionBytes = 64.0 * 1024 * 1024;

Eigen::Index partitionCount(Eigen::Index rows, Eigen::Index params, Accumulate what) {
  Eigen::Index k = std::clamp<Eigen::Index>(rows / kMinPartitionRows, 1, kMaxPartitions);
  if (what == Accumulate::NormalEquations) {
    const double bytes = 8.0 * static_cast<double>(params) * static_cast<double>(params);
    k = std::min(k, std::max<Eigen::Index>(1, static_cast<Eigen::Index>(kPartitionBytes / bytes)));
  }
  return k;
}

Accumulation zeroSums(Accumulate what, Eigen::Index params) {
  Accumulation a;
  if (what != Accumulate::Sse) a.jtr = Eigen::VectorXd::Zero(params);
  if (what == Accumulate::NormalEquations) a.jtj = Eigen::MatrixXd::Zero(params, params);
  return a;
}

// Adds rows [begin, end) to `sums`; `r` and `j` are the member's reusable buffers.
void addRows(const LeastSquaresProblem& problem, Accumulate what, Eigen::Index begin,
             Eigen::Index end, Eigen::VectorXd& r, Eigen::MatrixXd& j, Accumulation& sums) {
  const Eigen::Index n = end - begin;
  r.resize(n);
  if (what == Accumulate::Sse) {
    problem.evaluate(begin, end, r, nullptr);
  } else {
    j.resize(n, problem.parameterCount());
    problem.evaluate(begin, end, r, &j);
    sums.jtr.noalias() += j.transpose() * r;
    // Only the lower triangle: the symmetric rank-k update costs half a general product.
    if (what == Accumulate::NormalEquations)
      sums.jtj.selfadjointView<Eigen::Lower>().rankUpdate(j.transpose());
  }
  sums.sse += r.squaredNorm();
}

}  // namespace

Accumulation accumulate(const LeastSquaresProblem& problem, Accumulate what, Eigen::Index blockRows,
                        WorkerTeam* team, std::stop_token stop) {
  const Eigen::Index rows = problem.residualCount();
  const Eigen::Index params = problem.parameterCount();
  const Eigen::Index block = std::max<Eigen::Index>(1, blockRows);
  Accumulation total = zeroSums(what, params);
  Eigen::VectorXd r;
  Eigen::MatrixXd j;

  if (!problem.rowsIndependent()) {
    if (stop.stop_requested()) {
      total.cancelled = true;
      return total;
    }
    if (rows > 0) addRows(problem, what, 0, rows, r, j, total);
  } else if (rows > 0) {
    const Eigen::Index count = partitionCount(rows, params, what);
    std::vector<Accumulation> parts(static_cast<std::size_t>(count));
    const int members = team ? std::min<int>(team->size(), static_cast<int>(count)) : 1;
    auto work = [&](int member) {
      if (member >= members) return;
      Eigen::VectorXd mr;
      Eigen::MatrixXd mj;
      // Member m takes partitions m, m + members, ...; each partition's sums are its own.
      for (Eigen::Index p = member; p < count; p += members) {
        Accumulation& sums = parts[static_cast<std::size_t>(p)];
        sums = zeroSums(what, params);
        const Eigen::Index first = rows * p / count, last = rows * (p + 1) / count;
        for (Eigen::Index b = first; b < last; b += block) {
          if (stop.stop_requested()) {
            sums.cancelled = true;
            return;
          }
          addRows(problem, what, b, std::min(b + block, last), mr, mj, sums);
        }
      }
    };
    if (members > 1)
      team->run(work);
    else
      work(0);
    for (const Accumulation& part : parts) {
      total.cancelled = total.cancelled || part.cancelled;
      total.sse += part.sse;
      if (what != Accumulate::Sse && part.jtr.size() == params) total.jtr += part.jtr;
      if (what == Accumulate::NormalEquations && part.jtj.rows() == params) total.jtj += part.jtj;
    }
  }
  if (what == Accumulate::NormalEquations) {
    for (Eigen::Index c = 1; c < params; ++c)
      for (Eigen::Index i = 0; i < c; ++i)
        total.jtj(i, c) = total.jtj(c, i);
  }
  return total;
}

int usefulThreads(int requested, const LeastSquaresProblem& problem) {
  if (!problem.rowsIndependent()) return 1;
  const auto parts =
      partitionCount(problem.residualCount(), problem.parameterCount(), Accumulate::Gradient);
  return std::min(resolveThreads(requested), static_cast<int>(parts));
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

TrainingSummary trainInSegments(
    int segments, int epochsPerSegment,
    const std::function<TrainingSummary(int segment, int epochs)>& trainSegment) {
  TrainingSummary merged;
  for (int segment = 0; segment < segments; ++segment) {
    TrainingSummary s = trainSegment(segment, epochsPerSegment);
    const int offset = merged.epochs;
    for (EpochRecord record : s.history) {
      if (segment > 0 && record.epoch == 0) continue;
      record.epoch += offset;
      record.elapsed += merged.seconds;
      merged.history.push_back(record);
    }
    merged.epochs += s.epochs;
    merged.bestEpoch = offset + s.bestEpoch;
    merged.seconds += s.seconds;
    merged.reason = s.reason;
    merged.message = std::move(s.message);
    if (s.reason == StopReason::Cancelled || s.reason == StopReason::NumericalFailure) break;
  }
  return merged;
}

}  // namespace airmotor
