// The project file (io/project_store.h, io/project_recorder.h): exact round trips, atomic saves,
// refusals that leave the file alone, and records that survive an interruption. The file's
// layout is checked with Python's sqlite3 module, an independent reader.
#include <QCryptographicHash>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>
#include <bit>
#include <cmath>
#include <limits>
#include <random>

#include "io/project_recorder.h"
#include "io/project_store.h"
#include "plant/actuator.h"
#include "support/damage.h"
#include "test_skip.h"

using namespace airmotor;

namespace {

TimeSeries randomSeries(int inputs, Eigen::Index n, double ts, double t0, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> value(-1e6, 1e6);
  std::vector<Channel> in, out;
  for (int i = 0; i < inputs; ++i) {
    std::string name = "u";  // appended, not "u" + ...: GCC 12's false -Wstringop-overflow
    name += std::to_string(i + 1);
    Channel c{std::move(name), i == 0 ? "counts" : "bar", Eigen::VectorXd(n)};
    for (Eigen::Index k = 0; k < n; ++k)
      c.values[k] = value(rng);
    in.push_back(std::move(c));
  }
  Channel y{"speed", "rev/min", Eigen::VectorXd(n)};
  for (Eigen::Index k = 0; k < n; ++k)
    y.values[k] = value(rng) * 1e-300;  // includes subnormal-scale values
  if (n > 2) {
    y.values[0] = -0.0;
    y.values[1] = std::numeric_limits<double>::denorm_min();
  }
  out.push_back(std::move(y));
  return TimeSeries::create(ts, std::move(in), std::move(out), t0)
      .value()
      .withMetadata("source", "test")
      .withMetadata("seed", std::to_string(seed));
}

// Runs SQL statements (separated by "; ") on a project file behind the store's back.
bool tamper(const QString& path, const QByteArray& sql) {
  bool ok = true;
  {
    QSqlDatabase db = QSqlDatabase::addDatabase("QSQLITE", "tamper");
    db.setDatabaseName(path);
    ok = db.open();
    for (const QByteArray& statement : sql.split(';')) {
      if (!ok || statement.trimmed().isEmpty()) continue;
      QSqlQuery q(db);
      ok = q.exec(QString::fromUtf8(statement));
      if (!ok) qWarning("%s: %s", statement.constData(), qPrintable(q.lastError().text()));
    }
    db.close();
  }
  QSqlDatabase::removeDatabase("tamper");
  return ok;
}

bool sameBits(double a, double b) {
  return std::bit_cast<quint64>(a) == std::bit_cast<quint64>(b);
}

bool identical(const TimeSeries& a, const TimeSeries& b, QString& why) {
  if (a.size() != b.size() || a.ts() != b.ts() || a.t0() != b.t0() ||
      a.metadata() != b.metadata() || a.inputs().size() != b.inputs().size() ||
      a.outputs().size() != b.outputs().size()) {
    why = "shape, ts, t0 or metadata differ";
    return false;
  }
  const auto channels = [&why](const std::vector<Channel>& x, const std::vector<Channel>& y) {
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (x[i].name != y[i].name || x[i].unit != y[i].unit) {
        why = QString::fromStdString("channel " + x[i].name + " name/unit");
        return false;
      }
      for (Eigen::Index k = 0; k < x[i].values.size(); ++k) {
        if (!sameBits(x[i].values[k], y[i].values[k])) {
          why = QString::fromStdString("channel " + x[i].name + " sample " + std::to_string(k));
          return false;
        }
      }
    }
    return true;
  };
  return channels(a.inputs(), b.inputs()) && channels(a.outputs(), b.outputs());
}

QByteArray fileHash(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256);
}

