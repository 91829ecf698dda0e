#pragma once
// The NARX model with an MLP as its function, and the least-squares problem that trains it on
// one-step-ahead (series-parallel) regressors.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "common/result.h"
#include "model/mlp.h"
#include "model/model.h"
#include "train/least_squares.h"

namespace airmotor {

/// y(k) = unscale(mlp(scaled regressor of k)): the network works in the normalised units of
/// `normalisation()` (inputs and output 0 mapped to [-1, 1] on the estimation data); every
/// public call takes and returns engineering units. parameters() are the network's (Mlp layout).
class NarxMlp final : public Model {
 public:
  /// A network of structure.regressorSize() inputs, initialised from `seed` (Mlp::create).
  /// `normalisation` is fitted by the caller on the estimation data. Fails when the structure
  /// or the options are invalid or the normalisation does not have structure.inputs inputs and
  /// at least one output.
  static Result<NarxMlp> create(const NarxStructure& structure, const MlpOptions& options,
                                const Normalisation& normalisation, std::uint64_t seed);
  /// A model from its saved parts (model JSON); fails as create() does, or when the network does
  /// not have structure.regressorSize() inputs.
  static Result<NarxMlp> fromParts(const NarxStructure& structure,
                                   const Normalisation& normalisation, Mlp mlp);

  /// The mean of NARX MLPs fitted on the same data (SearchOptions::combine: a search's best
  /// candidates) as one NARX MLP of their widest lags: ny the largest ny, nk the least nk, nu
  /// reaching the oldest input lag of any (the largest nk + nu, less that nk). Each member's
  /// network reads its own regressor's entries out of the wider one (Mlp::withInputs), and the
  /// networks are averaged (Mlp::mean). Its one-step-ahead prediction is the mean of the
  /// members' to rounding (from the wider maxLag on); its free run feeds that mean back to every
  /// member. Fails when there is no member, when they differ in input channels or
  /// normalisation, or as Mlp::mean does (hidden layers, bypass, the neuron limit).
  static Result<NarxMlp> mean(const std::vector<const NarxMlp*>& members);

  std::string type() const override { return "narx-mlp"; }
  ConcreteModel concrete() const override { return this; }
  MutableConcreteModel concrete() override { return this; }
  const NarxStructure& structure() const override { return structure_; }
  const Normalisation& normalisation() const override { return normalisation_; }
  const Mlp& mlp() const { return mlp_; }
  Mlp& mlp() { return mlp_; }

  /// `data` must pass checkNarxData(structure(), normalisation(), data) (programmer error
  /// otherwise); the first min(N, maxLag) values are the measured y(0) (model.h's convention).
  Eigen::VectorXd predictOsa(const TimeSeries& data) const override;
  Eigen::VectorXd simulate(const TimeSeries& data) const override;

  Eigen::VectorXd parameters() const override { return mlp_.parameters(); }
  void setParameters(const Eigen::VectorXd& parameters) override;
  Eigen::Index parameterCount() const override { return mlp_.parameterCount(); }
  /// With a linear output: the bypass's output-lag weights, or without hidden layers the output
  /// neuron's (the output lags scale as the output, so the weights are the a_i as they are).
  Eigen::VectorXd linearOutputLags() const override;
  std::unique_ptr<Model> clone() const override { return std::make_unique<NarxMlp>(*this); }
  std::unique_ptr<ModelStepper> stepper() const override;

 private:
  NarxMlp(const NarxStructure& structure, const Normalisation& normalisation, Mlp mlp)
      : structure_(structure), normalisation_(normalisation), mlp_(std::move(mlp)) {}

