#pragma once

#include <Eigen/Core>
#include <complex>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "signal/normalisation.h"
#include "signal/records.h"
#include "signal/time_series.h"

namespace airmotor {

class NarxMlp;
class ElmanModel;
class ArxModel;
class NarxAnfis;

/// Every kind of model, as a pointer (never null) to the model: what Model::concrete() returns,
/// for std::visit with an Overloaded set of one function per kind (common/overloaded.h). A new
/// kind is one more alternative here, and then every visit without a function for it fails to
/// compile (docs/developer.md, "Adding a model kind").
using ConcreteModel =
    std::variant<const NarxMlp*, const ElmanModel*, const ArxModel*, const NarxAnfis*>;
/// ConcreteModel for a model that the visit may change (training).
using MutableConcreteModel = std::variant<NarxMlp*, ElmanModel*, ArxModel*, NarxAnfis*>;

/// The lags of a NARX model: y(k) = f(y(k-1..k-ny), u_j(k-nk..k-nk-nu+1) for every input j).
/// ny = 0, nu = 1, nk = 0 is a static map y(k) = f(u_1(k)..u_m(k)).
struct NarxStructure {
  /// The largest ny, nu and nk a model has (issue 17): far above any lag a user fits (the
  /// workbench offers 50, `airmotor train` 100), and small enough that nk + nu - 1, the
  /// regressor size and every buffer sized by them are small ints, whatever a file says.
  static constexpr int kMaxLag = 10000;
  /// The most input channels a model has: as many as a model file's data block may name.
  static constexpr int kMaxInputs = 1000;

  int ny = 2;      ///< output lags, 0 .. kMaxLag
  int nu = 2;      ///< input lags per input, 1 .. kMaxLag
  int nk = 1;      ///< input delay, 0 .. kMaxLag
  int inputs = 1;  ///< number of input channels, 1 .. kMaxInputs

  /// Samples needed before the first prediction: max(ny, nk + nu - 1).
  int maxLag() const;
  /// Length of one regressor: ny + nu * inputs.
  int regressorSize() const;
  /// Empty when every field lies in its range above, else a sentence naming the first that
  /// does not. maxLag() and regressorSize() are meaningful (no overflow) only when empty.
  std::string validate() const;
};

/// A model run one sample at a time in engineering units, free (its own outputs fed back into
/// the output lags): a model as a plant. Made by Model::stepper(), it holds its own copy of the
/// model's parameters, so it stays valid and unchanged when the model is changed or destroyed.
/// step() allocates nothing; one stepper is not to be shared between threads.
///
/// Timing: the state is that of sample k -- the outputs up to y(k) and the inputs before u(k) --
/// and step(u(k)) returns y(k+1) = f(y(k) .. y(k+1-ny), u_j(k+1-nk) .. u_j(k+2-nk-nu)), the lags of
/// Model::simulate, then moves to sample k+1. A model with nk = 0 needs u(k+1) for y(k+1): a
/// plant's input is held for the sample (zero-order hold), so step(u) takes u(k+1) = u(k);
/// step(u, next) takes it from `next` (a recorded run).
class ModelStepper {
 public:
  virtual ~ModelStepper() = default;

  /// The model at rest: every past output is y and every past input of channel j is u[j]
  /// (structure().inputs values), engineering units. A recurrent state (Elman) is set as after a
  /// long rest there with the outputs held at y: its fixed point, iterated to convergence (at
  /// most 10,000 iterations; the last one when it does not converge).
  virtual void reset(double y, const double* u) = 0;
  /// The state at sample k of a record, for a free run over it as Model::simulate does: outputs
  /// y(k), y(k-1), .. and inputs u(k-1), u(k-2), .. from `data`; a recurrent state zero at sample
  /// maxLag, as simulate starts it, and carried over the record's samples maxLag .. k with the
  /// measured outputs. `data` must pass checkNarxData and max(maxLag - 1, 0) <= k < data.size()
  /// (programmer errors otherwise). From k = max(maxLag - 1, 0), step(u(k), u(k+1)) gives
  /// simulate(data)'s y(k+1). Resets at increasing k on one record (the same object, unchanged)
  /// may reuse what the previous one carried (Elman), so that resetting at every sample in turn
  /// costs the record once (validate/prediction.h).
  virtual void reset(const TimeSeries& data, Eigen::Index k) = 0;

