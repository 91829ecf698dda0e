#pragma once

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "common/result.h"

namespace airmotor {

/// One named signal of a data set: its values (engineering units) and its unit ("V",
/// "rev/min", "" when unknown).
struct Channel {
  std::string name;
  std::string unit;
  Eigen::VectorXd values;
};

/// A regularly sampled input/output record: sample k is taken at t0 + k * ts seconds.
///
/// An immutable value: every accessor is const and every derivation (slice, withInput, ...)
/// returns a new series. Construction goes through create(), which checks the invariants, so
/// every TimeSeries in the program is consistent: ts > 0, all channels of one length, every
/// value finite, channel names non-empty and unique.
class TimeSeries {
 public:
  /// An empty series (no channels, no samples, ts = 1 s).
  TimeSeries() = default;

  /// Builds a series from its channels. Fails, with a message naming the channel, when ts is
  /// not a positive finite number, when channels differ in length, when a value is not finite,
  /// or when a name is empty or used twice.
  static Result<TimeSeries> create(double ts, std::vector<Channel> inputs,
                                   std::vector<Channel> outputs, double t0 = 0.0);

  /// Sample time in seconds.
  double ts() const { return ts_; }
  /// Time of the first sample in seconds.
  double t0() const { return t0_; }
  /// Number of samples.
  Eigen::Index size() const { return size_; }
  bool empty() const { return size_ == 0; }
  /// Time of sample k in seconds.
  double time(Eigen::Index k) const { return t0_ + static_cast<double>(k) * ts_; }
  /// Times of all samples in seconds.
  Eigen::VectorXd timeVector() const;

  const std::vector<Channel>& inputs() const { return inputs_; }
  const std::vector<Channel>& outputs() const { return outputs_; }
  /// Values of input i / output i; i must be in range (programmer error otherwise).
  const Eigen::VectorXd& u(std::size_t i = 0) const { return inputs_.at(i).values; }
  const Eigen::VectorXd& y(std::size_t i = 0) const { return outputs_.at(i).values; }
  /// Inputs as an N x nu matrix, outputs as an N x ny matrix.
  Eigen::MatrixXd inputMatrix() const;
  Eigen::MatrixXd outputMatrix() const;
  /// The channel with this name among inputs and outputs, or nullptr.
  const Channel* find(const std::string& name) const;

  /// Free-form key/value metadata (source, units, the command that made it, ...).
  const std::map<std::string, std::string>& metadata() const { return metadata_; }
  TimeSeries withMetadata(const std::string& key, const std::string& value) const;

  /// A copy with one more input / output channel; fails when its length differs from the other
  /// channels' (any length is fine for the first channel), its name is taken, or a value is not
  /// finite.
  Result<TimeSeries> withInput(Channel channel) const;
  Result<TimeSeries> withOutput(Channel channel) const;
  /// A copy whose channels are replaced (same checks as create(); ts, t0, metadata kept).
  Result<TimeSeries> withChannels(std::vector<Channel> inputs, std::vector<Channel> outputs) const;

  /// Samples [begin, begin + count), clamped to the series; t0 moves with begin.
  TimeSeries slice(Eigen::Index begin, Eigen::Index count) const;

 private:
  double ts_ = 1.0;
  double t0_ = 0.0;
  Eigen::Index size_ = 0;
  std::vector<Channel> inputs_;
  std::vector<Channel> outputs_;
  std::map<std::string, std::string> metadata_;
};

}  // namespace airmotor