  NarxStructure structure_;
  Normalisation normalisation_;
  Mlp mlp_;
};

/// 1/2 sum_i (mlp(x_i) - t_i)^2 over fixed regressor rows x_i and targets t_i, in normalised
/// units. Reads and writes the parameters of the network it was built on, which must outlive
/// the problem. evaluate() is thread-safe for disjoint blocks (rowsIndependent() is true);
/// setParameters() must not run concurrently with it.
class NarxMlpProblem : public LeastSquaresProblem {
 public:
  /// The OSA problem of `model` on `data` (in engineering units): data is normalised with the
  /// model's normalisation and its regressor matrix built once. Fails when data does not fit
  /// the model (checkNarxData) or has no sample after the first maxLag.
  static Result<NarxMlpProblem> create(NarxMlp& model, const TimeSeries& data);
  /// The OSA problem on several records (issue 22): every record's regressor rows, stacked
  /// (stackedNarxRegressors: no row straddles two records; a record of at most maxLag samples
  /// gives none). On one record exactly create(model, data). Fails as that does, naming the
  /// record, or when no record has a sample after its first maxLag.
  static Result<NarxMlpProblem> create(NarxMlp& model, const RecordSet& records);

  /// A problem on given rows: regressors (rows x mlp.inputCount()) and targets (rows).
  NarxMlpProblem(Mlp& mlp, Eigen::MatrixXd regressors, Eigen::VectorXd targets);

  Eigen::Index parameterCount() const override { return mlp_->parameterCount(); }
  Eigen::Index residualCount() const override { return targets_.size(); }
  Eigen::VectorXd parameters() const override { return mlp_->parameters(); }
  void setParameters(const Eigen::VectorXd& w) override { mlp_->setParameters(w); }
  bool rowsIndependent() const override { return true; }
  void evaluate(Eigen::Index begin, Eigen::Index end, Eigen::VectorXd& residuals,
                Eigen::MatrixXd* jacobian) const override;

  const Eigen::MatrixXd& regressors() const { return regressors_; }
  const Eigen::VectorXd& targets() const { return targets_; }

 private:
  Mlp* mlp_;
  Eigen::MatrixXd regressors_;
  Eigen::VectorXd targets_;
};

/// 1/2 sum_k (free-run output(k) - y(k))^2, k = maxLag .. N-1, in normalised units: the model's
/// own outputs fill the output lags from sample maxLag on (the first maxLag are the measured
/// initial conditions), as Model::simulate runs it. Training on it (parallel, "closed loop")
/// makes the free run itself fit; its Jacobian chains the derivatives of the fed-back outputs:
///   J(k) = df/dw (x_k) + sum_i df/dy(k-i) (x_k) J(k-i)   (dynamic backpropagation).
/// Rows are not independent: evaluate() always runs the record from its start, and holds the
/// Jacobian of every row it returns.
class NarxMlpFreeRunProblem : public LeastSquaresProblem {
 public:
  /// Fails as NarxMlpProblem::create does, or when the model has no output lags (ny = 0: the
  /// free run is the one-step-ahead prediction), or when the whole record's Jacobian would take
  /// more than `maxJacobianBytes`.
  static Result<NarxMlpFreeRunProblem> create(NarxMlp& model, const TimeSeries& data,
                                              double maxJacobianBytes = 512.0 * 1024 * 1024);

  Eigen::Index parameterCount() const override { return mlp_->parameterCount(); }
  Eigen::Index residualCount() const override { return y_.size() - structure_.maxLag(); }
  Eigen::VectorXd parameters() const override { return mlp_->parameters(); }
  void setParameters(const Eigen::VectorXd& w) override { mlp_->setParameters(w); }
  bool rowsIndependent() const override { return false; }
  void evaluate(Eigen::Index begin, Eigen::Index end, Eigen::VectorXd& residuals,
                Eigen::MatrixXd* jacobian) const override;

 private:
  NarxMlpFreeRunProblem(Mlp& mlp, const NarxStructure& s, Eigen::MatrixXd u, Eigen::VectorXd y)
      : mlp_(&mlp), structure_(s), u_(std::move(u)), y_(std::move(y)) {}
  Mlp* mlp_;
  NarxStructure structure_;
  Eigen::MatrixXd u_;  // normalised inputs, N x inputs
  Eigen::VectorXd y_;  // normalised measured output
};

}  // namespace airmotor
