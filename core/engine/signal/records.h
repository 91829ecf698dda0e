#pragma once
// Several records of one experiment set (issue 22, item 2): runs of one rig, each with its own
// initial conditions, trained on, validated on and searched over together without being joined
// into one record (a join would pair the last samples of one run with the first of the next in
// the regressors and the free run). docs/validation.md section 6 says how every part of the
// engine treats them.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "common/result.h"
#include "signal/time_series.h"

namespace airmotor {

/// One record of a set, or a piece of one (a split cuts a record in two).
struct Record {
  TimeSeries data;
  std::string name;        ///< what messages and reports call it (a file name); may be empty
  Eigen::Index first = 0;  ///< the index of data's sample 0 in the whole record it came from
};

/// An ordered list of records that share their channels (names and units, in order) and sample
/// time: the unit that training, validation and the structure search take. Every record keeps
/// its own time (t0) and metadata. A value type: derivations (slice) return new sets.
///
/// Samples are numbered over the records laid end to end (record 0's, then record 1's, ...):
/// slice(), the split and the hold-out cut that sequence, so that on one record they are what
/// they were on a TimeSeries. Nothing else looks across a boundary: a regressor, a free run, a
/// k-step run, an Elman context and a correlation lag stay inside their record.
class RecordSet {
 public:
  /// No records.
  RecordSet() = default;
  /// One record (always valid).
  explicit RecordSet(TimeSeries record, std::string name = {});

  /// The records in order. Fails, with a sentence naming the record (its name, else its
  /// position) and the channel, when the list is empty, a record has no samples, or a record's
  /// input or output channel names differ from the first record's (in order), a unit differs where
  /// both are known, or its sample time differs from the first's by more than
  /// kSampleTimeTolerance (relative).
  static Result<RecordSet> create(std::vector<Record> records);

  /// Records whose sample times may differ by this share of the first's (0.1 %: a model file's
  /// sample time is checked against data the same way, io/model_json.h dataMismatches).
  static constexpr double kSampleTimeTolerance = 1e-3;

  std::size_t size() const { return records_.size(); }
  bool empty() const { return records_.empty(); }
  const Record& operator[](std::size_t i) const { return records_[i]; }
  const Record& at(std::size_t i) const { return records_.at(i); }
  std::vector<Record>::const_iterator begin() const { return records_.begin(); }
  std::vector<Record>::const_iterator end() const { return records_.end(); }
  /// The first record's series: the channels and the sample time of the set. The set must not
  /// be empty (programmer error).
  const TimeSeries& front() const { return records_.front().data; }

  /// All samples of all records.
  Eigen::Index samples() const;
  /// The samples [begin, begin + count) of the records laid end to end (clamped), as the pieces
  /// of the records they cover, in order; a piece keeps its record's name, and `first` counts
  /// on from its record's. Pieces of no sample are left out.
  RecordSet slice(Eigen::Index begin, Eigen::Index count) const;
  /// The records end to end as one series, with the first's sample time, start and metadata: for
  /// what does not look across samples (a normalisation, an output range, a coverage histogram,
  /// a constant channel check), never for regressors or runs. For one record, that record.
  TimeSeries joined() const;
  /// "NAME" or "record N" (1-based) for messages.
  std::string label(std::size_t i) const;

 private:
  std::vector<Record> records_;
};

}  // namespace airmotor
