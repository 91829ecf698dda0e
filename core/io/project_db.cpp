#include "io/project_db.h"

#include "io/message_text.h"

#include <zlib.h>
#include <QDateTime>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSqlError>
#include <QSqlQuery>
#include <algorithm>
#include <atomic>
#include <bit>
#include <cstring>

#include "io/project_store.h"

namespace airmotor::project {
namespace {

static_assert(std::endian::native == std::endian::little,
              "the project file packs samples little-endian; add byte swapping for this host");

constexpr const char* kProjectFormat = "airmotor-project";

// The current schema (docs/formats.md); Db::migrate() brings an older file to it.
constexpr const char* kSchema[] = {
    "CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL)",
    "CREATE TABLE series("
    " id INTEGER PRIMARY KEY,"
    " kind TEXT NOT NULL CHECK (kind IN ('dataset', 'control_run')),"
    " name TEXT NOT NULL,"
    " position INTEGER NOT NULL,"
    " ts REAL NOT NULL CHECK (ts > 0),"
    " t0 REAL NOT NULL,"
    " channels TEXT NOT NULL,"
    " metadata TEXT NOT NULL,"
    " complete INTEGER NOT NULL CHECK (complete IN (0, 1)),"
    " created TEXT NOT NULL,"
    " UNIQUE (kind, name))",
    "CREATE TABLE chunks("
    " series INTEGER NOT NULL REFERENCES series(id) ON DELETE CASCADE,"
    " first INTEGER NOT NULL CHECK (first >= 0),"
    " rows INTEGER NOT NULL CHECK (rows > 0),"
    " data BLOB NOT NULL,"
    " crc32 INTEGER,"  // version 2: CRC-32 of data; NULL in chunks written before
    " PRIMARY KEY (series, first))",
    "CREATE TABLE models("
    " name TEXT PRIMARY KEY,"
    " position INTEGER NOT NULL,"
    " json TEXT NOT NULL,"
    " history TEXT NOT NULL)",
    "CREATE TABLE documents("
    " kind TEXT NOT NULL,"
    " name TEXT NOT NULL,"
    " position INTEGER NOT NULL,"
    " json TEXT NOT NULL,"
    " PRIMARY KEY (kind, name))",
    "CREATE TABLE state(key TEXT PRIMARY KEY, value BLOB NOT NULL)",
};

std::string sqlMessage(const QSqlError& e) {
  QString text = e.databaseText().isEmpty() ? e.text() : e.databaseText();
  return printableText(text.toStdString());  // SQLite quotes a damaged schema's bytes
}

QString nextConnectionName() {
  static std::atomic<unsigned long long> counter{0};
  return QStringLiteral("airmotor-project-%1").arg(++counter);
}

}  // namespace

Db::Db(QString path, QString connection)
    : path_(std::move(path)), connection_(std::move(connection)) {}

Db::~Db() {
  if (db_.isValid()) db_.close();
  db_ = QSqlDatabase();
  QSqlDatabase::removeDatabase(connection_);
}

Error Db::fail(const std::string& what) const {
  return Error{path_.toStdString() + ": " + what};
}

Status Db::openConnection(bool readOnly) {
  if (!db_.isValid()) db_ = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), connection_);
  if (!db_.isValid())
    return fail("Qt's SQLite driver (QSQLITE) is not available: install libqt6sql6-sqlite");
  db_.setDatabaseName(path_);
  db_.setConnectOptions(readOnly ? QStringLiteral("QSQLITE_OPEN_READONLY;QSQLITE_BUSY_TIMEOUT=5000")
                                 : QStringLiteral("QSQLITE_BUSY_TIMEOUT=5000"));
  if (!db_.open()) return fail("cannot open: " + sqlMessage(db_.lastError()));
  return {};
}

