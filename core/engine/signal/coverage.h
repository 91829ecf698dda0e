#pragma once
// Amplitude coverage: where the data a model was trained on lies, per channel, so that a loop or
// a simulation that drives the model elsewhere can say how much of its run it spent there
// (issue 19: a PRBS visits its two levels and little between them).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "signal/time_series.h"

namespace airmotor {

/// The histogram of one channel's training values: `counts` in bins of equal width over [min,
/// max] (a constant channel: one bin).
struct ChannelCoverage {
  double min = 0.0;
  double max = 0.0;
  std::vector<long long> counts;

  long long total() const;
  /// The bin of `value`, or -1 outside [min, max] (or not finite).
  int bin(double value) const;
};

/// The coverage of every input and of the output of a training record. A value is covered when
/// it lies in its channel's training range and its bin holds at least kMinShare of the training
/// samples (and at least one).
struct TrainingCoverage {
  static constexpr int kBins = 20;
  static constexpr double kMinShare = 0.01;

  std::vector<ChannelCoverage> inputs;
  ChannelCoverage output;

  bool empty() const { return inputs.empty(); }
  /// From the inputs and output 0 of `record`, kBins bins each.
  static TrainingCoverage of(const TimeSeries& record);
  bool covers(const ChannelCoverage& channel, double value) const;
  /// Whether sample (u[0..inputs), y) lies where the training data was.
  bool covers(const double* u, double y) const;
  /// The share of the samples k (rows of U: one column per input, y) not covered: 0 .. 1; NaN
  /// when empty.
  double outsideShare(const Eigen::MatrixXd& U, const Eigen::VectorXd& y) const;

  /// Empty when valid, else a sentence naming the channel and what is wrong.
  std::string validate() const;
};

}  // namespace airmotor
