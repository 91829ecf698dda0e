#pragma once
// k-step-ahead prediction (issue 22, item 6; MATLAB's predict(sys, data, k), SysIdentPy's
// n-step mode): between the one-step-ahead prediction and the free run, how a model does when
// it runs on its own for k samples from measured outputs. docs/validation.md section 4.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "common/result.h"
#include "model/mimo.h"
#include "model/model.h"
#include "signal/time_series.h"

namespace airmotor {

/// The horizon of the free run in a list of horizons ("mpo" on the command line).
inline constexpr int kFreeRunHorizon = 0;

/// "1", "10", ... or "mpo" for kFreeRunHorizon.
std::string horizonName(int horizon);

/// Parses "1,5,10,mpo" (positive integers and "mpo", each once, in any order); the message
/// names the bad item.
Result<std::vector<int>> parseHorizons(const std::string& text);

/// For every horizon k of `horizons`, the prediction of each y(t) from the measured outputs up
/// to y(t - k) and every input, the model run on its own outputs for the k samples from there
/// (ModelStepper). No run starts before the initial conditions (sample maxLag - 1), so k = 1 is
/// the one-step-ahead prediction (predictOsa), and any k >= N - maxLag + 1, or
/// kFreeRunHorizon, the free run (simulate), equal to them to rounding. One column per horizon
/// in the order given, one row per sample; the first maxLag rows are the measured outputs
/// (model.h's convention). Costs N times the largest finite horizon model steps. Fails, with a
/// sentence, when a horizon is negative or the data does not fit the model.
Result<Eigen::MatrixXd> predictAhead(const Model& model, const TimeSeries& data,
                                     const std::vector<int>& horizons);

/// predictAhead on every record in turn (issue 22), each from its own initial conditions (no run
/// starts in one record and goes on into the next): the records' rows one after the other, so
/// that k = 1 is every record's one-step-ahead prediction and k >= its length - maxLag + 1, or
/// kFreeRunHorizon, its free run. Fails as predictAhead does, naming the record.
/// predictAhead for a model of several outputs (issue 22, item 3), on every record in turn: each
/// run from sample s the members' joint free run (MimoModel::simulate) from the measured outputs
/// up to y(s). One matrix per output (rows the records' samples one after the other, a column
/// per horizon), so that k = 1 is MimoModel::predictOsa and kFreeRunHorizon its simulate, to
/// rounding. Fails as predictAhead does, naming the record.
Result<std::vector<Eigen::MatrixXd>> predictAhead(const MimoModel& model, const RecordSet& data,
                                                  const std::vector<int>& horizons);

Result<Eigen::MatrixXd> predictAhead(const Model& model, const RecordSet& data,
                                     const std::vector<int>& horizons);

}  // namespace airmotor
