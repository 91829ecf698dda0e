#include "model/narx_anfis.h"

#include <cassert>
#include <sstream>
#include <utility>

#include "model/narx.h"

namespace airmotor {
namespace {

// The ANFIS on the regressor in engineering units (it clips its inputs to its ranges itself).
class NarxAnfisStepper : public ModelStepper {
 public:
  NarxAnfisStepper(const NarxStructure& s, const Anfis& anfis)
      : history_(s, nullptr), anfis_(anfis) {}

  using ModelStepper::step;
  void reset(double y, const double* u) override { history_.reset(y, u); }
  void reset(const TimeSeries& data, Eigen::Index k) override { history_.reset(data, k); }
  double step(const double* u, const double* next) override {
    const double y = anfis_.evaluate(history_.regressor(u, next));
    history_.push(y);
    return y;
  }

 private:
  NarxHistory history_;
  Anfis anfis_;
};

}  // namespace

NarxAnfis::NarxAnfis(const NarxStructure& s, Anfis anfis)
    : structure_(s), anfis_(std::move(anfis)) {
  identity_.inputs.assign(std::size_t(s.inputs), MinMaxScaling{-1.0, 1.0, -1.0, 1.0});
  identity_.outputs = {MinMaxScaling{-1.0, 1.0, -1.0, 1.0}};
}

Result<NarxAnfis> NarxAnfis::create(const NarxStructure& structure, Anfis anfis) {
  if (std::string e = structure.validate(); !e.empty()) return Error{e};
  if (std::string e = anfis.validate(); !e.empty()) return Error{e};
  if (anfis.inputCount() != structure.regressorSize()) {
    std::ostringstream msg;
    msg << "The ANFIS has " << anfis.inputCount() << " inputs, but the NARX structure has "
        << structure.regressorSize() << " regressors.";
    return Error{msg.str()};
  }
  return NarxAnfis(structure, std::move(anfis));
}

Eigen::VectorXd NarxAnfis::predictOsa(const TimeSeries& data) const {
  assert(checkNarxData(structure_, identity_, data).empty());
  const Eigen::MatrixXd u = data.inputMatrix();
  const Eigen::VectorXd& y = data.y(0);
  const Eigen::MatrixXd X = narxRegressors(structure_, u, y);
  Eigen::VectorXd out(data.size());
  const Eigen::Index lag = data.size() - X.rows();
  out.head(lag) = y.head(lag);
  if (X.rows() > 0) out.tail(X.rows()) = anfis_.evaluate(X);
  return out;
}

Eigen::VectorXd NarxAnfis::simulate(const TimeSeries& data) const {
  assert(checkNarxData(structure_, identity_, data).empty());
  return simulateNarx(structure_, data.inputMatrix(), data.y(0),
                      [this](const double* x) { return anfis_.evaluate(x); });
}

std::unique_ptr<ModelStepper> NarxAnfis::stepper() const {
  return std::make_unique<NarxAnfisStepper>(structure_, anfis_);
}

Eigen::VectorXd NarxAnfis::parameters() const {
  Eigen::VectorXd p(parameterCount());
  p << anfis_.premiseParameters(), anfis_.consequentParameters();
  return p;
}

void NarxAnfis::setParameters(const Eigen::VectorXd& p) {
  assert(p.size() == parameterCount());
  anfis_.setPremiseParameters(p.head(anfis_.premiseCount()));
  anfis_.setConsequentParameters(p.tail(anfis_.consequentCount()));
}

Eigen::Index NarxAnfis::parameterCount() const {
  return anfis_.premiseCount() + anfis_.consequentCount();
}

}  // namespace airmotor
