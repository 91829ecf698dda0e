// Tests of the CSV data-file reader and writer (core/io/csv.h, docs/formats.md).
#include <QFile>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>

#include "io/csv.h"
#include "plant/actuator.h"
#include "test_support.h"

using airmotor::test::vec;

using namespace airmotor;

namespace {

std::vector<std::string> toStd(const QStringList& list) {
  std::vector<std::string> out;
  for (const QString& s : list)
    out.push_back(s.toStdString());
  return out;
}

QString writeFile(const QTemporaryDir& dir, const QString& name, const QByteArray& bytes) {
  const QString path = dir.filePath(name);
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size()) return {};
  return path;
}

bool sameBits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

bool near(double a, double b, double relTol) {
  return std::abs(a - b) <= relTol * std::max(std::abs(a), std::abs(b));
}

bool equals(const Eigen::VectorXd& v, std::initializer_list<double> expected) {
  return v.size() == static_cast<Eigen::Index>(expected.size()) &&
         std::equal(expected.begin(), expected.end(), v.data());
}

// One bad file: what the message must name. line 0 = no line applies; column "" = none.
struct BadFile {
  const char* tag;
  QByteArray text;
  int line;
  QString column;
  QString what;
  QString timeColumn = {};
  QStringList inputs = {"u"};
  QStringList outputs = {"y"};
  double ts = 0.0;
};

}  // namespace

class TestCsv : public QObject {
  Q_OBJECT

 private slots:
  void badFiles_data();
  void badFiles();
  void irregularTimeMessage();
  void jitterWithinTolerance();
  void jitterToleranceOption();
  void separators_data();
  void separators();
  void metadata();
  void headerOnly();
  void columnUnits_data();
  void columnUnits();
  void columnSelection();
  void timeUnits_data();
  void timeUnits();
  void noTimeColumn();
  void lenientFormatting();
  void unselectedColumnsNotParsed();
  void manyRowsAfterLongOnes();
  void mixedCleanAndLenientRows();
  void resampleIrregular();
  void roundTripExact();
  void roundTripChannelNamedT();
  void writeReplacesAndFails();
  void guessColumns_data();
  void guessColumns();
  void guessColumnRoles_data();
  void guessColumnRoles();
  void resampleHolding();
  void optionsChecked();
  void missingFile();
  void cascadedTanks();
  void silverbox();
};

