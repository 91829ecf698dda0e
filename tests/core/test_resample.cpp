// Tests of linear interpolation onto a grid, resampling and time-range selection.

#include <QTest>
#include <cctype>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "common/random.h"
#include "signal/resample.h"
#include "test_support.h"

using airmotor::test::isSentence;
using airmotor::test::kEps;
using airmotor::test::vec;

using airmotor::Channel;
using airmotor::holdOnGrid;
using airmotor::interpolateOnGrid;
using airmotor::Random;
using airmotor::resample;
using airmotor::selectTimeRange;
using airmotor::TimeSeries;

namespace {

// A series of n samples from t0 at ts: input u = 2 + 3 t, output y = sample index.
TimeSeries rampSeries(Eigen::Index n, double ts, double t0) {
  Eigen::VectorXd u(n), y(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    u(k) = 2.0 + 3.0 * (t0 + static_cast<double>(k) * ts);
    y(k) = static_cast<double>(k);
  }
  auto made = TimeSeries::create(ts, {{"u", "V", u}}, {{"omega", "rev/min", y}}, t0);
  Q_ASSERT(made.ok());
  return made->withMetadata("source", "ramp.csv").withMetadata("operator", "test");
}

}  // namespace

class TestResample : public QObject {
  Q_OBJECT

 private slots:
  void gridLength_data();
  void gridLength();
  void exactForLinearSignals();
  void keepsSamplesOnTheGrid();
  void sineWithinInterpolationBound_data();
  void sineWithinInterpolationBound();
  void interpolateRejects_data();
  void interpolateRejects();
  void holdKeepsTheLastSample();
  void holdRejects_data();
  void holdRejects();

  void resampleKeepsDescription();
  void resampleToSameSampleTime();
  void resampleCoarser();
  void resampleRejects();

  void selectTimeRange_data();
  void selectTimeRange();
  void selectTimeRangeRejects_data();
  void selectTimeRangeRejects();
  void selectTimeRangeOfEmptySeries();
};

void TestResample::gridLength_data() {
  QTest::addColumn<double>("t0");
  QTest::addColumn<double>("tEnd");
  QTest::addColumn<double>("ts");
  QTest::addColumn<qlonglong>("count");
  // floor((tEnd - t0) / ts) + 1, with end points that are whole steps away included although
  // the quotient rounds below the integer (0.3 / 0.1 = 2.9999999999999996).
  QTest::newRow("0.3 / 0.1") << 0.0 << 0.3 << 0.1 << 4LL;
  QTest::newRow("1 / 0.1") << 0.0 << 1.0 << 0.1 << 11LL;
  QTest::newRow("5.5 / 0.055") << 0.0 << 5.5 << 0.055 << 101LL;
  QTest::newRow("0.7 / 0.1 from 0.1") << 0.1 << 0.7 << 0.1 << 7LL;
  QTest::newRow("not a whole number") << 0.0 << 1.0 << 0.3 << 4LL;
  QTest::newRow("just short of a step") << 0.0 << 0.99 << 0.1 << 10LL;
  QTest::newRow("step longer than record") << 0.0 << 0.05 << 0.1 << 1LL;
  QTest::newRow("offset start") << 1.5 << 2.0 << 0.055 << 10LL;
  QTest::newRow("long record") << 0.0 << 100.0 << 0.001 << 100001LL;
}

void TestResample::gridLength() {
  QFETCH(double, t0);
  QFETCH(double, tEnd);
  QFETCH(double, ts);
  QFETCH(qlonglong, count);
  const Eigen::VectorXd t = vec({t0, tEnd});
  Eigen::MatrixXd values(2, 1);
  values << 1.0, 2.0;
  auto grid = interpolateOnGrid(t, values, ts);
  QVERIFY2(grid.ok(), grid.ok() ? "" : grid.message().c_str());
  QCOMPARE(grid->rows(), static_cast<Eigen::Index>(count));
  QCOMPARE(grid->cols(), Eigen::Index{1});
  QCOMPARE((*grid)(0, 0), 1.0);
  // Never past the last sample: the last grid value lies within the data.
  QVERIFY((*grid)(grid->rows() - 1, 0) <= 2.0);
}

