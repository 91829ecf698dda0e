#pragma once
// A model of several outputs (issue 22, item 3): one model per output, kept together, each
// predicting its output from the inputs and from the past of every output.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "common/result.h"
#include "model/model.h"
#include "signal/records.h"
#include "signal/time_series.h"

namespace airmotor {

/// y_i(k) = f_i(y_i(k-1..k-ny), u_j(k-nk..k-nk-nu+1) for every input j, y_l(k-nk..k-nk-nu+1)
/// for every other output l): member i is a MISO model (any kind) whose inputs are the data's
/// inputs followed by the other outputs in order (memberData), and whose output is output i.
/// The other outputs enter as inputs, delayed by nk >= 1: y_l(k) is not known when y_i(k) is
/// predicted. One step ahead every member reads the measured outputs; in free run (simulate)
/// all members run together, each fed the others' predictions, from the same measured initial
/// conditions (the first maxLag samples). Engineering units throughout.
class MimoModel {
 public:
  /// Fails when there are fewer than two members, a member is null, the members' structures
  /// differ in ny, nu or nk, nk is 0, or member i does not take inputs + outputs - 1 inputs.
  static Result<MimoModel> create(std::vector<std::unique_ptr<Model>> members, int inputs);

  MimoModel(const MimoModel& other);
  MimoModel& operator=(const MimoModel& other);
  MimoModel(MimoModel&&) noexcept = default;
  MimoModel& operator=(MimoModel&&) noexcept = default;

  int outputCount() const { return static_cast<int>(members_.size()); }
  int inputCount() const { return inputs_; }
  const Model& member(int i) const { return *members_[static_cast<std::size_t>(i)]; }
  /// The members' common maxLag: samples of measured initial conditions.
  int maxLag() const { return members_.front()->structure().maxLag(); }

  /// Member i's data from a record of inputCount() inputs and outputCount() outputs: its inputs
  /// followed by every output but i (as inputs, names and units kept), and output i. Fails when
  /// the record has other channel counts.
  Result<TimeSeries> memberData(const TimeSeries& data, int i) const;

  /// Member i's inputs at one sample into out[0 .. inputCount() + outputCount() - 1): u[0 ..
  /// inputCount()), then y[l] for every output l but i (memberData's order).
  void memberInputs(int i, const double* u, const double* y, double* out) const;

  /// One value per sample and output (N x outputCount()), model.h's convention per column: the
  /// first maxLag rows the measured outputs. `data` must have the model's channel counts and
  /// each member's data must fit it (checkNarxData; programmer error otherwise).
  Eigen::MatrixXd predictOsa(const TimeSeries& data) const;
  /// The joint free run: from sample maxLag on every output is predicted from the predicted
  /// outputs, its own and the others'.
  Eigen::MatrixXd simulate(const TimeSeries& data) const;

 private:
  MimoModel(std::vector<std::unique_ptr<Model>> members, int inputs)
      : members_(std::move(members)), inputs_(inputs) {}

  std::vector<std::unique_ptr<Model>> members_;
  int inputs_ = 1;
};

/// Output i's member data of a record of several outputs: its inputs followed by every other
/// output (as inputs, names and units kept), and output i alone (MimoModel::memberData without
/// its channel count check).
Result<TimeSeries> mimoMemberSeries(const TimeSeries& data, int i);
/// mimoMemberSeries of every record, names and first samples kept.
Result<RecordSet> mimoMemberRecords(const RecordSet& records, int i);
/// Every record with output i alone, its inputs kept: what output i's predictions are scored
/// and tested against.
Result<RecordSet> mimoOutputRecords(const RecordSet& records, int i);

}  // namespace airmotor
