// Tests of the MATLAB .mat reader and writer (core/io/mat_file.h, docs/formats.md), issue 9.
// The truth is an independent implementation: scipy.io (savemat / loadmat, MAT v5) run by
// tests/io/mat_peer.py under /usr/bin/python3; those parts skip when it lacks scipy. Files that
// must be refused are made with matio itself (any class, complex, char, matrices) or by scipy
// (sparse, cell, struct).
#include <matio.h>

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <map>
#include <vector>

#include "io/csv.h"
#include "io/mat_file.h"
#include "plant/actuator.h"
#include "test_skip.h"

using namespace airmotor;

namespace {

const char* kPython = "/usr/bin/python3";

bool sameBits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

bool sameBits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  if (a.size() != b.size()) return false;
  for (Eigen::Index k = 0; k < a.size(); ++k)
    if (!sameBits(a[k], b[k])) return false;
  return true;
}

// Runs mat_peer.py; its exit code (3: no scipy) and standard output.
struct Peer {
  int exitCode = -1;
  QByteArray out;
  QByteArray err;
};

Peer runPeer(const QStringList& args) {
  QProcess p;
  p.start(QString::fromLatin1(kPython), QStringList{QStringLiteral(AIRMOTOR_MAT_PEER)} + args);
  if (!p.waitForFinished(60000)) return {};
  return {p.exitCode(), p.readAllStandardOutput(), p.readAllStandardError()};
}

// A variable as scipy.io.loadmat gives it back: dtype name, shape, values (column-major).
struct PeerVar {
  QString dtype;
  int rows = 0, cols = 0;
  Eigen::VectorXd values;
  QJsonObject fields;  // of a struct
};

std::map<QString, PeerVar> parsePeerRead(const QByteArray& out) {
  std::map<QString, PeerVar> vars;
  const QList<QByteArray> lines = out.split('\n');
  for (qsizetype i = 0; i + 1 < lines.size(); i += 2) {
    const QList<QByteArray> head = lines[i].split(' ');
    if (head.size() != 4) break;
    PeerVar v;
    v.dtype = QString::fromLatin1(head[1]);
    v.rows = head[2].toInt();
    v.cols = head[3].toInt();
    if (v.dtype == "struct") {
      v.fields = QJsonDocument::fromJson(lines[i + 1]).object();
      vars[QString::fromLatin1(head[0])] = v;
      continue;
    }
    const QList<QByteArray> cells = lines[i + 1].split(' ');
    v.values.resize(cells.size());
    for (qsizetype k = 0; k < cells.size(); ++k)
      v.values[k] = std::strtod(cells[k].constData(), nullptr);  // float.hex: exact
    vars[QString::fromLatin1(head[0])] = v;
  }
  return vars;
}

// Variables written with matio directly, for the files airmotor must refuse.
struct RawVar {
  const char* name;
  matio_classes cls;
  matio_types type;
  std::vector<std::size_t> dims;
  std::vector<double> re;  // converted to the class's type
  std::vector<double> im;  // non-empty: complex
};

template <class T>
std::vector<char> bytesOf(const std::vector<double>& values) {
  std::vector<char> out(values.size() * sizeof(T));
  for (std::size_t k = 0; k < values.size(); ++k) {
    const T v = static_cast<T>(values[k]);
    std::memcpy(out.data() + k * sizeof(T), &v, sizeof(T));
  }
  return out;
}

std::vector<char> bytesFor(matio_classes cls, const std::vector<double>& values) {
  switch (cls) {
    case MAT_C_SINGLE:
      return bytesOf<float>(values);
    case MAT_C_INT16:
      return bytesOf<std::int16_t>(values);
    case MAT_C_UINT8:
    case MAT_C_CHAR:
      return bytesOf<std::uint8_t>(values);
    case MAT_C_INT64:
      return bytesOf<std::int64_t>(values);
    default:
      return bytesOf<double>(values);
  }
}

bool writeRaw(const QString& path, const std::vector<RawVar>& vars, mat_ft version = MAT_FT_MAT5) {
  mat_t* mat = Mat_CreateVer(QFile::encodeName(path).constData(), nullptr, version);
  if (!mat) return false;
  bool ok = true;
  for (const RawVar& v : vars) {
    std::vector<std::size_t> dims = v.dims;
    std::vector<char> re = bytesFor(v.cls, v.re), im = bytesFor(v.cls, v.im);
    mat_complex_split_t split{re.data(), im.data()};
    void* data = v.im.empty() ? static_cast<void*>(re.data()) : static_cast<void*>(&split);
    matvar_t* var = Mat_VarCreate(v.name, v.cls, v.type, static_cast<int>(dims.size()), dims.data(),
                                  data, MAT_F_DONT_COPY_DATA | (v.im.empty() ? 0 : MAT_F_COMPLEX));
    ok = ok && var && Mat_VarWrite(mat, var, MAT_COMPRESSION_NONE) == 0;
    Mat_VarFree(var);
  }
  return Mat_Close(mat) == 0 && ok;
}