void TestResample::exactForLinearSignals() {
  Random random(41);
  Eigen::VectorXd t(200);
  t(0) = -1.0;
  for (Eigen::Index k = 1; k < t.size(); ++k)
    t(k) = t(k - 1) + random.uniform(0.001, 0.2);
  Eigen::MatrixXd values(t.size(), 2);
  values.col(0) = (4.0 - 2.5 * t.array()).matrix();
  values.col(1) = (0.5 * t.array() + 100.0).matrix();
  const double ts = 0.037;
  auto grid = interpolateOnGrid(t, values, ts);
  QVERIFY(grid.ok());
  QCOMPARE(grid->rows(), static_cast<Eigen::Index>(std::floor((t(t.size() - 1) - t(0)) / ts)) + 1);
  for (Eigen::Index k = 0; k < grid->rows(); ++k) {
    const double tk = t(0) + static_cast<double>(k) * ts;
    QVERIFY(std::abs((*grid)(k, 0) - (4.0 - 2.5 * tk)) <= 1e-12);
    QVERIFY(std::abs((*grid)(k, 1) - (0.5 * tk + 100.0)) <= 1e-12);
  }
}

void TestResample::keepsSamplesOnTheGrid() {
  // When every sample lies on the grid the values come back unchanged.
  const Eigen::VectorXd t = vec({0.0, 0.5, 1.0, 1.5, 2.0});
  Eigen::MatrixXd values(5, 1);
  values << 3.0, -1.0, 4.0, 1.0, -5.0;
  auto same = interpolateOnGrid(t, values, 0.5);
  QVERIFY(same.ok());
  QVERIFY(*same == values);
  // Halfway points are the means of their neighbours.
  auto fine = interpolateOnGrid(t, values, 0.25);
  QVERIFY(fine.ok());
  QCOMPARE(fine->rows(), Eigen::Index{9});
  Eigen::VectorXd expected(9);
  expected << 3.0, 1.0, -1.0, 1.5, 4.0, 2.5, 1.0, -2.0, -5.0;
  QVERIFY(*fine == Eigen::MatrixXd(expected));
}

void TestResample::sineWithinInterpolationBound_data() {
  QTest::addColumn<double>("tsOld");
  QTest::addColumn<double>("tsNew");
  QTest::addColumn<double>("frequency");
  QTest::newRow("0.1 s to 0.013 s, 0.5 Hz") << 0.1 << 0.013 << 0.5;
  QTest::newRow("0.055 s to 0.01 s, 1 Hz") << 0.055 << 0.01 << 1.0;
  QTest::newRow("0.05 s to 0.001 s, 2 Hz") << 0.05 << 0.001 << 2.0;
}

void TestResample::sineWithinInterpolationBound() {
  QFETCH(double, tsOld);
  QFETCH(double, tsNew);
  QFETCH(double, frequency);
  const double w = 2 * std::numbers::pi * frequency;
  const Eigen::Index n = 400;
  Eigen::VectorXd x(n);
  for (Eigen::Index k = 0; k < n; ++k)
    x(k) = std::sin(w * static_cast<double>(k) * tsOld);
  auto series = TimeSeries::create(tsOld, {{"u", "", x}}, {});
  QVERIFY(series.ok());
  auto fine = resample(*series, tsNew);
  QVERIFY(fine.ok());
  QCOMPARE(fine->ts(), tsNew);
  // Linear interpolation error over a step h is at most h^2 / 8 max|f''| = h^2 w^2 / 8.
  const double bound = tsOld * tsOld * w * w / 8.0 + 1e-12;
  double worst = 0.0;
  for (Eigen::Index k = 0; k < fine->size(); ++k) {
    const double error = std::abs(fine->u()(k) - std::sin(w * fine->time(k)));
    worst = std::max(worst, error);
    QVERIFY2(error <= bound, qPrintable(QString("k=%1: %2 > %3").arg(k).arg(error).arg(bound)));
  }
  // And the bound is nearly attained, so the test would notice a cruder interpolation.
  QVERIFY(worst >= 0.5 * bound);
}

