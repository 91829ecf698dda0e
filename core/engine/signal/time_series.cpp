#include "signal/time_series.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

namespace airmotor {
namespace {

Status checkChannels(const std::vector<Channel>& inputs, const std::vector<Channel>& outputs) {
  std::set<std::string> names;
  Eigen::Index n = -1;
  for (const auto* group : {&inputs, &outputs}) {
    const char* kind = group == &inputs ? "input" : "output";
    for (std::size_t i = 0; i < group->size(); ++i) {
      const Channel& c = (*group)[i];
      if (c.name.empty()) {
        std::ostringstream msg;
        msg << "The " << kind << " channel at position " << i + 1 << " has an empty name.";
        return Error{msg.str()};
      }
      if (!names.insert(c.name).second) {
        return Error{"The channel name '" + c.name + "' is used twice."};
      }
      if (n >= 0 && c.values.size() != n) {
        std::ostringstream msg;
        msg << "The channel '" << c.name << "' has " << c.values.size() << " samples, expected "
            << n << " as in the channels before it.";
        return Error{msg.str()};
      }
      n = c.values.size();
      for (Eigen::Index k = 0; k < c.values.size(); ++k) {
        if (!std::isfinite(c.values[k])) {
          std::ostringstream msg;
          msg << "The channel '" << c.name << "' sample " << k << " is not finite (" << c.values[k]
              << ").";
          return Error{msg.str()};
        }
      }
    }
  }
  return {};
}

}  // namespace

Result<TimeSeries> TimeSeries::create(double ts, std::vector<Channel> inputs,
                                      std::vector<Channel> outputs, double t0) {
  if (!std::isfinite(ts) || ts <= 0.0) {
    std::ostringstream msg;
    msg << "The sample time must be a positive number of seconds, got " << ts << '.';
    return Error{msg.str()};
  }
  if (!std::isfinite(t0)) {
    std::ostringstream msg;
    msg << "The start time is not finite: t0 = " << t0 << '.';
    return Error{msg.str()};
  }
  if (Status s = checkChannels(inputs, outputs); !s) return Error{s.message()};
  TimeSeries series;
  series.ts_ = ts;
  series.t0_ = t0;
  series.size_ = !inputs.empty()    ? inputs.front().values.size()
                 : !outputs.empty() ? outputs.front().values.size()
                                    : 0;
  series.inputs_ = std::move(inputs);
  series.outputs_ = std::move(outputs);
  return series;
}

Eigen::VectorXd TimeSeries::timeVector() const {
  Eigen::VectorXd t(size_);
  for (Eigen::Index k = 0; k < size_; ++k)
    t[k] = time(k);
  return t;
}

static Eigen::MatrixXd toMatrix(const std::vector<Channel>& channels, Eigen::Index n) {
  Eigen::MatrixXd m(n, static_cast<Eigen::Index>(channels.size()));
  for (std::size_t i = 0; i < channels.size(); ++i)
    m.col(static_cast<Eigen::Index>(i)) = channels[i].values;
  return m;
}

Eigen::MatrixXd TimeSeries::inputMatrix() const {
  return toMatrix(inputs_, size_);
}
Eigen::MatrixXd TimeSeries::outputMatrix() const {
  return toMatrix(outputs_, size_);
}

const Channel* TimeSeries::find(const std::string& name) const {
  for (const auto* group : {&inputs_, &outputs_})
    for (const Channel& c : *group)
      if (c.name == name) return &c;
  return nullptr;
}

TimeSeries TimeSeries::withMetadata(const std::string& key, const std::string& value) const {
  TimeSeries copy = *this;
  copy.metadata_[key] = value;
  return copy;
}

Result<TimeSeries> TimeSeries::withChannels(std::vector<Channel> inputs,
                                            std::vector<Channel> outputs) const {
  Result<TimeSeries> made = create(ts_, std::move(inputs), std::move(outputs), t0_);
  if (made) made->metadata_ = metadata_;
  return made;
}

Result<TimeSeries> TimeSeries::withInput(Channel channel) const {
  std::vector<Channel> inputs = inputs_;
  inputs.push_back(std::move(channel));
  return withChannels(std::move(inputs), outputs_);
}

Result<TimeSeries> TimeSeries::withOutput(Channel channel) const {
  std::vector<Channel> outputs = outputs_;
  outputs.push_back(std::move(channel));
  return withChannels(inputs_, std::move(outputs));
}

TimeSeries TimeSeries::slice(Eigen::Index begin, Eigen::Index count) const {
  begin = std::clamp<Eigen::Index>(begin, 0, size_);
  count = std::clamp<Eigen::Index>(count, 0, size_ - begin);
  TimeSeries copy = *this;
  copy.t0_ = time(begin);
  copy.size_ = count;
  for (auto* group : {&copy.inputs_, &copy.outputs_})
    for (Channel& c : *group)
      c.values = c.values.segment(begin, count).eval();
  return copy;
}

}  // namespace airmotor
