#include "model/mimo.h"

#include <cassert>
#include <utility>

namespace airmotor {

Result<MimoModel> MimoModel::create(std::vector<std::unique_ptr<Model>> members, int inputs) {
  if (members.size() < 2) return Error{"A model of several outputs needs a model per output."};
  for (const auto& m : members)
    if (!m) return Error{"A model of several outputs has a missing member."};
  const NarxStructure& s = members.front()->structure();
  if (s.nk < 1)
    return Error{
        "A model of several outputs needs nk >= 1: another output's y(k) is not known "
        "when y(k) is predicted."};
  const auto outputs = static_cast<int>(members.size());
  for (const auto& m : members) {
    const NarxStructure& t = m->structure();
    if (t.ny != s.ny || t.nu != s.nu || t.nk != s.nk)
      return Error{"The models of a model of several outputs differ in their lags."};
    if (t.inputs != inputs + outputs - 1)
      return Error{"Each model of a model of " + std::to_string(outputs) + " outputs and " +
                   std::to_string(inputs) + " inputs takes " +
                   std::to_string(inputs + outputs - 1) + " inputs (the other outputs' too); " +
                   "one takes " + std::to_string(t.inputs) + "."};
  }
  return MimoModel(std::move(members), inputs);
}

MimoModel::MimoModel(const MimoModel& other) : inputs_(other.inputs_) {
  for (const auto& m : other.members_)
    members_.push_back(m->clone());
}

MimoModel& MimoModel::operator=(const MimoModel& other) {
  if (this != &other) *this = MimoModel(other);
  return *this;
}

Result<TimeSeries> MimoModel::memberData(const TimeSeries& data, int i) const {
  if (static_cast<int>(data.inputs().size()) != inputs_ ||
      static_cast<int>(data.outputs().size()) != outputCount())
    return Error{"The data have " + std::to_string(data.inputs().size()) + " inputs and " +
                 std::to_string(data.outputs().size()) + " outputs; the model " +
                 std::to_string(inputs_) + " and " + std::to_string(outputCount()) + "."};
  std::vector<Channel> in = data.inputs();
  for (int l = 0; l < outputCount(); ++l)
    if (l != i) in.push_back(data.outputs()[static_cast<std::size_t>(l)]);
  return data.withChannels(std::move(in), {data.outputs()[static_cast<std::size_t>(i)]});
}

Eigen::MatrixXd MimoModel::predictOsa(const TimeSeries& data) const {
  Eigen::MatrixXd out(data.size(), outputCount());
  for (int i = 0; i < outputCount(); ++i)
    out.col(i) = member(i).predictOsa(memberData(data, i).value());
  return out;
}

Eigen::MatrixXd MimoModel::simulate(const TimeSeries& data) const {
  const Eigen::Index n = data.size();
  const int p = outputCount();
  Eigen::MatrixXd y = data.outputMatrix();  // the measured initial conditions, then predictions
  const Eigen::MatrixXd u = data.inputMatrix();
  const Eigen::Index lag = maxLag();
  if (n <= lag) return y;
  const Eigen::Index start = std::max<Eigen::Index>(lag - 1, 0);
  std::vector<std::unique_ptr<ModelStepper>> steppers;
  for (int i = 0; i < p; ++i) {
    steppers.push_back(member(i).stepper());
    steppers.back()->reset(memberData(data, i).value(), start);
  }
  std::vector<double> in(static_cast<std::size_t>(inputs_ + p - 1));
  Eigen::VectorXd next(p);
  for (Eigen::Index k = start; k + 1 < n; ++k) {
    for (int i = 0; i < p; ++i) {
      std::size_t c = 0;
      for (int j = 0; j < inputs_; ++j)
        in[c++] = u(k, j);
      for (int l = 0; l < p; ++l)
        if (l != i) in[c++] = y(k, l);
      next(i) = steppers[static_cast<std::size_t>(i)]->step(in.data());  // nk >= 1: no u(k+1)
    }
    y.row(k + 1) = next.transpose();
  }
  return y;
}

}  // namespace airmotor
