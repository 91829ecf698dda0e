#include "model/narx_mlp.h"

#include <cassert>
#include <sstream>

#include "model/narx.h"

namespace airmotor {

Result<NarxMlp> NarxMlp::create(const NarxStructure& structure, const MlpOptions& options,
                                const Normalisation& normalisation, std::uint64_t seed) {
  if (std::string problem = structure.validate(); !problem.empty()) return Error{problem};
  if (std::string problem = options.validate(); !problem.empty()) return Error{problem};
  return fromParts(structure, normalisation, Mlp::create(structure.regressorSize(), options, seed));
}

Result<NarxMlp> NarxMlp::fromParts(const NarxStructure& structure,
                                   const Normalisation& normalisation, Mlp mlp) {
  if (std::string problem = structure.validate(); !problem.empty()) return Error{problem};
  if (std::string problem = checkNarxNormalisation(structure, normalisation); !problem.empty())
    return Error{problem};
  if (mlp.inputCount() != structure.regressorSize()) {
    std::ostringstream msg;
    msg << "The network has " << mlp.inputCount() << " inputs, but the NARX structure has "
        << structure.regressorSize() << " regressors.";
    return Error{msg.str()};
  }
  return NarxMlp(structure, normalisation, std::move(mlp));
}

Eigen::VectorXd NarxMlp::predictOsa(const TimeSeries& data) const {
  assert(checkNarxData(structure_, normalisation_, data).empty());
  const Eigen::MatrixXd u = normalisedInputs(normalisation_, data);
  const Eigen::VectorXd y = normalisedOutput(normalisation_, data);
  // All regressors are known in advance: one batch forward instead of a sample loop.
  const Eigen::VectorXd predicted = mlp_.evaluate(narxRegressors(structure_, u, y));
  const Eigen::Index lag = data.size() - predicted.size();
  Eigen::VectorXd out(data.size());
  out.head(lag) = data.y(0).head(lag);
  out.tail(predicted.size()) = normalisation_.outputs[0].invert(predicted);
  return out;
}

Eigen::VectorXd NarxMlp::simulate(const TimeSeries& data) const {
  assert(checkNarxData(structure_, normalisation_, data).empty());
  const Eigen::MatrixXd u = normalisedInputs(normalisation_, data);
  const Eigen::VectorXd y = normalisedOutput(normalisation_, data);
  const Eigen::VectorXd run =
      simulateNarx(structure_, u, y, [this](const double* x) { return mlp_.evaluate(x); });
  Eigen::VectorXd out = normalisation_.outputs[0].invert(run);
  // The initial conditions are the measured values exactly, not their round trip.
  const Eigen::Index lag = std::min<Eigen::Index>(data.size(), structure_.maxLag());
  out.head(lag) = data.y(0).head(lag);
  return out;
}

void NarxMlp::setParameters(const Eigen::VectorXd& parameters) {
  mlp_.setParameters(parameters);
}

Result<NarxMlpProblem> NarxMlpProblem::create(NarxMlp& model, const TimeSeries& data) {
  const NarxStructure& s = model.structure();
  if (std::string problem = checkNarxData(s, model.normalisation(), data); !problem.empty())
    return Error{problem};
  if (data.size() <= s.maxLag()) {
    std::ostringstream msg;
    msg << "The data has " << data.size() << " samples, but the model needs more than "
        << s.maxLag() << " (its largest lag) to train.";
    return Error{msg.str()};
  }
  const Eigen::MatrixXd u = normalisedInputs(model.normalisation(), data);
  const Eigen::VectorXd y = normalisedOutput(model.normalisation(), data);
  return NarxMlpProblem(model.mlp(), narxRegressors(s, u, y), narxTargets(s, y));
}

NarxMlpProblem::NarxMlpProblem(Mlp& mlp, Eigen::MatrixXd regressors, Eigen::VectorXd targets)
    : mlp_(&mlp), regressors_(std::move(regressors)), targets_(std::move(targets)) {
  assert(regressors_.rows() == targets_.size() && regressors_.cols() == mlp.inputCount());
}

void NarxMlpProblem::evaluate(Eigen::Index begin, Eigen::Index end, Eigen::VectorXd& residuals,
                              Eigen::MatrixXd* jacobian) const {
  assert(0 <= begin && begin <= end && end <= residualCount());
  if (jacobian != nullptr) {
    mlp_->jacobian(regressors_, begin, end, residuals, *jacobian);
  } else {
    mlp_->evaluate(regressors_, begin, end, residuals);
  }
  residuals -= targets_.segment(begin, end - begin);
}

}  // namespace airmotor
