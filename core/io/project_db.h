#pragma once

// Internal to the project store (project_store.cpp, project_recorder.cpp): one QSQLITE
// connection to a project file, the schema, and the series layout.

#include <QSqlDatabase>
#include <QString>
#include <QVariant>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "common/result.h"
#include "signal/time_series.h"

class QSqlQuery;

namespace airmotor::project {

/// One connection, closed and removed from Qt's registry on destruction. Used on the thread
/// that opened it.
class Db {
 public:
  /// Salvage: read-only, and a file that fails SQLite's integrity check is opened anyway, the
  /// check's report kept in damage() (the format and the schema version are still checked).
  enum class Mode { ReadOnly, ReadWrite, Salvage };

  /// Opens an existing project and checks it is one this build reads: an SQLite database whose
  /// meta table says format "airmotor-project" and a schema version <= kProjectSchemaVersion.
  /// In ReadWrite mode also checks, before anything is written, that every series' chunks add
  /// up (checkChunkLayout: a file to be appended to must read back whole), then switches to WAL
  /// and migrates an older schema.
  static Result<std::unique_ptr<Db>> open(const QString& path, Mode mode);
  /// Creates a new project file (it must not exist) with the current schema.
  static Result<std::unique_ptr<Db>> create(const QString& path, const std::string& name);

  ~Db();
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;

  const QString& path() const { return path_; }
  /// The file's schema version (after a migration, kProjectSchemaVersion).
  int schemaVersion() const { return schemaVersion_; }
  /// Mode::Salvage: what the integrity check reported, as a refusal would say it ("" when the
  /// file passed it).
  const std::string& damage() const { return damage_; }

  /// Runs `statement` with positional bindings; the error names the file.
  Status exec(const QString& statement, std::initializer_list<QVariant> bindings = {});
  /// Prepares and runs a query the caller then reads; the error names the file.
  Result<std::unique_ptr<QSqlQuery>> query(const QString& statement,
                                           std::initializer_list<QVariant> bindings = {});
  Status begin();
  Status commit();
  void rollback();

  /// "FILE: what" (the file's name as given).
  Error fail(const std::string& what) const;

  /// Writes the WAL back into the main file and leaves rollback-journal mode, so the file alone
  /// is the whole project (before a rename, or a close that hands the file on).
  Status checkpointToSingleFile();

 private:
  Db(QString path, QString connection);
  Status openConnection(bool readOnly);
  Status checkFormat();
  Status createSchema(const std::string& name);
  Status migrate();

  QString path_;
  int schemaVersion_ = 0;
  bool salvage_ = false;
  std::string damage_;
  QString connection_;
  QSqlDatabase db_;
};

/// A series' row: its layout as JSON (channels with name, unit and role; metadata; ts; t0) and
/// its samples packed little-endian, one row of doubles (inputs then outputs) per sample.
QByteArray channelsToJson(const TimeSeries& layout);
QByteArray metadataToJson(const TimeSeries& layout);
/// Appends rows [begin, begin + count) of `series`, inputs then outputs, to `out`.
void packRows(const TimeSeries& series, Eigen::Index begin, Eigen::Index count, QByteArray& out);

/// Inserts a series row (complete as given, no samples) and returns its id.
Result<qint64> insertSeries(Db& db, const std::string& kind, const std::string& name,
                            const TimeSeries& layout, bool complete);
/// Appends one chunk of packed rows starting at row `first`, with its CRC-32.
Status insertChunk(Db& db, qint64 seriesId, qint64 first, qint64 rows, const QByteArray& data);

/// The CRC-32 of a chunk's data, as zlib's crc32() (and Python's zlib.crc32) computes it.
qint64 chunkCrc32(const QByteArray& data);

/// Empty when a chunk fits its series: it starts at row `expected` (where the previous one
/// ended), says it holds `rows` >= 1 rows, and its data are `bytes` = rows x width doubles
/// (checked without overflow for any value a file holds). Else what is wrong, naming the field
/// ("the chunk at row 0: 'rows' says 2305843009213693952, but its 'data' hold 0 bytes (rows of
/// 3 values, 8 bytes each)").
std::string chunkProblem(qint64 expected, qint64 first, qint64 rows, qint64 bytes,
                         std::size_t width);

/// "data set 'NAME'" or "control run 'NAME'" for a series of `kind` ("dataset", "control_run").
std::string seriesWhat(const std::string& kind, const std::string& name);

/// Every series' chunks checked with chunkProblem(), without reading their samples: what a
/// file must pass before it is written to. Fails naming the file and the record.
Status checkChunkLayout(Db& db);

/// One channel of a series as its `channels` JSON lists it.
struct ChannelLayout {
  std::string name, unit;
  bool input = true;
};

/// The channels of a series from its `channels` JSON (a non-empty array of {name, unit, role}),
/// or an error naming the file and `what`.
Result<std::vector<ChannelLayout>> parseChannels(const Db& db, const std::string& what,
                                                 const QString& json);

}  // namespace airmotor::project
