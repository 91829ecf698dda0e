#pragma once

#include <Eigen/Core>

#include <vector>

#include "common/result.h"

namespace airmotor {

/// A half-open range of sample indices [first, last); last = -1 means "to the end".
struct SampleRange {
  Eigen::Index first = 0;
  Eigen::Index last = -1;
};

/// Error measures of a prediction yhat of a measured output y over a range of N samples, on the
/// original output scale (DESIGN.md section 4; formulas and sources in docs/validation.md). With
/// e_k = y_k - yhat_k and t_k = (k - first) ts, the time from the start of the range:
struct ErrorMetrics {
  Eigen::Index n = 0;  ///< N, the number of samples evaluated
  double itae = 0;     ///< sum t_k |e_k| ts            (units of y times s^2)
  double iae = 0;      ///< sum |e_k| ts                (units of y times s)
  double ise = 0;      ///< sum e_k^2 ts                (units of y squared times s)
  double sse = 0;      ///< sum e_k^2                   (units of y squared)
  double mse = 0;      ///< SSE / N
  double rmse = 0;     ///< sqrt(MSE)                   (units of y)
  /// RMSE / std(y), std the population standard deviation of y over the range (divisor N).
  double ndei = 0;
  /// 100 (1 - ||y - yhat|| / ||y - mean(y)||) in %, MATLAB compare's fit.
  double fitPercent = 0;
  /// 1 - SSE / sum (y_k - mean(y))^2.
  double r2 = 0;
  double maxAbsError = 0;  ///< max |e_k|                   (units of y)
};

/// The metrics of yhat against y over `range`, ts the sample time in s. When y is constant over
/// the range (std(y) = 0) the normalised measures are not NaN: a perfect prediction (SSE = 0)
/// gives ndei = 0, fitPercent = 100, r2 = 1; any error gives ndei = +inf, fitPercent = -inf,
/// r2 = -inf. Fails, naming the argument, when y and yhat differ in length, the range is empty
/// or outside the samples, ts is not a positive finite number, or a value in the range is not
/// finite.
Result<ErrorMetrics> errorMetrics(const Eigen::VectorXd& y, const Eigen::VectorXd& yhat, double ts,
                                  SampleRange range = {});

/// One record's share of pooled metrics: its measured output, its prediction (same length), its
/// sample time in s and the range of its samples evaluated. The vectors must outlive the call.
struct MetricsPart {
  const Eigen::VectorXd* y = nullptr;
  const Eigen::VectorXd* yhat = nullptr;
  double ts = 1.0;
  SampleRange range;
};

/// The metrics of several records' predictions pooled (issue 22; docs/validation.md section 6),
/// as if their ranges were one series but with each record's own clock: n, SSE, ISE, IAE and
/// the largest error over all their samples; ITAE with t_k the time from the start of the
/// record's own range (each record is an experiment of its own); MSE and RMSE over all n; NDEI,
/// fit % and R^2 against the mean and spread of y over all the ranges. On one part exactly
/// errorMetrics(). Fails as errorMetrics does, for the first part at fault, the message then
/// prefixed with "Record i: " (1-based).
Result<ErrorMetrics> pooledErrorMetrics(const std::vector<MetricsPart>& parts);

}  // namespace airmotor
