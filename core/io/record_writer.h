#pragma once

#include <QString>
#include <memory>
#include <span>
#include <string>

#include "common/result.h"
#include "signal/time_series.h"

namespace airmotor {

/// Where an acquisition's samples go as they arrive: a CSV file (CsvStreamWriter) or a data set
/// in a project file (ProjectRecorder). Either way, everything appended is on disk within the
/// flush interval, and after a failure the destination keeps every row appended before it.
/// Used from one thread at a time (the thread that opened it).
class RecordWriter {
 public:
  virtual ~RecordWriter() = default;
  /// Appends one row: the time in s, then one value per channel, inputs first then outputs.
  virtual Status append(double t, std::span<const double> values) = 0;
  /// Hands everything appended so far to the operating system.
  virtual Status flush() = 0;
  /// Flushes and closes, marking the record finished; later appends fail.
  virtual Status close() = 0;
  /// Flushes and closes a record that was cut short (a failure, a cancel): a project keeps it
  /// marked interrupted; a CSV file is simply closed.
  virtual Status closeInterrupted() { return close(); }
  /// Where the rows go, for messages: the file, or "FILE (data set NAME)".
  virtual QString destination() const = 0;
  virtual long long rows() const = 0;
};

/// What a record in a project file is: a data set (an acquisition) or a control run.
enum class RecordKind { DataSet, ControlRun };

/// True when `path` names a project file (.airmotor).
bool isProjectPath(const QString& path);

/// Opens the writer `path` calls for: a new data set (or control run, `kind`) named `name` in
/// the project file (created when missing; `name` made unique among its kind with " (2)",
/// " (3)" ... when taken) for a .airmotor path, else a CSV file (created or truncated; `name`
/// and `kind` unused). `layout` gives the sample time, channels, units and metadata.
Result<std::unique_ptr<RecordWriter>> openRecordWriter(const QString& path,
                                                       const TimeSeries& layout,
                                                       const std::string& name,
                                                       double flushInterval = 0.1,
                                                       RecordKind kind = RecordKind::DataSet);

}  // namespace airmotor