void TestCsv::badFiles_data() {
  QTest::addColumn<QByteArray>("text");
  QTest::addColumn<QString>("timeColumn");
  QTest::addColumn<QStringList>("inputs");
  QTest::addColumn<QStringList>("outputs");
  QTest::addColumn<double>("ts");
  QTest::addColumn<int>("line");
  QTest::addColumn<QString>("column");
  QTest::addColumn<QString>("what");

  const BadFile cases[] = {
      // Malformed cells.
      {"cell abc", "t,u,y\n0,1,2\n1,abc,3\n", 3, "u", "'abc' is not a number"},
      {"cell 1.2.3", "t,u,y\n0,1,2\n1,2,1.2.3\n", 3, "y", "'1.2.3' is not a number"},
      {"cell empty", "t,u,y\n0,,2\n", 2, "u", "empty cell"},
      {"cell empty last", "t,u,y\n0,1,\n", 2, "y", "empty cell"},
      {"cell trailing garbage", "t,u,y\n0,1,2\n1,1.5x,2\n", 3, "u", "unexpected 'x'"},
      {"cell inner space", "t,u,y\n0,1 2,3\n", 2, "u", "'1 2' is not a number"},
      // A damaged file's bytes are shown, never echoed: one line of text (found by tests/fuzz).
      {"cell raw bytes", QByteArray("t,u,y\n0,0.0\x80\x01,3\n"), 2, "u",
       "'0.0\\x80\\x01' is not a number"},
      {"header raw byte", QByteArray("t,u\x07,y\n0,1,3\n"), 1, "u",
       "no such input column; the header has: t, u\\x07, y"},
      {"cell hex", "t,u,y\n0,0x10,3\n", 2, "u", "not a number"},
      {"cell time malformed", "t,u,y\n0,1,2\nzero,1,2\n", 3, "t", "'zero' is not a number"},
      {"cell decimal comma", "t;u;y\n0;1,5;2\n", 2, "u", "decimal commas"},
      {"cell out of range", "t,u,y\n0,1e999,2\n", 2, "u", "out of the range"},
      // Non-finite values.
      {"nan", "t,u,y\n0,nan,1\n", 2, "u", "not a finite number"},
      {"NaN quoted", "t,u,y\n0,1,\"NaN\"\n", 2, "y", "not a finite number"},
      {"inf", "t,u,y\n0,1,2\n1,inf,1\n", 3, "u", "not a finite number"},
      {"-Infinity", "t,u,y\n0,1,-Infinity\n", 2, "y", "not a finite number"},
      // Ragged rows.
      {"too few fields", "t,u,y\n0,1,2\n1,2\n", 3, "y", "2 fields, the header 3"},
      {"one field", "t,u,y\n0,1,2\n1\n", 3, "u", "1 field, the header 3"},
      {"too many fields", "t,u,y\n0,1,2,3\n", 2, "y", "4 fields, the header 3"},
      {"too many in unselected", "k,t,u,y\n0,0,1,2\n1,1,1,2,5,6\n", 3, "y",
       "6 fields, the header 4"},
      {"wrong separator in row", "t,u,y\n0;1;2\n", 2, "u", "separated by ';'"},
      // Time.
      {"time repeats", "t,u,y\n0,1,2\n1,1,2\n1,1,2\n", 4, "t", "not after"},
      {"time decreases", "t,u,y\n0,1,2\n2,1,2\n1,1,2\n", 4, "t", "line 3"},
      {"time irregular", "t,u,y\n0,1,2\n1,1,2\n2,1,2\n3.5,1,2\n4.5,1,2\n", 5, "t", "irregular"},
      {"single row no ts", "t,u,y\n0,1,2\n", 2, "t", "'# ts='"},
      {"ts line disagrees", "# ts=0.5\nt,u,y\n0,1,2\n1,1,2\n2,1,2\n", 1, "t", "disagrees"},
      {"option ts disagrees", "t,u,y\n0,1,2\n1,1,2\n", 1, "t", "--ts", "", {"u"}, {"y"}, 0.5},
      {"t0 line disagrees", "# t0=5\nt,u,y\n0,1,2\n1,1,2\n", 1, "t", "'# t0=5' disagrees"},
      {"time unit not time", "# unit.t=V\nt,u,y\n0,1,2\n1,1,2\n", 1, "t", "not a time unit"},
      {"time suffix not time", "time_V,u,y\n0,1,2\n1,1,2\n", 1, "time_V", "not a time unit",
       "time_V"},
      {"no sample time", "u,y\n1,2\n", 1, "", "--ts S"},
      // Empty, header only, structure.
      {"empty file", "", 0, "", "empty file"},
      {"blank lines only", "\n  \r\n\t\n", 0, "", "empty file"},
      {"BOM only", "\xEF\xBB\xBF", 0, "", "empty file"},
      {"metadata only", "# ts=1\n# source=x\n", 0, "", "no header row"},
      {"header only", "t,u,y\n", 1, "", "no data rows"},
      {"header and blank lines", "# ts=1\nu,y\n\n\r\n", 2, "", "no data rows"},
      {"blank line inside data", "t,u,y\n0,1,2\n\n1,1,2\n", 3, "", "blank line"},
      {"comment inside data", "t,u,y\n0,1,2\n# note\n1,1,2\n", 3, "", "'#' lines"},
      {"unterminated quote", "\"t,u,y\n0,1,2\n", 1, "", "unterminated quote"},
      // Columns.
      {"missing input", "t,u,y\n0,1,2\n", 1, "speed", "the header has: t, u, y", "", {"speed"}},
      {"missing output",
       "t,u,y\n0,1,2\n",
       1,
       "omega",
       "no such output column",
       "",
       {"u"},
       {"omega"}},
      {"missing time", "t,u,y\n0,1,2\n", 1, "time", "no such time column", "time"},
      {"no header row", "0,1,2\n3,4,5\n", 1, "u", "looks like a data row"},
      {"selected twice",
       "t,u,y\n0,1,2\n",
       1,
       "u",
       "selected twice (as input and as output)",
       "",
       {"u"},
       {"u"}},
      {"time also input", "t,u,y\n0,1,2\n", 1, "t", "selected twice", "t", {"t"}, {"y"}},
      {"header name twice", "t,u,u,y\n0,1,2,3\n", 1, "u", "columns 2 and 3"},
      // Metadata.
      {"ts not a number", "# ts=abc\nt,u,y\n0,1,2\n", 1, "", "'# ts=abc'"},
      {"ts negative", "# ts=-1\nu,y\n0,1\n", 1, "", "not positive"},
      {"ts zero", "# ts=0\nu,y\n0,1\n", 1, "", "not positive"},
      {"t0 with unit", "# source=x\n# t0=1.5s\nu,y\n0,1\n", 2, "", "'# t0=1.5s'"},
      {"metadata key twice", "# ts=1\n# ts=2\nu,y\n0,1\n", 2, "", "first on line 1"},
      {"metadata without key", "# =2\nu,y\n0,1\n", 1, "", "no key"},
      // The actuator a record was made with (issue 19): all three keys, finite, consistent.
      {"actuator not a number",
       "# ts=1\n# actuator.min=low\n# actuator.max=1\n# actuator.rest=0\nu,y\n0,1\n", 2, "",
       "metadata 'actuator.min': 'low' is not a finite number"},
      {"actuator infinite",
       "# ts=1\n# actuator.min=-1\n# actuator.max=inf\n# actuator.rest=0\nu,y\n0,1\n", 3, "",
       "metadata 'actuator.max': 'inf' is not a finite number"},
      {"actuator incomplete", "# ts=1\n# actuator.max=1\n# actuator.rest=0\nu,y\n0,1\n", 2, "",
       "metadata 'actuator.min' is missing"},
      {"actuator min above max",
       "# ts=1\n# actuator.min=2\n# actuator.max=1\n# actuator.rest=1\nu,y\n0,1\n", 2, "",
       "actuator.min 2 must lie below actuator.max 1"},
      {"actuator rest outside",
       "# ts=1\n# actuator.min=-1\n# actuator.max=1\n# actuator.rest=2\nu,y\n0,1\n", 4, "",
       "actuator.rest 2 lies outside [-1, 1]"},
      // Physical line numbers count BOM-prefixed, CRLF, metadata and blank lines.
      {"physical line numbers", "\xEF\xBB\xBF# ts=1\r\n# source=rig\r\n\r\nu,y\r\n1,2\r\n3,x\r\n",
       6, "y", "'x'"},
  };
  for (const BadFile& c : cases) {
    QTest::newRow(c.tag) << c.text << c.timeColumn << c.inputs << c.outputs << c.ts << c.line
                         << c.column << c.what;
  }
}

void TestCsv::badFiles() {
  QFETCH(QByteArray, text);
  QFETCH(QString, timeColumn);
  QFETCH(QStringList, inputs);
  QFETCH(QStringList, outputs);
  QFETCH(double, ts);
  QFETCH(int, line);
  QFETCH(QString, column);
  QFETCH(QString, what);

  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  const QString path = writeFile(dir, "bad_case.csv", text);
  QVERIFY(!path.isEmpty());
  CsvReadOptions options;
  options.timeColumn = timeColumn.toStdString();
  options.inputColumns = toStd(inputs);
  options.outputColumns = toStd(outputs);
  options.ts = ts;

  const Result<TimeSeries> r = readCsv(path, options);
  QVERIFY2(!r.ok(), "a bad file was accepted");
  const QString msg = QString::fromStdString(r.message());
  const QString where = line > 0 ? path + ":" + QString::number(line) + ": " : path + ": ";
  QVERIFY2(msg.startsWith(where), qPrintable("expected '" + where + "' in: " + msg));
  if (!column.isEmpty())
    QVERIFY2(msg.contains("column '" + column + "'"), qPrintable("no column in: " + msg));
  QVERIFY2(msg.contains(what), qPrintable("expected '" + what + "' in: " + msg));
  QVERIFY2(std::none_of(msg.begin(), msg.end(), [](QChar c) { return c.unicode() < 0x20; }),
           qPrintable("a control character in: " + msg));

  // parseCsv on the same text says the same, with the name it is given.
  const Result<TimeSeries> parsed =
      parseCsv(std::string_view(text.constData(), static_cast<std::size_t>(text.size())),
               path.toStdString(), options);
  QVERIFY(!parsed.ok());
  QCOMPARE(parsed.message(), r.message());
}

