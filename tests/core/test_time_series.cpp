// Tests of the TimeSeries value type: its invariants, accessors and derivations.

#include <QTest>
#include <cctype>
#include <limits>
#include <string>
#include <vector>

#include "signal/time_series.h"
#include "test_support.h"

using airmotor::test::isSentence;
using airmotor::test::vec;

using airmotor::Channel;
using airmotor::TimeSeries;

Q_DECLARE_METATYPE(std::vector<Channel>)

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Two inputs and one output of five samples, from t0 = 2 s at 0.5 s.
TimeSeries makeSeries() {
  auto made = TimeSeries::create(
      0.5, {{"u", "V", vec({1, 2, 3, 4, 5})}, {"p", "bar", vec({10, 20, 30, 40, 50})}},
      {{"omega", "rev/min", vec({-1, -2, -3, -4, -5})}}, 2.0);
  Q_ASSERT(made.ok());
  return made->withMetadata("source", "run.csv");
}

}  // namespace

class TestTimeSeries : public QObject {
  Q_OBJECT

 private slots:
  void defaultIsEmpty();
  void createAndAccessors();
  void createWithOutputsOnly();
  void createWithEmptyChannels();
  void createRejects_data();
  void createRejects();
  void matrices();
  void find();
  void metadata();
  void slice_data();
  void slice();
  void sliceOfSlice();
  void withInputAndOutput();
  void withInputRejects_data();
  void withInputRejects();
  void withChannels();
};

void TestTimeSeries::defaultIsEmpty() {
  const TimeSeries s;
  QVERIFY(s.empty());
  QCOMPARE(s.size(), Eigen::Index{0});
  QCOMPARE(s.ts(), 1.0);
  QCOMPARE(s.t0(), 0.0);
  QVERIFY(s.inputs().empty());
  QVERIFY(s.outputs().empty());
  QVERIFY(s.metadata().empty());
  QCOMPARE(s.timeVector().size(), Eigen::Index{0});
  QCOMPARE(s.inputMatrix().rows(), Eigen::Index{0});
  QCOMPARE(s.find("u"), nullptr);
}

void TestTimeSeries::createAndAccessors() {
  const TimeSeries s = makeSeries();
  QVERIFY(!s.empty());
  QCOMPARE(s.size(), Eigen::Index{5});
  QCOMPARE(s.ts(), 0.5);
  QCOMPARE(s.t0(), 2.0);
  QCOMPARE(s.time(0), 2.0);
  QCOMPARE(s.time(3), 3.5);
  QVERIFY(s.timeVector() == vec({2.0, 2.5, 3.0, 3.5, 4.0}));
  QCOMPARE(s.inputs().size(), std::size_t{2});
  QCOMPARE(s.outputs().size(), std::size_t{1});
  QCOMPARE(s.inputs()[1].name, std::string("p"));
  QCOMPARE(s.inputs()[1].unit, std::string("bar"));
  QVERIFY(s.u() == vec({1, 2, 3, 4, 5}));
  QVERIFY(s.u(1) == vec({10, 20, 30, 40, 50}));
  QVERIFY(s.y() == vec({-1, -2, -3, -4, -5}));
  QVERIFY(s.y(0) == s.outputs()[0].values);
}

void TestTimeSeries::createWithOutputsOnly() {
  auto s = TimeSeries::create(0.055, {}, {{"omega", "", vec({1, 2, 3})}});
  QVERIFY(s.ok());
  QCOMPARE(s->size(), Eigen::Index{3});
  QCOMPARE(s->t0(), 0.0);
  QCOMPARE(s->inputMatrix().rows(), Eigen::Index{3});
  QCOMPARE(s->inputMatrix().cols(), Eigen::Index{0});
}

void TestTimeSeries::createWithEmptyChannels() {
  auto s = TimeSeries::create(0.1, {{"u", "", Eigen::VectorXd()}}, {{"y", "", Eigen::VectorXd()}});
  QVERIFY(s.ok());
  QVERIFY(s->empty());
  QCOMPARE(s->inputs().size(), std::size_t{1});
}