ProjectContents everyKind() {
  ProjectContents c;
  c.name = "lab 3";
  // A record made from a plant carries its actuator (issue 19).
  c.dataSets.push_back(
      {"prbs low", withActuator(randomSeries(1, 10'000, 0.055, 0.0, 1), {-2048, 2047, 0}), true});
  c.dataSets.push_back({"two inputs", randomSeries(2, 4097, 0.01, 12.5, 2), true});
  c.dataSets.push_back({"empty", randomSeries(1, 0, 0.1, 0.0, 3), true});
  c.dataSets.push_back({"interrupted", randomSeries(1, 77, 0.055, 0.0, 4), false});
  c.controlRuns.push_back({"clamp", randomSeries(3, 500, 0.055, 0.0, 5), true});
  c.models.push_back({"mlp", R"({"format":"airmotor-model","version":1,"type":"narx-mlp"})",
                      R"([{"epoch":1,"train_mse":0.5}])"});
  c.models.push_back(
      {"arx", R"({"format":"airmotor-model","version":1,"type":"arx"})", QByteArray()});
  c.documents.push_back({"validation", "mlp on prbs low", R"({"sets":{}})"});
  c.documents.push_back({"controller", "pi", R"({"kp":-0.5,"ki":-3})"});
  c.documents.push_back({"rig-profile", "rig", R"({"kind":"modbus"})"});
  c.state["window/state"] = QByteArray("\x00\x01\xff binary", 10);
  c.state["current"] = "prbs low";
  c.state["empty"] = QByteArray();  // null values are stored as empty ones
  c.documents.push_back({"note", "empty", QByteArray()});
  return c;
}

}  // namespace

class TestProjectStore : public QObject {
  Q_OBJECT

 private slots:
  void everyKindRoundTripsExactly() {
    QTemporaryDir dir;
    const QString path = dir.filePath("lab.airmotor");
    const ProjectContents saved = everyKind();
    Status st = saveProject(path, saved);
    QVERIFY2(st.ok(), st.ok() ? "" : st.message().c_str());
    Result<ProjectContents> read = readProject(path);
    QVERIFY2(read.ok(), read.ok() ? "" : read.message().c_str());
    QCOMPARE(read->name, saved.name);
    const auto sameSeries = [](const std::vector<ProjectSeries>& a,
                               const std::vector<ProjectSeries>& b) {
      QCOMPARE(a.size(), b.size());
      for (std::size_t i = 0; i < a.size(); ++i) {
        QCOMPARE(a[i].name, b[i].name);
        QCOMPARE(a[i].complete, b[i].complete);
        QString why;
        QVERIFY2(identical(a[i].data, b[i].data, why), qPrintable(why));
      }
    };
    sameSeries(read->dataSets, saved.dataSets);
    QVERIFY(actuatorOf(read->dataSets[0].data) == (Actuator{-2048.0, 2047.0, 0.0}));
    sameSeries(read->controlRuns, saved.controlRuns);
    QCOMPARE(read->models.size(), saved.models.size());
    for (std::size_t i = 0; i < saved.models.size(); ++i) {
      QCOMPARE(read->models[i].name, saved.models[i].name);
      QCOMPARE(read->models[i].json, saved.models[i].json);
      QCOMPARE(read->models[i].history, saved.models[i].history);
    }
    QCOMPARE(read->documents.size(), saved.documents.size());
    for (std::size_t i = 0; i < saved.documents.size(); ++i) {
      QCOMPARE(read->documents[i].kind, saved.documents[i].kind);
      QCOMPARE(read->documents[i].name, saved.documents[i].name);
      QCOMPARE(read->documents[i].json, saved.documents[i].json);
    }
    QVERIFY(read->state == saved.state);
    // A save leaves one file: no journal, WAL or temporary beside it.
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{"lab.airmotor"});
  }

  // The layout docs/formats.md describes, read by another SQLite client: Python's sqlite3.
  void anotherReaderSeesTheDocumentedLayout() {
    const QString python = QStringLiteral("/usr/bin/python3");
    if (!QFile::exists(python)) AIRMOTOR_SKIP("no /usr/bin/python3");
    QTemporaryDir dir;
    const QString path = dir.filePath("lab.airmotor");
    ProjectContents c;
    c.dataSets.push_back({"rec", randomSeries(2, 5000, 0.055, 1.5, 9), true});
    QVERIFY(saveProject(path, c).ok());
    QProcess p;
    p.start(python, {QStringLiteral(AIRMOTOR_PROJECT_PEER), path, "rec"});
    QVERIFY(p.waitForFinished(20000));
    QCOMPARE(p.exitCode(), 0);
    const TimeSeries& d = c.dataSets[0].data;
    // Python's repr is the shortest round-trip form; compare as numbers.
    const QStringList got = QString::fromUtf8(p.readAllStandardOutput()).split(' ');
    QCOMPARE(got.size(), 7);
    QCOMPARE(got.mid(0, 5).join(' '), QStringLiteral("0.055 1.5 1 u1,u2,speed 5000"));
    QVERIFY(sameBits(got[5].toDouble(), d.u(1)[4321]));
    QVERIFY(sameBits(got[6].trimmed().toDouble(), d.y()[4999]));
  }

  // A save replaces the file whole; a save that fails leaves the old file as it was.
  void savesAreAtomic() {
    QTemporaryDir dir;
    const QString path = dir.filePath("lab.airmotor");
    ProjectContents first;
    first.dataSets.push_back({"a", randomSeries(1, 100, 0.1, 0.0, 1), true});
    QVERIFY(saveProject(path, first).ok());
    const QByteArray before = fileHash(path);

    ProjectContents bad = everyKind();
    bad.models.push_back(bad.models[0]);  // two models named "mlp"
    Status st = saveProject(path, bad);
    QVERIFY(!st.ok());
    QCOMPARE(st.message(), path.toStdString() + ": two models named 'mlp'");
    QCOMPARE(fileHash(path), before);

    // A failure while writing (the temporary's name is taken by a directory): old file intact,
    // nothing left behind.
    QVERIFY(QDir(dir.path()).mkdir("lab.airmotor.saving"));
    st = saveProject(path, everyKind());
    QVERIFY(!st.ok());
    QVERIFY2(st.message().starts_with(path.toStdString() + ": cannot save: "),
             st.message().c_str());
    QCOMPARE(fileHash(path), before);
    QVERIFY(QDir(dir.path()).rmdir("lab.airmotor.saving"));

    QVERIFY(saveProject(path, everyKind()).ok());
    Result<ProjectContents> read = readProject(path);
    QVERIFY(read.ok());
    QCOMPARE(read->dataSets.size(), std::size_t(4));
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{"lab.airmotor"});
  }

  void refusesWhatItCannotRead_data() {
    QTest::addColumn<QByteArray>("sql");   // statements run on a valid project, or "bytes:..."
    QTest::addColumn<QString>("message");  // after "PATH: "
    QTest::newRow("newer schema") << QByteArray(
                                         "UPDATE meta SET value='3' WHERE key='schema_version'")
                                  << "the project's schema version 3 is newer than this "
                                     "workbench's (2); open it with a newer Air Motor "
                                     "Workbench. The file was not changed.";
    QTest::newRow("other format") << QByteArray("UPDATE meta SET value='x' WHERE key='format'")
                                  << "not an Air Motor Workbench project (meta format is 'x', "
                                     "expected 'airmotor-project')";
    // A damaged format's bytes are shown, never echoed (found by tests/fuzz).
    QTest::newRow("format with raw bytes")
        << QByteArray("UPDATE meta SET value=CAST(X'6169726d01' AS TEXT) WHERE key='format'")
        << "not an Air Motor Workbench project (meta format is 'airm\\x01', expected "
           "'airmotor-project')";
    QTest::newRow("bad version") << QByteArray(
                                        "UPDATE meta SET value='one' WHERE key='schema_version'")
                                 << "meta schema_version 'one' is not a version number";
    QTest::newRow("no meta") << QByteArray("DROP TABLE meta")
                             << "not an Air Motor Workbench project (no meta table)";
    QTest::newRow("not sqlite") << QByteArray("bytes:t,u,y\n0,1,2\n")
                                << "cannot open: file is not a database";
  }
  void refusesWhatItCannotRead() {
    QFETCH(QByteArray, sql);
    QFETCH(QString, message);
    QTemporaryDir dir;
    const QString path = dir.filePath("lab.airmotor");
    if (sql.startsWith("bytes:")) {
      QFile f(path);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write(sql.mid(6));
    } else {
      QVERIFY(saveProject(path, everyKind()).ok());
      QVERIFY(tamper(path, sql));
    }
    const QByteArray before = fileHash(path);
    Result<ProjectContents> read = readProject(path);
    QVERIFY(!read.ok());
    const std::string expected = path.toStdString() + ": " + message.toStdString();
    if (message.startsWith("cannot open"))  // SQLite words the first failure itself
      QVERIFY2(read.message().starts_with(path.toStdString() + ": "), read.message().c_str());
    else
      QCOMPARE(read.message(), expected);
    QCOMPARE(fileHash(path), before);
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{"lab.airmotor"});
  }

  // A record that cannot be read is left out, named with the field at fault; the rest of the
  // project reads (issue 17: a chunk saying 2^61 rows aborted the workbench on open), and a
  // recorder refuses to append to the file.
  void leavesOutARecordItCannotRead_data() {
    QTest::addColumn<QByteArray>("sql");   // statements run on a valid project
    QTest::addColumn<QString>("name");     // the record left out
    QTest::addColumn<QString>("message");  // after "PATH: "
    QTest::newRow("missing rows") << QByteArray("DELETE FROM chunks WHERE first = 4096")
                                  << "prbs low"
                                  << "data set 'prbs low': its samples jump from row 4096 to 8192";
    QTest::newRow("short chunk")
        << QByteArray(
               "UPDATE chunks SET data = substr(data, 1, 16) WHERE first = 0 AND "
               "series = (SELECT id FROM series WHERE name = 'prbs low')")
        << "prbs low"
        << "data set 'prbs low': the chunk at row 0: 'rows' says 4096, but its 'data' hold 16 "
           "bytes (rows of 2 values, 8 bytes each)";
    // rows x 2 values x 8 bytes is 0 modulo 2^64: a multiplied size check passes it.
    QTest::newRow("rows 2^61") << QByteArray(
                                      "UPDATE chunks SET rows = 2305843009213693952, data = x'' "
                                      "WHERE first = 0 AND series = (SELECT id FROM series "
                                      "WHERE name = 'prbs low')")
                               << "prbs low"
                               << "data set 'prbs low': the chunk at row 0: 'rows' says "
                                  "2305843009213693952, but its 'data' hold 0 bytes (rows of 2 "
                                  "values, 8 bytes each)";
    QTest::newRow("bad channels") << QByteArray(
                                         "UPDATE series SET channels = '{}' WHERE name = 'clamp'")
                                  << "clamp"
                                  << "control run 'clamp': its channels are not a JSON array";
  }
  void leavesOutARecordItCannotRead() {
    QFETCH(QByteArray, sql);
    QFETCH(QString, name);
    QFETCH(QString, message);
    QTemporaryDir dir;
    const QString path = dir.filePath("lab.airmotor");
    const ProjectContents saved = everyKind();
    QVERIFY(saveProject(path, saved).ok());
    QVERIFY(tamper(path, sql));
    const QByteArray before = fileHash(path);
    Result<ProjectContents> read = readProject(path);
    QVERIFY2(read.ok(), read.ok() ? "" : read.message().c_str());
    QCOMPARE(read->problems.size(), std::size_t(1));
    QCOMPARE(read->problems[0],
             path.toStdString() + ": " + message.toStdString() + "; it is left out");
    const auto names = [](const std::vector<ProjectSeries>& list) {
      QStringList out;
      for (const ProjectSeries& s : list)
        out << QString::fromStdString(s.name);
      return out;
    };
    QStringList expected = names(saved.dataSets) + names(saved.controlRuns);
    expected.removeOne(name);
    QCOMPARE(names(read->dataSets) + names(read->controlRuns), expected);
    QCOMPARE(read->models.size(), saved.models.size());
    // A file with a record that does not add up is not appended to.
    auto recorder = ProjectRecorder::open(path, randomSeries(1, 0, 0.055, 0.0, 1), "more", 0.0);
    QVERIFY(!recorder.ok());
    QVERIFY2(recorder.message().starts_with(path.toStdString() + ": "), recorder.message().c_str());
    QCOMPARE(fileHash(path), before);
  }

  // Issue 17, item 2: every chunk carries a CRC-32 of its samples; a chunk whose samples changed
  // on disk is left out with its record instead of read as if they were right.
  void aDamagedChunkFailsItsChecksum() {
    QTemporaryDir dir;
    const QString path = dir.filePath("lab.airmotor");
    QVERIFY(saveProject(path, everyKind()).ok());
    // One byte changed inside the second chunk of 'prbs low', the CRC left as it was.
    {
      QSqlDatabase db = QSqlDatabase::addDatabase("QSQLITE", "flip");
      db.setDatabaseName(path);
      QVERIFY(db.open());
      const QString where = QStringLiteral(
          " WHERE first = 4096 AND series = (SELECT id FROM series WHERE name = 'prbs low')");
      QSqlQuery q(db);
      QVERIFY(q.exec("SELECT data FROM chunks" + where) && q.next());
      QByteArray data = q.value(0).toByteArray();
      data[100] = char(data[100] ^ 0x5A);
      QVERIFY(q.prepare("UPDATE chunks SET data = ?" + where));
      q.addBindValue(data);
      QVERIFY2(q.exec(), qPrintable(q.lastError().text()));
      q.finish();
      db.close();
    }
    QSqlDatabase::removeDatabase("flip");
    Result<ProjectContents> read = readProject(path);
    QVERIFY(read.ok());
    QCOMPARE(read->problems.size(), std::size_t(1));
    QCOMPARE(read->problems[0], path.toStdString() +
                                    ": data set 'prbs low': the chunk at row 4096: its 'data' do "
                                    "not match their 'crc32': the samples are damaged; it is "
                                    "left out");
    QCOMPARE(read->dataSets.size(), everyKind().dataSets.size() - 1);
  }

  // A version 1 file (no checksums) still reads; appending to it brings it to version 2: the
  // old chunks stay unchecked (NULL), the new ones carry their CRC-32.
  // A file whose pages are damaged fails SQLite's check, which lists a problem a line: the
  // refusal names the first and counts the rest, on one line (found by tests/fuzz).
  void aDamagedFileIsRefusedOnOneLine() {
    QTemporaryDir dir;
    const QString path = dir.filePath("lab.airmotor");
    QVERIFY(saveProject(path, everyKind()).ok());
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadWrite));
    QByteArray bytes = f.readAll();
    const int page = (quint8(bytes[16]) << 8) | quint8(bytes[17]);  // the header's page size
    QVERIFY(bytes.size() >= 4 * page);
    for (int p = 2; p < 4; ++p)  // two b-tree pages, their headers kept
      for (int i = p * page + 8; i < (p + 1) * page; ++i)
        bytes[i] = char(0xff);
    QVERIFY(f.seek(0) && f.write(bytes) == bytes.size());
    f.close();
    Result<ProjectContents> read = readProject(path);
    QVERIFY(!read.ok());
    const QString message = QString::fromStdString(read.message());
    QVERIFY2(message.startsWith(path + ": damaged: the SQLite integrity check reports '"),
             qPrintable(message));
    QVERIFY2(!message.contains(QLatin1Char('\n')), qPrintable(message));
    QVERIFY2(
        message.contains(QRegularExpression(QStringLiteral("' and \\d+ more problem\\(s\\)$"))),
        qPrintable(message));
  }

  // Issue 17, item 2: a project whose models' pages are destroyed fails the integrity check and
  // is refused whole; salvaged, every data set and control run comes back bit for bit, and the
  // documents and the window state, the models' loss named.
  void aDamagedProjectIsSalvaged() {
    QTemporaryDir dir;
    const QString path = dir.filePath("lab.airmotor");
    const ProjectContents saved = everyKind();
    QVERIFY(saveProject(path, saved).ok());
    // The models table's pages destroyed.
    QVERIFY(airmotor::test::destroyTablePages(path, QStringLiteral("models")));
    QVERIFY(!readProject(path).ok());
    Result<ProjectContents> salvaged = salvageProject(path);
    QVERIFY2(salvaged.ok(), salvaged.ok() ? "" : salvaged.message().c_str());
    QCOMPARE(salvaged->name, saved.name);
    QCOMPARE(salvaged->dataSets.size(), saved.dataSets.size());
    for (std::size_t i = 0; i < saved.dataSets.size(); ++i) {
      QString why;
      QVERIFY2(identical(salvaged->dataSets[i].data, saved.dataSets[i].data, why), qPrintable(why));
    }
    QCOMPARE(salvaged->controlRuns.size(), saved.controlRuns.size());
    QCOMPARE(salvaged->documents.size(), saved.documents.size());
    QVERIFY(salvaged->state == saved.state);
    QVERIFY(salvaged->models.size() < saved.models.size());
    // The integrity report first, then the models' table named; every problem on one line.
    QVERIFY(salvaged->problems.size() >= 2);
    QVERIFY2(salvaged->problems[0].find("integrity check") != std::string::npos,
             salvaged->problems[0].c_str());
    QVERIFY(std::any_of(
        salvaged->problems.begin(), salvaged->problems.end(),
        [](const std::string& p) { return p.find("the models") != std::string::npos; }));
    for (const std::string& p : salvaged->problems) {
      QVERIFY2(p.find('\n') == std::string::npos, p.c_str());
      QVERIFY2(p.rfind(path.toStdString(), 0) == 0, p.c_str());
    }
    // Saved anew, the salvage is a sound project.
    const QString again = dir.filePath("salvaged.airmotor");
    QVERIFY(saveProject(again, *salvaged).ok());
    Result<ProjectContents> reread = readProject(again);
    QVERIFY2(reread.ok(), reread.ok() ? "" : reread.message().c_str());
    QVERIFY(reread->problems.empty());
    QCOMPARE(reread->dataSets.size(), saved.dataSets.size());
  }

  void aVersionOneFileReadsAndMigrates() {
    QTemporaryDir dir;
    const QString path = dir.filePath("lab.airmotor");
    ProjectContents c;
    c.dataSets.push_back({"old", randomSeries(1, 5000, 0.055, 0.0, 3), true});
    QVERIFY(saveProject(path, c).ok());
    QVERIFY(tamper(path,
                   "ALTER TABLE chunks DROP COLUMN crc32; "
                   "UPDATE meta SET value = '1' WHERE key = 'schema_version'"));
    Result<ProjectContents> read = readProject(path);
    QVERIFY2(read.ok(), read.ok() ? "" : read.message().c_str());
    QVERIFY(read->problems.empty());
    QString why;
    QVERIFY2(identical(read->dataSets[0].data, c.dataSets[0].data, why), qPrintable(why));
    {
      auto recorder = ProjectRecorder::open(path, randomSeries(1, 0, 0.055, 0.0, 1), "new", 0.0);
      QVERIFY2(recorder.ok(), recorder.ok() ? "" : recorder.message().c_str());
      const double row[] = {1.0, 2.0};
      QVERIFY((*recorder)->append(0.0, row).ok());
      QVERIFY((*recorder)->close().ok());
    }
    QSqlDatabase db = QSqlDatabase::addDatabase("QSQLITE", "inspect");
    db.setDatabaseName(path);
    QVERIFY(db.open());
    {
      QSqlQuery q(db);
      QVERIFY(q.exec("SELECT value FROM meta WHERE key = 'schema_version'") && q.next());
      QCOMPARE(q.value(0).toString(), QStringLiteral("2"));
      QVERIFY(q.exec("SELECT count(*), count(crc32) FROM chunks") && q.next());
      QCOMPARE(q.value(0).toInt(), 3);  // two old chunks of 'old', one new
      QCOMPARE(q.value(1).toInt(), 1);
    }
    db.close();
    db = QSqlDatabase();
    QSqlDatabase::removeDatabase("inspect");
    read = readProject(path);
    QVERIFY(read.ok() && read->problems.empty());
    QCOMPARE(read->dataSets.size(), std::size_t(2));
  }

  void missingFile() {
    Result<ProjectContents> read = readProject("/nonexistent/lab.airmotor");
    QVERIFY(!read.ok());
    QCOMPARE(read.message(), std::string("/nonexistent/lab.airmotor: no such project file"));
  }

  // Rows are committed while recording; a record never closed stays, interrupted, with them.
  void recorderCommitsAsItGoes() {
    QTemporaryDir dir;
    const QString path = dir.filePath("rig.airmotor");
    const TimeSeries layout = randomSeries(1, 0, 0.055, 0.0, 1);
    auto recorder = ProjectRecorder::open(path, layout, "run", /*flushInterval=*/0.0);
    QVERIFY2(recorder.ok(), recorder.ok() ? "" : recorder.message().c_str());
    for (int k = 0; k < 250; ++k) {
      const double row[] = {double(k), -0.5 * k};
      QVERIFY((*recorder)->append(k * 0.055, row).ok());
    }
    // Another reader, the recorder still open: every row is there, the record interrupted.
    Result<ProjectContents> sofar = readProject(path);
    QVERIFY2(sofar.ok(), sofar.ok() ? "" : sofar.message().c_str());
    QCOMPARE(sofar->dataSets.size(), std::size_t(1));
    QCOMPARE(sofar->dataSets[0].data.size(), Eigen::Index(250));
    QVERIFY(!sofar->dataSets[0].complete);
    QCOMPARE(sofar->dataSets[0].data.y()[249], -124.5);
    QCOMPARE(sofar->dataSets[0].data.metadata().at("source"), std::string("test"));
    Result<std::vector<std::string>> interrupted = interruptedRecords(path);
    QVERIFY(interrupted.ok());
    QCOMPARE(*interrupted, std::vector<std::string>{"run"});

    QVERIFY((*recorder)->close().ok());
    QVERIFY((*recorder)->append(0, std::vector<double>{1, 2}).message().find("closed") !=
            std::string::npos);
    QVERIFY(interruptedRecords(path)->empty());
    // Closed, the project is one file in rollback-journal mode -- its header's write and read
    // versions (bytes 18 and 19) 1, not WAL's 2 (SQLite's file format, section 1.3) -- so that it
    // opens from read-only media (issue 17, item 2).
    const auto oneFile = [&path] {
      QFile head(path);
      if (QFile::exists(path + "-wal") || !head.open(QIODevice::ReadOnly)) return false;
      const QByteArray h = head.read(20);
      return h.size() == 20 && h[18] == 1 && h[19] == 1;
    };
    QVERIFY(oneFile());

    // A second record of the same name is made unique; one dropped without close() stays
    // interrupted with what it had.
    {
      auto second = ProjectRecorder::open(path, layout, "run", 0.0);
      QVERIFY(second.ok());
      QCOMPARE((*second)->name(), std::string("run (2)"));
      const double row[] = {1.0, 2.0};
      QVERIFY((*second)->append(0.0, row).ok());
      QVERIFY((*second)->append(0.0, std::vector<double>{1.0}).message().find("needs 2 values") !=
              std::string::npos);
    }
    QCOMPARE(*interruptedRecords(path), std::vector<std::string>{"run (2)"});
    QVERIFY(oneFile());  // so is one dropped without close()
    QVERIFY(keepInterruptedRecord(path, "run (2)").ok());
    QVERIFY(interruptedRecords(path)->empty());
    Result<ProjectContents> all = readProject(path);
    QVERIFY(all.ok());
    QCOMPARE(all->dataSets.size(), std::size_t(2));
    QCOMPARE(all->dataSets[1].data.size(), Eigen::Index(1));
    QVERIFY(all->dataSets[1].complete);

    {
      auto third = ProjectRecorder::open(path, layout, "run", 0.0);
      QVERIFY(third.ok());
    }
    QCOMPARE(*interruptedRecords(path), std::vector<std::string>{"run (3)"});
    QVERIFY(discardInterruptedRecord(path, "run (3)").ok());
    QCOMPARE(readProject(path)->dataSets.size(), std::size_t(2));
    QCOMPARE(discardInterruptedRecord(path, "run").message(),
             path.toStdString() + ": no interrupted record named 'run'");
  }

  // A recorder appends to a project that already holds other things, and keeps them.
  void recorderAddsToAnExistingProject() {
    QTemporaryDir dir;
    const QString path = dir.filePath("lab.airmotor");
    QVERIFY(saveProject(path, everyKind()).ok());
    auto recorder = openRecordWriter(path, randomSeries(1, 0, 0.055, 0, 1), "prbs low");
    QVERIFY(recorder.ok());
    QCOMPARE((*recorder)->destination(), path + " (data set 'prbs low (2)')");
    const double row[] = {1.0, 2.0};
    QVERIFY((*recorder)->append(0.0, row).ok());
    QVERIFY((*recorder)->close().ok());
    Result<ProjectContents> read = readProject(path);
    QVERIFY(read.ok());
    QCOMPARE(read->dataSets.size(), std::size_t(5));
    QCOMPARE(read->dataSets[4].name, std::string("prbs low (2)"));
    QCOMPARE(read->models.size(), std::size_t(2));
    QString why;
    QVERIFY2(identical(read->dataSets[0].data, everyKind().dataSets[0].data, why), qPrintable(why));
  }
};

QTEST_GUILESS_MAIN(TestProjectStore)
#include "test_project_store.moc"