void TestCsv::irregularTimeMessage() {
  // Steps 1, 1, 1, 1.5 (the one ending on line 6), 1, 1.
  const std::string text = "t,u,y\n0,1,2\n1,1,2\n2,1,2\n3,1,2\n4.5,1,2\n5.5,1,2\n6.5,1,2\n";
  const Result<TimeSeries> r = parseCsv(text, "jitter.csv");
  QVERIFY(!r.ok());
  const QString msg = QString::fromStdString(r.message());
  QVERIFY2(msg.startsWith("jitter.csv:6: column 't' (1): irregular time steps"), qPrintable(msg));
  QVERIFY2(msg.contains("from 1 s to 1.5 s"), qPrintable(msg));
  QVERIFY2(msg.contains("median 1 s"), qPrintable(msg));
  QVERIFY2(msg.contains("on line 6"), qPrintable(msg));
  QVERIFY2(msg.contains("by 50 %"), qPrintable(msg));
  QVERIFY2(msg.contains("tolerance 1 %"), qPrintable(msg));
  // The flags that read it (issue 22, item 1), not the internal option's name.
  QVERIFY2(msg.contains("--resample linear"), qPrintable(msg));
  QVERIFY2(msg.contains("--resample zoh"), qPrintable(msg));
  QVERIFY2(!msg.contains("CsvReadOptions"), qPrintable(msg));
  QVERIFY2(msg.contains("Resample to a regular grid"), qPrintable(msg));
}

void TestCsv::jitterWithinTolerance() {
  // Steps alternate 0.01002 and 0.00998 s: 0.2 % from the median, inside the 1 % default.
  std::string text = "t,u,y\n";
  for (int k = 0; k <= 10; ++k)
    text += std::to_string(k * 0.01 + (k % 2 ? 0.00002 : 0.0)) + "," + std::to_string(k) + ",0\n";
  const Result<TimeSeries> r = parseCsv(text, "jitter.csv");
  QVERIFY2(r.ok(), r.ok() ? "" : r.message().c_str());
  QCOMPARE(r->size(), Eigen::Index{11});
  QVERIFY(near(r->ts(), 0.01, 1e-12));
  QCOMPARE(r->t0(), 0.0);
  QCOMPARE(r->u()[10], 10.0);
}

void TestCsv::jitterToleranceOption() {
  const std::string text = "t,u,y\n0,1,2\n1,1,2\n2.25,1,2\n3.25,1,2\n";  // one step 25 % long
  CsvReadOptions options;
  options.jitterTolerance = 0.2;
  Result<TimeSeries> r = parseCsv(text, "tol.csv", options);
  QVERIFY(!r.ok());
  QVERIFY2(r.message().find("by 25 % (tolerance 20 %)") != std::string::npos, r.message().c_str());
  options.jitterTolerance = 0.3;
  r = parseCsv(text, "tol.csv", options);
  QVERIFY2(r.ok(), r.ok() ? "" : r.message().c_str());
  QVERIFY(near(r->ts(), 3.25 / 3.0, 1e-15));  // the mean step
}

void TestCsv::separators_data() {
  QTest::addColumn<QByteArray>("text");
  QTest::addColumn<char>("separator");
  QTest::addColumn<QString>("input");

  QTest::newRow("comma") << QByteArray("t,u,y\n0,1.5,2\n1,2.5,3\n") << ',' << "u";
  QTest::newRow("semicolon") << QByteArray("t;u;y\n0;1.5;2\n1;2.5;3\n") << ';' << "u";
  QTest::newRow("tab") << QByteArray("t\tu\ty\n0\t1.5\t2\n1\t2.5\t3\n") << '\t' << "u";
  // Header with both: the one that splits the header like the first data row wins.
  QTest::newRow("semicolon, comma in a name")
      << QByteArray("t;u,filtered;y\n0;1.5;2\n1;2.5;3\n") << ';' << "u,filtered";
  QTest::newRow("comma, semicolon in a name")
      << QByteArray("t,u;raw,y\n0,1.5,2\n1,2.5,3\n") << ',' << "u;raw";
  QTest::newRow("tab, comma in a name")
      << QByteArray("t\tu,a\ty\n0\t1.5\t2\n1\t2.5\t3\n") << '\t' << "u,a";
  QTest::newRow("quoted name with separator")
      << QByteArray("t,\"u,raw\",y\n0,1.5,2\n1,2.5,3\n") << ',' << "u,raw";
}

void TestCsv::separators() {
  QFETCH(QByteArray, text);
  QFETCH(char, separator);
  QFETCH(QString, input);
  const std::string_view sv(text.constData(), static_cast<std::size_t>(text.size()));
  const Result<CsvHeader> header = parseCsvHeader(sv, "sep.csv");
  QVERIFY(header.ok());
  QCOMPARE(header->separator, separator);
  QCOMPARE(header->columns.size(), std::size_t{3});
  CsvReadOptions options;
  options.inputColumns = {input.toStdString()};
  const Result<TimeSeries> r = parseCsv(sv, "sep.csv", options);
  QVERIFY2(r.ok(), r.ok() ? "" : r.message().c_str());
  QVERIFY(equals(r->u(), {1.5, 2.5}));
  QVERIFY(equals(r->y(), {2.0, 3.0}));
  QCOMPARE(r->ts(), 1.0);
}