void TestTimeSeries::createRejects_data() {
  QTest::addColumn<double>("ts");
  QTest::addColumn<double>("t0");
  QTest::addColumn<std::vector<Channel>>("inputs");
  QTest::addColumn<std::vector<Channel>>("outputs");
  QTest::addColumn<QString>("expected");
  const std::vector<Channel> u = {{"u", "V", vec({1, 2, 3})}};
  const std::vector<Channel> y = {{"y", "", vec({4, 5, 6})}};
  QTest::newRow("ts zero") << 0.0 << 0.0 << u << y << "sample time";
  QTest::newRow("ts negative") << -0.055 << 0.0 << u << y << "sample time";
  QTest::newRow("ts NaN") << kNan << 0.0 << u << y << "sample time";
  QTest::newRow("ts infinite") << kInf << 0.0 << u << y << "sample time";
  QTest::newRow("t0 NaN") << 0.1 << kNan << u << y << "start time";
  QTest::newRow("t0 infinite") << 0.1 << -kInf << u << y << "start time";
  QTest::newRow("empty input name")
      << 0.1 << 0.0 << std::vector<Channel>{u[0], {"", "", vec({1, 2, 3})}} << y
      << "input channel at position 2 has an empty name";
  QTest::newRow("empty output name")
      << 0.1 << 0.0 << u << std::vector<Channel>{{"", "", vec({1, 2, 3})}}
      << "output channel at position 1 has an empty name";
  QTest::newRow("name twice among inputs")
      << 0.1 << 0.0 << std::vector<Channel>{u[0], {"u", "", vec({1, 2, 3})}} << y
      << "'u' is used twice";
  QTest::newRow("name shared by input and output")
      << 0.1 << 0.0 << u << std::vector<Channel>{{"u", "", vec({1, 2, 3})}} << "'u' is used twice";
  QTest::newRow("input length") << 0.1 << 0.0 << std::vector<Channel>{u[0], {"p", "", vec({1, 2})}}
                                << y << "'p' has 2 samples, expected 3";
  QTest::newRow("output length") << 0.1 << 0.0 << u
                                 << std::vector<Channel>{{"y", "", vec({1, 2, 3, 4})}}
                                 << "'y' has 4 samples, expected 3";
  QTest::newRow("NaN value") << 0.1 << 0.0 << u
                             << std::vector<Channel>{{"y", "", vec({1, kNan, 3})}}
                             << "'y' sample 1 is not finite";
  QTest::newRow("infinite value") << 0.1 << 0.0
                                  << std::vector<Channel>{{"u", "", vec({kInf, 2, 3})}} << y
                                  << "'u' sample 0 is not finite";
}

void TestTimeSeries::createRejects() {
  QFETCH(double, ts);
  QFETCH(double, t0);
  QFETCH(std::vector<Channel>, inputs);
  QFETCH(std::vector<Channel>, outputs);
  QFETCH(QString, expected);
  auto s = TimeSeries::create(ts, inputs, outputs, t0);
  QVERIFY(!s.ok());
  QVERIFY2(QString::fromStdString(s.message()).contains(expected), s.message().c_str());
  QVERIFY2(isSentence(s.message()), s.message().c_str());
}

void TestTimeSeries::matrices() {
  const TimeSeries s = makeSeries();
  const Eigen::MatrixXd u = s.inputMatrix();
  QCOMPARE(u.rows(), Eigen::Index{5});
  QCOMPARE(u.cols(), Eigen::Index{2});
  QVERIFY(u.col(0) == s.u(0));
  QVERIFY(u.col(1) == s.u(1));
  QCOMPARE(u(4, 1), 50.0);
  const Eigen::MatrixXd y = s.outputMatrix();
  QCOMPARE(y.rows(), Eigen::Index{5});
  QCOMPARE(y.cols(), Eigen::Index{1});
  QVERIFY(y.col(0) == s.y());
}