Status Db::checkFormat() {
  // The first read of a file that is not a database fails here ("file is not a database").
  Result<std::unique_ptr<QSqlQuery>> tables =
      query("SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'meta'");
  if (!tables) return Error{tables.message()};
  if (!(*tables)->next() || (*tables)->value(0).toInt() != 1)
    return fail("not an Air Motor Workbench project (no meta table)");
  Result<std::unique_ptr<QSqlQuery>> meta = query("SELECT key, value FROM meta");
  if (!meta) return Error{meta.message()};
  QString format, version;
  while ((*meta)->next()) {
    const QString key = (*meta)->value(0).toString();
    if (key == QLatin1String("format")) format = (*meta)->value(1).toString();
    if (key == QLatin1String("schema_version")) version = (*meta)->value(1).toString();
  }
  if (format != QLatin1String(kProjectFormat))
    return fail("not an Air Motor Workbench project (meta format is '" +
                printableText(format.toStdString(), 80) + "', expected '" + kProjectFormat + "')");
  bool ok = false;
  const int number = version.toInt(&ok);
  if (!ok || number < 1)
    return fail("meta schema_version '" + printableText(version.toStdString(), 80) +
                "' is not a version number");
  if (number > kProjectSchemaVersion)
    return fail("the project's schema version " + std::to_string(number) +
                " is newer than this workbench's (" + std::to_string(kProjectSchemaVersion) +
                "); open it with a newer Air Motor Workbench. The file was not changed.");
  schemaVersion_ = number;
  Result<std::unique_ptr<QSqlQuery>> check = query("PRAGMA quick_check");
  if (!check) return Error{check.message()};
  if (!(*check)->next() || (*check)->value(0).toString() != QLatin1String("ok")) {
    // Its first problem, on one line (SQLite lists one a line, often dozens, under a heading).
    QStringList lines;
    for (const QString& line : (*check)->value(0).toString().split(QLatin1Char('\n')))
      if (!line.trimmed().isEmpty() && !line.startsWith(QLatin1String("***")))
        lines << line.trimmed();
    std::string said = "damaged: the SQLite integrity check reports '";
    said += lines.value(0).toStdString();
    said += "'";
    if (lines.size() > 1) {
      said += " and ";
      said += std::to_string(lines.size() - 1);
      said += " more problem(s)";
    }
    if (salvage_) {
      damage_ = fail(said).message;
      return {};
    }
    return fail(said);
  }
  return {};
}

Result<std::unique_ptr<Db>> Db::open(const QString& path, Mode mode) {
  if (!QFileInfo(path).isFile()) return Error{path.toStdString() + ": no such project file"};
  std::unique_ptr<Db> db(new Db(path, nextConnectionName()));
  db->salvage_ = mode == Mode::Salvage;
  // Checked read-only first, so that a file this build refuses is never written to.
  if (Status st = db->openConnection(true); !st) return Error{st.message()};
  if (Status st = db->checkFormat(); !st) return Error{st.message()};
  if (mode != Mode::ReadWrite) return db;
  if (Status st = checkChunkLayout(*db); !st) return Error{st.message()};
  db->db_.close();
  if (Status st = db->openConnection(false); !st) return Error{st.message()};
  if (Status st = db->exec("PRAGMA journal_mode = WAL"); !st) return Error{st.message()};
  if (Status st = db->exec("PRAGMA foreign_keys = ON"); !st) return Error{st.message()};
  if (Status st = db->migrate(); !st) return Error{st.message()};
  return db;
}

Status Db::migrate() {
  if (schemaVersion_ >= kProjectSchemaVersion) return {};
  // 1 -> 2: the chunks' CRC-32, NULL for the chunks already there (they stay unchecked).
  if (Status st = begin(); !st) return st;
  Status st = exec("ALTER TABLE chunks ADD COLUMN crc32 INTEGER");
  if (st)
    st = exec("UPDATE meta SET value = ? WHERE key = 'schema_version'",
              {QString::number(kProjectSchemaVersion)});
  if (!st) {
    rollback();
    return fail("cannot bring the project to schema version " +
                std::to_string(kProjectSchemaVersion) + ": " + st.message());
  }
  if (st = commit(); !st) return st;
  schemaVersion_ = kProjectSchemaVersion;
  return {};
}

Result<std::unique_ptr<Db>> Db::create(const QString& path, const std::string& name) {
  if (QFileInfo::exists(path)) return Error{path.toStdString() + ": already exists"};
  std::unique_ptr<Db> db(new Db(path, nextConnectionName()));
  if (Status st = db->openConnection(false); !st) return Error{st.message()};
  if (Status st = db->exec("PRAGMA journal_mode = WAL"); !st) return Error{st.message()};
  if (Status st = db->exec("PRAGMA foreign_keys = ON"); !st) return Error{st.message()};
  if (Status st = db->createSchema(name); !st) return Error{st.message()};
  db->schemaVersion_ = kProjectSchemaVersion;
  return db;
}