void TestCsv::metadata() {
  const std::string text =
      "# ts=0.5\n"
      "# t0=10\n"
      "# unit.u=V\n"
      "#   source = rig 3, run 7  \n"
      "# operator=Ann\n"
      "# a free comment without an equals sign\n"
      "u,y\n"
      "1,2\n"
      "3,4\n";
  const Result<CsvHeader> header = parseCsvHeader(text, "meta.csv");
  QVERIFY(header.ok());
  QCOMPARE(header->headerLine, 7);
  QCOMPARE(header->columns, (std::vector<std::string>{"u", "y"}));
  const std::map<std::string, std::string> all = {{"ts", "0.5"},
                                                  {"t0", "10"},
                                                  {"unit.u", "V"},
                                                  {"source", "rig 3, run 7"},
                                                  {"operator", "Ann"}};
  QCOMPARE(header->metadata, all);

  const Result<TimeSeries> r = parseCsv(text, "meta.csv");
  QVERIFY2(r.ok(), r.ok() ? "" : r.message().c_str());
  QCOMPARE(r->ts(), 0.5);
  QCOMPARE(r->t0(), 10.0);
  QVERIFY(equals(r->timeVector(), {10.0, 10.5}));
  QCOMPARE(r->inputs()[0].unit, std::string("V"));
  QCOMPARE(r->outputs()[0].unit, std::string());
  // ts, t0 and units become the series' own fields; the rest stays metadata.
  const std::map<std::string, std::string> kept = {{"source", "rig 3, run 7"}, {"operator", "Ann"}};
  QCOMPARE(r->metadata(), kept);
}

void TestCsv::headerOnly() {
  // The header alone is fine for parseCsvHeader (an import dialog), not for parseCsv.
  const Result<CsvHeader> header = parseCsvHeader("\xEF\xBB\xBFk;t_s;u_V;y_V\r\n", "h.csv");
  QVERIFY(header.ok());
  QCOMPARE(header->separator, ';');
  QCOMPARE(header->headerLine, 1);
  QCOMPARE(header->columns, (std::vector<std::string>{"k", "t_s", "u_V", "y_V"}));
}

void TestCsv::columnUnits_data() {
  QTest::addColumn<QString>("column");
  QTest::addColumn<QString>("metadataUnit");
  QTest::addColumn<QString>("unit");
  const auto row = [](const char* tag, const char* column, const char* metadataUnit,
                      const char* unit) {
    QTest::newRow(tag) << QString::fromUtf8(column) << QString::fromUtf8(metadataUnit)
                       << QString::fromUtf8(unit);
  };
  row("V", "u_V", "", "V");
  row("rpm", "y_rpm", "", "rpm");
  row("kPa", "p_supply_kPa", "", "kPa");
  row("ms", "time_ms", "", "ms");
  row("micro sign", "t_\xC2\xB5s", "", "\xC2\xB5s");
  row("percent", "duty_%", "", "%");
  row("counts", "encoder_counts", "", "counts");
  row("unknown suffix", "x_raw", "", "");
  row("no suffix", "speed", "", "");
  row("metadata wins", "u_V", "mV", "mV");
  row("metadata only", "speed", "rev/min", "rev/min");
}

void TestCsv::columnUnits() {
  QFETCH(QString, column);
  QFETCH(QString, metadataUnit);
  QFETCH(QString, unit);
  CsvHeader header;
  header.columns = {column.toStdString()};
  if (!metadataUnit.isEmpty())
    header.metadata["unit." + column.toStdString()] = metadataUnit.toStdString();
  QCOMPARE(QString::fromStdString(columnUnit(header, column.toStdString())), unit);
}

void TestCsv::columnSelection() {
  const std::string text = "k,time,a_V,b,c\n0,0,1,2,3\n1,0.1,4,5,6\n2,0.2,7,8,9\n";
  CsvReadOptions options;
  options.timeColumn = "time";
  options.inputColumns = {"c", "a_V"};
  options.outputColumns = {"b"};
  const Result<TimeSeries> r = parseCsv(text, "sel.csv", options);
  QVERIFY2(r.ok(), r.ok() ? "" : r.message().c_str());
  QCOMPARE(r->inputs().size(), std::size_t{2});
  QCOMPARE(r->inputs()[0].name, std::string("c"));
  QCOMPARE(r->inputs()[1].name, std::string("a_V"));
  QCOMPARE(r->inputs()[1].unit, std::string("V"));
  QCOMPARE(r->outputs()[0].name, std::string("b"));
  QVERIFY(equals(r->u(0), {3, 6, 9}));
  QVERIFY(equals(r->u(1), {1, 4, 7}));
  QVERIFY(equals(r->y(), {2, 5, 8}));
  QCOMPARE(r->ts(), 0.1);
  QCOMPARE(r->t0(), 0.0);
}

void TestCsv::timeUnits_data() {
  QTest::addColumn<QByteArray>("text");
  QTest::addColumn<QString>("timeColumn");
  QTest::addColumn<double>("ts");
  QTest::addColumn<double>("t0");
  QTest::newRow("suffix ms") << QByteArray("time_ms,u,y\n0,1,2\n10,1,2\n20,1,2\n") << "time_ms"
                             << 0.01 << 0.0;
  QTest::newRow("metadata ms") << QByteArray("# unit.t=ms\nt,u,y\n5,1,2\n15,1,2\n25,1,2\n") << ""
                               << 0.01 << 0.005;
  QTest::newRow("suffix us") << QByteArray("t_us,u,y\n0,1,2\n250,1,2\n500,1,2\n") << "t_us"
                             << 0.00025 << 0.0;
  QTest::newRow("suffix min") << QByteArray("t_min,u,y\n1,1,2\n2,1,2\n3,1,2\n") << "t_min" << 60.0
                              << 60.0;
  QTest::newRow("metadata h") << QByteArray("# unit.clock=h\nclock,u,y\n0,1,2\n0.5,1,2\n")
                              << "clock" << 1800.0 << 0.0;
  QTest::newRow("suffix s") << QByteArray("t_s,u,y\n0,1,2\n0.5,1,2\n") << "t_s" << 0.5 << 0.0;
}