void TestTimeSeries::find() {
  const TimeSeries s = makeSeries();
  const Channel* p = s.find("p");
  QVERIFY(p != nullptr);
  QCOMPARE(p, &s.inputs()[1]);
  const Channel* omega = s.find("omega");
  QVERIFY(omega != nullptr);
  QCOMPARE(omega, &s.outputs()[0]);
  QCOMPARE(omega->unit, std::string("rev/min"));
  QCOMPARE(s.find("Omega"), nullptr);
  QCOMPARE(s.find(""), nullptr);
}

void TestTimeSeries::metadata() {
  const TimeSeries s = makeSeries();
  QCOMPARE(s.metadata().size(), std::size_t{1});
  QCOMPARE(s.metadata().at("source"), std::string("run.csv"));
  const TimeSeries t = s.withMetadata("source", "other.csv").withMetadata("command", "import");
  QCOMPARE(t.metadata().size(), std::size_t{2});
  QCOMPARE(t.metadata().at("source"), std::string("other.csv"));
  QCOMPARE(t.metadata().at("command"), std::string("import"));
  // The original is a value and unchanged.
  QCOMPARE(s.metadata().at("source"), std::string("run.csv"));
  QCOMPARE(s.metadata().size(), std::size_t{1});
  // Everything else is carried over.
  QVERIFY(t.u(1) == s.u(1));
  QCOMPARE(t.t0(), s.t0());
}

void TestTimeSeries::slice_data() {
  QTest::addColumn<qlonglong>("begin");
  QTest::addColumn<qlonglong>("count");
  QTest::addColumn<qlonglong>("first");     // expected first sample taken
  QTest::addColumn<qlonglong>("expected");  // expected count
  QTest::newRow("middle") << 1LL << 3LL << 1LL << 3LL;
  QTest::newRow("whole") << 0LL << 5LL << 0LL << 5LL;
  QTest::newRow("tail") << 3LL << 2LL << 3LL << 2LL;
  QTest::newRow("count past end") << 3LL << 100LL << 3LL << 2LL;
  QTest::newRow("negative begin") << -2LL << 2LL << 0LL << 2LL;
  QTest::newRow("begin past end") << 7LL << 2LL << 5LL << 0LL;
  QTest::newRow("zero count") << 2LL << 0LL << 2LL << 0LL;
  QTest::newRow("negative count") << 2LL << -1LL << 2LL << 0LL;
}

void TestTimeSeries::slice() {
  QFETCH(qlonglong, begin);
  QFETCH(qlonglong, count);
  QFETCH(qlonglong, first);
  QFETCH(qlonglong, expected);
  const TimeSeries s = makeSeries();
  const TimeSeries part = s.slice(begin, count);
  QCOMPARE(part.size(), static_cast<Eigen::Index>(expected));
  QCOMPARE(part.t0(), s.time(first));
  QCOMPARE(part.ts(), s.ts());
  QCOMPARE(part.metadata(), s.metadata());
  QCOMPARE(part.inputs().size(), s.inputs().size());
  QCOMPARE(part.outputs()[0].name, s.outputs()[0].name);
  for (std::size_t i = 0; i < 2; ++i) {
    QCOMPARE(part.u(i).size(), static_cast<Eigen::Index>(expected));
    QVERIFY(part.u(i) == s.u(i).segment(first, expected));
  }
  QVERIFY(part.y() == s.y().segment(first, expected));
  QVERIFY(part.inputMatrix() == s.inputMatrix().middleRows(first, expected));
}

void TestTimeSeries::sliceOfSlice() {
  const TimeSeries s = makeSeries();
  const TimeSeries inner = s.slice(1, 4).slice(2, 10);
  QCOMPARE(inner.size(), Eigen::Index{2});
  QCOMPARE(inner.t0(), s.time(3));
  QVERIFY(inner.u() == vec({4, 5}));
  QCOMPARE(inner.time(1), s.time(4));
}

