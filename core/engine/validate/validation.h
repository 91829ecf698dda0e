#pragma once
// Validation of a model on a record: one-step-ahead (OSA) and model-predicted output (MPO, free
// run, the study's eq. 5-6), their residuals, error metrics and the five correlation tests,
// on the estimation and on the test part (the study's section 3.2; DESIGN.md section 4).

#include <Eigen/Core>
#include <complex>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "common/result.h"
#include "model/mimo.h"
#include "model/model.h"
#include "signal/time_series.h"
#include "validate/correlation.h"
#include "validate/metrics.h"

namespace airmotor {

/// The values a free run may take and still count as a prediction: the measured output of the
/// estimation part, [ymin, ymax], widened by its span ymax - ymin on either side. A free run that
/// leaves it, or is not finite, has diverged (docs/validation.md section 3).
struct OutputRange {
  double low = -std::numeric_limits<double>::infinity();
  double high = std::numeric_limits<double>::infinity();

  /// [ymin - span, ymax + span] of the finite values of y, in y's units. The whole real line
  /// when y has no finite value or is constant (span 0): there is no scale to judge by, and
  /// only a non-finite free run counts as diverged.
  static OutputRange widenedOf(const Eigen::VectorXd& y);
  bool contains(double value) const { return value >= low && value <= high; }
};

struct ValidationOptions {
  CorrelationOptions correlation;  ///< maxLag L (default 20) and the band's z
  /// Samples left out at the start of every record on top of the model's maxLag() initial
  /// conditions (benchmark protocols skip a transient).
  Eigen::Index skip = 0;
  /// The range a free run must stay inside. Unset: validateModel takes the estimation part's,
  /// OutputRange::widenedOf(estimation y), for both parts; validateSet alone that of its record.
  std::optional<OutputRange> freeRunRange;
  /// k-step-ahead horizons to evaluate besides OSA and MPO (validate/prediction.h: k >= 1
  /// samples, or kFreeRunHorizon), each once; empty: none.
  std::vector<int> horizons;

  /// Empty when valid, else a sentence naming the field.
  std::string validate() const;
};

/// One prediction of one record: the predicted output, the residual e = y - prediction over the
/// evaluated samples [from, N), and what they give. When the prediction is not finite over that
/// range (a free run that diverged), `error` says from which sample, the metrics are left empty
/// and the tests hold no values.
///
/// The verdict (docs/validation.md section 3): a prediction that is not finite over [from, N),
/// or a free run (MPO) that leaves ValidationOptions::freeRunRange there, has `diverged`: it is
/// no prediction, `verdict` says so in a sentence, and every correlation test fails with the
/// reason (CorrelationTest::failedBecause). The metrics of a finite diverged run are kept (they
/// are what the numbers are), but say nothing about the model.
/// The five correlation tests of a residual against one input (ue, u2e, u2e2, eeu use it; ee
/// does not, and is the same for every input).
struct InputCorrelation {
  std::string input;       ///< the input channel's name
  CorrelationSuite tests;  ///< failed all with the reason when the prediction diverged
  std::string error;       ///< empty when the tests ran; else why not (a constant input)
};

struct PredictionValidation {
  Eigen::VectorXd prediction;  ///< one value per sample (model.h's convention)
  Eigen::VectorXd residual;    ///< y - prediction for samples from .. N-1
  ErrorMetrics metrics;
  CorrelationSuite tests;  ///< against the first input (testsByInput[0].tests)
  /// The tests against every input, in the record's order (issue 22); the first is `tests`,
  /// whose failure is `error`. Empty when the metrics could not be computed.
  std::vector<InputCorrelation> testsByInput;
  std::string error;
  bool diverged = false;
  std::string verdict;  ///< empty unless diverged: from which sample, and how far it went
  /// Metrics and tests were computed (diverged or not).
  bool ok() const { return error.empty(); }
};

/// One record's share of a prediction of several records (issue 22): its own metrics.
struct RecordPrediction {
  ErrorMetrics metrics;  ///< over the record's evaluated samples
  /// Not finite, or (a free run) outside the range, on this record.
  bool diverged = false;
  std::string error;  ///< why there are no metrics (no sample past the initial conditions, ...)
  bool ok() const { return error.empty(); }
};

/// Where one record of a set lies in its SetValidation, and how the predictions did on it.
struct RecordValidation {
  std::string name;          ///< Record::name
  Eigen::Index first = 0;    ///< its sample 0 in the whole record it was cut from (Record::first)
  Eigen::Index offset = 0;   ///< its sample 0 in the set's predictions (records end to end)
  Eigen::Index samples = 0;  ///< its samples, initial conditions included
  RecordPrediction osa;
  RecordPrediction mpo;
};

/// The k-step-ahead prediction of one record at one horizon.
struct HorizonValidation {
  int horizon = 1;  ///< samples ahead, or kFreeRunHorizon
  PredictionValidation prediction;
};

/// OSA and MPO of one record, and the k-step-ahead predictions asked for. Of several records
/// (issue 22), the predictions hold the records' samples end to end, each record run from its
/// own initial conditions; the residual, the metrics and the tests are pooled over the evaluated
/// samples of all records (docs/validation.md section 6), and `records` says where each lies.
struct SetValidation {
  Eigen::Index from = 0;  ///< first evaluated sample of every record: maxLag + skip
  /// One per record, in order (one for a single record).
  std::vector<RecordValidation> records;
  PredictionValidation osa;
  PredictionValidation mpo;
  /// One per ValidationOptions::horizons, in that order; judged as the free run is (a
  /// prediction more than one step ahead that leaves the range has diverged).
  std::vector<HorizonValidation> horizons;
};

/// The poles of a model with an output polynomial A(q) (ARX) and what they say.
struct PoleVerdict {
  /// ArxModel::poles(): the roots of z^ny A(z), by decreasing magnitude.
  std::vector<std::complex<double>> poles;
  bool stable = true;   ///< every |pole| < 1
  std::string verdict;  ///< empty when stable, else a sentence naming the largest |pole|
};

/// The estimation and the test part.
struct ModelValidation {
  SetValidation estimation;
  SetValidation test;
  /// Set for an ARX model (whatever its ny; no poles for ny = 0), unset for the others, whose
  /// dynamics have no poles to report.
  std::optional<PoleVerdict> poles;