void TestCsv::timeUnits() {
  QFETCH(QByteArray, text);
  QFETCH(QString, timeColumn);
  QFETCH(double, ts);
  QFETCH(double, t0);
  CsvReadOptions options;
  options.timeColumn = timeColumn.toStdString();
  const Result<TimeSeries> r =
      parseCsv(std::string_view(text.constData(), static_cast<std::size_t>(text.size())),
               "units.csv", options);
  QVERIFY2(r.ok(), r.ok() ? "" : r.message().c_str());
  QVERIFY2(near(r->ts(), ts, 1e-14), qPrintable(QString::number(r->ts(), 'g', 17)));
  QVERIFY(near(r->t0(), t0, 1e-14) || (t0 == 0.0 && r->t0() == 0.0));
}

void TestCsv::noTimeColumn() {
  // Sample time from the options, else from '# ts='; options win over the file.
  const std::string text = "# ts=0.25\n# t0=3\nu,y\n1,2\n3,4\n";
  Result<TimeSeries> r = parseCsv(text, "nt.csv");
  QVERIFY2(r.ok(), r.ok() ? "" : r.message().c_str());
  QCOMPARE(r->ts(), 0.25);
  QCOMPARE(r->t0(), 3.0);
  CsvReadOptions options;
  options.ts = 0.5;
  r = parseCsv(text, "nt.csv", options);
  QVERIFY(r.ok());
  QCOMPARE(r->ts(), 0.5);
  r = parseCsv("u,y\n1,2\n", "nt.csv", options);
  QVERIFY(r.ok());
  QCOMPARE(r->ts(), 0.5);
  QCOMPARE(r->size(), Eigen::Index{1});
}

void TestCsv::lenientFormatting() {
  // BOM, CRLF, quoted header names, space around cells, a leading '+', quoted numbers and
  // trailing blank lines are all accepted.
  const std::string text =
      "\xEF\xBB\xBF# ts=0.5\r\n\r\n \"u\" , \"y\"\r\n 1.5 ,+2\r\n\"3\",4e0\r\n-.5,5.\r\n\r\n \r\n";
  const Result<TimeSeries> r = parseCsv(text, "lenient.csv");
  QVERIFY2(r.ok(), r.ok() ? "" : r.message().c_str());
  QVERIFY(equals(r->u(), {1.5, 3.0, -0.5}));
  QVERIFY(equals(r->y(), {2.0, 4.0, 5.0}));
  QCOMPARE(r->ts(), 0.5);
}

void TestCsv::unselectedColumnsNotParsed() {
  // Cells of columns that are not selected are counted but never parsed, so text is fine.
  const std::string text = "k,label,t,u,y\n0,hello world,0,1,2\n1,\"a, b\",1,3,4\n2,,2,5,6\n";
  const Result<TimeSeries> r = parseCsv(text, "labels.csv");
  QVERIFY2(r.ok(), r.ok() ? "" : r.message().c_str());
  QVERIFY(equals(r->u(), {1, 3, 5}));
  QVERIFY(equals(r->y(), {2, 4, 6}));
}

void TestCsv::manyRowsAfterLongOnes() {
  // The reader sizes its columns from the first 64 KiB; here the rows after them are much
  // shorter, so it has to grow them on the way.
  std::string text = "t,u,y,note\n";
  const std::string longNote(200, 'x');
  int k = 0;
  while (text.size() < 100000) {
    text += std::to_string(k) + "," + std::to_string(2 * k) + ",1," + longNote + "\n";
    ++k;
  }
  const int longRows = k;
  for (; k < longRows + 50000; ++k)
    text += std::to_string(k) + "," + std::to_string(2 * k) + ",1,\n";
  const Result<TimeSeries> r = parseCsv(text, "grow.csv");
  QVERIFY2(r.ok(), r.ok() ? "" : r.message().c_str());
  QCOMPARE(r->size(), Eigen::Index{k});
  QCOMPARE(r->u()[k - 1], 2.0 * (k - 1));
  QCOMPARE(r->u()[longRows], 2.0 * longRows);
  QCOMPARE(r->ts(), 1.0);
}

void TestCsv::mixedCleanAndLenientRows() {
  // Rows that need the careful path (space, '+', quotes, CRLF) between plain ones give the
  // same numbers as plain rows would.
  const std::string text = "t,u,y\n0,1,2\n1, 3 ,4\r\n2,+5,\"6\"\n3,7,8\r\n4,9,10\n5,11 ,12";
  const Result<TimeSeries> r = parseCsv(text, "mixed.csv");
  QVERIFY2(r.ok(), r.ok() ? "" : r.message().c_str());
  QVERIFY(equals(r->u(), {1, 3, 5, 7, 9, 11}));
  QVERIFY(equals(r->y(), {2, 4, 6, 8, 10, 12}));
  // An error after a careful row still names its physical line.
  const Result<TimeSeries> bad = parseCsv("t,u,y\n0,1,2\n1, 3 ,4\r\n2,5,6\n3,7,8x\n", "m.csv");
  QVERIFY(!bad.ok());
  QVERIFY2(bad.message().find("m.csv:5: column 'y' (3)") == 0, bad.message().c_str());
}

