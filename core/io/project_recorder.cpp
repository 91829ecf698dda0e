#include "io/project_recorder.h"

#include <QFileInfo>
#include <QSqlQuery>
#include <cstring>

#include "io/csv_stream.h"
#include "io/project_db.h"

namespace airmotor {

using project::Db;

namespace {

const char* seriesKind(RecordKind kind) {
  return kind == RecordKind::ControlRun ? "control_run" : "dataset";
}

const char* seriesNoun(RecordKind kind) {
  return kind == RecordKind::ControlRun ? "control run" : "data set";
}

}  // namespace

ProjectRecorder::ProjectRecorder(std::unique_ptr<Db> db, qint64 id, std::string name,
                                 std::size_t columns, double flushInterval, RecordKind kind)
    : db_(std::move(db)),
      path_(db_->path()),
      id_(id),
      name_(std::move(name)),
      kind_(kind),
      columns_(columns),
      flushInterval_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(flushInterval))),
      lastFlush_(std::chrono::steady_clock::now()) {}

Result<std::unique_ptr<ProjectRecorder>> ProjectRecorder::open(const QString& path,
                                                               const TimeSeries& layout,
                                                               const std::string& name,
                                                               double flushInterval,
                                                               RecordKind kind) {
  Result<std::unique_ptr<Db>> db =
      QFileInfo::exists(path) ? Db::open(path, Db::Mode::ReadWrite)
                              : Db::create(path, QFileInfo(path).completeBaseName().toStdString());
  if (!db) return Error{db.message()};
  // A free name: NAME, then NAME (2), NAME (3), ...
  std::string unique = name;
  for (int n = 2;; ++n) {
    Result<std::unique_ptr<QSqlQuery>> taken =
        (*db)->query("SELECT count(*) FROM series WHERE kind = ? AND name = ?",
                     {QString::fromLatin1(seriesKind(kind)), QString::fromStdString(unique)});
    if (!taken) return Error{taken.message()};
    (*taken)->next();
    if ((*taken)->value(0).toInt() == 0) break;
    unique = name + " (" + std::to_string(n) + ")";
  }
  Result<qint64> id =
      project::insertSeries(**db, seriesKind(kind), unique, layout.slice(0, 0), false);
  if (!id) return Error{id.message()};
  const std::size_t columns = layout.inputs().size() + layout.outputs().size();
  return std::unique_ptr<ProjectRecorder>(
      new ProjectRecorder(std::move(*db), *id, std::move(unique), columns, flushInterval, kind));
}

ProjectRecorder::~ProjectRecorder() {
  // Not close(): a recorder destroyed without close() (an error path) leaves the record
  // interrupted, with every row so far committed.
  if (!db_) return;
  (void)flush();
  leaveWal();
}

QString ProjectRecorder::destination() const {
  // Kept after close(): the command line names where the record went once it is closed.
  return path_ + QStringLiteral(" (%1 '%2')")
                     .arg(QLatin1String(seriesNoun(kind_)), QString::fromStdString(name_));
}

Status ProjectRecorder::append(double, std::span<const double> values) {
  if (!db_) return Error{"the project record '" + name_ + "' is closed"};
  if (values.size() != columns_) {
    return db_->fail(std::string("a row of ") + seriesNoun(kind_) + " '" + name_ + "' needs " +
                     std::to_string(columns_) + " values, got " + std::to_string(values.size()));
  }
  const qsizetype at = pending_.size();
  pending_.resize(at + static_cast<qsizetype>(values.size_bytes()));
  std::memcpy(pending_.data() + at, values.data(), values.size_bytes());
  ++pendingRows_;
  ++rows_;
  if (std::chrono::steady_clock::now() - lastFlush_ >= flushInterval_) return flush();
  return {};
}

Status ProjectRecorder::flush() {
  lastFlush_ = std::chrono::steady_clock::now();
  if (!db_ || pendingRows_ == 0) return {};
  // One transaction per chunk: committed (in the WAL) when this returns.
  if (Status st = project::insertChunk(*db_, id_, rows_ - pendingRows_, pendingRows_, pending_);
      !st)
    return st;
  pending_.clear();
  pendingRows_ = 0;
  return {};
}

Status ProjectRecorder::close() {
  if (!db_) return {};
  Status st = flush();
  if (st) st = db_->exec("UPDATE series SET complete = 1 WHERE id = ?", {id_});
  leaveWal();
  db_.reset();
  return st;
}

Status ProjectRecorder::closeInterrupted() {
  if (!db_) return {};
  Status st = flush();
  leaveWal();
  db_.reset();
  return st;
}

void ProjectRecorder::leaveWal() {
  // The WAL written back and rollback-journal mode set, as saveProject leaves a file: a closed
  // project is then one file that opens from read-only media (issue 17, item 2). Every row is
  // committed already, so when another connection keeps SQLite from it (busy), the file stays
  // in WAL mode and loses nothing.
  (void)db_->checkpointToSingleFile();
}

bool isProjectPath(const QString& path) {
  return path.endsWith(QStringLiteral(".airmotor"), Qt::CaseInsensitive);
}

Result<std::unique_ptr<RecordWriter>> openRecordWriter(const QString& path,
                                                       const TimeSeries& layout,
                                                       const std::string& name,
                                                       double flushInterval, RecordKind kind) {
  if (isProjectPath(path)) {
    Result<std::unique_ptr<ProjectRecorder>> r =
        ProjectRecorder::open(path, layout, name, flushInterval, kind);
    if (!r) return Error{r.message()};
    return std::unique_ptr<RecordWriter>(std::move(*r));
  }
  Result<std::unique_ptr<CsvStreamWriter>> w = CsvStreamWriter::open(path, layout, flushInterval);
  if (!w) return Error{w.message()};
  return std::unique_ptr<RecordWriter>(std::move(*w));
}

}  // namespace airmotor