Status Db::createSchema(const std::string& name) {
  if (Status st = begin(); !st) return st;
  for (const char* statement : kSchema) {
    if (Status st = exec(QString::fromLatin1(statement)); !st) {
      rollback();
      return st;
    }
  }
  const QString now = QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs);
  const std::pair<QString, QString> rows[] = {
      {QStringLiteral("format"), QString::fromLatin1(kProjectFormat)},
      {QStringLiteral("schema_version"), QString::number(kProjectSchemaVersion)},
      {QStringLiteral("name"), QString::fromStdString(name)},
      {QStringLiteral("created"), now},
      {QStringLiteral("byte_order"), QStringLiteral("little")},
  };
  for (const auto& [key, value] : rows) {
    if (Status st = exec("INSERT INTO meta(key, value) VALUES (?, ?)", {key, value}); !st) {
      rollback();
      return st;
    }
  }
  return commit();
}

Result<std::unique_ptr<QSqlQuery>> Db::query(const QString& statement,
                                             std::initializer_list<QVariant> bindings) {
  auto q = std::make_unique<QSqlQuery>(db_);
  if (!q->prepare(statement)) return fail(sqlMessage(q->lastError()));
  for (const QVariant& v : bindings)
    q->addBindValue(v);
  if (!q->exec()) return fail(sqlMessage(q->lastError()));
  return q;
}

Status Db::exec(const QString& statement, std::initializer_list<QVariant> bindings) {
  Result<std::unique_ptr<QSqlQuery>> q = query(statement, bindings);
  if (!q) return Error{q.message()};
  return {};
}

Status Db::begin() {
  if (!db_.transaction()) return fail("cannot begin a transaction: " + sqlMessage(db_.lastError()));
  return {};
}

Status Db::commit() {
  if (!db_.commit()) {
    const std::string message = sqlMessage(db_.lastError());
    db_.rollback();
    return fail("cannot commit: " + message);
  }
  return {};
}

void Db::rollback() {
  db_.rollback();
}

Status Db::checkpointToSingleFile() {
  if (Status st = exec("PRAGMA wal_checkpoint(TRUNCATE)"); !st) return st;
  return exec("PRAGMA journal_mode = DELETE");
}

QByteArray channelsToJson(const TimeSeries& layout) {
  QJsonArray channels;
  const auto add = [&channels](const Channel& c, const char* role) {
    channels.append(QJsonObject{{"name", QString::fromStdString(c.name)},
                                {"unit", QString::fromStdString(c.unit)},
                                {"role", QString::fromLatin1(role)}});
  };
  for (const Channel& c : layout.inputs())
    add(c, "input");
  for (const Channel& c : layout.outputs())
    add(c, "output");
  return QJsonDocument(channels).toJson(QJsonDocument::Compact);
}

QByteArray metadataToJson(const TimeSeries& layout) {
  QJsonObject o;
  for (const auto& [key, value] : layout.metadata())
    o.insert(QString::fromStdString(key), QString::fromStdString(value));
  return QJsonDocument(o).toJson(QJsonDocument::Compact);
}

void packRows(const TimeSeries& series, Eigen::Index begin, Eigen::Index count, QByteArray& out) {
  const std::size_t width = series.inputs().size() + series.outputs().size();
  const qsizetype start = out.size();
  out.resize(start + static_cast<qsizetype>(count * width * sizeof(double)));
  char* p = out.data() + start;
  for (Eigen::Index k = begin; k < begin + count; ++k) {
    for (const Channel& c : series.inputs()) {
      std::memcpy(p, &c.values[k], sizeof(double));
      p += sizeof(double);
    }
    for (const Channel& c : series.outputs()) {
      std::memcpy(p, &c.values[k], sizeof(double));
      p += sizeof(double);
    }
  }
}

Result<qint64> insertSeries(Db& db, const std::string& kind, const std::string& name,
                            const TimeSeries& layout, bool complete) {
  Result<std::unique_ptr<QSqlQuery>> position =
      db.query("SELECT coalesce(max(position), -1) + 1 FROM series WHERE kind = ?",
               {QString::fromStdString(kind)});
  if (!position) return Error{position.message()};
  (*position)->next();
  const qint64 pos = (*position)->value(0).toLongLong();
  Result<std::unique_ptr<QSqlQuery>> q = db.query(
      "INSERT INTO series(kind, name, position, ts, t0, channels, metadata, complete, created) "
      "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)",
      {QString::fromStdString(kind), QString::fromStdString(name), pos, layout.ts(), layout.t0(),
       QString::fromUtf8(channelsToJson(layout)), QString::fromUtf8(metadataToJson(layout)),
       complete ? 1 : 0, QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs)});
  if (!q) return Error{q.message()};
  return (*q)->lastInsertId().toLongLong();
}