void TestCsv::resampleIrregular() {
  // u = 2t + 1 and y = -t are linear in t, so interpolation recovers them on any grid.
  const std::string text =
      "t,u,y\n0,1,0\n0.9,2.8,-0.9\n2.1,5.2,-2.1\n3,7,-3\n4.2,9.4,-4.2\n5,11,-5\n";
  QVERIFY(!parseCsv(text, "irregular.csv").ok());

  CsvReadOptions options;
  options.resample = Resampling::Linear;
  Result<TimeSeries> r = parseCsv(text, "irregular.csv", options);
  QVERIFY2(r.ok(), r.ok() ? "" : r.message().c_str());
  QVERIFY(near(r->ts(), 0.9, 1e-12));  // the median step
  QCOMPARE(r->t0(), 0.0);
  QCOMPARE(r->size(), Eigen::Index{6});  // 0, 0.9, ..., 4.5
  for (Eigen::Index k = 0; k < r->size(); ++k) {
    const double t = r->time(k);
    QVERIFY(std::abs(r->u()[k] - (2 * t + 1)) < 1e-12);
    QVERIFY(std::abs(r->y()[k] + t) < 1e-12);
  }

  options.ts = 1.0;  // the grid the caller asks for
  r = parseCsv(text, "irregular.csv", options);
  QVERIFY2(r.ok(), r.ok() ? "" : r.message().c_str());
  QCOMPARE(r->ts(), 1.0);
  QCOMPARE(r->size(), Eigen::Index{6});  // 0, 1, ..., 5
  for (Eigen::Index k = 0; k < r->size(); ++k) {
    QVERIFY(std::abs(r->u()[k] - (2.0 * static_cast<double>(k) + 1)) < 1e-12);
    QVERIFY(std::abs(r->y()[k] + static_cast<double>(k)) < 1e-12);
  }

  // A regular file is read as it is, resample or not.
  const std::string regular = "t,u,y\n0,1,2\n1,3,4\n2,5,6\n";
  options.ts = 0.0;
  r = parseCsv(regular, "regular.csv", options);
  QVERIFY(r.ok());
  QVERIFY(equals(r->u(), {1, 3, 5}));
  // Non-increasing time stays an error.
  r = parseCsv("t,u,y\n0,1,2\n1,3,4\n1,5,6\n", "back.csv", options);
  QVERIFY(!r.ok());
  QVERIFY2(r.message().find("back.csv:4: column 't' (1)") == 0, r.message().c_str());
}

void TestCsv::roundTripExact() {
  // Random bit patterns cover the whole double range (subnormals, huge, negative zero); the
  // other channels are everyday values. Every value must come back with the same bits.
  std::mt19937_64 rng(20240611);
  const Eigen::Index n = 2000;
  Eigen::VectorXd bits(n), normal(n), small(n);
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (Eigen::Index k = 0; k < n; ++k) {
    double v = 0.0;
    do
      v = std::bit_cast<double>(rng());
    while (!std::isfinite(v));
    bits[k] = v;
    normal[k] = 100.0 * gauss(rng);
    small[k] = 1e-9 * gauss(rng);
  }
  bits[0] = -0.0;
  bits[1] = 5e-324;
  bits[2] = 1.7976931348623157e308;
  Result<TimeSeries> made = TimeSeries::create(0.1, {{"u_V", "V", normal}, {"valve", "", small}},
                                               {{"speed", "rev/min", bits}}, 12.3);
  QVERIFY(made.ok());
  // With an actuator (issue 19), whose values must come back exactly as well.
  const TimeSeries series =
      withActuator(made->withMetadata("source", "sim, seed 7").withMetadata("note", "a=b"),
                   Actuator{-2048.0, 2047.0, 0.1});

  QTemporaryDir dir;
  const QString path = dir.filePath("round.csv");
  const Status written = writeCsv(path, series);
  QVERIFY2(written.ok(), written.message().c_str());
  QFile file(path);
  QVERIFY(file.open(QIODevice::ReadOnly));
  const QByteArray bytes = file.readAll();
  QCOMPARE(bytes.toStdString(), formatCsv(series));
  QVERIFY(bytes.startsWith("# ts=0.1\n# t0=12.3\n# unit.u_V=V\n# unit.speed=rev/min\n"));

  CsvReadOptions options;
  options.inputColumns = {"u_V", "valve"};
  options.outputColumns = {"speed"};
  const Result<TimeSeries> back = readCsv(path, options);
  QVERIFY2(back.ok(), back.ok() ? "" : back.message().c_str());
  QVERIFY(sameBits(back->ts(), series.ts()));
  QVERIFY(sameBits(back->t0(), series.t0()));
  QCOMPARE(back->size(), n);
  QCOMPARE(back->metadata(), series.metadata());
  QVERIFY(actuatorOf(*back) == (Actuator{-2048.0, 2047.0, 0.1}));
  for (std::size_t i = 0; i < 2; ++i) {
    QCOMPARE(back->inputs()[i].name, series.inputs()[i].name);
    QCOMPARE(back->inputs()[i].unit, series.inputs()[i].unit);
  }
  QCOMPARE(back->outputs()[0].unit, std::string("rev/min"));
  for (Eigen::Index k = 0; k < n; ++k) {
    QVERIFY2(sameBits(back->u(0)[k], normal[k]), qPrintable(QString::number(k)));
    QVERIFY2(sameBits(back->u(1)[k], small[k]), qPrintable(QString::number(k)));
    QVERIFY2(sameBits(back->y()[k], bits[k]), qPrintable(QString::number(bits[k], 'g', 17)));
  }
}

void TestCsv::roundTripChannelNamedT() {
  // A channel called "t" pushes the time column aside; ts and t0 come back from the metadata.
  Result<TimeSeries> made =
      TimeSeries::create(0.02, {{"t", "", vec({1, 2, 3})}}, {{"y", "", vec({4, 5, 6})}}, 1.0 / 3.0);
  QVERIFY(made.ok());
  const std::string text = formatCsv(*made);
  QVERIFY2(text.find("\nt_s,t,y\n") != std::string::npos, text.c_str());
  CsvReadOptions options;
  options.inputColumns = {"t"};
  const Result<TimeSeries> back = parseCsv(text, "t.csv", options);
  QVERIFY2(back.ok(), back.ok() ? "" : back.message().c_str());
  QVERIFY(sameBits(back->ts(), 0.02));
  QVERIFY(sameBits(back->t0(), 1.0 / 3.0));
  QVERIFY(equals(back->u(), {1, 2, 3}));
}

