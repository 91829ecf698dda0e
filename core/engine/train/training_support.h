#pragma once
// What the trainers share: a fork-join team of threads, the blocked accumulation of J'J, J'r and
// the sum of squared residuals over row blocks, the validation-check tracker and the epoch
// bookkeeping; and segmented training. Implemented in training.cpp.

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <chrono>
#include <functional>
#include <memory>
#include <stop_token>
#include <string>
#include <vector>

#include "train/least_squares.h"
#include "train/training.h"

namespace airmotor {

/// Threads for `requested` (0 = automatic: std::thread::hardware_concurrency(), at least 1 and
/// at most kMaxPartitions, the most that RowAccumulator can keep busy).
int resolveThreads(int requested);

/// Threads worth having for `problem`: resolveThreads(requested), but no more than the
/// partitions RowAccumulator cuts its rows into for J'J (1 when !problem.rowsIndependent()).
int usefulThreads(int requested, const LeastSquaresProblem& problem);
/// Threads for a training run on `train` and, when given, `validation`.
int usefulThreads(int requested, const LeastSquaresProblem& train,
                  const LeastSquaresProblem* validation);

/// A number for a message: %g with 4 significant digits ("1e-07", "0.0123").
std::string formatValue(double value);

/// A fork-join team: run() executes a task on every member and returns when all are done. The
/// calling thread is member 0; the others are threads that wait between runs, so a run costs a
/// wake-up, not a thread start (it matters for small data sets, where an epoch takes < 1 ms).
/// Whether a team's members take part when the machine has no core to spare for them.
enum class TeamSharing {
  Adaptive,  ///< no: the caller then does every member's part in turn (the same result)
  Always,    ///< yes, whatever the load (tests that check the members really run)
};

class WorkerTeam {
 public:
  /// `threads` members (>= 1); 1 means run() calls the task on the calling thread only.
  explicit WorkerTeam(int threads, TeamSharing sharing = TeamSharing::Adaptive);
  ~WorkerTeam();
  WorkerTeam(const WorkerTeam&) = delete;
  WorkerTeam& operator=(const WorkerTeam&) = delete;

  int size() const { return size_; }
  /// Calls task(member) for member = 0 .. size() - 1 concurrently and waits for all of them.
  /// Rethrows the first exception a member threw (after every member has finished).
  void run(const std::function<void(int member)>& task);

 private:
  struct State;
  int size_ = 1;
  TeamSharing sharing_ = TeamSharing::Adaptive;
  std::unique_ptr<State> state_;
};

/// What RowAccumulator::accumulate() computes besides the sum of squared residuals.
enum class Accumulate {
  Sse,              ///< residuals only (no Jacobian is formed)
  Gradient,         ///< and J'r
  NormalEquations,  ///< and J'r and J'J
};

/// Sums over all residual rows of a problem at its current parameters.
struct Accumulation {
  double sse = 0.0;        ///< sum r_i^2
  Eigen::VectorXd jtr;     ///< J'r (gradient of 1/2 SSE); empty for Accumulate::Sse
  Eigen::MatrixXd jtj;     ///< J'J, full symmetric; empty unless Accumulate::NormalEquations
  bool cancelled = false;  ///< the stop token fired between blocks: the sums are incomplete

  /// Whether sse and every entry of jtr and jtj are finite.
  bool finite() const;
};

/// Largest number of row partitions RowAccumulator uses (and so of threads that pay).
constexpr int kMaxPartitions = 8;

/// SSE, J'r and J'J of a problem at its current parameters, summed over blocks of at most
/// blockRows rows, so memory is O(P^2 + blockRows * P) per thread, never O(N * P). Owns its
/// threads and buffers, which it reuses from call to call (one per training run).
///
/// The rows are cut into a fixed number of contiguous partitions that depends on the row and
/// parameter counts and the kind of sums only (a power of two up to kMaxPartitions, at least 128
/// rows each, 1024 for Accumulate::Sse, and at most 64 MiB of J'J copies); each partition has
/// its own sums, the threads share the partitions, and the partition sums are added in order
/// at the end. So the result is bit-identical for any number of threads. When
/// !problem.rowsIndependent() the problem is evaluated in one call over all rows on the calling
/// thread (its Jacobian, N x P, is then held). `stop` is checked before every block.
class RowAccumulator {
 public:
  /// Blocks of `blockRows` (>= 1) rows, on `threads` (>= 1) threads including the caller's.
  RowAccumulator(Eigen::Index blockRows, int threads, TeamSharing sharing = TeamSharing::Adaptive);

  int threads() const { return team_.size(); }
  /// The sums for `problem`, which must be thread-safe for disjoint blocks when
  /// rowsIndependent(). Exceptions from evaluate() propagate (after all threads finished).
  /// Accumulate::NormalEquations keeps the Jacobian's blocks for normalProduct() when they fit
  /// in kKeptJacobianBytes.
  Accumulation accumulate(const LeastSquaresProblem& problem, Accumulate what,
                          std::stop_token stop = {});
  /// The same sums into `sums`, reusing its buffers when they have the size (an epoch's J'J
  /// then allocates nothing).
  void accumulate(const LeastSquaresProblem& problem, Accumulate what, Accumulation& sums,
                  std::stop_token stop = {});