Status insertChunk(Db& db, qint64 seriesId, qint64 first, qint64 rows, const QByteArray& data) {
  return db.exec("INSERT INTO chunks(series, first, rows, data, crc32) VALUES (?, ?, ?, ?, ?)",
                 {seriesId, first, rows, data, chunkCrc32(data)});
}

qint64 chunkCrc32(const QByteArray& data) {
  uLong crc = crc32(0L, Z_NULL, 0);
  const auto* p = reinterpret_cast<const Bytef*>(data.constData());
  for (qsizetype at = 0; at < data.size();) {
    const auto n = static_cast<uInt>(std::min<qsizetype>(data.size() - at, 1 << 30));
    crc = crc32(crc, p + at, n);
    at += n;
  }
  return static_cast<qint64>(crc);
}

std::string chunkProblem(qint64 expected, qint64 first, qint64 rows, qint64 bytes,
                         std::size_t width) {
  if (first != expected)
    return "its samples jump from row " + std::to_string(expected) + " to " + std::to_string(first);
  const auto rowBytes = static_cast<qint64>(width * sizeof(double));
  // Divided, not multiplied: rows x width x 8 overflows for rows a file may hold (2^61).
  if (rows < 1 || bytes % rowBytes != 0 || bytes / rowBytes != rows)
    return "the chunk at row " + std::to_string(first) + ": 'rows' says " + std::to_string(rows) +
           ", but its 'data' hold " + std::to_string(bytes) + " bytes (rows of " +
           std::to_string(width) + " values, 8 bytes each)";
  return {};
}

std::string seriesWhat(const std::string& kind, const std::string& name) {
  return (kind == "dataset" ? "data set '" : "control run '") + name + "'";
}

Result<std::vector<ChannelLayout>> parseChannels(const Db& db, const std::string& what,
                                                 const QString& json) {
  QJsonParseError error;
  const QJsonDocument doc = QJsonDocument::fromJson(json.toUtf8(), &error);
  if (!doc.isArray()) return db.fail(what + ": its channels are not a JSON array");
  std::vector<ChannelLayout> out;
  for (const QJsonValue& v : doc.array()) {
    const QJsonObject o = v.toObject();
    const QString role = o.value("role").toString();
    if (!o.value("name").isString() || (role != "input" && role != "output"))
      return db.fail(what + ": a channel without a name or with a role other than input/output");
    out.push_back({o.value("name").toString().toStdString(),
                   o.value("unit").toString().toStdString(), role == "input"});
  }
  if (out.empty()) return db.fail(what + ": has no channels");
  return out;
}

Status checkChunkLayout(Db& db) {
  Result<std::unique_ptr<QSqlQuery>> series =
      db.query("SELECT id, kind, name, channels FROM series ORDER BY kind, position");
  if (!series) return Error{series.message()};
  while ((*series)->next()) {
    const std::string what = seriesWhat((*series)->value(1).toString().toStdString(),
                                        (*series)->value(2).toString().toStdString());
    Result<std::vector<ChannelLayout>> layout =
        parseChannels(db, what, (*series)->value(3).toString());
    if (!layout) return Error{layout.message() + "; the file was not changed"};
    // length() of a blob reads no sample.
    Result<std::unique_ptr<QSqlQuery>> chunks =
        db.query("SELECT first, rows, length(data) FROM chunks WHERE series = ? ORDER BY first",
                 {(*series)->value(0)});
    if (!chunks) return Error{chunks.message()};
    qint64 total = 0;
    while ((*chunks)->next()) {
      const qint64 first = (*chunks)->value(0).toLongLong();
      const qint64 rows = (*chunks)->value(1).toLongLong();
      if (std::string problem =
              chunkProblem(total, first, rows, (*chunks)->value(2).toLongLong(), layout->size());
          !problem.empty())
        return db.fail(what + ": " + problem + "; the file was not changed");
      total += rows;
    }
  }
  return {};
}

}  // namespace airmotor::project