void TestCsv::writeReplacesAndFails() {
  QTemporaryDir dir;
  const QString path = writeFile(dir, "old.csv", QByteArray(100000, 'x'));
  QVERIFY(!path.isEmpty());
  Result<TimeSeries> made = TimeSeries::create(1.0, {{"u", "", vec({1})}}, {{"y", "", vec({2})}});
  QVERIFY(made.ok());
  QVERIFY(writeCsv(path, *made).ok());
  QFile file(path);
  QVERIFY(file.open(QIODevice::ReadOnly));
  QCOMPARE(file.readAll(), QByteArray("# ts=1\nt,u,y\n0,1,2\n"));

  const QString bad = dir.filePath("no-such-dir/out.csv");
  const Status s = writeCsv(bad, *made);
  QVERIFY(!s.ok());
  QVERIFY2(s.message().find(bad.toStdString()) == 0, s.message().c_str());
}

void TestCsv::guessColumns_data() {
  QTest::addColumn<QString>("header");
  QTest::addColumn<QString>("time");
  QTest::addColumn<QString>("input");
  QTest::addColumn<QString>("output");
  const auto row = [](const char* tag, const char* header, const char* time, const char* input,
                      const char* output) {
    QTest::newRow(tag) << QString(header) << QString(time) << QString(input) << QString(output);
  };
  row("t,u,y", "y,u,t", "t", "u", "y");
  row("time", "time,u,y", "time", "u", "y");
  row("case", "Time,U,Y", "Time", "U", "Y");
  row("cascaded tanks", "k,t_s,u_V,y_V", "t_s", "u_V", "y_V");
  row("silverbox", "k,t_s,V1_input_V,V2_output_V", "t_s", "V1_input_V", "V2_output_V");
  row("electric drives", "k,t_s,u,z_pulley_speed", "t_s", "u", "z_pulley_speed");
  row("cylinder", "time_ms,laser_V,pressure_V,force_N", "time_ms", "laser_V", "force_N");
  row("no time", "u,y", "", "u", "y");
  row("positional", "a,b,c", "", "a", "c");
  row("index skipped", "k,a,b", "", "a", "b");
}

void TestCsv::guessColumns() {
  QFETCH(QString, header);
  QFETCH(QString, time);
  QFETCH(QString, input);
  QFETCH(QString, output);
  CsvHeader parsed;
  parsed.columns = toStd(header.split(','));
  const CsvReadOptions o = airmotor::guessColumns(parsed);
  QCOMPARE(QString::fromStdString(o.timeColumn), time);
  QCOMPARE(o.inputColumns, std::vector<std::string>{input.toStdString()});
  QCOMPARE(o.outputColumns, std::vector<std::string>{output.toStdString()});
}

// Issue 22, item 1: which guesses are sure (one candidate) and which only the first of equals,
// with every candidate; guessColumns (the import dialog's) guesses as before in every case.
void TestCsv::guessColumnRoles_data() {
  QTest::addColumn<QString>("header");
  QTest::addColumn<QString>("time");  // candidates, '|'-separated; "" none
  QTest::addColumn<QString>("input");
  QTest::addColumn<QString>("output");
  const auto row = [](const char* tag, const char* header, const char* time, const char* input,
                      const char* output) {
    QTest::newRow(tag) << QString(header) << QString(time) << QString(input) << QString(output);
  };
  row("t,u,y", "y,u,t", "t", "u", "y");
  row("cascaded tanks", "k,t_s,u_V,y_V", "t_s", "u_V", "y_V");
  row("silverbox", "k,t_s,V1_input_V,V2_output_V", "t_s", "V1_input_V", "V2_output_V");
  row("electric drives", "k,t_s,u11,z11_pulley_speed", "t_s", "u11", "z11_pulley_speed");
  row("two inputs", "t,u1,u2,y", "t", "u1|u2", "y");
  row("two outputs", "t,u,y_V,y_raw", "t", "u", "y_V|y_raw");
  row("two times", "t_s,time_ms,u,y", "t_s|time_ms", "u", "y");
  row("exact beats prefix", "t,t_s,u,u_V,y", "t", "u", "y");
  row("cylinder", "time_ms,laser_V,pressure_V,force_N", "time_ms", "laser_V|pressure_V|force_N",
      "laser_V|pressure_V|force_N");
  row("mackey-glass", "x1,x2,x3", "", "x1|x2|x3", "x1|x2|x3");
  row("positional pair", "k,a,b", "", "a|b", "a|b");
  row("single column", "a", "", "a", "");
  row("input named, output left", "u,a,b", "", "u", "a|b");
}

void TestCsv::guessColumnRoles() {
  QFETCH(QString, header);
  QFETCH(QString, time);
  QFETCH(QString, input);
  QFETCH(QString, output);
  CsvHeader parsed;
  parsed.columns = toStd(header.split(','));
  const ColumnRoles roles = airmotor::guessColumnRoles(parsed);
  const auto check = [](const ColumnGuess& g, const QString& expected, bool fromBack) {
    const std::vector<std::string> candidates =
        expected.isEmpty() ? std::vector<std::string>{} : toStd(expected.split('|'));
    if (g.candidates != candidates) return false;
    if (g.sure() != (candidates.size() == 1)) return false;
    // The guess is the first candidate (the output's positional guess the last).
    const std::string first = candidates.empty() ? std::string() : candidates.front();
    const std::string last = candidates.empty() ? std::string() : candidates.back();
    return g.column == (fromBack && g.byPosition ? last : first);
  };
  QVERIFY(check(roles.time, time, false));
  QVERIFY(check(roles.input, input, false));
  QVERIFY(check(roles.output, output, true));
  QVERIFY(!roles.time.byPosition);
  // guessColumns is the same guess.
  const CsvReadOptions o = airmotor::guessColumns(parsed);
  QCOMPARE(o.timeColumn, roles.time.column);
  QCOMPARE(o.inputColumns.empty() ? std::string() : o.inputColumns.front(), roles.input.column);
  QCOMPARE(o.outputColumns.empty() ? std::string() : o.outputColumns.front(), roles.output.column);
}