  /// y(k+1) for the inputs u(k) (one per channel, engineering units), the input held for nk = 0;
  /// moves to sample k+1. A non-finite output is returned as it is.
  double step(const double* u) { return step(u, u); }
  /// y(k+1) for the inputs u(k) and u(k+1) = next (read only when nk = 0); moves to sample k+1.
  virtual double step(const double* u, const double* next) = 0;
};

/// A black-box model of a SISO/MISO plant. Every public call takes and returns engineering units;
/// the model keeps the normalisation it was trained with.
///
/// Prediction convention: both predictOsa and simulate return one value per sample of `data`; the
/// first structure().maxLag() values are the measured outputs (the initial conditions), the rest
/// are predictions. Metrics are computed from sample maxLag() on.
class Model {
 public:
  virtual ~Model() = default;

  /// "narx-mlp", "elman", "arx" or "anfis" (the `type` of the model JSON).
  virtual std::string type() const = 0;
  /// This model as its kind, for std::visit instead of a chain of dynamic_casts. Every kind is a
  /// final class returning `this`.
  virtual ConcreteModel concrete() const = 0;
  virtual MutableConcreteModel concrete() = 0;
  virtual const NarxStructure& structure() const = 0;
  virtual const Normalisation& normalisation() const = 0;

  /// One-step-ahead (series-parallel) prediction: measured outputs in the regressor.
  virtual Eigen::VectorXd predictOsa(const TimeSeries& data) const = 0;
  /// Model-predicted output (parallel, free run): the model's own outputs fed back.
  virtual Eigen::VectorXd simulate(const TimeSeries& data) const = 0;

  /// All trainable parameters as one vector (in the model's internal, normalised scale).
  virtual Eigen::VectorXd parameters() const = 0;
  virtual void setParameters(const Eigen::VectorXd& parameters) = 0;
  virtual Eigen::Index parameterCount() const = 0;

  /// The output-lag coefficients a_1 .. a_ny of the linear part the free run follows where every
  /// saturating part of the model is constant (far outside its training data):
  /// y(k) = sum a_i y(k-i) + bounded terms. ARX: its a; an MLP with a linear output and a bypass
  /// (or no hidden layer): the output-lag weights of that linear path. Empty for a model with no
  /// unbounded linear path (a network's tanh layers alone, Elman) and for ANFIS, whose rules'
  /// consequents each hold one (not checked).
  virtual Eigen::VectorXd linearOutputLags() const { return {}; }

  virtual std::unique_ptr<Model> clone() const = 0;
  /// A stepper of this model (its parameters copied); its histories and state are zero until
  /// reset.
  virtual std::unique_ptr<ModelStepper> stepper() const = 0;
};

/// Model::predictOsa / Model::simulate of every record in turn, each from its own measured
/// initial conditions (a recurrent state starting afresh on each): one vector per record, in
/// order. Every record must fit the model (checkNarxData; programmer error otherwise).
std::vector<Eigen::VectorXd> predictRecordsOsa(const Model& model, const RecordSet& records);
std::vector<Eigen::VectorXd> simulateRecords(const Model& model, const RecordSet& records);

/// The roots of z^n - a_1 z^(n-1) - ... - a_n (the poles of 1 / A(q) for
/// A(q) = 1 - a_1 q^-1 - ... - a_n q^-n), as the eigenvalues of its companion matrix (first row
/// a, ones below the diagonal). Sorted by decreasing magnitude, then by decreasing imaginary part
/// (of a conjugate pair, +im first), then by decreasing real part. Empty for n = 0; NaN values
/// when a coefficient is not finite or the eigenvalue iteration does not converge.
std::vector<std::complex<double>> outputPolynomialPoles(const Eigen::VectorXd& a);

/// Every pole strictly inside the unit circle (true for none); false when one is NaN.
bool insideUnitCircle(const std::vector<std::complex<double>>& poles);

}  // namespace airmotor
