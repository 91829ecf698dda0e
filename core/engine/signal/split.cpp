#include "signal/split.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace airmotor {
namespace {

// Relative tolerance on the sample times of two records (the ts of a file is parsed from text).
constexpr double kSampleTimeTolerance = 1e-9;
// fraction * N may round just below the whole number the user meant (0.29 * 100 gives
// 28.999999999999996); the floor forgives this much.
constexpr double kFractionTolerance = 1e-9;

std::vector<std::string> namesOf(const std::vector<Channel>& channels) {
  std::vector<std::string> names;
  names.reserve(channels.size());
  for (const Channel& c : channels)
    names.push_back(c.name);
  return names;
}

std::string listed(const std::vector<std::string>& names) {
  std::string out = "(";
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i ? ", " : "") + names[i];
  return out + ")";
}

Status sameNames(const std::vector<Channel>& estimation, const std::vector<Channel>& test,
                 const char* kind) {
  const std::vector<std::string> a = namesOf(estimation);
  const std::vector<std::string> b = namesOf(test);
  if (a == b) return {};
  return Error{std::string("The estimation and test records have different ") + kind +
               " channels: " + listed(a) + " and " + listed(b) + "."};
}

}  // namespace

Result<DataSplit> splitByFraction(const TimeSeries& series, double fraction) {
  if (!(fraction > 0.0 && fraction < 1.0)) {
    std::ostringstream msg;
    msg << "The estimation fraction must lie strictly between 0 and 1; got " << fraction << '.';
    return Error{msg.str()};
  }
  const Eigen::Index n = series.size();
  const auto estimation = static_cast<Eigen::Index>(
      std::floor(fraction * static_cast<double>(n) * (1.0 + kFractionTolerance)));
  if (estimation < 1 || estimation >= n) {
    std::ostringstream msg;
    msg << "An estimation fraction of " << fraction << " of " << n << " samples leaves "
        << (estimation < 1 ? "no sample for estimation" : "no sample for test") << '.';
    return Error{msg.str()};
  }
  return DataSplit{series.slice(0, estimation), series.slice(estimation, n - estimation)};
}

Result<DataSplit> splitByRecords(TimeSeries estimation, TimeSeries test) {
  if (Status s = sameNames(estimation.inputs(), test.inputs(), "input"); !s) {
    return Error{s.message()};
  }
  if (Status s = sameNames(estimation.outputs(), test.outputs(), "output"); !s) {
    return Error{s.message()};
  }
  const double a = estimation.ts();
  const double b = test.ts();
  if (std::abs(a - b) > kSampleTimeTolerance * std::max(a, b)) {
    std::ostringstream msg;
    msg.precision(12);
    msg << "The estimation and test records have different sample times: " << a << " s and " << b
        << " s.";
    return Error{msg.str()};
  }
  return DataSplit{std::move(estimation), std::move(test)};
}

Result<RecordSplit> splitByFraction(const RecordSet& records, double fraction) {
  if (records.size() == 1) {
    Result<DataSplit> one = splitByFraction(records.front(), fraction);
    if (!one) return one.error();
    const Record& r = records[0];
    const Eigen::Index cut = one->estimation.size();
    Result<RecordSet> estimation =
        RecordSet::create({Record{std::move(one->estimation), r.name, r.first}});
    Result<RecordSet> test =
        RecordSet::create({Record{std::move(one->test), r.name, r.first + cut}});
    return RecordSplit{std::move(estimation).value(), std::move(test).value()};
  }
  if (!(fraction > 0.0 && fraction < 1.0)) {
    std::ostringstream msg;
    msg << "The estimation fraction must lie strictly between 0 and 1; got " << fraction << '.';
    return Error{msg.str()};
  }
  const Eigen::Index n = records.samples();
  const auto estimation = static_cast<Eigen::Index>(
      std::floor(fraction * static_cast<double>(n) * (1.0 + kFractionTolerance)));
  if (estimation < 1 || estimation >= n) {
    std::ostringstream msg;
    msg << "An estimation fraction of " << fraction << " of the " << n << " samples of "
        << records.size() << " records leaves "
        << (estimation < 1 ? "no sample for estimation" : "no sample for test") << '.';
    return Error{msg.str()};
  }
  return RecordSplit{records.slice(0, estimation), records.slice(estimation, n - estimation)};
}

Result<RecordSplit> splitByRecords(RecordSet estimation, RecordSet test) {
  if (estimation.empty() || test.empty())
    return Error{"The estimation and the test part each need at least one record."};
  if (estimation.size() == 1 && test.size() == 1) {
    Result<DataSplit> one = splitByRecords(estimation.front(), test.front());
    if (!one) return one.error();
    return RecordSplit{std::move(estimation), std::move(test)};
  }
  // The test records against the estimation records' channels and sample time, as one set's.
  std::vector<Record> all(estimation.begin(), estimation.end());
  all.insert(all.end(), test.begin(), test.end());
  if (Result<RecordSet> together = RecordSet::create(std::move(all)); !together)
    return together.error();
  return RecordSplit{std::move(estimation), std::move(test)};
}

}  // namespace airmotor
