#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>

#include "common/random.h"
#include "common/result.h"
#include "model/model.h"
#include "train/least_squares.h"

namespace airmotor {

/// An Elman (simple recurrent) network: a hidden layer of H tanh neurons whose previous outputs
/// (the context layer) are fed back, and one linear output. For inputs x(k) of size R:
///   h(k) = tanh(W_x x(k) + W_c h(k-1) + b_h),  h(-1) = 0,
///   y(k) = w_o . h(k) + b_o.
///
/// Parameter vector layout, P = H (R + H + 2) + 1 values, matrices column-major:
///   [0, HR)                W_x (H x R), W_x(i, j) at i + H j
///   [HR, HR + HH)          W_c (H x H), W_c(i, j) at HR + i + H j
///   [HR + HH, +H)          b_h
///   [HR + HH + H, +H)      w_o
///   P - 1                  b_o
/// A sequence is a matrix with one time step per row (N x R), laid out as a NARX regressor
/// matrix; every sequence starts from h(-1) = 0. Inputs of the wrong width are programmer errors.
class ElmanNetwork {
 public:
  /// The most hidden neurons an Elman network has (issue 17): its context weights grow as H^2,
  /// 4 million of them (32 MB) at this size, far beyond the 5 to 30 neurons one is trained with.
  static constexpr int kMaxHidden = 2000;

  /// R = inputs >= 1 inputs, H = hidden in 1 .. kMaxHidden neurons, all parameters zero.
  ElmanNetwork(int inputs, int hidden);
  ElmanNetwork() : ElmanNetwork(1, 1) {}

  /// The parameter count of a network of R = inputs and H = hidden, H R + H^2 + 2 H + 1, without
  /// making one (a reader checks a file's count before it allocates); in 64 bits, exact for any
  /// int arguments >= 0.
  static Eigen::Index parameterCount(int inputs, int hidden);

  int inputCount() const { return inputs_; }
  int hiddenCount() const { return hidden_; }
  Eigen::Index parameterCount() const { return parameters_.size(); }
  /// The first hiddenParameterCount() parameters (W_x, W_c, b_h) feed the hidden layer.
  Eigen::Index hiddenParameterCount() const { return parameters_.size() - hidden_ - 1; }

  const Eigen::VectorXd& parameters() const { return parameters_; }
  /// Replaces all parameters; the size must be parameterCount() (programmer error otherwise).
  void setParameters(const Eigen::VectorXd& parameters);

  /// Views of the parameter blocks: W_x (H x R), W_c (H x H), b_h, w_o (H), b_o.
  Eigen::Map<const Eigen::MatrixXd> inputWeights() const;
  Eigen::Map<const Eigen::MatrixXd> contextWeights() const;
  Eigen::Map<const Eigen::VectorXd> hiddenBias() const;
  Eigen::Map<const Eigen::VectorXd> outputWeights() const;
  double outputBias() const { return parameters_(parameters_.size() - 1); }

  /// Draws all parameters for inputs scaled to [-1, 1]: W_x rows of random direction and norm
  /// beta = 0.7 H^(1/R) and b_h spread over [-beta, beta] (Nguyen-Widrow, as MATLAB's initnw),
  /// W_c uniform in +-0.1, w_o uniform in +-1/sqrt(H), b_o = 0.
  void initialise(Random& random);

  /// One time step: h <- h(k) from h = h(k-1) and x = x(k); returns y(k).
  double step(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::VectorXd& h) const;

  /// Outputs y(0..N-1) of the sequence x (N x R); when `states` is not null, the hidden states
  /// into it (H x N, column k = h(k)). O(N H (R + H)).
  Eigen::VectorXd forward(const Eigen::Ref<const Eigen::MatrixXd>& x,
                          Eigen::MatrixXd* states = nullptr) const;

  /// Outputs of the sequence x, and their Jacobian d y(k) / d w into `jacobian` (N x P), by
  /// forward-mode (real-time recurrent learning): the sensitivities dh(k)/dw (H x (P - H - 1))
  /// are carried along the sequence, S(k) = diag(1 - h(k)^2) (direct(k) + W_c S(k-1)).
  /// O(N H^2 P) time, O(H P) besides the N x P result; exact for the whole sequence (a reverse
  /// sweep per output row would cost O(N^2 P)).
  Eigen::VectorXd jacobian(const Eigen::Ref<const Eigen::MatrixXd>& x,
                           Eigen::MatrixXd& jacobian) const;

  /// Gradient of E = 1/2 sum_k (y(k) - target(k))^2 with respect to the parameters, by reverse
  /// mode (backpropagation through time), O(N P) time, O(N H) memory. truncation = 0 is the
  /// exact gradient; truncation = T > 0 cuts the sequence into windows [mT, (m+1)T) and stops
  /// the backward flow through W_c at every window start (truncated BPTT with k1 = k2 = T; the
  /// forward states still run through the whole sequence). When `residuals` is not null, the
  /// residuals y(k) - target(k) go into it. target must have N values (programmer error).
  Eigen::VectorXd gradient(const Eigen::Ref<const Eigen::MatrixXd>& x,
                           const Eigen::VectorXd& target, int truncation = 0,
                           Eigen::VectorXd* residuals = nullptr) const;