  /// J'(J d) at the problem's current parameters, formed from the Jacobian itself and not from
  /// J'J: its rounding is of the order of eps * cond(J), where J'J d carries eps * cond(J)^2 (the
  /// product that iterative refinement of a step solved on the normal equations needs). When the
  /// problem and its parameters are those of the last accumulate(NormalEquations) and its
  /// blocks were kept, they are used; else the Jacobian is evaluated again block by block. The
  /// rows are cut into the partitions of NormalEquations and the partitions added in order, so
  /// both ways give the same bits, for any number of threads.
  Eigen::VectorXd normalProduct(const LeastSquaresProblem& problem, const Eigen::VectorXd& d);

  /// Largest Jacobian (bytes) that accumulate(NormalEquations) keeps for normalProduct().
  static constexpr double kKeptJacobianBytes = 128.0 * 1024 * 1024;

 private:
  struct Scratch {
    Eigen::VectorXd residuals;
    Eigen::VectorXd product;  // J d of a block
    // A few Jacobian buffers by shape (full blocks and the partitions' last blocks), so that
    // repeated calls allocate nothing: buffers of this size would be mapped and unmapped.
    std::array<Eigen::MatrixXd, 4> jacobians;
    std::size_t next = 0;
    Eigen::MatrixXd& jacobian(Eigen::Index rows, Eigen::Index cols);
  };
  // Kept Jacobian blocks: blocks[p][b] is block b of partition p.
  struct KeptJacobian {
    const LeastSquaresProblem* problem = nullptr;
    Eigen::VectorXd parameters;
    std::vector<std::vector<Eigen::MatrixXd>> blocks;
    bool valid = false;
  };
  // Calls work(member, partition) for every partition of `rows` (cut into `count`), partition
  // p on member p % members, concurrently on the team when members > 1.
  void forPartitions(Eigen::Index count,
                     const std::function<void(int member, Eigen::Index partition)>& work);
  // Blocks of partition p of `count` over `rows`: [first, last) cut into blockRows_.
  Eigen::Index blocksIn(Eigen::Index rows, Eigen::Index count, Eigen::Index p) const;
  static void addRows(const LeastSquaresProblem& problem, Accumulate what, Eigen::Index begin,
                      Eigen::Index end, Scratch& scratch, Accumulation& sums,
                      Eigen::MatrixXd* keep);

  Eigen::Index blockRows_;
  WorkerTeam team_;
  std::vector<Scratch> scratch_;           // one per thread
  std::vector<Accumulation> parts_;        // one per partition
  std::vector<Eigen::VectorXd> products_;  // normalProduct's sum per partition
  KeptJacobian kept_;
};

/// MATLAB's validation checks: the first observation (epoch 0) is the best so far; later,
/// an error below the best becomes the best and clears the failure count, an error above it
/// (or a non-finite one) counts a failure, an equal one changes nothing.
class ValidationTracker {
 public:
  /// Exhausted after max(maxFail, patience * best epoch) epochs without improvement.
  explicit ValidationTracker(int maxFail, double patience = 0.0)
      : maxFail_(maxFail), patience_(patience) {}

  /// Records the validation MSE of `epoch`, reached with parameters `w`.
  void observe(int epoch, double mse, const Eigen::VectorXd& w);
  /// Whether enough failures in a row have been counted.
  bool exhausted() const {
    return failures_ >= std::max(static_cast<double>(maxFail_), patience_ * bestEpoch_);
  }
  int failures() const { return failures_; }
  int bestEpoch() const { return bestEpoch_; }
  double bestMse() const { return bestMse_; }
  const Eigen::VectorXd& bestParameters() const { return best_; }

 private:
  int maxFail_;
  double patience_;
  int failures_ = 0;
  int bestEpoch_ = -1;
  double bestMse_ = 0.0;
  Eigen::VectorXd best_;
};

/// The bookkeeping of one training run: elapsed time, history, progress callback, summary.
class EpochLog {
 public:
  explicit EpochLog(const ProgressCallback& progress);

  /// s since construction.
  double elapsed() const;
  /// Stamps record.elapsed, appends it to the history and calls the progress callback.
  void add(EpochRecord record);
  /// The summary with `reason`, `message`, epochs = the last recorded epoch, `bestEpoch`, the
  /// history and the elapsed time.
  TrainingSummary finish(StopReason reason, std::string message, int bestEpoch);

 private:
  const ProgressCallback& progress_;
  std::chrono::steady_clock::time_point start_;
  std::vector<EpochRecord> history_;
};

/// Appends a further training phase to `merged`: its records numbered on from merged's epochs
/// (its epoch-0 record dropped unless merged has none), elapsed times added; its reason,
/// message and best epoch (shifted) replace merged's.
void appendTraining(TrainingSummary& merged, TrainingSummary next);

/// Segmented training as the study used it (10 segments x 30 epochs): the caller cuts the
/// training rows into `segments` parts and trainSegment(segment, epochsPerSegment) trains the
/// current parameters on part `segment` (0-based) and returns its summary; parameters carry
/// over from one segment to the next inside the caller's problems.
///
/// The merged summary: epochs and seconds summed; history concatenated with epochs renumbered
/// consecutively (later segments' epoch-0 records, the state before their first step, are
/// dropped, so epochs increase by one); bestEpoch of the last segment, renumbered; reason and
/// message of the last segment run. A segment ending Cancelled or NumericalFailure ends the whole
/// run; any other reason moves on to the next segment. segments < 1 returns an empty summary.
TrainingSummary trainInSegments(
    int segments, int epochsPerSegment,
    const std::function<TrainingSummary(int segment, int epochs)>& trainSegment);

}  // namespace airmotor