void TestResample::interpolateRejects_data() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  QTest::addColumn<Eigen::VectorXd>("t");
  QTest::addColumn<qlonglong>("rows");
  QTest::addColumn<double>("ts");
  QTest::addColumn<QString>("expected");
  QTest::newRow("ts zero") << vec({0, 1, 2}) << 3LL << 0.0 << "sample time ts";
  QTest::newRow("ts negative") << vec({0, 1, 2}) << 3LL << -0.1 << "sample time ts";
  QTest::newRow("ts NaN") << vec({0, 1, 2}) << 3LL << nan << "sample time ts";
  QTest::newRow("one sample") << vec({0}) << 1LL << 0.1 << "at least two samples";
  QTest::newRow("no sample") << Eigen::VectorXd() << 0LL << 0.1 << "at least two samples";
  QTest::newRow("repeated time") << vec({0, 1, 1, 2}) << 4LL << 0.1 << "strictly increasing";
  QTest::newRow("decreasing time") << vec({0, 2, 1}) << 3LL << 0.1 << "strictly increasing";
  QTest::newRow("NaN time") << vec({0, nan, 2}) << 3LL << 0.1 << "not finite";
  QTest::newRow("rows differ") << vec({0, 1, 2}) << 2LL << 0.1 << "2 rows";
}

void TestResample::interpolateRejects() {
  QFETCH(Eigen::VectorXd, t);
  QFETCH(qlonglong, rows);
  QFETCH(double, ts);
  QFETCH(QString, expected);
  auto grid = interpolateOnGrid(t, Eigen::MatrixXd::Zero(rows, 2), ts);
  QVERIFY(!grid.ok());
  QVERIFY2(QString::fromStdString(grid.message()).contains(expected), grid.message().c_str());
  QVERIFY(isSentence(grid.message()));
}

// Zero-order hold on a jittered clock (issue 22, item 1): at each grid time the value of the last
// sample at or before it, in closed form for a ramp (2 + 3 t_j at that sample's time t_j) and a
// step (1 from the first sample after the switch); linear interpolation of the same ramp is the
// ramp itself, so the two differ exactly by 3 (t - t_j).
void TestResample::holdKeepsTheLastSample() {
  Random random(22);
  Eigen::VectorXd t(300);
  for (Eigen::Index k = 0; k < t.size(); ++k)
    t(k) = 0.05 * static_cast<double>(k) + (k == 0 ? 0.0 : random.uniform(-0.01, 0.01));
  const double tSwitch = 7.0;  // the step's samples: 1 from the first t >= 7 s
  Eigen::MatrixXd values(t.size(), 2);
  for (Eigen::Index k = 0; k < t.size(); ++k) {
    values(k, 0) = 2.0 + 3.0 * t(k);
    values(k, 1) = t(k) >= tSwitch ? 1.0 : 0.0;
  }
  const double ts = 0.033;
  auto held = holdOnGrid(t, values, ts);
  auto linear = interpolateOnGrid(t, values, ts);
  QVERIFY(held.ok() && linear.ok());
  QCOMPARE(held->rows(), linear->rows());
  QCOMPARE(held->rows(), static_cast<Eigen::Index>(std::floor((t(t.size() - 1) - t(0)) / ts)) + 1);
  for (Eigen::Index k = 0; k < held->rows(); ++k) {
    const double tk = t(0) + static_cast<double>(k) * ts;
    Eigen::Index j = 0;
    while (j + 1 < t.size() && t(j + 1) <= tk)
      ++j;
    QCOMPARE((*held)(k, 0), 2.0 + 3.0 * t(j));
    QCOMPARE((*held)(k, 1), t(j) >= tSwitch ? 1.0 : 0.0);
    QVERIFY(std::abs((*linear)(k, 0) - (*held)(k, 0) - 3.0 * (tk - t(j))) <= 1e-12);
  }
  // Samples on the grid come back unchanged, as with interpolation.
  const Eigen::VectorXd grid = vec({0.0, 0.5, 1.0, 1.5});
  Eigen::MatrixXd v(4, 1);
  v << 3.0, -1.0, 4.0, 1.0;
  auto same = holdOnGrid(grid, v, 0.5);
  QVERIFY(same.ok() && *same == v);
  auto finer = holdOnGrid(grid, v, 0.25);
  QVERIFY(finer.ok());
  Eigen::VectorXd expected(7);
  expected << 3.0, 3.0, -1.0, -1.0, 4.0, 4.0, 1.0;
  QVERIFY(*finer == Eigen::MatrixXd(expected));
}

