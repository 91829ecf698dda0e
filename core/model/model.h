#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>

#include "signal/normalisation.h"
#include "signal/time_series.h"

namespace airmotor {

/// The lags of a NARX model: y(k) = f(y(k-1..k-ny), u_j(k-nk..k-nk-nu+1) for every input j).
/// ny = 0, nu = 1, nk = 0 is a static map y(k) = f(u_1(k)..u_m(k)).
struct NarxStructure {
  int ny = 2;      ///< output lags, >= 0
  int nu = 2;      ///< input lags per input, >= 1
  int nk = 1;      ///< input delay, >= 0
  int inputs = 1;  ///< number of input channels, >= 1

  /// Samples needed before the first prediction: max(ny, nk + nu - 1).
  int maxLag() const;
  /// Length of one regressor: ny + nu * inputs.
  int regressorSize() const;
  std::string validate() const;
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

  /// "narx-mlp", "elman" or "arx" (the `type` of the model JSON).
  virtual std::string type() const = 0;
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

  virtual std::unique_ptr<Model> clone() const = 0;
};

}  // namespace airmotor
