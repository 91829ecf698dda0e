#pragma once
// Validation results as files: the JSON of `airmotor validate --json` (DESIGN.md section 6) and
// the residuals CSV of --residuals.

#include <QJsonObject>
#include <QString>

#include "common/result.h"
#include "signal/records.h"
#include "signal/time_series.h"
#include "validate/validation.h"

namespace airmotor {

/// {"n", "itae", "iae", "ise", "sse", "mse", "rmse", "ndei", "fit_percent", "r2",
/// "max_abs_error", "tests": {"ee", "ue", "u2e", "u2e2", "eeu"}, "tests_by_input": [{"input":
/// NAME, "tests": {...}}, ...], "diverged"} of one prediction ("tests" against the first input,
/// "tests_by_input" against each input in order, {"input", "error"} for one whose tests could not
/// be computed);
/// each test {"lags", "values", "band", "pass", "outside", "allowed_outside", "limit"} (plus
/// "not_applicable" with the reason when it could not be computed, and "reason" when it was
/// failed whatever its values; the verdict rules are in docs/validation.md). "diverged" is the
/// verdict of PredictionValidation (true: the prediction is none, every test has "pass": false
/// and a "reason"), with "verdict", a sentence, when true. A prediction that is not finite gives
/// {"error": sentence, "diverged": true, "verdict": sentence, "tests": {...}} instead (the tests
/// without values); any other failure {"error": sentence, "diverged": false}. Non-finite numbers
/// (ndei of a constant output) are written as null.
QJsonObject predictionToJson(const PredictionValidation& prediction);

/// {"sets": {"estimation": {"osa": M, "mpo": M}, "test": {...}}}; a set of several records
/// (issue 22) adds "records": [{"name", "first", "samples", "osa": R, "mpo": R}], R that
/// record's {"n", "itae", "iae", "ise", "sse", "mse", "rmse", "ndei", "fit_percent", "r2",
/// "max_abs_error", "diverged"} (or {"error", "diverged"}); and for an ARX model
/// (ModelValidation::poles) "poles": [{"re": x, "im": y}, ...] (by decreasing magnitude; [] for
/// ny = 0), "stable": every |pole| < 1, and when not stable "stability", a sentence.
QJsonObject validationToJson(const ModelValidation& validation);

/// Writes the columns t,set,u,y,osa,mpo,e_osa,e_mpo,scored, then in_<name> for every input and
/// out_<name> for every output channel, for every sample of both parts (t each record's own
/// time, as a split keeps it; `set` is "estimation" or "test", u the first input, y the first
/// output, e = y - prediction, 0 for the initial conditions; scored 1 for the samples the metrics
/// and tests count, from SetValidation::from on, else 0), atomically (write, then rename). The
/// parts must have the same channels. Fails with the file named (docs/formats.md).
Status writeResidualsCsv(const QString& path, const TimeSeries& estimation, const TimeSeries& test,
                         const ModelValidation& validation);
/// The same for several records each side (issue 22): every record's samples in turn, t its
/// own time, and with more than one record on either side a last column `record`, the record's
/// name (RecordSet::label).
Status writeResidualsCsv(const QString& path, const RecordSet& estimation, const RecordSet& test,
                         const ModelValidation& validation);
/// The same for a model of several outputs (validateMimo; issue 22): the columns as above, u,
/// y, osa, mpo and the errors those of the first output, then for every output
/// osa_<name>, mpo_<name>, e_osa_<name>, e_mpo_<name> (before `record`). `outputs` has one
/// validation per output channel of the records.
Status writeResidualsCsv(const QString& path, const RecordSet& estimation, const RecordSet& test,
                         const std::vector<ModelValidation>& outputs);

}  // namespace airmotor