void TestResample::holdRejects_data() {
  interpolateRejects_data();
}

void TestResample::holdRejects() {
  QFETCH(Eigen::VectorXd, t);
  QFETCH(qlonglong, rows);
  QFETCH(double, ts);
  QFETCH(QString, expected);
  auto grid = holdOnGrid(t, Eigen::MatrixXd::Zero(rows, 2), ts);
  QVERIFY(!grid.ok());
  QVERIFY2(QString::fromStdString(grid.message()).contains(expected), grid.message().c_str());
  QVERIFY(isSentence(grid.message()));
}

void TestResample::resampleKeepsDescription() {
  const TimeSeries series = rampSeries(21, 0.1, 3.0);  // 3.0 .. 5.0 s
  auto out = resample(series, 0.025);
  QVERIFY2(out.ok(), out.ok() ? "" : out.message().c_str());
  QCOMPARE(out->ts(), 0.025);
  QCOMPARE(out->t0(), 3.0);
  QCOMPARE(out->size(), Eigen::Index{81});
  QCOMPARE(out->metadata(), series.metadata());
  QCOMPARE(out->inputs().size(), std::size_t{1});
  QCOMPARE(out->outputs().size(), std::size_t{1});
  QCOMPARE(out->inputs()[0].name, std::string("u"));
  QCOMPARE(out->inputs()[0].unit, std::string("V"));
  QCOMPARE(out->outputs()[0].name, std::string("omega"));
  QCOMPARE(out->outputs()[0].unit, std::string("rev/min"));
  QVERIFY(out->time(out->size() - 1) <= series.time(series.size() - 1) + 1e-12);
  for (Eigen::Index k = 0; k < out->size(); ++k) {
    QVERIFY(std::abs(out->u()(k) - (2.0 + 3.0 * out->time(k))) <= 1e-12);
    QVERIFY(std::abs(out->y()(k) - 0.25 * static_cast<double>(k)) <= 1e-12);
  }
}

void TestResample::resampleToSameSampleTime() {
  const TimeSeries series = rampSeries(50, 0.055, 0.0);
  auto out = resample(series, 0.055);
  QVERIFY(out.ok());
  QCOMPARE(out->size(), series.size());
  QVERIFY((out->inputMatrix() - series.inputMatrix()).cwiseAbs().maxCoeff() <= 1e-12);
  QVERIFY((out->outputMatrix() - series.outputMatrix()).cwiseAbs().maxCoeff() <= 1e-12);
}

void TestResample::resampleCoarser() {
  const TimeSeries series = rampSeries(10, 0.1, 0.0);  // 0 .. 0.9 s
  auto out = resample(series, 0.25);                   // 0, 0.25, 0.5, 0.75
  QVERIFY(out.ok());
  QCOMPARE(out->size(), Eigen::Index{4});
  QVERIFY(std::abs(out->y()(3) - 7.5) <= 1e-12);
}

void TestResample::resampleRejects() {
  auto bad = resample(rampSeries(10, 0.1, 0.0), -0.1);
  QVERIFY(!bad.ok());
  QVERIFY(QString::fromStdString(bad.message()).contains("sample time ts"));
  QVERIFY(isSentence(bad.message()));
  auto one = resample(rampSeries(1, 0.1, 0.0), 0.05);
  QVERIFY(!one.ok());
  QVERIFY(QString::fromStdString(one.message()).contains("at least two samples"));
  QVERIFY(isSentence(one.message()));
  auto empty = resample(TimeSeries(), 0.05);
  QVERIFY(!empty.ok());
}

