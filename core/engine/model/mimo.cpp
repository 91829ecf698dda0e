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
  return mimoMemberSeries(data, i);
}

void MimoModel::memberInputs(int i, const double* u, const double* y, double* out) const {
  for (int j = 0; j < inputs_; ++j)
    *out++ = u[j];
  for (int l = 0; l < outputCount(); ++l)
    if (l != i) *out++ = y[l];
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
  // Row-major: a sample's inputs and outputs contiguous for memberInputs. The outputs are the
  // measured initial conditions, then the predictions.
  using Rows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  Rows y = data.outputMatrix();
  const Rows u = data.inputMatrix();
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
      memberInputs(i, u.row(k).data(), y.row(k).data(), in.data());
      next(i) = steppers[static_cast<std::size_t>(i)]->step(in.data());  // nk >= 1: no u(k+1)
    }
    y.row(k + 1) = next.transpose();
  }
  return y;
}

namespace {

// Every record through f, names and first samples kept.
template <class F>
Result<RecordSet> eachRecord(const RecordSet& records, F f) {
  std::vector<Record> out;
  for (const Record& r : records) {
    Result<TimeSeries> data = f(r.data);
    if (!data) return data.error();
    out.push_back(Record{std::move(data).value(), r.name, r.first});
  }
  return RecordSet::create(std::move(out));
}

}  // namespace

Result<TimeSeries> mimoMemberSeries(const TimeSeries& data, int i) {
  std::vector<Channel> in = data.inputs();
  for (std::size_t l = 0; l < data.outputs().size(); ++l)
    if (static_cast<int>(l) != i) in.push_back(data.outputs()[l]);
  return data.withChannels(std::move(in), {data.outputs()[static_cast<std::size_t>(i)]});
}

Result<RecordSet> mimoMemberRecords(const RecordSet& records, int i) {
  return eachRecord(records, [i](const TimeSeries& d) { return mimoMemberSeries(d, i); });
}

Result<RecordSet> mimoOutputRecords(const RecordSet& records, int i) {
  return eachRecord(records, [i](const TimeSeries& d) {
    return d.withChannels(d.inputs(), {d.outputs()[static_cast<std::size_t>(i)]});
  });
}

}  // namespace airmotor
