#include "signal/records.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <tuple>
#include <utility>

namespace airmotor {
namespace {

// "(a, b)" of the channels' names.
std::string channelNames(const std::vector<Channel>& channels) {
  std::string out = "(";
  for (std::size_t i = 0; i < channels.size(); ++i) {
    if (i) out.append(", ");
    out.append(channels[i].name);
  }
  return out + ")";
}

}  // namespace

RecordSet::RecordSet(TimeSeries record, std::string name) {
  records_.push_back(Record{std::move(record), std::move(name), 0});
}

std::string RecordSet::label(std::size_t i) const {
  if (i < records_.size() && !records_[i].name.empty()) return records_[i].name;
  return "record " + std::to_string(i + 1);
}

Result<RecordSet> RecordSet::create(std::vector<Record> records) {
  RecordSet set;
  set.records_ = std::move(records);
  if (set.records_.empty()) return Error{"A record set needs at least one record."};
  const TimeSeries& first = set.records_.front().data;
  for (std::size_t i = 0; i < set.records_.size(); ++i) {
    const TimeSeries& r = set.records_[i].data;
    const std::string name = set.label(i);
    if (r.empty()) return Error{name + ": the record has no samples."};
    if (i == 0) continue;
    for (const auto& [mine, theirs, kind] :
         {std::tuple{&r.inputs(), &first.inputs(), "input"},
          std::tuple{&r.outputs(), &first.outputs(), "output"}}) {
      bool same = mine->size() == theirs->size();
      for (std::size_t c = 0; same && c < mine->size(); ++c)
        same = (*mine)[c].name == (*theirs)[c].name;
      if (!same) {
        std::ostringstream msg;
        msg << name << ": its " << kind << " columns " << channelNames(*mine) << " differ from "
            << set.label(0) << "'s " << channelNames(*theirs)
            << "; the records of one set share their columns.";
        return Error{msg.str()};
      }
      for (std::size_t c = 0; c < mine->size(); ++c) {
        const Channel& a = (*mine)[c];
        const Channel& b = (*theirs)[c];
        if (!a.unit.empty() && !b.unit.empty() && a.unit != b.unit) {
          std::ostringstream msg;
          msg << name << ": column '" << a.name << "' is in " << a.unit << ", in " << set.label(0)
              << " in " << b.unit << "; the records of one set share their units.";
          return Error{msg.str()};
        }
      }
    }
    if (std::abs(r.ts() - first.ts()) > kSampleTimeTolerance * first.ts()) {
      std::ostringstream msg;
      msg.precision(12);
      msg << name << ": sampled every " << r.ts() << " s, " << set.label(0) << " every "
          << first.ts() << " s; the records of one set share their sample time (within 0.1 %).";
      return Error{msg.str()};
    }
  }
  return set;
}

Eigen::Index RecordSet::samples() const {
  Eigen::Index n = 0;
  for (const Record& r : records_)
    n += r.data.size();
  return n;
}

RecordSet RecordSet::slice(Eigen::Index begin, Eigen::Index count) const {
  const Eigen::Index total = samples();
  begin = std::clamp<Eigen::Index>(begin, 0, total);
  const Eigen::Index end = begin + std::clamp<Eigen::Index>(count, 0, total - begin);
  RecordSet out;
  Eigen::Index offset = 0;  // of the current record's sample 0 in the sequence
  for (const Record& r : records_) {
    const Eigen::Index n = r.data.size();
    const Eigen::Index from = std::max(begin, offset), to = std::min(end, offset + n);
    if (from < to)
      out.records_.push_back(
          Record{r.data.slice(from - offset, to - from), r.name, r.first + from - offset});
    offset += n;
  }
  return out;
}

TimeSeries RecordSet::joined() const {
  if (records_.size() == 1) return records_.front().data;
  if (records_.empty()) return {};
  const Eigen::Index n = samples();
  const auto joinedChannels = [&](const std::vector<Channel>& (TimeSeries::*group)() const) {
    std::vector<Channel> channels = (front().*group)();
    for (std::size_t c = 0; c < channels.size(); ++c) {
      Eigen::VectorXd values(n);
      Eigen::Index at = 0;
      for (const Record& r : records_) {
        values.segment(at, r.data.size()) = (r.data.*group)()[c].values;
        at += r.data.size();
      }
      channels[c].values = std::move(values);
    }
    return channels;
  };
  Result<TimeSeries> made = front().withChannels(joinedChannels(&TimeSeries::inputs),
                                                 joinedChannels(&TimeSeries::outputs));
  return made ? std::move(made).value() : TimeSeries();
}

}  // namespace airmotor