void TestResample::selectTimeRange_data() {
  const double inf = std::numeric_limits<double>::infinity();
  QTest::addColumn<double>("tBegin");
  QTest::addColumn<double>("tEnd");
  QTest::addColumn<qlonglong>("first");
  QTest::addColumn<qlonglong>("count");
  // The series: 11 samples at 1.0, 1.1, ..., 2.0 s (as 1.0 + k * 0.1).
  QTest::newRow("inner, bounds on samples") << 1.2 << 1.5 << 2LL << 4LL;
  // 1.0 + 7 * 0.1 = 1.7000000000000002 > 1.7: still inside, as an end or a single sample.
  QTest::newRow("end below sample by rounding") << 1.5 << 1.7 << 5LL << 3LL;
  QTest::newRow("single sample by rounding") << 1.7 << 1.7 << 7LL << 1LL;
  QTest::newRow("begin below sample by rounding") << 1.7 << 1.8 << 7LL << 2LL;
  QTest::newRow("bounds between samples") << 1.25 << 1.75 << 3LL << 5LL;
  QTest::newRow("whole") << 1.0 << 2.0 << 0LL << 11LL;
  QTest::newRow("wider than series") << -5.0 << 10.0 << 0LL << 11LL;
  QTest::newRow("infinite") << -inf << inf << 0LL << 11LL;
  QTest::newRow("first sample") << 0.0 << 1.0 << 0LL << 1LL;
  QTest::newRow("last sample") << 2.0 << 3.0 << 10LL << 1LL;
}

void TestResample::selectTimeRange() {
  QFETCH(double, tBegin);
  QFETCH(double, tEnd);
  QFETCH(qlonglong, first);
  QFETCH(qlonglong, count);
  const TimeSeries series = rampSeries(11, 0.1, 1.0);
  auto part = airmotor::selectTimeRange(series, tBegin, tEnd);
  QVERIFY2(part.ok(), part.ok() ? "" : part.message().c_str());
  QCOMPARE(part->size(), static_cast<Eigen::Index>(count));
  QCOMPARE(part->t0(), series.time(first));
  QCOMPARE(part->ts(), series.ts());
  QCOMPARE(part->metadata(), series.metadata());
  QVERIFY(part->u() == series.u().segment(first, count));
  QVERIFY(part->y() == series.y().segment(first, count));
}

void TestResample::selectTimeRangeRejects_data() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  QTest::addColumn<double>("tBegin");
  QTest::addColumn<double>("tEnd");
  QTest::addColumn<QString>("expected");
  QTest::newRow("between two samples") << 1.21 << 1.29 << "No sample lies";
  QTest::newRow("before the series") << 0.0 << 0.9 << "No sample lies";
  QTest::newRow("after the series") << 2.1 << 3.0 << "No sample lies";
  QTest::newRow("reversed") << 1.5 << 1.2 << "tBegin";
  QTest::newRow("NaN begin") << nan << 1.2 << "NaN";
  QTest::newRow("NaN end") << 1.0 << nan << "NaN";
}

void TestResample::selectTimeRangeRejects() {
  QFETCH(double, tBegin);
  QFETCH(double, tEnd);
  QFETCH(QString, expected);
  auto part = airmotor::selectTimeRange(rampSeries(11, 0.1, 1.0), tBegin, tEnd);
  QVERIFY(!part.ok());
  QVERIFY2(QString::fromStdString(part.message()).contains(expected), part.message().c_str());
  QVERIFY(isSentence(part.message()));
}

void TestResample::selectTimeRangeOfEmptySeries() {
  auto part = airmotor::selectTimeRange(TimeSeries(), 0.0, 1.0);
  QVERIFY(!part.ok());
  QVERIFY2(QString::fromStdString(part.message()).contains("empty"), part.message().c_str());
  QVERIFY(isSentence(part.message()));
}

QTEST_APPLESS_MAIN(TestResample)
#include "test_resample.moc"