 private:
  int inputs_ = 1;
  int hidden_ = 1;
  Eigen::VectorXd parameters_;
};

/// A NARX-fed Elman model (type "elman"): the Elman network's input at sample k is the NARX
/// regressor of k, [y(k-1)..y(k-ny), u_1(k-nk)..u_1(k-nk-nu+1), ..., u_m(..)], in normalised
/// units, and its output the normalised y(k). The hidden state starts at zero at sample maxLag.
/// In predictOsa the y lags are the measured outputs; in simulate the model's own (with ny = 0
/// both are the same). Data passed to predictOsa / simulate must pass checkNarxData (model/narx.h;
/// programmer error otherwise); output channel 0 is modelled.
class ElmanModel final : public Model {
 public:
  /// A model with seeded random parameters (ElmanNetwork::initialise on Random(seed)). Fails,
  /// with a message, when the structure is invalid, hidden < 1, or the normalisation does not
  /// have structure.inputs input channels and at least one output channel.
  static Result<ElmanModel> create(const NarxStructure& structure, int hidden,
                                   const Normalisation& normalisation, std::uint64_t seed);

  std::string type() const override { return "elman"; }
  ConcreteModel concrete() const override { return this; }
  MutableConcreteModel concrete() override { return this; }
  const NarxStructure& structure() const override { return structure_; }
  const Normalisation& normalisation() const override { return normalisation_; }
  const ElmanNetwork& network() const { return network_; }

  /// Both in engineering units, one value per sample, the first maxLag the measured outputs.
  Eigen::VectorXd predictOsa(const TimeSeries& data) const override;
  Eigen::VectorXd simulate(const TimeSeries& data) const override;

  Eigen::VectorXd parameters() const override { return network_.parameters(); }
  void setParameters(const Eigen::VectorXd& parameters) override;
  Eigen::Index parameterCount() const override { return network_.parameterCount(); }
  std::unique_ptr<Model> clone() const override;
  /// The recurrent state after reset(data, k) is zero at sample maxLag, as simulate() starts it,
  /// then carried over the record's regressors (measured outputs) up to sample k; after
  /// reset(y, u) it is the hidden layer's fixed point for the constant regressor (ModelStepper).
  std::unique_ptr<ModelStepper> stepper() const override;

  /// The normalised regressor matrix of `data` with measured y lags (row k - maxLag for sample
  /// k >= maxLag, narxRegressors' layout) and, when `targets` is not null, the normalised outputs
  /// y(maxLag .. N-1) into it. Fails, with checkNarxData's message, when data does not fit.
  Result<Eigen::MatrixXd> regressors(const TimeSeries& data, Eigen::VectorXd* targets) const;

 private:
  ElmanModel(const NarxStructure& structure, const Normalisation& normalisation,
             ElmanNetwork network);

  NarxStructure structure_;
  Normalisation normalisation_;
  ElmanNetwork network_;
};

/// Teacher-forced training of an Elman model on one record: residuals r(i) = y_hat(k) - y(k),
/// k = maxLag + i, in normalised units, y_hat from the network fed with the measured regressors
/// along the whole record. Rows are not independent: evaluate() recomputes the sequence from
/// sample maxLag up to `end` (call it with [0, residualCount()); other ranges are correct but
/// waste the prefix). Holds its own copy of the parameters; copy them back into the model after
/// training.
class ElmanProblem : public LeastSquaresProblem {
 public:
  /// Fails, with a sentence, when data does not fit the model (checkNarxData), has no more than
  /// maxLag samples, or when truncation < 0.
  static Result<ElmanProblem> create(const ElmanModel& model, const TimeSeries& data,
                                     int truncation = 0);

  Eigen::Index parameterCount() const override { return network_.parameterCount(); }
  Eigen::Index residualCount() const override { return targets_.size(); }
  Eigen::VectorXd parameters() const override { return network_.parameters(); }
  void setParameters(const Eigen::VectorXd& w) override { network_.setParameters(w); }
  bool rowsIndependent() const override { return false; }
  /// Jacobian by ElmanNetwork::jacobian (forward mode, O(end H^2 P)).
  void evaluate(Eigen::Index begin, Eigen::Index end, Eigen::VectorXd& residuals,
                Eigen::MatrixXd* jacobian) const override;

  /// Gradient of 1/2 sum r^2 (= J' r when truncation() == 0) by BPTT, O(N P); the residuals
  /// into `residuals` when it is not null.
  Eigen::VectorXd gradient(Eigen::VectorXd* residuals = nullptr) const;
  /// BPTT truncation depth for gradient(), 0 = full; must be >= 0 (programmer error).
  int truncation() const { return truncation_; }
  void setTruncation(int truncation);

  const ElmanNetwork& network() const { return network_; }
  const Eigen::MatrixXd& regressors() const { return regressors_; }
  const Eigen::VectorXd& targets() const { return targets_; }

 private:
  ElmanProblem(ElmanNetwork network, Eigen::MatrixXd regressors, Eigen::VectorXd targets,
               int truncation);

  ElmanNetwork network_;
  Eigen::MatrixXd regressors_;
  Eigen::VectorXd targets_;
  int truncation_ = 0;
};

}  // namespace airmotor
