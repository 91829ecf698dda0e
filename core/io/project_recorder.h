#pragma once

#include <QByteArray>
#include <chrono>

#include "io/record_writer.h"

namespace airmotor {

namespace project {
class Db;
}

/// Appends an acquisition (or a control run) to a project file as a data set (a control run)
/// while it runs: the series is
/// created with `complete = false`, rows are committed in small transactions at least every
/// flush interval (WAL, so a crash, kill -9 or power cut loses at most that interval), and
/// close() marks the data set complete. A record that never reaches close() stays in the file
/// as an interrupted record (interruptedRecords(), project_store.h).
class ProjectRecorder final : public RecordWriter {
 public:
  /// Opens or creates the project at `path` and adds a data set (a control run, `kind`) named
  /// `name` (made unique among its kind when taken) with the layout's channels, units and
  /// metadata.
  static Result<std::unique_ptr<ProjectRecorder>> open(const QString& path,
                                                       const TimeSeries& layout,
                                                       const std::string& name,
                                                       double flushInterval = 0.1,
                                                       RecordKind kind = RecordKind::DataSet);
  ~ProjectRecorder() override;

  Status append(double t, std::span<const double> values) override;
  Status flush() override;
  Status close() override;
  Status closeInterrupted() override;
  QString destination() const override;
  long long rows() const override { return rows_; }
  /// The data set's name in the project (after making it unique).
  const std::string& name() const { return name_; }

 private:
  void leaveWal();
  ProjectRecorder(std::unique_ptr<project::Db> db, qint64 id, std::string name, std::size_t columns,
                  double flushInterval, RecordKind kind);

  std::unique_ptr<project::Db> db_;
  QString path_;
  qint64 id_;
  std::string name_;
  RecordKind kind_;
  std::size_t columns_;
  std::chrono::steady_clock::duration flushInterval_;
  std::chrono::steady_clock::time_point lastFlush_;
  QByteArray pending_;
  long long pendingRows_ = 0;
  long long rows_ = 0;
};

}  // namespace airmotor
