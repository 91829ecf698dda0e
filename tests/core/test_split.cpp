// Tests of the estimation/test splits.

#include <QTest>
#include <cctype>
#include <limits>
#include <string>
#include <vector>

#include "signal/split.h"
#include "test_support.h"

using airmotor::test::isSentence;

using airmotor::Channel;
using airmotor::DataSplit;
using airmotor::splitByFraction;
using airmotor::splitByRecords;
using airmotor::TimeSeries;

Q_DECLARE_METATYPE(std::vector<std::string>)

namespace {

Eigen::VectorXd ramp(Eigen::Index n, double start) {
  return Eigen::VectorXd::LinSpaced(n, start, start + static_cast<double>(n - 1));
}

TimeSeries makeSeries(Eigen::Index n, double ts = 0.055, std::vector<std::string> inputs = {"u"},
                      std::vector<std::string> outputs = {"omega"}) {
  std::vector<Channel> in, out;
  double start = 0.0;
  for (const std::string& name : inputs)
    in.push_back({name, "V", ramp(n, start += 1000.0)});
  for (const std::string& name : outputs)
    out.push_back({name, "rev/min", ramp(n, start += 1000.0)});
  auto made = TimeSeries::create(ts, std::move(in), std::move(out), 1.5);
  Q_ASSERT(made.ok());
  return made->withMetadata("source", "run1.csv");
}

}  // namespace

class TestSplit : public QObject {
  Q_OBJECT

 private slots:
  void byFraction_data();
  void byFraction();
  void byFractionParts();
  void byFractionRejects_data();
  void byFractionRejects();

  void byRecords();
  void byRecordsRejects_data();
  void byRecordsRejects();
};

void TestSplit::byFraction_data() {
  QTest::addColumn<qlonglong>("samples");
  QTest::addColumn<double>("fraction");
  QTest::addColumn<qlonglong>("estimation");
  QTest::newRow("half") << 10LL << 0.5 << 5LL;
  QTest::newRow("odd half") << 11LL << 0.5 << 5LL;
  QTest::newRow("0.7") << 10LL << 0.7 << 7LL;
  QTest::newRow("floor of 7.5") << 10LL << 0.75 << 7LL;
  QTest::newRow("floor of 9.5") << 10LL << 0.95 << 9LL;
  // 0.29 * 100 = 28.999999999999996 in binary: the fraction a user typed still gives 29.
  QTest::newRow("0.29 of 100") << 100LL << 0.29 << 29LL;
  QTest::newRow("0.57 of 100") << 100LL << 0.57 << 57LL;
  QTest::newRow("two samples") << 2LL << 0.5 << 1LL;
  QTest::newRow("one for test") << 1000LL << 0.999 << 999LL;
}

void TestSplit::byFraction() {
  QFETCH(qlonglong, samples);
  QFETCH(double, fraction);
  QFETCH(qlonglong, estimation);
  const TimeSeries series = makeSeries(samples);
  auto split = splitByFraction(series, fraction);
  QVERIFY2(split.ok(), split.ok() ? "" : split.message().c_str());
  QCOMPARE(split->estimation.size(), static_cast<Eigen::Index>(estimation));
  QCOMPARE(split->test.size(), static_cast<Eigen::Index>(samples - estimation));
}

void TestSplit::byFractionParts() {
  const TimeSeries series = makeSeries(20);
  auto split = splitByFraction(series, 0.6);
  QVERIFY(split.ok());
  const TimeSeries& e = split->estimation;
  const TimeSeries& t = split->test;
  QCOMPARE(e.t0(), series.t0());
  QCOMPARE(t.t0(), series.time(12));
  for (const TimeSeries* part : {&e, &t}) {
    QCOMPARE(part->ts(), series.ts());
    QCOMPARE(part->metadata(), series.metadata());
    QCOMPARE(part->inputs()[0].name, std::string("u"));
    QCOMPARE(part->outputs()[0].unit, std::string("rev/min"));
  }
  QVERIFY(e.u() == series.u().head(12));
  QVERIFY(t.u() == series.u().tail(8));
  QVERIFY(e.y() == series.y().head(12));
  QVERIFY(t.y() == series.y().tail(8));
}