// Zero-order hold (--resample zoh): every grid time takes the last sample at or before it, so a
// step stays a step; the same record linearly resampled blends across the step.
void TestCsv::resampleHolding() {
  const std::string text = "t,u,y\n0,0,10\n0.9,0,11\n2.1,1,12\n3,1,13\n4.2,1,14\n5,1,15\n";
  CsvReadOptions options;
  options.resample = Resampling::ZeroOrderHold;
  options.ts = 1.0;
  Result<TimeSeries> r = parseCsv(text, "irregular.csv", options);
  QVERIFY2(r.ok(), r.ok() ? "" : r.message().c_str());
  QCOMPARE(r->ts(), 1.0);
  // Grid 0..5: the samples at or before are t = 0, 0.9, 0.9, 3, 3, 5.
  QVERIFY(equals(r->u(), {0, 0, 0, 1, 1, 1}));
  QVERIFY(equals(r->y(), {10, 11, 11, 13, 13, 15}));
  options.resample = Resampling::Linear;
  r = parseCsv(text, "irregular.csv", options);
  QVERIFY2(r.ok(), r.ok() ? "" : r.message().c_str());
  QVERIFY(std::abs(r->u()[2] - (2.0 - 0.9) / (2.1 - 0.9)) < 1e-12);  // between the samples
  QVERIFY(std::abs(r->y()[4] - (13.0 + 1.0 / 1.2)) < 1e-12);
}

void TestCsv::optionsChecked() {
  CsvReadOptions options;
  options.jitterTolerance = -0.1;
  Result<TimeSeries> r = parseCsv("t,u,y\n0,1,2\n1,1,2\n", "o.csv", options);
  QVERIFY(!r.ok());
  QVERIFY2(r.message().find("o.csv: CsvReadOptions::jitterTolerance") == 0, r.message().c_str());
  options = {};
  options.ts = std::nan("");
  r = parseCsv("t,u,y\n0,1,2\n1,1,2\n", "o.csv", options);
  QVERIFY(!r.ok());
  QVERIFY2(r.message().find("CsvReadOptions::ts") != std::string::npos, r.message().c_str());
  options = {};
  options.inputColumns = {};
  options.outputColumns = {};
  r = parseCsv("t,u,y\n0,1,2\n1,1,2\n", "o.csv", options);
  QVERIFY(!r.ok());
}

void TestCsv::missingFile() {
  const QString path = "/nonexistent-dir/data.csv";
  const Result<TimeSeries> r = readCsv(path);
  QVERIFY(!r.ok());
  QVERIFY2(r.message().find(path.toStdString() + ": cannot open") == 0, r.message().c_str());
  QVERIFY(!readCsvHeader(path).ok());
}

void TestCsv::cascadedTanks() {
  // Schoukens et al., cascaded tanks benchmark, estimation record: 1024 samples at 4 s
  // (../shared/data/cascaded-tanks/PROVENANCE.txt).
  const QString path = AIRMOTOR_SHARED_DATA "/cascaded-tanks/estimation.csv";
  const Result<CsvHeader> header = readCsvHeader(path);
  QVERIFY2(header.ok(), header.ok() ? "" : header.message().c_str());
  const CsvReadOptions options = airmotor::guessColumns(*header);
  QCOMPARE(options.timeColumn, std::string("t_s"));
  const Result<TimeSeries> r = readCsv(path, options);
  QVERIFY2(r.ok(), r.ok() ? "" : r.message().c_str());
  QCOMPARE(r->size(), Eigen::Index{1024});
  QCOMPARE(r->ts(), 4.0);
  QCOMPARE(r->t0(), 0.0);
  QCOMPARE(r->inputs()[0].name, std::string("u_V"));
  QCOMPARE(r->inputs()[0].unit, std::string("V"));
  QCOMPARE(r->outputs()[0].name, std::string("y_V"));
  QCOMPARE(r->outputs()[0].unit, std::string("V"));
  QCOMPARE(r->u()[0], 3.2567);
  QCOMPARE(r->y()[0], 5.205);
  QCOMPARE(r->u()[1], 3.2466);
  QCOMPARE(r->y()[1], 5.2154);
  QCOMPARE(r->u()[1023], 3.2615);
  QCOMPARE(r->y()[1023], 3.6831);
}

void TestCsv::silverbox() {
  // Silverbox, Wigren & Schoukens 2013: fs = 10^7 / 2^14 Hz, so ts = 2^14 / 10^7 = 0.0016384 s
  // exactly (../shared/data/silverbox/PROVENANCE.txt). The file's t_s column is k / fs
  // printed to at most 5 decimals, so single steps are 0.00163 .. 0.00164 s (0.55 % off, inside
  // the 1 % tolerance) and their median is 0.001639 s; the sample time the reader reports is the
  // mean step, which is within 2e-8 of the true one.
  const QString path = AIRMOTOR_SHARED_DATA "/silverbox/SNLS80mV.csv";
  const Result<CsvHeader> header = readCsvHeader(path);
  QVERIFY2(header.ok(), header.ok() ? "" : header.message().c_str());
  const CsvReadOptions options = airmotor::guessColumns(*header);
  const Result<TimeSeries> r = readCsv(path, options);
  QVERIFY2(r.ok(), r.ok() ? "" : r.message().c_str());
  QCOMPARE(r->size(), Eigen::Index{131072});
  QVERIFY2(near(r->ts(), 16384.0 / 1e7, 1e-7), qPrintable(QString::number(r->ts(), 'g', 17)));
  QCOMPARE(r->t0(), 0.0);
  QCOMPARE(r->inputs()[0].name, std::string("V1_input_V"));
  QCOMPARE(r->outputs()[0].name, std::string("V2_output_V"));
  QCOMPARE(r->u()[0], 0.0057756);
  QCOMPARE(r->y()[0], 0.0093978);
  QCOMPARE(r->u()[131071], 0.0096732);
  QCOMPARE(r->y()[131071], -0.0072247);

  // A tighter tolerance than the file's rounding rejects it and says by how much.
  CsvReadOptions strict = options;
  strict.jitterTolerance = 0.001;
  const Result<TimeSeries> rejected = readCsv(path, strict);
  QVERIFY(!rejected.ok());
  QVERIFY2(rejected.message().find("irregular time steps") != std::string::npos,
           rejected.message().c_str());
}

QTEST_GUILESS_MAIN(TestCsv)
#include "test_csv.moc"
