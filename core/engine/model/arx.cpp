#include "model/arx.h"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "model/narx.h"

namespace airmotor {
namespace {

// The regressor matrix with a column of ones for the constant.
Eigen::MatrixXd withConstant(Eigen::MatrixXd x) {
  x.conservativeResize(Eigen::NoChange, x.cols() + 1);
  x.col(x.cols() - 1).setOnes();
  return x;
}

// The linear recursion on the scaled regressor, as simulate() computes it.
class ArxStepper : public ModelStepper {
 public:
  ArxStepper(const NarxStructure& s, const Normalisation& n, const Eigen::VectorXd& coefficients)
      : history_(s, &n), output_(n.outputs[0]), coefficients_(coefficients) {}

  using ModelStepper::step;
  void reset(double y, const double* u) override { history_.reset(y, u); }
  void reset(const TimeSeries& data, Eigen::Index k) override { history_.reset(data, k); }
  double step(const double* u, const double* next) override {
    const Eigen::Index r = coefficients_.size() - 1;
    const double y = Eigen::Map<const Eigen::VectorXd>(history_.regressor(u, next), r)
                         .dot(coefficients_.head(r)) +
                     coefficients_(r);
    history_.push(y);
    return output_.invert(y);
  }

 private:
  NarxHistory history_;
  MinMaxScaling output_;
  Eigen::VectorXd coefficients_;
};

}  // namespace

Result<ArxModel> ArxModel::fit(const NarxStructure& structure, const TimeSeries& estimation) {
  return fit(structure, RecordSet(estimation));
}

Result<ArxModel> ArxModel::fit(const NarxStructure& structure, const RecordSet& estimation) {
  if (std::string problem = structure.validate(); !problem.empty()) return Error{problem};
  if (estimation.empty() || estimation.samples() == 0)
    return Error{"The estimation data has no samples."};
  const Normalisation normalisation = Normalisation::fit(estimation.joined());
  for (std::size_t i = 0; i < estimation.size(); ++i) {
    if (std::string problem = checkNarxData(structure, normalisation, estimation[i].data);
        !problem.empty())
      return Error{estimation.size() == 1 ? problem : estimation.label(i) + ": " + problem};
  }

  Eigen::MatrixXd regressors;
  Eigen::VectorXd target;
  stackedNarxRegressors(structure, estimation, &normalisation, regressors, target);
  const Eigen::MatrixXd x = withConstant(regressors);
  const Eigen::Index p = x.cols();
  if (x.rows() <= p) {
    std::ostringstream msg;
    msg << "The ARX model has " << p << " coefficients, but the estimation data gives only "
        << x.rows() << " usable samples; it needs at least " << p + 1 << '.';
    return Error{msg.str()};
  }

  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(x);
  if (qr.rank() < p) {
    std::ostringstream msg;
    msg << "The ARX regressors are rank deficient (rank " << qr.rank() << " of " << p
        << "): an input is constant or not rich enough for the lags asked.";
    return Error{msg.str()};
  }
  ArxModel model(structure, normalisation, qr.solve(target));

  // sigma^2 (X'X)^-1 from X P = Q R: (X'X)^-1 = P R^-1 R^-T P'.
  const Eigen::VectorXd residuals = x * model.coefficients_ - target;
  model.residualVariance_ = residuals.squaredNorm() / static_cast<double>(x.rows() - p);
  const Eigen::MatrixXd rInverse =
      qr.matrixR().topLeftCorner(p, p).triangularView<Eigen::Upper>().solve(
          Eigen::MatrixXd::Identity(p, p));
  const Eigen::MatrixXd pivoted = rInverse * rInverse.transpose();
  const auto& permutation = qr.colsPermutation();
  model.covariance_ = model.residualVariance_ * (permutation * pivoted * permutation.transpose());
  return model;
}

Result<ArxModel> ArxModel::fromParts(const NarxStructure& structure,
                                     const Normalisation& normalisation,
                                     Eigen::VectorXd coefficients) {
  if (std::string problem = structure.validate(); !problem.empty()) return Error{problem};
  if (std::string problem = checkNarxNormalisation(structure, normalisation); !problem.empty())
    return Error{problem};
  if (coefficients.size() != structure.regressorSize() + 1) {
    std::ostringstream msg;
    msg << "An ARX model of this structure has " << structure.regressorSize() + 1
        << " coefficients, not " << coefficients.size() << '.';
    return Error{msg.str()};
  }
  return ArxModel(structure, normalisation, std::move(coefficients));
}

Eigen::VectorXd ArxModel::standardErrors() const {
  return covariance_.diagonal().cwiseSqrt();
}

void ArxModel::engineeringMap(Eigen::MatrixXd& T, Eigen::VectorXd& t) const {
  // Each scaling is affine, s(x) = g x + o. Substituting y_n = g_y y + o_y and
  // u_nj = g_j u_j + o_j into the normalised model and solving for y(k) gives the map.
  const Eigen::Index p = coefficients_.size();
  const MinMaxScaling& sy = normalisation_.outputs[0];
  const double gy = sy.gain();
  const double oy = sy.apply(0.0);
  T = Eigen::MatrixXd::Zero(p, p);
  t = Eigen::VectorXd::Zero(p);
  Eigen::Index c = 0;
  for (int i = 0; i < structure_.ny; ++i, ++c) {
    T(c, c) = 1.0;
    T(p - 1, c) = oy / gy;
  }
  for (int j = 0; j < structure_.inputs; ++j) {
    const MinMaxScaling& su = normalisation_.inputs[std::size_t(j)];
    for (int i = 0; i < structure_.nu; ++i, ++c) {
      T(c, c) = su.gain() / gy;
      T(p - 1, c) = su.apply(0.0) / gy;
    }
  }
  T(p - 1, p - 1) = 1.0 / gy;
  t(p - 1) = -oy / gy;
}

Eigen::VectorXd ArxModel::engineeringCoefficients() const {
  Eigen::MatrixXd T;
  Eigen::VectorXd t;
  engineeringMap(T, t);
  return T * coefficients_ + t;
}

Eigen::VectorXd ArxModel::engineeringStandardErrors() const {
  if (covariance_.size() == 0) return {};
  Eigen::MatrixXd T;
  Eigen::VectorXd t;
  engineeringMap(T, t);
  return (T * covariance_ * T.transpose()).diagonal().cwiseSqrt();
}

std::vector<std::complex<double>> ArxModel::poles() const {
  return outputPolynomialPoles(linearOutputLags());
}

bool ArxModel::isStable() const {
  return insideUnitCircle(poles());
}

Eigen::VectorXd ArxModel::predictOsa(const TimeSeries& data) const {
  assert(checkNarxData(structure_, normalisation_, data).empty());
  const Eigen::MatrixXd u = normalisedInputs(normalisation_, data);
  const Eigen::VectorXd y = normalisedOutput(normalisation_, data);
  const Eigen::Index p = coefficients_.size();
  const Eigen::VectorXd predicted =
      (narxRegressors(structure_, u, y) * coefficients_.head(p - 1)).array() + coefficients_(p - 1);
  const Eigen::Index lag = data.size() - predicted.size();
  Eigen::VectorXd out(data.size());
  out.head(lag) = data.y(0).head(lag);
  out.tail(predicted.size()) = normalisation_.outputs[0].invert(predicted);
  return out;
}

Eigen::VectorXd ArxModel::simulate(const TimeSeries& data) const {
  assert(checkNarxData(structure_, normalisation_, data).empty());
  const Eigen::MatrixXd u = normalisedInputs(normalisation_, data);
  const Eigen::VectorXd y = normalisedOutput(normalisation_, data);
  const Eigen::Index r = coefficients_.size() - 1;
  const Eigen::VectorXd run = simulateNarx(structure_, u, y, [this, r](const double* x) {
    return Eigen::Map<const Eigen::VectorXd>(x, r).dot(coefficients_.head(r)) + coefficients_(r);
  });
  Eigen::VectorXd out = normalisation_.outputs[0].invert(run);
  const Eigen::Index lag = std::min<Eigen::Index>(data.size(), structure_.maxLag());
  out.head(lag) = data.y(0).head(lag);
  return out;
}

std::unique_ptr<ModelStepper> ArxModel::stepper() const {
  return std::make_unique<ArxStepper>(structure_, normalisation_, coefficients_);
}

void ArxModel::setParameters(const Eigen::VectorXd& parameters) {
  assert(parameters.size() == coefficients_.size());
  coefficients_ = parameters;
  covariance_.resize(0, 0);
  residualVariance_ = 0.0;
}

}  // namespace airmotor
