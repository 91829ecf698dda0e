#include "train/anfis_training.h"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "train/training_support.h"

namespace airmotor {

std::string AnfisTrainingOptions::validate() const {
  if (maxEpochs < 0) return "maxEpochs must be >= 0";
  if (!(goal >= 0.0) || !std::isfinite(goal)) return "goal must be a finite MSE >= 0";
  if (!(stepSize > 0.0) || !std::isfinite(stepSize)) return "stepSize must be positive";
  if (!(stepDecrease > 0.0 && stepDecrease < 1.0)) return "stepDecrease must lie in (0, 1)";
  if (!(stepIncrease > 1.0) || !std::isfinite(stepIncrease))
    return "stepIncrease must be finite and > 1";
  if (!(minWidth > 0.0) || !std::isfinite(minWidth)) return "minWidth must be positive";
  if (!(ridge >= 0.0) || !std::isfinite(ridge)) return "ridge must be finite and >= 0";
  return {};
}

Status refitConsequents(Anfis& model, const Eigen::MatrixXd& X, const Eigen::VectorXd& t,
                        double ridge, Eigen::MatrixXd* design) {
  // Columns scaled to unit norm first: in engineering units the x-columns (hundreds of counts or
  // rev/min) and the constant columns (at most 1) differ by orders of magnitude, which the
  // normal equations would square.
  Eigen::MatrixXd local;
  Eigen::MatrixXd& A = design ? *design : local;
  model.consequentDesign(X, A);
  Eigen::VectorXd norms = A.colwise().norm().transpose();
  for (Eigen::Index j = 0; j < norms.size(); ++j)
    if (!(norms(j) > 0.0)) norms(j) = 1.0;
  A.array().rowwise() /= norms.transpose().array();
  // A'A by rank updates of row chunks whose packed copies stay under Eigen's stack limit (as
  // the LM accumulation does): larger products malloc and fault in fresh pages every epoch.
  const Eigen::Index p = A.cols();
  Eigen::MatrixXd lhs = Eigen::MatrixXd::Zero(p, p);
  const Eigen::Index chunk =
      std::max<Eigen::Index>(16, (96 * 1024) / (8 * std::max<Eigen::Index>(p, 1)));
  for (Eigen::Index c = 0; c < A.rows(); c += chunk)
    lhs.selfadjointView<Eigen::Lower>().rankUpdate(
        A.middleRows(c, std::min(chunk, A.rows() - c)).transpose());
  // (LLT reads the lower triangle only.)
  const Eigen::VectorXd rhs = A.transpose() * t;
  lhs.diagonal().array() += ridge;  // unit diagonal: the ridge is relative
  const Eigen::LLT<Eigen::MatrixXd> llt(lhs);
  Eigen::VectorXd c;
  if (llt.info() == Eigen::Success) c = llt.solve(rhs);
  if (c.size() == 0 || !c.allFinite()) c = A.colPivHouseholderQr().solve(t);
  c = c.cwiseQuotient(norms);
  if (!c.allFinite())
    return Error{
        "The least-squares consequents are not finite: the data or the membership "
        "functions are degenerate."};
  model.setConsequentParameters(c);
  return {};
}

namespace {

double mseOf(const Anfis& model, const Eigen::MatrixXd& X, const Eigen::VectorXd& t) {
  return (model.evaluate(X) - t).squaredNorm() / static_cast<double>(t.size());
}

// Per premise parameter, the unit its step is measured in: 1 (the input's own unit) for widths,
// centres and feet; 1 / the input's range (the model's where finite, else the data's) for the
// dimensionless gbell slopes.
Eigen::VectorXd premiseScales(const Anfis& model, const Eigen::MatrixXd& X) {
  Eigen::VectorXd s(model.premiseCount());
  Eigen::Index at = 0;
  for (int j = 0; j < model.inputCount(); ++j) {
    double range = 0.0;
    if (model.rangeLow().size() == model.inputCount())
      range = model.rangeHigh()(j) - model.rangeLow()(j);
    if (!(std::isfinite(range) && range > 0.0) && X.rows() > 0)
      range = X.col(j).maxCoeff() - X.col(j).minCoeff();
    if (!(std::isfinite(range) && range > 0.0)) range = 1.0;
    for (const Membership& m : model.memberships()[std::size_t(j)])
      for (int i = 0; i < m.parameterCount(); ++i)
        s(at++) = m.kind == MembershipKind::GBell && i == 1 ? 1.0 / range : 1.0;
  }
  return s;
}

// Jang's step-size rule on the history of training errors.
double adaptStep(const std::vector<double>& errors, double step, const AnfisTrainingOptions& o) {
  const std::size_t n = errors.size();
  if (n < 5) return step;
  const double* e = errors.data() + n - 5;
  const bool fourDown = e[0] > e[1] && e[1] > e[2] && e[2] > e[3] && e[3] > e[4];
  const bool twoUpDown = e[0] < e[1] && e[1] > e[2] && e[2] < e[3] && e[3] > e[4];
  if (fourDown) return step * o.stepIncrease;
  if (twoUpDown) return step * o.stepDecrease;
  return step;
}

}  // namespace

TrainingSummary trainAnfis(Anfis& model, const Eigen::MatrixXd& X, const Eigen::VectorXd& t,
                           const Eigen::MatrixXd* checkX, const Eigen::VectorXd* checkT,
                           const AnfisTrainingOptions& options, const ProgressCallback& progress,
                           std::stop_token stop) {
  EpochLog log(progress);
  if (std::string e = options.validate(); !e.empty())
    return log.finish(StopReason::InvalidOptions, "Invalid options: " + e + ".", 0);
  if (X.rows() == 0 || X.rows() != t.size() || X.cols() != model.inputCount())
    return log.finish(StopReason::NumericalFailure,
                      "The training rows do not match the model's inputs or the targets.", 0);
  const bool checking = checkX != nullptr && checkT != nullptr && checkT->size() > 0;
  const auto rows = static_cast<double>(t.size());

  Anfis best = model;
  int bestEpoch = 0;
  double bestCheck = std::numeric_limits<double>::infinity();
  Anfis last = model;  // the parameters of the last recorded epoch
  std::vector<double> errors;
  double step = options.stepSize;
  Eigen::VectorXd gradient;
  Eigen::MatrixXd design;  // the least-squares design matrix, one buffer for every epoch
  const Eigen::VectorXd scale = options.rangeScaledSlopes
                                    ? premiseScales(model, X)
                                    : Eigen::VectorXd::Ones(model.premiseCount());

  auto record = [&](int epoch, double trainMse, double gradientNorm) {
    double checkMse = -1.0;
    if (checking) {
      checkMse = mseOf(model, *checkX, *checkT);
      if (checkMse < bestCheck) {
        bestCheck = checkMse;
        best = model;
        bestEpoch = epoch;
      }
    }
    last = model;
    log.add({epoch, trainMse, checkMse, gradientNorm, step, 0.0});
  };
  auto end = [&](StopReason reason, std::string message, int epochs) {
    model = checking ? best : last;
    TrainingSummary s = log.finish(reason, std::move(message), checking ? bestEpoch : epochs);
    s.epochs = epochs;
    return s;
  };

  double sse = model.premiseGradient(X, t, gradient);
  if (!std::isfinite(sse))
    return end(StopReason::NumericalFailure, "The initial error is not finite.", 0);
  record(0, sse / rows, gradient.cwiseProduct(scale).norm());
  for (int epoch = 1; epoch <= options.maxEpochs; ++epoch) {
    if (stop.stop_requested())
      return end(StopReason::Cancelled, "Training was cancelled.", epoch - 1);
    // Forward pass: the consequents by least squares (hybrid) ...
    if (options.hybrid) {
      if (Status st = refitConsequents(model, X, t, options.ridge, &design); !st)
        return end(StopReason::NumericalFailure, st.message(), epoch - 1);
    }
    // ... backward pass: the error and its premise gradient at these consequents.
    sse = model.premiseGradient(X, t, gradient);
    Eigen::VectorXd consequentGradient;
    if (!options.hybrid) {
      const Eigen::MatrixXd A = model.consequentDesign(X);
      consequentGradient = A.transpose() * (A * model.consequentParameters() - t);
    }
    if (!std::isfinite(sse) || !gradient.allFinite())
      return end(StopReason::NumericalFailure,
                 "The error became non-finite at epoch " + std::to_string(epoch) +
                     "; the parameters of epoch " + std::to_string(epoch - 1) + " are kept.",
                 epoch - 1);
    // The gradient in the step's coordinates p_i / s_i.
    gradient.array() *= scale.array();
    const double norm = std::sqrt(gradient.squaredNorm() + consequentGradient.squaredNorm());
    errors.push_back(std::sqrt(sse / rows));
    step = adaptStep(errors, step, options);
    record(epoch, sse / rows, norm);
    if (sse / rows <= options.goal)
      return end(StopReason::Goal,
                 "The training MSE " + formatValue(sse / rows) + " reached the goal.", epoch);
    if (norm == 0.0) return end(StopReason::MinGradient, "The gradient vanished.", epoch);
    if (epoch == options.maxEpochs) break;
    // Jang's premise update: a step of length `step` against the gradient.
    model.setPremiseParameters(model.premiseParameters() -
                               (step / norm) * gradient.cwiseProduct(scale));
    if (!options.hybrid)
      model.setConsequentParameters(model.consequentParameters() -
                                    (step / norm) * consequentGradient);
    model.constrain(options.minWidth);
  }
  return end(StopReason::MaxEpochs,
             "Reached the maximum of " + std::to_string(options.maxEpochs) + " epochs.",
             options.maxEpochs);
}

}  // namespace airmotor
