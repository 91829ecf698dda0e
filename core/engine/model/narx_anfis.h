#pragma once
// The NARX model with an ANFIS as its function (the study's third model), in engineering units:
// the membership functions lie over the regressors' own ranges (rev/min, counts), as a user
// reads and drags them, and as MATLAB's .fis files hold them.

#include <Eigen/Core>
#include <memory>
#include <string>

#include "common/result.h"
#include "model/anfis.h"
#include "model/model.h"

namespace airmotor {

/// y(k) = anfis(regressor of k) with the regressor of fillNarxRegressor() in engineering units.
/// normalisation() is the identity (one scaling per input and the output), kept for the Model
/// contract. parameters(): the premises, then the consequents (Anfis's orders).
class NarxAnfis final : public Model {
 public:
  /// Fails when the structure is invalid or the ANFIS does not have structure.regressorSize()
  /// inputs or is invalid.
  static Result<NarxAnfis> create(const NarxStructure& structure, Anfis anfis);

  std::string type() const override { return "anfis"; }
  ConcreteModel concrete() const override { return this; }
  MutableConcreteModel concrete() override { return this; }
  const NarxStructure& structure() const override { return structure_; }
  const Normalisation& normalisation() const override { return identity_; }
  const Anfis& anfis() const { return anfis_; }
  Anfis& anfis() { return anfis_; }

  /// `data` must pass checkNarxData (programmer error otherwise); model.h's conventions.
  Eigen::VectorXd predictOsa(const TimeSeries& data) const override;
  Eigen::VectorXd simulate(const TimeSeries& data) const override;

  Eigen::VectorXd parameters() const override;
  void setParameters(const Eigen::VectorXd& parameters) override;
  Eigen::Index parameterCount() const override;
  std::unique_ptr<Model> clone() const override { return std::make_unique<NarxAnfis>(*this); }
  std::unique_ptr<ModelStepper> stepper() const override;

 private:
  NarxAnfis(const NarxStructure& s, Anfis anfis);
  NarxStructure structure_;
  Normalisation identity_;
  Anfis anfis_;
};

}  // namespace airmotor