std::vector<double> ramp(int n, double step = 1.0) {
  std::vector<double> v(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k)
    v[static_cast<std::size_t>(k)] = k * step;
  return v;
}

RawVar dbl(const char* name, std::vector<double> values, bool row = false) {
  const std::size_t n = values.size();
  return {name,         MAT_C_DOUBLE,
          MAT_T_DOUBLE, row ? std::vector<std::size_t>{1, n} : std::vector<std::size_t>{n, 1},
          values,       {}};
}

// A series with values that only an exact writer and reader keep: thirds, tiny and huge
// numbers, a negative zero, a subnormal.
TimeSeries awkwardSeries(double t0) {
  const Eigen::Index n = 257;
  Eigen::VectorXd u(n), y(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    u[k] = static_cast<double>(k) / 3.0 - 40.0;
    y[k] = std::ldexp(1.0 + static_cast<double>(k) / 7.0, static_cast<int>(k % 50) - 25);
  }
  u[1] = -0.0;
  u[2] = std::numeric_limits<double>::denorm_min();
  u[3] = std::numeric_limits<double>::max();
  u[4] = 1e-300;
  // Units that are not the names' suffixes, one of them not ASCII.
  Result<TimeSeries> s = TimeSeries::create(
      0.001, {Channel{"u", "\xC2\xB5V", u}, Channel{"u2_bar", "bar", u.reverse()}},
      {Channel{"y_rpm", "rev/min", y}}, t0);
  return s->withMetadata("plant", "sim:low").withMetadata("source", "airmotor acquire --out d.csv");
}

void compareSeries(const TimeSeries& a, const TimeSeries& b, bool metadata = true) {
  if (metadata) QCOMPARE(a.metadata(), b.metadata());
  QVERIFY(sameBits(a.ts(), b.ts()));
  QVERIFY(sameBits(a.t0(), b.t0()));
  QCOMPARE(a.inputs().size(), b.inputs().size());
  QCOMPARE(a.outputs().size(), b.outputs().size());
  for (std::size_t i = 0; i < a.inputs().size(); ++i) {
    QCOMPARE(a.inputs()[i].name, b.inputs()[i].name);
    QCOMPARE(a.inputs()[i].unit, b.inputs()[i].unit);
    QVERIFY2(sameBits(a.u(i), b.u(i)), a.inputs()[i].name.c_str());
  }
  for (std::size_t i = 0; i < a.outputs().size(); ++i) {
    QCOMPARE(a.outputs()[i].name, b.outputs()[i].name);
    QCOMPARE(a.outputs()[i].unit, b.outputs()[i].unit);
    QVERIFY2(sameBits(a.y(i), b.y(i)), a.outputs()[i].name.c_str());
  }
}

CsvReadOptions columns(std::vector<std::string> inputs, std::vector<std::string> outputs,
                       std::string time = {}, double ts = 0.0) {
  CsvReadOptions o;
  o.inputColumns = std::move(inputs);
  o.outputColumns = std::move(outputs);
  o.timeColumn = std::move(time);
  o.ts = ts;
  return o;
}

}  // namespace

Q_DECLARE_METATYPE(std::vector<RawVar>)