  /// A prediction of either part diverged.
  bool anyDiverged() const;
};

/// Runs the model over `data` both ways and evaluates both predictions from sample maxLag + skip
/// on: metrics with the record's sample time, correlation tests of the residual against every
/// input (`tests` the first's), and the verdict (PredictionValidation) against
/// options.freeRunRange, or when that is unset against OutputRange::widenedOf(data's output).
/// Fails, with a sentence naming what is wrong, when the data does not fit the model (inputs,
/// normalisation), has too few samples for the lags, or the options are invalid. A prediction that
/// diverged is a result, not a failure.
Result<SetValidation> validateSet(const Model& model, const TimeSeries& data,
                                  const ValidationOptions& options = {});

/// validateSet on both parts, the free runs of both judged against the estimation part's range
/// (unless options.freeRunRange is set), and for an ARX model its poles; the message says
/// which part failed.
Result<ModelValidation> validateModel(const Model& model, const TimeSeries& estimation,
                                      const TimeSeries& test,
                                      const ValidationOptions& options = {});

/// validateSet on several records (issue 22; docs/validation.md section 6): every record run
/// from its own initial conditions (OSA, MPO and each horizon), evaluated from its sample
/// maxLag + skip on; the metrics pooled over the evaluated samples of all records
/// (pooledErrorMetrics), the correlation tests on their residuals with no lag across a record's
/// end (correlationTests' `records`), the free-run range unless given that of all their outputs;
/// a prediction that diverges on any record has diverged, the verdict naming the record. Each
/// record's own metrics are in SetValidation::records. Fails as validateSet does, or when the
/// evaluated samples of all records are too few for the correlation lags. On one record exactly
/// validateSet(TimeSeries).
Result<SetValidation> validateSet(const Model& model, const RecordSet& data,
                                  const ValidationOptions& options = {});

/// validateModel on several records each side: the free-run range, unless given, that of all the
/// estimation records' outputs. On one record each exactly validateModel(TimeSeries, ...).
Result<ModelValidation> validateModel(const Model& model, const RecordSet& estimation,
                                      const RecordSet& test, const ValidationOptions& options = {});

/// A model of several outputs (issue 22, item 3) on several records each side: for every output
/// a ModelValidation as validateModel makes it -- one step ahead, the joint free run
/// (MimoModel::simulate), each record from its own initial conditions, the metrics pooled,
/// the correlation tests of that output's residual against every input, the free run judged
/// against that output's estimation range widened by its span, and each of options.horizons
/// (predictAhead(MimoModel)) -- without poles (the outputs' dynamics are coupled). Fails as
/// validateModel does, the message naming the output.
Result<std::vector<ModelValidation>> validateMimo(const MimoModel& model,
                                                  const RecordSet& estimation,
                                                  const RecordSet& test,
                                                  const ValidationOptions& options = {});

}  // namespace airmotor