void TestTimeSeries::withInputAndOutput() {
  const TimeSeries s = makeSeries();
  auto more = s.withInput({"i", "A", vec({0.1, 0.2, 0.3, 0.4, 0.5})});
  QVERIFY2(more.ok(), more.ok() ? "" : more.message().c_str());
  QCOMPARE(more->inputs().size(), std::size_t{3});
  QCOMPARE(more->inputs()[2].name, std::string("i"));
  QCOMPARE(more->inputs()[2].unit, std::string("A"));
  QCOMPARE(more->ts(), s.ts());
  QCOMPARE(more->t0(), s.t0());
  QCOMPARE(more->metadata(), s.metadata());
  QCOMPARE(s.inputs().size(), std::size_t{2});  // unchanged
  auto derived = more->withOutput({"domega", "rev/min/s", vec({0, 2, 2, 2, 2})});
  QVERIFY(derived.ok());
  QCOMPARE(derived->outputs().size(), std::size_t{2});
  QVERIFY(derived->y(1) == vec({0, 2, 2, 2, 2}));
  QVERIFY(derived->find("domega") == &derived->outputs()[1]);
  QCOMPARE(derived->inputMatrix().cols(), Eigen::Index{3});
  QCOMPARE(derived->outputMatrix().cols(), Eigen::Index{2});
}

void TestTimeSeries::withInputRejects_data() {
  QTest::addColumn<bool>("asOutput");
  QTest::addColumn<QString>("name");
  QTest::addColumn<Eigen::Index>("length");
  QTest::addColumn<double>("value");
  QTest::addColumn<QString>("expected");
  QTest::newRow("input too short") << false << "i" << Eigen::Index{4} << 1.0 << "'i' has 4 samples";
  QTest::newRow("output too long") << true << "d" << Eigen::Index{6} << 1.0 << "'d' has 6 samples";
  QTest::newRow("input name taken")
      << false << "omega" << Eigen::Index{5} << 1.0 << "'omega' is used twice";
  QTest::newRow("output name taken")
      << true << "u" << Eigen::Index{5} << 1.0 << "'u' is used twice";
  QTest::newRow("empty name") << false << "" << Eigen::Index{5} << 1.0
                              << "input channel at position 3 has an empty name";
  QTest::newRow("NaN") << true << "d" << Eigen::Index{5} << kNan << "'d' sample 0 is not finite";
}

void TestTimeSeries::withInputRejects() {
  QFETCH(bool, asOutput);
  QFETCH(QString, name);
  QFETCH(Eigen::Index, length);
  QFETCH(double, value);
  QFETCH(QString, expected);
  const TimeSeries s = makeSeries();
  Channel c{name.toStdString(), "", Eigen::VectorXd::Constant(length, value)};
  auto result = asOutput ? s.withOutput(std::move(c)) : s.withInput(std::move(c));
  QVERIFY(!result.ok());
  QVERIFY2(QString::fromStdString(result.message()).contains(expected), result.message().c_str());
  QVERIFY(isSentence(result.message()));
}

void TestTimeSeries::withChannels() {
  const TimeSeries s = makeSeries();
  auto other = s.withChannels({{"v", "V", vec({1, 2})}}, {{"w", "", vec({3, 4})}});
  QVERIFY(other.ok());
  QCOMPARE(other->size(), Eigen::Index{2});
  QCOMPARE(other->ts(), s.ts());
  QCOMPARE(other->t0(), s.t0());
  QCOMPARE(other->metadata(), s.metadata());
  QVERIFY(other->find("u") == nullptr);
  QVERIFY(other->find("w") != nullptr);
  auto bad = s.withChannels({{"v", "", vec({1, 2})}}, {{"w", "", vec({3})}});
  QVERIFY(!bad.ok());
  QVERIFY(QString::fromStdString(bad.message()).contains("'w' has 1 samples, expected 2"));
}

QTEST_APPLESS_MAIN(TestTimeSeries)
#include "test_time_series.moc"