class TestMatFile : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QProcess probe;
    probe.start(QString::fromLatin1(kPython), {"-c", "import scipy.io, numpy"});
    haveScipy_ = probe.waitForFinished(60000) && probe.exitStatus() == QProcess::NormalExit &&
                 probe.exitCode() == 0;
  }

  void suffixDecidesTheFormat() {
    QVERIFY(isMatPath("rec.mat"));
    QVERIFY(isMatPath("/a/b/REC.MAT"));
    QVERIFY(!isMatPath("rec.csv"));
    QVERIFY(!isMatPath("mat"));
  }

  // (a) scipy.savemat's file, with double, int16, single and logical variables as row and column
  // vectors, reads to exactly the values scipy was given.
  void readsScipyFile() {
    if (!haveScipy_) AIRMOTOR_SKIP("scipy is not installed for /usr/bin/python3");
    const QString path = dir_.filePath("scipy.mat");
    const int n = 1000;
    const Peer peer = runPeer({"write", path, QString::number(n)});
    QVERIFY2(peer.exitCode == 0, peer.err.constData());

    Result<TimeSeries> s = readMat(path, columns({"u", "v", "w"}, {"y"}));
    QVERIFY2(s.ok(), s.ok() ? "" : s.message().c_str());
    QCOMPARE(s->size(), Eigen::Index{n});
    QVERIFY(sameBits(s->ts(), 0.01));  // the variable ts, which agrees with t
    QVERIFY(sameBits(s->t0(), 0.0));
    QCOMPARE(s->inputs()[0].unit, std::string("counts"));
    QCOMPARE(s->inputs()[1].unit, std::string());
    QCOMPARE(s->outputs()[0].unit, std::string("\xC2\xB5V"));
    QCOMPARE(s->metadata(),
             (std::map<std::string, std::string>{{"plant", "sim:low"}, {"gain", "2.5"}}));
    for (int k = 0; k < n; ++k) {
      QCOMPARE(s->u(0)[k], static_cast<double>((k * 37 % 2001) - 1000));
      QVERIFY(sameBits(s->u(1)[k], k / 3.0 - 5.0));
      QCOMPARE(s->u(2)[k], k % 3 == 0 ? 1.0 : 0.0);
      QVERIFY(sameBits(s->y()[k], static_cast<double>(static_cast<float>(k / 7.0))));
    }
    // The time vector itself, as the only input, converted exactly too.
    Result<TimeSeries> t = readMat(path, columns({"t"}, {}, "", 0.01));
    QVERIFY2(t.ok(), t.ok() ? "" : t.message().c_str());
    for (int k = 0; k < n; ++k)
      QVERIFY(sameBits(t->u()[k], k * 0.01));

    Result<CsvHeader> header = readMatHeader(path);
    QVERIFY2(header.ok(), header.ok() ? "" : header.message().c_str());
    QCOMPARE(header->columns, (std::vector<std::string>{"t", "u", "y", "v", "w"}));
    QCOMPARE(header->metadata.at("ts"), std::string("0.01"));
    const CsvReadOptions guess = guessColumns(*header);
    QCOMPARE(guess.timeColumn, std::string("t"));
    QCOMPARE(guess.inputColumns, std::vector<std::string>{"u"});
    QCOMPARE(guess.outputColumns, std::vector<std::string>{"y"});
  }

  // (b) our v5 file, compressed or not, read by scipy.loadmat: the same bits, column vectors,
  // a scalar ts.
  void scipyReadsOurFile_data() {
    QTest::addColumn<bool>("compress");
    QTest::newRow("compressed") << true;
    QTest::newRow("uncompressed") << false;
  }
  void scipyReadsOurFile() {
    if (!haveScipy_) AIRMOTOR_SKIP("scipy is not installed for /usr/bin/python3");
    QFETCH(bool, compress);
    // A metadata key that is not a MATLAB name is written as one; the actuator's (issue 19)
    // come back under their own names.
    const TimeSeries series =
        withActuator(awkwardSeries(2.5).withMetadata("odd key!", "x"), {-2048.0, 2047.0, 0.0});
    const QString path = dir_.filePath(compress ? "ours_z.mat" : "ours.mat");
    MatWriteOptions options;
    options.compress = compress;
    const Status st = writeMat(path, series, options);
    QVERIFY2(st.ok(), st.message().c_str());

    const Peer peer = runPeer({"read", path});
    QVERIFY2(peer.exitCode == 0, peer.err.constData());
    const std::map<QString, PeerVar> vars = parsePeerRead(peer.out);
    QCOMPARE(vars.size(), std::size_t{7});
    const auto n = static_cast<int>(series.size());
    const std::map<QString, Eigen::VectorXd> expected{{"t", series.timeVector()},
                                                      {"u", series.u(0)},
                                                      {"u2_bar", series.u(1)},
                                                      {"y_rpm", series.y()}};
    for (const auto& [name, values] : expected) {
      QVERIFY2(vars.count(name), qPrintable(name));
      const PeerVar& v = vars.at(name);
      QCOMPARE(v.dtype, QStringLiteral("float64"));
      QCOMPARE(v.rows, n);
      QCOMPARE(v.cols, 1);
      QVERIFY2(sameBits(v.values, values), qPrintable(name));
    }
    const PeerVar& ts = vars.at("ts");
    QCOMPARE(ts.rows, 1);
    QCOMPARE(ts.cols, 1);
    QVERIFY(sameBits(ts.values[0], 0.001));
    QCOMPARE(vars.at("units").fields,
             (QJsonObject{
                 {"u", QString::fromUtf8("\xC2\xB5V")}, {"u2_bar", "bar"}, {"y_rpm", "rev/min"}}));
    QCOMPARE(vars.at("metadata").fields, (QJsonObject{{"actuator_max", "2047"},
                                                      {"actuator_min", "-2048"},
                                                      {"actuator_rest", "0"},
                                                      {"odd_key_", "x"},
                                                      {"plant", "sim:low"},
                                                      {"source", "airmotor acquire --out d.csv"}}));

    // And we read back what we wrote.
    Result<TimeSeries> back = readMat(path, columns({"u", "u2_bar"}, {"y_rpm"}));
    QVERIFY2(back.ok(), back.ok() ? "" : back.message().c_str());
    compareSeries(series, *back, false);
    QCOMPARE(back->metadata().at("odd_key_"), std::string("x"));
    QCOMPARE(back->metadata().at("plant"), std::string("sim:low"));
    QVERIFY(actuatorOf(*back) == (Actuator{-2048.0, 2047.0, 0.0}));
  }

  // (c) v7.3 (HDF5), which scipy cannot read: our reader gives back the same bits.
  void v73RoundTrip() {
    const TimeSeries series = awkwardSeries(-1.0);
    const QString path = dir_.filePath("ours73.mat");
    MatWriteOptions options;
    options.version = MatVersion::V7_3;
    const Status st = writeMat(path, series, options);
    if (!st && st.message().find("HDF5") != std::string::npos)
      AIRMOTOR_SKIP("this matio has no HDF5 (MAT v7.3); Debian's libmatio-dev has");
    QVERIFY2(st.ok(), st.message().c_str());
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QByteArray bytes = file.readAll();
    QVERIFY(bytes.startsWith("MATLAB 7.3 MAT-file"));
    QCOMPARE(bytes.mid(512, 8), QByteArray("\x89HDF\r\n\x1a\n", 8));  // the HDF5 signature
    Result<TimeSeries> back = readMat(path, columns({"u", "u2_bar"}, {"y_rpm"}));
    QVERIFY2(back.ok(), back.ok() ? "" : back.message().c_str());
    compareSeries(series, *back);
  }

  // (d) CSV -> .mat -> TimeSeries, bit for bit, with a time column in ms; the metadata too,
  // the actuator's dotted keys included (issue 19).
  void csvRoundTrip() {
    std::string text =
        "# ts=0.02\n# unit.speed_rpm=rev/min\n# plant=sim:low\n# actuator.min=-10\n"
        "# actuator.max=10\n# actuator.rest=0.1\ntime_ms,cmd_V,speed_rpm\n";
    for (int k = 0; k < 500; ++k) {
      std::array<char, 128> row{};
      std::snprintf(row.data(), row.size(), "%d,%.17g,%.17g\n", 1000 + 20 * k,
                    std::cos(0.01 * k) / 3.0, 1e4 * std::exp(-0.003 * k));
      text.append(row.data());
    }
    const CsvReadOptions options = columns({"cmd_V"}, {"speed_rpm"}, "time_ms");
    Result<TimeSeries> csv = parseCsv(text, "rec.csv", options);
    QVERIFY2(csv.ok(), csv.ok() ? "" : csv.message().c_str());
    const QString path = dir_.filePath("from_csv.mat");
    const Status st = writeMat(path, *csv);
    QVERIFY2(st.ok(), st.message().c_str());
    Result<TimeSeries> mat = readMat(path, columns({"cmd_V"}, {"speed_rpm"}));
    QVERIFY2(mat.ok(), mat.ok() ? "" : mat.message().c_str());
    compareSeries(*csv, *mat);
    QCOMPARE(mat->inputs()[0].unit, std::string("V"));
    QCOMPARE(mat->outputs()[0].unit, std::string("rev/min"));
    QCOMPARE(mat->metadata().at("plant"), std::string("sim:low"));
    QVERIFY(actuatorOf(*mat) == (Actuator{-10.0, 10.0, 0.1}));
    QVERIFY(sameBits(mat->t0(), 1.0));
  }

  // A malformed actuator in the struct metadata is refused, naming the field MATLAB shows.
  void aMalformedActuatorIsRefused() {
    const TimeSeries series = awkwardSeries(0.0)
                                  .withMetadata("actuator.min", "5")
                                  .withMetadata("actuator.max", "1")
                                  .withMetadata("actuator.rest", "1");
    const QString path = dir_.filePath("bad_actuator.mat");
    QVERIFY(writeMat(path, series).ok());
    Result<TimeSeries> r = readMat(path, columns({"u"}, {"y_rpm"}));
    QVERIFY(!r.ok());
    QVERIFY2(r.message().rfind(path.toStdString() + ": variable 'metadata', field 'actuator_min'",
                               0) == 0,
             r.message().c_str());
    QVERIFY2(r.message().find("actuator.min 5 must lie below actuator.max 1") != std::string::npos,
             r.message().c_str());
  }

  // A channel called t: the time vector becomes t_s and t0 is kept in a scalar, as a CSV file
  // keeps it in '# t0='.
  void channelCalledT() {
    Eigen::VectorXd a = Eigen::VectorXd::LinSpaced(50, -3.0, 7.0), b = a.array().square();
    Result<TimeSeries> s =
        TimeSeries::create(0.125, {Channel{"t", "", a}}, {Channel{"y", "", b}}, 1.25);
    QVERIFY(s.ok());
    const QString path = dir_.filePath("t_channel.mat");
    const Status st = writeMat(path, *s);
    QVERIFY2(st.ok(), st.message().c_str());
    Result<CsvHeader> header = readMatHeader(path);
    QVERIFY(header.ok());
    QCOMPARE(header->columns, (std::vector<std::string>{"t_s", "t", "y"}));
    QCOMPARE(header->metadata.at("t0"), std::string("1.25"));
    Result<TimeSeries> back = readMat(path, columns({"t"}, {"y"}));
    QVERIFY2(back.ok(), back.ok() ? "" : back.message().c_str());
    compareSeries(*s, *back);
    Result<TimeSeries> timed = readMat(path, columns({"t"}, {"y"}, "t_s"));
    QVERIFY2(timed.ok(), timed.ok() ? "" : timed.message().c_str());
    compareSeries(*s, *timed);
  }

  // (e) Every refusal names the file and the variable; never a partial series.
  void readErrors_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<std::vector<RawVar>>("vars");
    QTest::addColumn<QStringList>("inputs");
    QTest::addColumn<QString>("time");
    QTest::addColumn<QString>("message");  // after "PATH: "

    const std::vector<double> u1000 = ramp(1000), t4 = ramp(4, 0.1);
    QTest::newRow("length") << "len.mat"
                            << std::vector<RawVar>{dbl("u", u1000), dbl("y", ramp(999), true)}
                            << QStringList{"u"} << ""
                            << "variable 'y' has 999 elements, 'u' has 1000";
    QTest::newRow("missing") << "miss.mat"
                             << std::vector<RawVar>{dbl("t", t4), dbl("speed", t4), dbl("cmd", t4)}
                             << QStringList{"u"} << ""
                             << "no variable 'u' (it has: t, speed, cmd)";
    QTest::newRow("missing time") << "misst.mat" << std::vector<RawVar>{dbl("u", t4), dbl("y", t4)}
                                  << QStringList{"u"} << "time"
                                  << "no variable 'time' (it has: u, y)";
    QTest::newRow("complex")
        << "cplx.mat"
        << std::vector<RawVar>{dbl("y", t4), {"u", MAT_C_DOUBLE, MAT_T_DOUBLE, {4, 1}, t4, t4}}
        << QStringList{"u"} << ""
        << "variable 'u' is complex; data must be real";
    QTest::newRow("char")
        << "char.mat"
        << std::vector<RawVar>{dbl("y", t4),
                               {"u", MAT_C_CHAR, MAT_T_UINT8, {1, 4}, {65, 66, 67, 68}, {}}}
        << QStringList{"u"} << ""
        << "variable 'u' is text (char); data must be a real numeric vector";
    QTest::newRow("matrix")
        << "matrix.mat"
        << std::vector<RawVar>{dbl("y", t4), {"u", MAT_C_DOUBLE, MAT_T_DOUBLE, {2, 2}, t4, {}}}
        << QStringList{"u"} << ""
        << "variable 'u' is a 2x2 matrix, not a vector; save each signal as "
           "its own variable";
    QTest::newRow("empty variable")
        << "emptyvar.mat"
        << std::vector<RawVar>{dbl("y", t4), {"u", MAT_C_DOUBLE, MAT_T_DOUBLE, {0, 0}, {}, {}}}
        << QStringList{"u"} << ""
        << "variable 'u' is empty";
    QTest::newRow("nan") << "nan.mat"
                         << std::vector<RawVar>{dbl("u", t4), dbl("y", {1, 2, NAN, 4}),
                                                dbl("ts", {1})}
                         << QStringList{"u"} << ""
                         << "variable 'y': element 3 is NaN; every value must be a finite number";
    QTest::newRow("-inf in single")
        << "inf.mat"
        << std::vector<RawVar>{{"u", MAT_C_SINGLE, MAT_T_SINGLE, {1, 4}, {1, -INFINITY, 3, 4}, {}},
                               dbl("y", t4),
                               dbl("ts", {1})}
        << QStringList{"u"} << ""
        << "variable 'u': element 2 is -Inf; every value must be a finite number";
    QTest::newRow("time not increasing")
        << "tinc.mat"
        << std::vector<RawVar>{dbl("t", {0, 0.1, 0.1, 0.3}), dbl("u", t4), dbl("y", t4)}
        << QStringList{"u"} << ""
        << "time variable 't': element 3 (0.1 s) is not after element 2 (0.1 s); time must "
           "increase strictly";
    QTest::newRow("time unit") << "tunit.mat"
                               << std::vector<RawVar>{dbl("t_V", t4), dbl("u", t4), dbl("y", t4)}
                               << QStringList{"u"} << "t_V"
                               << "time variable 't_V': unit 'V' is not a time unit (s, ms, us, "
                                  "ns, min, h)";
    QTest::newRow("bad ts") << "badts.mat"
                            << std::vector<RawVar>{dbl("u", t4), dbl("y", t4), dbl("ts", {-1})}
                            << QStringList{"u"} << ""
                            << "variable 'ts' is -1; the sample time must be a positive number "
                               "of seconds";
    QTest::newRow("ts vector") << "tsvec.mat"
                               << std::vector<RawVar>{dbl("u", t4), dbl("y", t4), dbl("ts", t4)}
                               << QStringList{"u"} << ""
                               << "variable 'ts' is a 4x1 array, not a scalar (it must hold the "
                                  "sample time in s)";
    QTest::newRow("no timing") << "notime.mat" << std::vector<RawVar>{dbl("u", t4), dbl("y", t4)}
                               << QStringList{"u"} << ""
                               << "no time variable ('t' is not in the file and none was "
                                  "selected) and no sample time: give one (--ts S on the command "
                                  "line or a scalar variable ts in the file), or select the time "
                                  "variable";
    QTest::newRow("twice") << "twice.mat" << std::vector<RawVar>{dbl("u", t4), dbl("y", t4)}
                           << QStringList{"u", "y"} << ""
                           << "variable 'y' selected twice (as input and as output)";
  }
  void readErrors() {
    QFETCH(QString, file);
    QFETCH(std::vector<RawVar>, vars);
    QFETCH(QStringList, inputs);
    QFETCH(QString, time);
    QFETCH(QString, message);
    const QString path = dir_.filePath(file);
    QVERIFY(writeRaw(path, vars));
    std::vector<std::string> in;
    for (const QString& s : inputs)
      in.push_back(s.toStdString());
    Result<TimeSeries> r = readMat(path, columns(in, {"y"}, time.toStdString()));
    QVERIFY(!r.ok());
    QCOMPARE(QString::fromStdString(r.message()), path + ": " + message);
  }

  // The same refusals in v7.3, whose reader is another code path in matio.
  void readErrorsV73() {
    const QString path = dir_.filePath("bad73.mat");
    if (!writeRaw(path, {dbl("u", ramp(10)), dbl("y", ramp(9))}, MAT_FT_MAT73))
      AIRMOTOR_SKIP("this matio has no HDF5 (MAT v7.3); Debian's libmatio-dev has");
    Result<TimeSeries> r = readMat(path, columns({"u"}, {"y"}, "", 1.0));
    QVERIFY(!r.ok());
    QCOMPARE(r.message(), path.toStdString() + ": variable 'y' has 9 elements, 'u' has 10");
    const QString cplx = dir_.filePath("cplx73.mat");
    QVERIFY(writeRaw(
        cplx, {dbl("y", ramp(4)), {"u", MAT_C_DOUBLE, MAT_T_DOUBLE, {4, 1}, ramp(4), ramp(4)}},
        MAT_FT_MAT73));
    r = readMat(cplx, columns({"u"}, {"y"}, "", 1.0));
    QVERIFY(!r.ok());
    QCOMPARE(r.message(), cplx.toStdString() + ": variable 'u' is complex; data must be real");
  }

  // Issue 17: a damaged v4 or v5 file is refused, naming the variable and the part at fault,
  // before matio allocates what it declares (a name of 3229896704 bytes once took 1.6 GB and
  // hung). Each row writes u = 0..9 (and y) and changes one 32-bit word at a byte offset
  // (negative: cuts the file to that many bytes from its end).
  void damagedFilesAreRefused_data() {
    QTest::addColumn<int>("kind");  // 4: v4; 5: v5; 6: v5 compressed (writeMat)
    QTest::addColumn<int>("offset");
    QTest::addColumn<quint32>("value");
    QTest::addColumn<QString>("expected");  // after "PATH: "
    // v5, uncompressed: the tag of u at 128 (miMATRIX, its size at 132), its array flags at
    // 136, its dimensions' tag at 152 and values at 160, its name (small element) at 168, the
    // tag of its data at 176 (miDOUBLE, the size at 180).
    QTest::newRow("v5 element beyond the file")
        << 5 << 132 << quint32(0x7FFFFFF0)
        << "variable 1: its tag says 2147483632 bytes, where the file has 264 left; the file is "
           "damaged";
    QTest::newRow("v5 negative dimension")
        << 5 << 160 << quint32(0xFFFFFFFF)
        << "variable 1: its dimension 1 is negative; the file is damaged";
    QTest::newRow("v5 name beyond a small element")
        << 5 << 168 << quint32(0xFFFF0001)
        << "variable 1: its name says 65535 bytes in a 4-byte small element; the file is damaged";
    QTest::newRow("v5 data shorter than the dimensions")
        << 5 << 180 << quint32(72)
        << "variable 1 ('u'): its data holds 72 bytes for 10 values of 8 bytes; the file is "
           "damaged";
    QTest::newRow("v5 dimensions beyond the data")
        << 5 << 160 << quint32(0x7FFFFFFF)
        << "variable 1 ('u'): its data holds 80 bytes for 2147483647 values of 8 bytes; the file "
           "is damaged";
    QTest::newRow("v5 cut short") << 5 << -200 << quint32(0)
                                  << "variable 1: its tag says 128 bytes, where the file has 64 "
                                     "left; the file is damaged";
    // v5 compressed: variable 1 (t) at 128 is miCOMPRESSED, its size at 132; 20 bytes of its
    // stream inflate to less than the array its tag announces.
    QTest::newRow("v5 compressed stream cut")
        << 6 << 132 << quint32(20)
        << "variable 1: the data of its dimensions end before the size its tag says; the file is "
           "damaged";
    // v4: type, rows, columns, imaginary flag, name length; then the name and the values.
    QTest::newRow("v4 rows beyond the file")
        << 4 << 4 << quint32(0x7FFFFFFF)
        << "variable 1: its header says 2147483647x1 values, where the file has 184 bytes left; "
           "the file is damaged";
    QTest::newRow("v4 name length") << 4 << 16 << quint32(100000)
                                    << "variable 1: its name length is not 1 to 4096; the file is "
                                       "damaged";
  }
  void damagedFilesAreRefused() {
    QFETCH(int, kind);
    QFETCH(int, offset);
    QFETCH(quint32, value);
    QFETCH(QString, expected);
    const QString path = dir_.filePath("damaged.mat");
    QFile::remove(path);
    if (kind == 6) {
      Result<TimeSeries> series =
          TimeSeries::create(0.1, {{"u", "", Eigen::VectorXd::LinSpaced(10, 0, 9)}},
                             {{"y", "", Eigen::VectorXd::Zero(10)}});
      QVERIFY(series.ok());
      QVERIFY(writeMat(path, *series).ok());
    } else {
      QVERIFY(writeRaw(path, {dbl("u", ramp(10)), dbl("y", ramp(10))},
                       kind == 4 ? MAT_FT_MAT4 : MAT_FT_MAT5));
    }
    // Read back whole first: the check passes what matio writes.
    QVERIFY2(readMat(path, columns({"u"}, {"y"}, "", 0.1)).ok(), "the undamaged file");
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadWrite));
    if (offset < 0) {
      QVERIFY(f.resize(f.size() + offset));
    } else {
      QVERIFY(f.seek(offset));
      QCOMPARE(f.write(reinterpret_cast<const char*>(&value), 4), qint64(4));
    }
    f.close();
    Result<TimeSeries> r = readMat(path, columns({"u"}, {"y"}, "", 0.1));
    QVERIFY(!r.ok());
    QCOMPARE(QString::fromStdString(r.message()), path + ": " + expected);
    QVERIFY(!readMatHeader(path).ok());
  }

  void notAMatFile() {
    const QString text = dir_.filePath("text.mat");
    QFile f(text);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("t,u,y\n0,1,2\n0.1,2,3\n");
    f.close();
    Result<TimeSeries> r = readMat(text);
    QVERIFY(!r.ok());
    QCOMPARE(r.message(), text.toStdString() + ": not a MATLAB .mat file (v4, v5/v7 or v7.3)");
    QVERIFY(!readMatHeader(text).ok());

    const QString empty = dir_.filePath("empty.mat");
    QFile e(empty);
    QVERIFY(e.open(QIODevice::WriteOnly));
    e.close();
    r = readMat(empty);
    QVERIFY(!r.ok());
    QCOMPARE(r.message(), empty.toStdString() + ": the file is empty, not a MATLAB .mat file");

    const QString missing = dir_.filePath("missing.mat");
    r = readMat(missing);
    QVERIFY(!r.ok());
    QVERIFY2(r.message().rfind(missing.toStdString() + ": cannot open", 0) == 0,
             r.message().c_str());
  }

  // Sparse, cell and struct variables, as scipy writes them, refused by name.
  void scipyFixturesRefused() {
    if (!haveScipy_) AIRMOTOR_SKIP("scipy is not installed for /usr/bin/python3");
    const Peer peer = runPeer({"fixtures", dir_.path()});
    QVERIFY2(peer.exitCode == 0, peer.err.constData());
    const std::vector<std::array<std::string, 3>> cases{{"sparse.mat", "sp", "a sparse matrix"},
                                                        {"cell.mat", "c", "a cell array"},
                                                        {"struct.mat", "s", "a struct"}};
    for (const auto& [file, name, kind] : cases) {
      const QString path = dir_.filePath(QString::fromStdString(file));
      const std::string what =
          "variable '" + name + "' is " + kind + "; data must be a real numeric vector";
      Result<TimeSeries> r = readMat(path, columns({"u"}, {name}, "", 1.0));
      QVERIFY(!r.ok());
      QCOMPARE(r.message(), path.toStdString() + ": " + what);
    }
    const QString rec = dir_.filePath("rec.mat");
    Result<TimeSeries> r = readMat(rec);
    QVERIFY(!r.ok());
    QCOMPARE(r.message(), rec.toStdString() + ": no variable 'u' (it has: t, speed, cmd)");
    Result<TimeSeries> ok = readMat(rec, columns({"cmd"}, {"speed"}));
    QVERIFY2(ok.ok(), ok.ok() ? "" : ok.message().c_str());
    QVERIFY(std::abs(ok->ts() - 0.1) < 1e-15);
  }

  void writeErrors() {
    const QString path = dir_.filePath("keep.mat");
    const TimeSeries good = awkwardSeries(0.0);
    QVERIFY(writeMat(path, good).ok());
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray before = f.readAll();
    f.close();

    Eigen::VectorXd v = Eigen::VectorXd::Ones(5);
    Result<TimeSeries> badName =
        TimeSeries::create(1.0, {Channel{"speed rpm", "", v}}, {Channel{"y", "", v}});
    QVERIFY(badName.ok());
    Status st = writeMat(path, *badName);
    QVERIFY(!st.ok());
    QCOMPARE(st.message(), path.toStdString() +
                               ": channel 'speed rpm' is not a MATLAB variable name (a letter, "
                               "then letters, digits or '_', at most 63); rename the channel");
    Result<TimeSeries> ts = TimeSeries::create(1.0, {Channel{"ts", "", v}}, {Channel{"y", "", v}});
    st = writeMat(path, *ts);
    QVERIFY(!st.ok());
    QCOMPARE(st.message(), path.toStdString() +
                               ": channel 'ts' has the name of a variable the file keeps its "
                               "timing, units or metadata in (ts, t0, units, metadata); rename "
                               "the channel");
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), before);  // untouched
    f.close();

    const QString noDir = dir_.filePath("no/such/dir/out.mat");
    st = writeMat(noDir, good);
    QVERIFY(!st.ok());
    QVERIFY2(st.message().rfind(noDir.toStdString() + ": cannot create", 0) == 0,
             st.message().c_str());
    // No temporary file is left behind.
    for (const QString& name : QDir(dir_.path()).entryList(QDir::Files))
      QVERIFY2(!name.startsWith("keep.mat."), qPrintable(name));
  }

 private:
  QTemporaryDir dir_;
  bool haveScipy_ = false;
};

QTEST_GUILESS_MAIN(TestMatFile)
#include "test_mat_file.moc"
