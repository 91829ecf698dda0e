#include "io/project_store.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSqlError>
#include <QSqlQuery>
#include <cstdio>
#include <cstring>
#include <functional>
#include <set>
#include <tuple>

#include "io/message_text.h"
#include "io/project_db.h"

namespace airmotor {
namespace {

using project::Db;

constexpr Eigen::Index kSaveChunkRows = 4096;

// An empty value is stored as an empty text or blob, never as SQL NULL (the columns are NOT NULL,
// and a null QByteArray or QString binds as NULL).
QVariant text(const QByteArray& utf8) {
  return utf8.isEmpty() ? QVariant(QStringLiteral("")) : QVariant(QString::fromUtf8(utf8));
}
QVariant text(const std::string& s) {
  return s.empty() ? QVariant(QStringLiteral("")) : QVariant(QString::fromStdString(s));
}
QVariant blob(const QByteArray& b) {
  return b.isEmpty() ? QVariant(QByteArray("", 0)) : QVariant(b);
}

using project::ChannelLayout;

// One series row's samples and layout as a TimeSeries, or what makes it unreadable (naming the
// file, the record and the field; nothing allocated beyond what its chunks hold).
Result<TimeSeries> readOneSeries(Db& db, const QSqlQuery& s, const std::string& what) {
  const qint64 id = s.value(0).toLongLong();
  Result<std::vector<ChannelLayout>> layout =
      project::parseChannels(db, what, s.value(4).toString());
  if (!layout) return Error{layout.message()};
  const std::size_t width = layout->size();

  // The samples, chunk by chunk; each must start where the previous one ended, and match its
  // CRC-32 where it has one (schema version 2).
  Result<std::unique_ptr<QSqlQuery>> chunks =
      db.query(db.schemaVersion() >= 2
                   ? "SELECT first, rows, data, crc32 FROM chunks WHERE series = ? ORDER BY first"
                   : "SELECT first, rows, data, NULL FROM chunks WHERE series = ? ORDER BY first",
               {id});
  if (!chunks) return Error{chunks.message()};
  std::vector<double> values;
  qint64 total = 0;
  while ((*chunks)->next()) {
    const qint64 first = (*chunks)->value(0).toLongLong();
    const qint64 count = (*chunks)->value(1).toLongLong();
    const QByteArray data = (*chunks)->value(2).toByteArray();
    if (std::string problem = project::chunkProblem(total, first, count, data.size(), width);
        !problem.empty())
      return db.fail(what + ": " + problem);
    if (const QVariant crc = (*chunks)->value(3);
        !crc.isNull() && crc.toLongLong() != project::chunkCrc32(data))
      return db.fail(what + ": the chunk at row " + std::to_string(first) +
                     ": its 'data' do not match their 'crc32': the samples are damaged");
    const std::size_t at = values.size();
    values.resize(at + static_cast<std::size_t>(count) * width);
    std::memcpy(values.data() + at, data.constData(), static_cast<std::size_t>(data.size()));
    total += count;
  }
  std::vector<Channel> inputs, outputs;
  for (std::size_t c = 0; c < width; ++c) {
    Channel channel{(*layout)[c].name, (*layout)[c].unit, Eigen::VectorXd(total)};
    for (qint64 k = 0; k < total; ++k)
      channel.values[k] = values[static_cast<std::size_t>(k) * width + c];
    ((*layout)[c].input ? inputs : outputs).push_back(std::move(channel));
  }
  Result<TimeSeries> data = TimeSeries::create(s.value(2).toDouble(), std::move(inputs),
                                               std::move(outputs), s.value(3).toDouble());
  if (!data) return db.fail(what + ": " + data.message());
  const QJsonObject metadata = QJsonDocument::fromJson(s.value(5).toString().toUtf8()).object();
  for (auto it = metadata.begin(); it != metadata.end(); ++it)
    *data = data->withMetadata(it.key().toStdString(), it.value().toString().toStdString());
  return data;
}

// The series of one kind; a series that cannot be read is left out, its message in `problems`.
Result<std::vector<ProjectSeries>> readSeries(Db& db, const std::string& kind,
                                              std::vector<std::string>& problems) {
  Result<std::unique_ptr<QSqlQuery>> rows = db.query(
      "SELECT id, name, ts, t0, channels, metadata, complete FROM series WHERE kind = ? "
      "ORDER BY position",
      {QString::fromStdString(kind)});
  if (!rows) return Error{rows.message()};
  std::vector<ProjectSeries> out;
  QSqlQuery& s = **rows;
  while (s.next()) {
    ProjectSeries series;
    series.name = s.value(1).toString().toStdString();
    series.complete = s.value(6).toInt() == 1;
    const std::string what = project::seriesWhat(kind, series.name);
    Result<TimeSeries> data = readOneSeries(db, s, what);
    if (!data) {
      problems.push_back(data.message() + "; it is left out");
      continue;
    }
    series.data = std::move(*data);
    out.push_back(std::move(series));
  }
  if (s.lastError().isValid())  // a damaged page: the records before it are kept
    problems.push_back(db.path().toStdString() + ": the " +
                       (kind == "dataset" ? "data sets" : "control runs") +
                       ": reading stopped after " + std::to_string(out.size()) + ": " +
                       printableText(s.lastError().text().toStdString()));
  return out;
}

Status writeSeries(Db& db, const std::string& kind, const std::vector<ProjectSeries>& list) {
  for (const ProjectSeries& s : list) {
    Result<qint64> id = project::insertSeries(db, kind, s.name, s.data, s.complete);
    if (!id) return Error{id.message()};
    for (Eigen::Index first = 0; first < s.data.size(); first += kSaveChunkRows) {
      const Eigen::Index count = std::min(kSaveChunkRows, s.data.size() - first);
      QByteArray packed;
      project::packRows(s.data, first, count, packed);
      if (Status st = project::insertChunk(db, *id, first, count, packed); !st) return st;
    }
  }
  return {};
}

template <class T, class Key>
Status checkUnique(const std::vector<T>& list, Key key, const std::string& what,
                   const QString& path) {
  std::set<std::string> seen;
  for (const T& item : list) {
    if (!seen.insert(key(item)).second)
      return Error{path.toStdString() + ": two " + what + " named '" + key(item) + "'"};
  }
  return {};
}

Status writeAll(Db& db, const ProjectContents& c) {
  if (Status st = writeSeries(db, "dataset", c.dataSets); !st) return st;
  if (Status st = writeSeries(db, "control_run", c.controlRuns); !st) return st;
  for (std::size_t i = 0; i < c.models.size(); ++i) {
    const ProjectModel& m = c.models[i];
    if (Status st = db.exec("INSERT INTO models(name, position, json, history) VALUES (?, ?, ?, ?)",
                            {text(m.name), qint64(i), text(m.json), text(m.history)});
        !st)
      return st;
  }
  for (std::size_t i = 0; i < c.documents.size(); ++i) {
    const ProjectDocument& d = c.documents[i];
    if (Status st = db.exec("INSERT INTO documents(kind, name, position, json) VALUES (?, ?, ?, ?)",
                            {text(d.kind), text(d.name), qint64(i), text(d.json)});
        !st)
      return st;
  }
  for (const auto& [key, value] : c.state) {
    if (Status st =
            db.exec("INSERT INTO state(key, value) VALUES (?, ?)", {text(key), blob(value)});
        !st)
      return st;
  }
  return {};
}

}  // namespace

namespace {

// The whole project from an open connection. Reading it (readProject) a table that cannot be
// read fails; salvaging it, it is said in `problems` and the rest is read, and a table whose
// rows stop part way (a damaged page) keeps the rows before.
Result<ProjectContents> readContents(Db& db, bool salvage) {
  ProjectContents c;
  if (!db.damage().empty()) c.problems.push_back(db.damage());
  const auto lost = [&](const std::string& what, const std::string& why) -> Status {
    if (!salvage) return Error{why};
    c.problems.push_back(db.path().toStdString() + ": " + what + ": " + why);
    return {};
  };
  // Rows read until the query stops; a stop that is an error is lost (salvage) or fails.
  const auto rows = [&](const QString& sql, const std::string& what,
                        const std::function<void(QSqlQuery&)>& take) -> Status {
    Result<std::unique_ptr<QSqlQuery>> q = db.query(sql);
    if (!q) return lost(what + " could not be read", q.message());
    std::size_t n = 0;
    while ((*q)->next()) {
      take(**q);
      ++n;
    }
    if ((*q)->lastError().isValid())
      return lost(what + ": reading stopped after " + std::to_string(n),
                  printableText((*q)->lastError().text().toStdString()));
    return {};
  };
  if (Result<std::unique_ptr<QSqlQuery>> q = db.query("SELECT value FROM meta WHERE key = 'name'");
      q && (*q)->next())
    c.name = (*q)->value(0).toString().toStdString();
  for (const auto& [kind, list, what] :
       {std::tuple{"dataset", &c.dataSets, "the data sets"},
        std::tuple{"control_run", &c.controlRuns, "the control runs"}}) {
    Result<std::vector<ProjectSeries>> series = readSeries(db, kind, c.problems);
    if (series)
      *list = std::move(*series);
    else if (Status st = lost(std::string(what) + " could not be read", series.message()); !st)
      return Error{st.message()};
  }
  if (Status st = rows("SELECT name, json, history FROM models ORDER BY position", "the models",
                       [&c](QSqlQuery& q) {
                         c.models.push_back({q.value(0).toString().toStdString(),
                                             q.value(1).toString().toUtf8(),
                                             q.value(2).toString().toUtf8()});
                       });
      !st)
    return Error{st.message()};
  if (Status st = rows("SELECT kind, name, json FROM documents ORDER BY position", "the documents",
                       [&c](QSqlQuery& q) {
                         c.documents.push_back({q.value(0).toString().toStdString(),
                                                q.value(1).toString().toStdString(),
                                                q.value(2).toString().toUtf8()});
                       });
      !st)
    return Error{st.message()};
  if (Status st = rows("SELECT key, value FROM state", "the window state",
                       [&c](QSqlQuery& q) {
                         c.state[q.value(0).toString().toStdString()] = q.value(1).toByteArray();
                       });
      !st)
    return Error{st.message()};
  return c;
}

}  // namespace

Result<ProjectContents> readProject(const QString& path) {
  Result<std::unique_ptr<Db>> opened = Db::open(path, Db::Mode::ReadOnly);
  if (!opened) return Error{opened.message()};
  return readContents(**opened, false);
}

Result<ProjectContents> salvageProject(const QString& path) {
  Result<std::unique_ptr<Db>> opened = Db::open(path, Db::Mode::Salvage);
  if (!opened) return Error{opened.message()};
  return readContents(**opened, true);
}

Status saveProject(const QString& path, const ProjectContents& c) {
  const auto name = [](const auto& item) { return item.name; };
  if (Status st = checkUnique(c.dataSets, name, "data sets", path); !st) return st;
  if (Status st = checkUnique(c.controlRuns, name, "control runs", path); !st) return st;
  if (Status st = checkUnique(c.models, name, "models", path); !st) return st;
  if (Status st = checkUnique(
          c.documents, [](const ProjectDocument& d) { return d.kind + "/" + d.name; }, "documents",
          path);
      !st)
    return st;

  // Into a new file beside the project, then renamed over it.
  const QString temporary = path + QStringLiteral(".saving");
  const auto cleanUp = [&temporary] {
    for (const char* suffix : {"", "-wal", "-shm", "-journal"})
      QFile::remove(temporary + QLatin1String(suffix));
  };
  cleanUp();  // what an earlier failed save may have left
  {
    Result<std::unique_ptr<Db>> created = Db::create(temporary, c.name);
    if (!created) {
      cleanUp();
      return Error{path.toStdString() + ": cannot save: " + created.message()};
    }
    Db& db = **created;
    Status st = db.begin();
    if (st) st = writeAll(db, c);
    if (st) {
      st = db.commit();
    } else {
      db.rollback();
    }
    if (st) st = db.checkpointToSingleFile();
    if (!st) {
      created->reset();
      cleanUp();
      return Error{path.toStdString() + ": cannot save: " + st.message()};
    }
  }
  // POSIX rename replaces the old file atomically; QFile::rename would refuse an existing one.
  if (std::rename(QFile::encodeName(temporary).constData(), QFile::encodeName(path).constData()) !=
      0) {
    const std::string reason = std::strerror(errno);
    cleanUp();
    return Error{path.toStdString() + ": cannot save: renaming " + temporary.toStdString() +
                 " over it failed: " + reason};
  }
  // A -wal/-shm pair of the old file would be replayed into the new one: remove them.
  QFile::remove(path + QStringLiteral("-wal"));
  QFile::remove(path + QStringLiteral("-shm"));
  return {};
}

Result<std::vector<std::string>> interruptedRecords(const QString& path) {
  Result<std::unique_ptr<Db>> opened = Db::open(path, Db::Mode::ReadOnly);
  if (!opened) return Error{opened.message()};
  Result<std::unique_ptr<QSqlQuery>> q = (*opened)->query(
      "SELECT name FROM series WHERE kind = 'dataset' AND complete = 0 ORDER BY position");
  if (!q) return Error{q.message()};
  std::vector<std::string> names;
  while ((*q)->next())
    names.push_back((*q)->value(0).toString().toStdString());
  return names;
}

namespace {

Status changeInterrupted(const QString& path, const std::string& name, bool keep) {
  Result<std::unique_ptr<Db>> opened = Db::open(path, Db::Mode::ReadWrite);
  if (!opened) return Error{opened.message()};
  Db& db = **opened;
  Result<std::unique_ptr<QSqlQuery>> found =
      db.query("SELECT id FROM series WHERE kind = 'dataset' AND complete = 0 AND name = ?",
               {QString::fromStdString(name)});
  if (!found) return Error{found.message()};
  if (!(*found)->next()) return db.fail("no interrupted record named '" + name + "'");
  const qint64 id = (*found)->value(0).toLongLong();
  found->reset();
  if (keep) return db.exec("UPDATE series SET complete = 1 WHERE id = ?", {id});
  if (Status st = db.begin(); !st) return st;
  Status st = db.exec("DELETE FROM chunks WHERE series = ?", {id});
  if (st) st = db.exec("DELETE FROM series WHERE id = ?", {id});
  if (!st) {
    db.rollback();
    return st;
  }
  return db.commit();
}

}  // namespace

Status keepInterruptedRecord(const QString& path, const std::string& name) {
  return changeInterrupted(path, name, true);
}

Status discardInterruptedRecord(const QString& path, const std::string& name) {
  return changeInterrupted(path, name, false);
}

}  // namespace airmotor
