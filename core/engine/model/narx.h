#pragma once
// NARX regressors and the two ways of running a NARX model over a record: one step ahead
// (series-parallel, measured outputs in the regressor) and free run (parallel, the model's own
// outputs fed back). Shared by every model of the NARX family (MLP, ARX).

#include <Eigen/Core>
#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include "model/model.h"
#include "signal/normalisation.h"
#include "signal/records.h"
#include "signal/time_series.h"

namespace airmotor {

/// The model function of a NARX model: the prediction y(k) from one regressor of
/// structure.regressorSize() values laid out as fillNarxRegressor() writes them.
using NarxFunction = std::function<double(const double* regressor)>;

/// Writes the regressor of sample k into out[0 .. s.regressorSize()), in the order
///   y(k-1) .. y(k-ny), u_1(k-nk) .. u_1(k-nk-nu+1), u_2(k-nk) .. u_2(k-nk-nu+1), ...
/// u is N x s.inputs (one column per input channel), y has N values; k must satisfy
/// s.maxLag() <= k < N (programmer error otherwise). Units are whatever u and y are in.
void fillNarxRegressor(const NarxStructure& s, const Eigen::MatrixXd& u, const Eigen::VectorXd& y,
                       Eigen::Index k, double* out);

/// The names of the regressor's entries in fillNarxRegressor()'s order: "y(k-1)" .. "y(k-ny)",
/// then "u(k-nk)" .. per input ("u1(k-1)", "u2(k-1)", ... with several inputs; "u(k)" for lag 0).
std::vector<std::string> narxRegressorNames(const NarxStructure& s);

/// The regressors of samples k = s.maxLag() .. N-1, one per row: a (N - maxLag) x regressorSize
/// matrix (no rows when N <= maxLag). Row r belongs to sample maxLag + r, whose target is y(k).
Eigen::MatrixXd narxRegressors(const NarxStructure& s, const Eigen::MatrixXd& u,
                               const Eigen::VectorXd& y);

/// The targets of narxRegressors(): y(maxLag .. N-1) (empty when N <= maxLag).
Eigen::VectorXd narxTargets(const NarxStructure& s, const Eigen::VectorXd& y);

/// The regressors and targets of every record in turn, stacked: narxRegressors() and
/// narxTargets() of each record, their rows one after the other (record 0's first). No row
/// straddles two records: each record's first maxLag samples only seed its own rows, and a record
/// of at most maxLag samples gives none. The inputs and output 0 are scaled by `scaling` when it
/// is given, else taken in engineering units. Every record must pass checkNarxData(s, ...)
/// (programmer error otherwise). On one record, exactly narxRegressors() and narxTargets().
void stackedNarxRegressors(const NarxStructure& s, const RecordSet& records,
                           const Normalisation* scaling, Eigen::MatrixXd& regressors,
                           Eigen::VectorXd& targets);

/// Free run (parallel, MPO): returns N = u.rows() outputs, the first min(N, maxLag) copied from
/// yInitial (which must hold at least that many values), every later one f(regressor) with the
/// model's own earlier outputs in the output lags.
Eigen::VectorXd simulateNarx(const NarxStructure& s, const Eigen::MatrixXd& u,
                             const Eigen::VectorXd& yInitial, const NarxFunction& f);

/// One step ahead (series-parallel, OSA): returns N = u.rows() outputs, the first
/// min(N, maxLag) copied from the measured y, every later one f(regressor of measured values).
/// y must have N values.
Eigen::VectorXd predictNarxOsa(const NarxStructure& s, const Eigen::MatrixXd& u,
                               const Eigen::VectorXd& y, const NarxFunction& f);

/// The bookkeeping of a NARX model run one sample at a time (ModelStepper's timing): the output
/// history y(k), y(k-1), .., the input history of every channel, and the regressor of y(k+1),
/// in the model's units. Engineering values are scaled on the way in by the normalisation given
/// (none: the model works in engineering units). Allocates only when constructed.
class NarxHistory {
 public:
  /// For a valid structure s; `scaling`, when given, must pass checkNarxNormalisation(s, *scaling)
  /// (programmer errors otherwise) and is copied.
  NarxHistory(const NarxStructure& s, const Normalisation* scaling);

  /// Every past output y and every past input of channel j u[j], engineering units.
  void reset(double y, const double* u);
  /// The histories at sample k of `data` (ModelStepper::reset's conditions).
  void reset(const TimeSeries& data, Eigen::Index k);
  /// The regressor of y(k+1) in fillNarxRegressor()'s layout and the model's units, from the
  /// histories, the inputs u(k) and next = u(k+1) (engineering units; next is read only when
  /// nk = 0). Valid until the next call.
  const double* regressor(const double* u, const double* next);
  /// Completes the step: y(k+1) (model units) enters the output history, the inputs shift.
  void push(double y);

 private:
  double scaleInput(int j, double u) const;
  double scaleOutput(double y) const;
  // Values kept per input channel: u(k+1) and u(k) always (both are written every step), and
  // every lag the regressor reads.
  int blockSize() const { return std::max(2, s_.nk + s_.nu); }

  NarxStructure s_;
  bool scaled_ = false;
  Normalisation scaling_;
  std::vector<double> y_;  // y(k), y(k-1), .., y(k+1-ny)
  // Channel j's blockSize() values at j * blockSize(): u(k+1), u(k), u(k-1), ..
  std::vector<double> u_;
  std::vector<double> x_;  // the regressor of y(k+1)
};

/// Empty when n fits a model of structure s: n.inputs has s.inputs scalings and n.outputs at
/// least one (the model uses output 0). Otherwise a sentence saying what does not match.
std::string checkNarxNormalisation(const NarxStructure& s, const Normalisation& n);

/// Empty when `data` fits a model of structure s normalised by n: data has exactly s.inputs
/// input channels and at least one output (the model uses output 0), and n passes
/// checkNarxNormalisation. Otherwise a sentence saying what does not match.
std::string checkNarxData(const NarxStructure& s, const Normalisation& n, const TimeSeries& data);

/// The inputs of `data` as an N x inputs matrix scaled by n.inputs, and output 0 scaled by
/// n.outputs[0]. `data` must pass checkNarxData (programmer error otherwise).
Eigen::MatrixXd normalisedInputs(const Normalisation& n, const TimeSeries& data);
Eigen::VectorXd normalisedOutput(const Normalisation& n, const TimeSeries& data);

}  // namespace airmotor
