#pragma once
// Damage done to a project file on purpose (issue 17's salvage tests): the pages of one table
// destroyed, as a failing disk or a bad copy would, found through SQLite's own page map.

#include <QByteArray>
#include <QFile>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QString>
#include <vector>

namespace airmotor::test {

/// Overwrites every page of `table` in the SQLite file `path` with 0xff bytes (from byte
/// `keep` of each page on: 8 keeps a b-tree page's header), the pages as the dbstat table lists
/// them. False when the file cannot be read or written or the table has no page.
inline bool destroyTablePages(const QString& path, const QString& table, int keep = 0) {
  std::vector<int> pages;
  {
    QSqlDatabase db =
        QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("damage"));
    db.setDatabaseName(path);
    if (db.open()) {
      QSqlQuery q(db);
      if (q.exec(QStringLiteral("SELECT pageno FROM dbstat WHERE name = '%1'").arg(table)))
        while (q.next())
          pages.push_back(q.value(0).toInt());
      q.finish();
      db.close();
    }
  }
  QSqlDatabase::removeDatabase(QStringLiteral("damage"));
  QFile f(path);
  if (pages.empty() || !f.open(QIODevice::ReadWrite)) return false;
  QByteArray bytes = f.readAll();
  if (bytes.size() < 100) return false;
  const int size = (quint8(bytes[16]) << 8) | quint8(bytes[17]);  // the header's page size
  for (const int page : pages)                                    // 1-based
    for (qsizetype i = qsizetype(page - 1) * size + keep; i < qsizetype(page) * size; ++i)
      if (i < bytes.size()) bytes[i] = char(0xff);
  return f.seek(0) && f.write(bytes) == bytes.size();
}

}  // namespace airmotor::test
