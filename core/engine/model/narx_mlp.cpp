#include "model/narx_mlp.h"

#include <algorithm>
#include <cassert>
#include <sstream>

#include "model/narx.h"

namespace airmotor {
namespace {

// The network on the scaled regressor, its output unscaled.
class NarxMlpStepper : public ModelStepper {
 public:
  NarxMlpStepper(const NarxStructure& s, const Normalisation& n, const Mlp& mlp)
      : history_(s, &n), output_(n.outputs[0]), mlp_(mlp) {}

  using ModelStepper::step;
  void reset(double y, const double* u) override { history_.reset(y, u); }
  void reset(const TimeSeries& data, Eigen::Index k) override { history_.reset(data, k); }
  double step(const double* u, const double* next) override {
    const double y = mlp_.evaluate(history_.regressor(u, next));
    history_.push(y);
    return output_.invert(y);
  }

 private:
  NarxHistory history_;
  MinMaxScaling output_;
  Mlp mlp_;
};

}  // namespace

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

Result<NarxMlp> NarxMlp::mean(const std::vector<const NarxMlp*>& members) {
  if (members.empty()) return Error{"A mean of models needs at least one model."};
  const NarxMlp& first = *members.front();
  NarxStructure wide = first.structure_;
  int oldest = first.structure_.nk + first.structure_.nu;  // one past the oldest input lag
  for (const NarxMlp* m : members) {
    const NarxStructure& s = m->structure_;
    if (s.inputs != first.structure_.inputs)
      return Error{"The models to average differ in their input channels."};
    if (!(m->normalisation_ == first.normalisation_))
      return Error{
          "The models to average differ in their normalisation: they were not fitted on the "
          "same data."};
    wide.ny = std::max(wide.ny, s.ny);
    wide.nk = std::min(wide.nk, s.nk);
    oldest = std::max(oldest, s.nk + s.nu);
  }
  wide.nu = oldest - wide.nk;
  if (std::string problem = wide.validate(); !problem.empty()) return Error{problem};
  // A member of the wide structure already is averaged as it is; the others read their own
  // regressors out of the wide one.
  std::vector<Mlp> widened;
  widened.reserve(members.size());
  std::vector<const Mlp*> networks;
  for (const NarxMlp* m : members) {
    const NarxStructure& s = m->structure_;
    if (s.ny == wide.ny && s.nu == wide.nu && s.nk == wide.nk) {
      networks.push_back(&m->mlp_);
      continue;
    }
    std::vector<int> position;  // fillNarxRegressor's layout: the output lags, then per input
    for (int i = 0; i < s.ny; ++i)
      position.push_back(i);
    for (int c = 0; c < s.inputs; ++c)
      for (int j = 0; j < s.nu; ++j)
        position.push_back(wide.ny + c * wide.nu + (s.nk + j - wide.nk));
    Result<Mlp> network = m->mlp_.withInputs(wide.regressorSize(), position);
    if (!network) return network.error();
    widened.push_back(std::move(network).value());
    networks.push_back(&widened.back());
  }
  Result<Mlp> averaged = Mlp::mean(networks);
  if (!averaged) return averaged.error();
  return fromParts(wide, first.normalisation_, std::move(averaged).value());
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

std::unique_ptr<ModelStepper> NarxMlp::stepper() const {
  return std::make_unique<NarxMlpStepper>(structure_, normalisation_, mlp_);
}

Eigen::VectorXd NarxMlp::linearOutputLags() const {
  if (mlp_.outputActivation() != OutputActivation::Linear) return {};
  const Eigen::Index ny = structure_.ny;  // the regressor's first ny values are the output lags
  if (mlp_.hasBypass()) return mlp_.parameters().segment(mlp_.bypassOffset(), ny);
  if (mlp_.hiddenSizes().empty()) return mlp_.parameters().segment(mlp_.outputOffset(), ny);
  return {};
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

Result<NarxMlpProblem> NarxMlpProblem::create(NarxMlp& model, const RecordSet& records) {
  if (records.size() == 1) return create(model, records.front());
  const NarxStructure& s = model.structure();
  for (std::size_t i = 0; i < records.size(); ++i)
    if (std::string problem = checkNarxData(s, model.normalisation(), records[i].data);
        !problem.empty())
      return Error{records.label(i) + ": " + problem};
  Eigen::MatrixXd x;
  Eigen::VectorXd t;
  stackedNarxRegressors(s, records, &model.normalisation(), x, t);
  if (t.size() == 0) {
    std::ostringstream msg;
    msg << "None of the " << records.size() << " records has more than " << s.maxLag()
        << " samples (the model's largest lag): there is nothing to train on.";
    return Error{msg.str()};
  }
  return NarxMlpProblem(model.mlp(), std::move(x), std::move(t));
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

Result<NarxMlpFreeRunProblem> NarxMlpFreeRunProblem::create(NarxMlp& model, const TimeSeries& data,
                                                            double maxJacobianBytes) {
  const NarxStructure& s = model.structure();
  if (std::string problem = checkNarxData(s, model.normalisation(), data); !problem.empty())
    return Error{problem};
  if (s.ny == 0)
    return Error{
        "The model has no output lags (ny = 0): its free run is its one-step-ahead "
        "prediction, so there is nothing to train in free run."};
  if (data.size() <= s.maxLag()) {
    std::ostringstream msg;
    msg << "The data has " << data.size() << " samples, but the model needs more than "
        << s.maxLag() << " (its largest lag) to train.";
    return Error{msg.str()};
  }
  const double bytes = 8.0 * static_cast<double>(data.size() - s.maxLag()) *
                       static_cast<double>(model.mlp().parameterCount());
  if (bytes > maxJacobianBytes) {
    std::ostringstream msg;
    msg << "Free-run training holds the Jacobian of the whole record: " << data.size() - s.maxLag()
        << " rows x " << model.mlp().parameterCount()
        << " parameters = " << bytes / (1024.0 * 1024.0) << " MiB, over the limit of "
        << maxJacobianBytes / (1024.0 * 1024.0) << " MiB; train it on a shorter record.";
    return Error{msg.str()};
  }
  return NarxMlpFreeRunProblem(model.mlp(), s, normalisedInputs(model.normalisation(), data),
                               normalisedOutput(model.normalisation(), data));
}

void NarxMlpFreeRunProblem::evaluate(Eigen::Index begin, Eigen::Index end,
                                     Eigen::VectorXd& residuals, Eigen::MatrixXd* jacobian) const {
  assert(0 <= begin && begin <= end && end <= residualCount());
  const Eigen::Index lag = structure_.maxLag();
  const Eigen::Index n = y_.size();
  const Eigen::Index params = mlp_->parameterCount();
  const int ny = structure_.ny;
  // The free run in normalised units: measured initial conditions, then own outputs.
  Eigen::VectorXd run = y_;
  Eigen::VectorXd x(structure_.regressorSize());
  Eigen::VectorXd dx(structure_.regressorSize());
  // Rows of d run(k) / dw for every k >= lag (zero for the initial conditions); all of them are
  // needed when a Jacobian is asked for, as the recursion reaches back ny rows.
  Eigen::MatrixXd all;
  if (jacobian) all.setZero(n - lag, params);
  Eigen::VectorXd dw(params);
  residuals.resize(end - begin);
  const Eigen::Index last = lag + end;  // samples lag .. last-1 are needed
  for (Eigen::Index k = lag; k < last; ++k) {
    fillNarxRegressor(structure_, u_, run, k, x.data());
    if (jacobian) {
      run(k) = mlp_->gradients(x.data(), dw.data(), dx.data());
      auto row = all.row(k - lag);
      row = dw.transpose();
      // The output lags are the regressor's first ny entries: y(k-1) .. y(k-ny).
      for (int i = 1; i <= ny; ++i)
        if (k - i >= lag) row += dx(i - 1) * all.row(k - i - lag);
    } else {
      run(k) = mlp_->evaluate(x.data());
    }
    if (k - lag >= begin) residuals(k - lag - begin) = run(k) - y_(k);
  }
  if (jacobian) *jacobian = all.middleRows(begin, end - begin);
}

}  // namespace airmotor
