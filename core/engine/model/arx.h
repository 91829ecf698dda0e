#pragma once
// The linear ARX model, fitted by linear least squares: the baseline for the networks.

#include <Eigen/Core>
#include <complex>
#include <memory>
#include <string>
#include <vector>

#include "common/result.h"
#include "model/model.h"

namespace airmotor {

/// y(k) = sum_i a_i y(k-i) + sum_j sum_i b_ji u_j(k-nk-i+1) + c, with i = 1..ny for a and
/// i = 1..nu for b, in the normalised units of normalisation() (inputs and output 0 mapped to
/// [-1, 1] on the estimation data). The constant c absorbs the offsets of the normalisation and
/// of the plant (an operating point that is not at zero).
///
/// Coefficient layout (parameters(), coefficients(), standardErrors(), the rows and columns of
/// covariance()): the regressor order of fillNarxRegressor() followed by the constant,
///   [a_1 .. a_ny, b_11 .. b_1nu, b_21 .. b_2nu, ..., b_m1 .. b_mnu, c],
/// regressorSize() + 1 values.
class ArxModel final : public Model {
 public:
  /// Fits the normalisation on `estimation` (which must have structure.inputs input channels
  /// and at least one output; the model uses output 0), then the coefficients by least squares
  /// on the one-step-ahead regressors of samples maxLag .. N-1, with column-pivoting Householder
  /// QR. Fails when the structure is invalid, the channels do not match, there are not more
  /// usable samples than coefficients, or the regressors are rank deficient (e.g. a constant
  /// input, or an input that is not rich enough for the lags asked).
  static Result<ArxModel> fit(const NarxStructure& structure, const TimeSeries& estimation);
  /// The same on several records (issue 22): the normalisation fitted on all their samples, the
  /// least squares on every record's regressor rows stacked (stackedNarxRegressors: no row
  /// straddles two records, each record's first maxLag samples only its initial conditions). On
  /// one record exactly fit(structure, record).
  static Result<ArxModel> fit(const NarxStructure& structure, const RecordSet& estimation);
  /// A model from its saved parts (model JSON), without covariance. Fails when the structure or
  /// normalisation is invalid or coefficients has not regressorSize() + 1 values.
  static Result<ArxModel> fromParts(const NarxStructure& structure,
                                    const Normalisation& normalisation,
                                    Eigen::VectorXd coefficients);

  std::string type() const override { return "arx"; }
  ConcreteModel concrete() const override { return this; }
  MutableConcreteModel concrete() override { return this; }
  const NarxStructure& structure() const override { return structure_; }
  const Normalisation& normalisation() const override { return normalisation_; }

  /// In normalised units, in the layout above.
  const Eigen::VectorXd& coefficients() const { return coefficients_; }
  /// Covariance of the coefficients, sigma^2 (X'X)^-1 with sigma^2 = RSS / (rows - p), in
  /// normalised units; empty when the model was not fitted (fromParts, setParameters).
  const Eigen::MatrixXd& covariance() const { return covariance_; }
  /// sqrt(diag(covariance())), or empty.
  Eigen::VectorXd standardErrors() const;
  /// The residual variance sigma^2 of the fit in normalised units (0 when not fitted).
  double residualVariance() const { return residualVariance_; }

  /// The same model in engineering units: y(k) = sum a_i y(k-i) + sum b_ji u_j(...) + c with
  /// raw signals (a unchanged, b_ji scaled by gain(u_j) / gain(y), c collecting the offsets).
  Eigen::VectorXd engineeringCoefficients() const;
  /// Standard errors of engineeringCoefficients() (from the transformed covariance), or empty.
  Eigen::VectorXd engineeringStandardErrors() const;

  /// The poles: the ny roots of the output polynomial, z^ny A(z) = z^ny - a_1 z^(ny-1) - ... -
  /// a_ny for A(q) = 1 - a_1 q^-1 - ... - a_ny q^-ny, computed as the eigenvalues of its
  /// companion matrix (first row a_1 .. a_ny, ones below the diagonal). Sorted by decreasing
  /// magnitude, then by decreasing imaginary part (of a conjugate pair, +im first), then by
  /// decreasing real part. The same in normalised and engineering units (the scalings leave a
  /// unchanged). Empty for ny = 0 (a finite impulse response). NaN values when a coefficient is
  /// not finite or the eigenvalue iteration does not converge.
  std::vector<std::complex<double>> poles() const;
  Eigen::VectorXd linearOutputLags() const override { return coefficients_.head(structure_.ny); }
  /// Every pole strictly inside the unit circle (true for ny = 0): the free run forgets its
  /// initial conditions and follows a bounded input with a bounded output. False when a pole is
  /// NaN.
  bool isStable() const;

  /// `data` must pass checkNarxData(structure(), normalisation(), data) (programmer error
  /// otherwise); the first min(N, maxLag) values are the measured y(0) (model.h's convention).
  Eigen::VectorXd predictOsa(const TimeSeries& data) const override;
  Eigen::VectorXd simulate(const TimeSeries& data) const override;

  Eigen::VectorXd parameters() const override { return coefficients_; }
  /// Replaces the coefficients (size parameterCount(), programmer error otherwise) and drops
  /// the covariance, which belonged to the fitted ones.
  void setParameters(const Eigen::VectorXd& parameters) override;
  Eigen::Index parameterCount() const override { return coefficients_.size(); }
  std::unique_ptr<Model> clone() const override { return std::make_unique<ArxModel>(*this); }
  std::unique_ptr<ModelStepper> stepper() const override;

 private:
  ArxModel(const NarxStructure& structure, const Normalisation& normalisation,
           Eigen::VectorXd coefficients)
      : structure_(structure),
        normalisation_(normalisation),
        coefficients_(std::move(coefficients)) {}
  // theta_engineering = T theta + t (an affine map, as the scalings are).
  void engineeringMap(Eigen::MatrixXd& T, Eigen::VectorXd& t) const;

  NarxStructure structure_;
  Normalisation normalisation_;
  Eigen::VectorXd coefficients_;
  Eigen::MatrixXd covariance_;
  double residualVariance_ = 0.0;
};

}  // namespace airmotor