void TestSplit::byFractionRejects_data() {
  QTest::addColumn<qlonglong>("samples");
  QTest::addColumn<double>("fraction");
  QTest::addColumn<QString>("expected");
  QTest::newRow("zero") << 10LL << 0.0 << "strictly between 0 and 1";
  QTest::newRow("one") << 10LL << 1.0 << "strictly between 0 and 1";
  QTest::newRow("negative") << 10LL << -0.2 << "strictly between 0 and 1";
  QTest::newRow("above one") << 10LL << 1.5 << "strictly between 0 and 1";
  QTest::newRow("NaN") << 10LL << std::numeric_limits<double>::quiet_NaN()
                       << "strictly between 0 and 1";
  QTest::newRow("no estimation sample") << 10LL << 0.05 << "no sample for estimation";
  QTest::newRow("no test sample") << 10LL << 1.0 - 1e-13 << "no sample for test";
  QTest::newRow("one sample") << 1LL << 0.5 << "no sample for estimation";
  QTest::newRow("empty series") << 0LL << 0.5 << "no sample for estimation";
}

void TestSplit::byFractionRejects() {
  QFETCH(qlonglong, samples);
  QFETCH(double, fraction);
  QFETCH(QString, expected);
  auto split = splitByFraction(makeSeries(samples), fraction);
  QVERIFY(!split.ok());
  const QString message = QString::fromStdString(split.message());
  QVERIFY2(message.contains(expected) && message.contains("fraction"), qPrintable(message));
  QVERIFY(isSentence(split.message()));
}

void TestSplit::byRecords() {
  const TimeSeries a = makeSeries(100, 0.055, {"u", "p"}, {"omega"});
  const TimeSeries b = makeSeries(60, 0.055 * (1 + 5e-10), {"u", "p"}, {"omega"});
  auto split = splitByRecords(a, b);
  QVERIFY2(split.ok(), split.ok() ? "" : split.message().c_str());
  QCOMPARE(split->estimation.size(), Eigen::Index{100});
  QCOMPARE(split->test.size(), Eigen::Index{60});
  QVERIFY(split->estimation.u(1) == a.u(1));
  QVERIFY(split->test.y() == b.y());
  QCOMPARE(split->test.ts(), b.ts());
}

void TestSplit::byRecordsRejects_data() {
  using Names = std::vector<std::string>;
  QTest::addColumn<double>("ts");
  QTest::addColumn<Names>("inputs");
  QTest::addColumn<Names>("outputs");
  QTest::addColumn<QString>("expected");
  QTest::newRow("other input") << 0.055 << Names{"u", "q"} << Names{"omega"}
                               << "different input channels: (u, p) and (u, q).";
  QTest::newRow("input order") << 0.055 << Names{"p", "u"} << Names{"omega"}
                               << "different input channels: (u, p) and (p, u).";
  QTest::newRow("fewer inputs") << 0.055 << Names{"u"} << Names{"omega"}
                                << "different input channels: (u, p) and (u).";
  QTest::newRow("other output") << 0.055 << Names{"u", "p"} << Names{"speed"}
                                << "different output channels: (omega) and (speed).";
  QTest::newRow("no output") << 0.055 << Names{"u", "p"} << Names{}
                             << "different output channels: (omega) and ().";
  QTest::newRow("sample time") << 0.056 << Names{"u", "p"} << Names{"omega"}
                               << "different sample times: 0.055 s and 0.056 s.";
  QTest::newRow("sample time, 1e-8 apart")
      << 0.055 * (1 + 1e-8) << Names{"u", "p"} << Names{"omega"} << "different sample times";
}

void TestSplit::byRecordsRejects() {
  using Names = std::vector<std::string>;
  QFETCH(double, ts);
  QFETCH(Names, inputs);
  QFETCH(Names, outputs);
  QFETCH(QString, expected);
  const TimeSeries estimation = makeSeries(50, 0.055, {"u", "p"}, {"omega"});
  auto split = splitByRecords(estimation, makeSeries(50, ts, inputs, outputs));
  QVERIFY(!split.ok());
  QVERIFY2(QString::fromStdString(split.message()).contains(expected), split.message().c_str());
  QVERIFY(isSentence(split.message()));
}

QTEST_APPLESS_MAIN(TestSplit)
#include "test_split.moc"
