// Tests of MinMaxScaling and Normalisation against closed forms and MATLAB's mapminmax.

#include <QTest>
#include <cctype>
#include <cmath>
#include <limits>
#include <string>

#include "common/random.h"
#include "signal/normalisation.h"
#include "test_support.h"

using airmotor::test::isSentence;
using airmotor::test::kEps;
using airmotor::test::vec;

using airmotor::Channel;
using airmotor::MinMaxScaling;
using airmotor::Normalisation;
using airmotor::Random;
using airmotor::TimeSeries;

namespace {

Eigen::VectorXd randomVector(Random& random, Eigen::Index n, double lo, double hi) {
  Eigen::VectorXd v(n);
  for (Eigen::Index k = 0; k < n; ++k)
    v(k) = random.uniform(lo, hi);
  return v;
}

TimeSeries makeSeries(Random& random, Eigen::Index n) {
  auto made = TimeSeries::create(0.055,
                                 {{"u", "V", randomVector(random, n, -5.0, 5.0)},
                                  {"p", "bar", randomVector(random, n, 1.0, 6.0)}},
                                 {{"omega", "rev/min", randomVector(random, n, 0.0, 3000.0)}}, 2.5);
  Q_ASSERT(made.ok());
  return made->withMetadata("source", "test");
}

}  // namespace

class TestNormalisation : public QObject {
  Q_OBJECT

 private slots:
  void closedForm_data();
  void closedForm();
  void matchesFormulaOnRandomData();
  void extremesAreExact();
  void roundTripOnRandomData();
  void gain();
  void constantChannelPassesThrough();
  void nearlyConstantChannelPassesThrough();
  void matlabDocumentationExample();
  void normalisationKeepsEverythingButValues();
  void normalisationRoundTrip();
  void normalisationAppliesFittedParameters();
  void normalisationRejectsChannelCounts_data();
  void normalisationRejectsChannelCounts();
};

void TestNormalisation::closedForm_data() {
  QTest::addColumn<Eigen::VectorXd>("x");
  QTest::addColumn<double>("yMin");
  QTest::addColumn<double>("yMax");
  QTest::addColumn<Eigen::VectorXd>("expected");
  QTest::newRow("[-1,1]") << vec({0, 5, 10}) << -1.0 << 1.0 << vec({-1, 0, 1});
  QTest::newRow("[0,1]") << vec({0, 5, 10}) << 0.0 << 1.0 << vec({0, 0.5, 1});
  QTest::newRow("unordered") << vec({10, 0, 2.5, 5}) << -1.0 << 1.0 << vec({1, -1, -0.5, 0});
  QTest::newRow("negative x") << vec({-4, -2, 0}) << 0.0 << 1.0 << vec({0, 0.5, 1});
  QTest::newRow("[-5,5]") << vec({-850, -750, -650}) << -5.0 << 5.0 << vec({-5, 0, 5});
  QTest::newRow("[2,6]") << vec({1, 2, 3, 5}) << 2.0 << 6.0 << vec({2, 3, 4, 6});
}

void TestNormalisation::closedForm() {
  QFETCH(Eigen::VectorXd, x);
  QFETCH(double, yMin);
  QFETCH(double, yMax);
  QFETCH(Eigen::VectorXd, expected);
  const MinMaxScaling s = MinMaxScaling::fit(x, yMin, yMax);
  QCOMPARE(s.xMin, x.minCoeff());
  QCOMPARE(s.xMax, x.maxCoeff());
  QCOMPARE(s.yMin, yMin);
  QCOMPARE(s.yMax, yMax);
  const Eigen::VectorXd y = s.apply(x);
  QCOMPARE(y.size(), x.size());
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    QVERIFY2(std::abs(y(k) - expected(k)) <= 4 * kEps * std::abs(yMax - yMin),
             qPrintable(QString("k=%1: %2 vs %3").arg(k).arg(y(k), 0, 'g', 17).arg(expected(k))));
    QVERIFY(std::abs(s.invert(y)(k) - x(k)) <= 4 * kEps * x.cwiseAbs().maxCoeff());
  }
}

void TestNormalisation::matchesFormulaOnRandomData() {
  Random random(11);
  for (int trial = 0; trial < 50; ++trial) {
    const double offset = random.uniform(-1e3, 1e3);
    const double scale = std::pow(10.0, random.uniform(-3.0, 3.0));
    const Eigen::VectorXd x = randomVector(random, 200, offset - scale, offset + scale);
    const double yMin = random.uniform(-2.0, 0.0);
    const double yMax = yMin + random.uniform(0.5, 3.0);
    const MinMaxScaling s = MinMaxScaling::fit(x, yMin, yMax);
    const double xRange = s.xMax - s.xMin;
    for (Eigen::Index k = 0; k < x.size(); ++k) {
      // mapminmax's algorithm line: y = (ymax-ymin)*(x-xmin)/(xmax-xmin) + ymin.
      const double formula = (yMax - yMin) * (x(k) - s.xMin) / xRange + yMin;
      QVERIFY(std::abs(s.apply(x(k)) - formula) <= 8 * kEps * (std::abs(yMin) + std::abs(yMax)));
    }
  }
}

void TestNormalisation::extremesAreExact() {
  Random random(12);
  for (int trial = 0; trial < 200; ++trial) {
    const double offset = random.uniform(-1e4, 1e4);
    const double scale = std::pow(10.0, random.uniform(-4.0, 4.0));
    const Eigen::VectorXd x = randomVector(random, 50, offset - scale, offset + scale);
    const double yMin = random.uniform(-3.0, 1.0);
    const double yMax = yMin + random.uniform(0.1, 5.0);
    const MinMaxScaling s = MinMaxScaling::fit(x, yMin, yMax);
    QCOMPARE(s.apply(s.xMin), yMin);
    QCOMPARE(s.apply(s.xMax), yMax);
    QCOMPARE(s.invert(yMin), s.xMin);
    QCOMPARE(s.invert(yMax), s.xMax);
    const Eigen::VectorXd y = s.apply(x);
    QCOMPARE(y.minCoeff(), yMin);
    QCOMPARE(y.maxCoeff(), yMax);
    // Exactness means ==, not QCOMPARE's fuzzy comparison of doubles.
    QVERIFY(y.minCoeff() == yMin && y.maxCoeff() == yMax);
    QVERIFY(s.invert(yMin) == s.xMin && s.invert(yMax) == s.xMax);
  }
  // The defaults and an interval that is not exactly representable.
  const MinMaxScaling s = MinMaxScaling::fit(vec({0.1, 0.7, 0.3}), 0.1, 0.3);
  QVERIFY(s.apply(0.1) == 0.1);
  QVERIFY(s.apply(0.7) == 0.3);
}

void TestNormalisation::roundTripOnRandomData() {
  Random random(13);
  for (int trial = 0; trial < 100; ++trial) {
    const double offset = random.uniform(-1e5, 1e5);
    const double scale = std::pow(10.0, random.uniform(-5.0, 5.0));
    const Eigen::VectorXd x = randomVector(random, 100, offset - scale, offset + scale);
    const MinMaxScaling s = MinMaxScaling::fit(x, -1.0, 1.0);
    const Eigen::VectorXd back = s.invert(s.apply(x));
    const double ulp = kEps * std::max(std::abs(s.xMin), std::abs(s.xMax));
    for (Eigen::Index k = 0; k < x.size(); ++k)
      QVERIFY2(std::abs(back(k) - x(k)) <= 4 * ulp,
               qPrintable(QString("trial %1 k %2: off by %3 ulps")
                              .arg(trial)
                              .arg(k)
                              .arg(std::abs(back(k) - x(k)) / ulp)));
    // New data beyond the fitted range (the test half) also comes back.
    const Eigen::VectorXd wider = randomVector(random, 20, offset - 2 * scale, offset + 2 * scale);
    const Eigen::VectorXd wideBack = s.invert(s.apply(wider));
    for (Eigen::Index k = 0; k < wider.size(); ++k)
      QVERIFY(std::abs(wideBack(k) - wider(k)) <= 8 * ulp + 8 * kEps * std::abs(wider(k)));
  }
}

void TestNormalisation::gain() {
  QCOMPARE(MinMaxScaling::fit(vec({0, 5, 10})).gain(), 0.2);
  QCOMPARE(MinMaxScaling::fit(vec({-1, 3}), 0.0, 1.0).gain(), 0.25);
  QCOMPARE(MinMaxScaling{}.gain(), 1.0);
  QCOMPARE(MinMaxScaling{}.apply(0.37), 0.37);
}

// Since Neural Network Toolbox 7, +mapminmax/create.m sets gain(fix) = 1 and xoffset(fix) = ymin
// for constant rows, and apply computes (x - xoffset) .* gain + ymin: the row passes unchanged.
void TestNormalisation::constantChannelPassesThrough() {
  const MinMaxScaling s = MinMaxScaling::fit(Eigen::VectorXd::Constant(20, 3.5));
  QCOMPARE(s.xMin, 3.5);
  QCOMPARE(s.xMax, 3.5);
  QCOMPARE(s.gain(), 1.0);
  for (double x : {3.5, 0.0, -2.0, 1e6}) {
    QCOMPARE(s.apply(x), x);
    QCOMPARE(s.invert(x), x);
  }
  const Eigen::VectorXd y = s.apply(Eigen::VectorXd::Constant(5, 3.5));
  QVERIFY(y.allFinite());
  QVERIFY((y.array() == 3.5).all());
  // With a custom range too, and for a constant zero channel.
  const MinMaxScaling z = MinMaxScaling::fit(Eigen::VectorXd::Zero(3), 0.0, 1.0);
  QCOMPARE(z.gain(), 1.0);
  QCOMPARE(z.apply(0.0), 0.0);
  QCOMPARE(z.apply(0.25), 0.25);
}

void TestNormalisation::nearlyConstantChannelPassesThrough() {
  // A range of 2 ulps of 1 gives a gain above mapminmax's 1e14 limit.
  const double x1 = 1.0 + 2 * kEps;
  const MinMaxScaling s = MinMaxScaling::fit(vec({1.0, x1}));
  QCOMPARE(s.gain(), 1.0);
  QCOMPARE(s.apply(x1), x1);
  // A range of 1e-13 is a gain of 2e13, still scaled.
  const MinMaxScaling t = MinMaxScaling::fit(vec({0.0, 1e-13}));
  QVERIFY(std::abs(t.gain() - 2e13) <= 1e13 * 1e-12);
  QCOMPARE(t.apply(1e-13), 1.0);
}

// The example of mapminmax's help text, rows as channels: x1 = [1 2 4; 1 1 1; 3 2 2; 0 0 0],
// then x2 = [5 2 3; 1 1 1; 6 7 3; 0 0 0] through the settings of x1. Expected values follow
// from the formula by hand; constant rows pass through (NNT 7 behaviour).
void TestNormalisation::matlabDocumentationExample() {
  const Eigen::VectorXd x1[] = {vec({1, 2, 4}), vec({1, 1, 1}), vec({3, 2, 2}), vec({0, 0, 0})};
  const Eigen::VectorXd x2[] = {vec({5, 2, 3}), vec({1, 1, 1}), vec({6, 7, 3}), vec({0, 0, 0})};
  const Eigen::VectorXd y1[] = {vec({-1, -1.0 / 3, 1}), vec({1, 1, 1}), vec({1, -1, -1}),
                                vec({0, 0, 0})};
  const Eigen::VectorXd y2[] = {vec({5.0 / 3, -1.0 / 3, 1.0 / 3}), vec({1, 1, 1}), vec({7, 9, 1}),
                                vec({0, 0, 0})};
  for (int row = 0; row < 4; ++row) {
    const MinMaxScaling s = MinMaxScaling::fit(x1[row]);
    const Eigen::VectorXd a = s.apply(x1[row]);
    const Eigen::VectorXd b = s.apply(x2[row]);
    for (Eigen::Index k = 0; k < 3; ++k) {
      QVERIFY2(std::abs(a(k) - y1[row](k)) <= 8 * kEps, qPrintable(QString("row %1").arg(row)));
      QVERIFY2(std::abs(b(k) - y2[row](k)) <= 32 * kEps, qPrintable(QString("row %1").arg(row)));
    }
    const Eigen::VectorXd x1Again = s.invert(a);
    for (Eigen::Index k = 0; k < 3; ++k)
      QVERIFY(std::abs(x1Again(k) - x1[row](k)) <= 8 * kEps);
  }
}

void TestNormalisation::normalisationKeepsEverythingButValues() {
  Random random(21);
  const TimeSeries series = makeSeries(random, 300);
  const Normalisation n = Normalisation::fit(series, 0.0, 1.0);
  QCOMPARE(n.inputs.size(), std::size_t{2});
  QCOMPARE(n.outputs.size(), std::size_t{1});
  auto scaled = n.apply(series);
  QVERIFY2(scaled.ok(), scaled.ok() ? "" : scaled.message().c_str());
  QCOMPARE(scaled->ts(), series.ts());
  QCOMPARE(scaled->t0(), series.t0());
  QCOMPARE(scaled->size(), series.size());
  QCOMPARE(scaled->metadata(), series.metadata());
  for (std::size_t i = 0; i < 2; ++i) {
    QCOMPARE(scaled->inputs()[i].name, series.inputs()[i].name);
    QCOMPARE(scaled->inputs()[i].unit, series.inputs()[i].unit);
    QVERIFY(scaled->u(i).minCoeff() == 0.0 && scaled->u(i).maxCoeff() == 1.0);
    QCOMPARE(n.inputs[i].xMin, series.u(i).minCoeff());
    QCOMPARE(n.inputs[i].xMax, series.u(i).maxCoeff());
  }
  QCOMPARE(scaled->outputs()[0].name, std::string("omega"));
  QCOMPARE(scaled->outputs()[0].unit, std::string("rev/min"));
  QVERIFY(scaled->y().minCoeff() == 0.0 && scaled->y().maxCoeff() == 1.0);
}

void TestNormalisation::normalisationRoundTrip() {
  Random random(22);
  const TimeSeries series = makeSeries(random, 500);
  const Normalisation n = Normalisation::fit(series);
  auto scaled = n.apply(series);
  QVERIFY(scaled.ok());
  auto back = n.invert(*scaled);
  QVERIFY(back.ok());
  QCOMPARE(back->metadata(), series.metadata());
  QCOMPARE(back->t0(), series.t0());
  const Eigen::MatrixXd du = back->inputMatrix() - series.inputMatrix();
  const Eigen::MatrixXd dy = back->outputMatrix() - series.outputMatrix();
  QVERIFY(du.cwiseAbs().maxCoeff() <= 4 * kEps * 6.0);
  QVERIFY(dy.cwiseAbs().maxCoeff() <= 4 * kEps * 3000.0);
}

void TestNormalisation::normalisationAppliesFittedParameters() {
  Random random(23);
  const TimeSeries estimation = makeSeries(random, 200);
  const TimeSeries test = makeSeries(random, 50);
  const Normalisation n = Normalisation::fit(estimation);
  auto scaled = n.apply(test);
  QVERIFY(scaled.ok());
  for (Eigen::Index k = 0; k < test.size(); ++k) {
    QCOMPARE(scaled->u(1)(k), n.inputs[1].apply(test.u(1)(k)));
    QCOMPARE(scaled->y(0)(k), n.outputs[0].apply(test.y(0)(k)));
  }
}

void TestNormalisation::normalisationRejectsChannelCounts_data() {
  QTest::addColumn<int>("inputs");
  QTest::addColumn<int>("outputs");
  QTest::addColumn<QString>("expected");
  QTest::newRow("fewer inputs") << 1 << 1 << "1 input channels";
  QTest::newRow("more inputs") << 3 << 1 << "3 input channels";
  QTest::newRow("no outputs") << 2 << 0 << "0 output channels";
  QTest::newRow("more outputs") << 2 << 2 << "2 output channels";
}

void TestNormalisation::normalisationRejectsChannelCounts() {
  QFETCH(int, inputs);
  QFETCH(int, outputs);
  QFETCH(QString, expected);
  Random random(24);
  const Normalisation n = Normalisation::fit(makeSeries(random, 10));
  std::vector<Channel> in, out;
  // Names built with append(): GCC 12 warns falsely (-Wrestrict) on "u" + std::to_string(i).
  for (int i = 0; i < inputs; ++i)
    in.push_back({std::string("u").append(std::to_string(i)), "", randomVector(random, 10, 0, 1)});
  for (int i = 0; i < outputs; ++i)
    out.push_back({std::string("y").append(std::to_string(i)), "", randomVector(random, 10, 0, 1)});
  auto other = TimeSeries::create(0.055, in, out);
  QVERIFY(other.ok());
  for (const auto& result : {n.apply(*other), n.invert(*other)}) {
    QVERIFY(!result.ok());
    QVERIFY2(QString::fromStdString(result.message()).contains(expected), result.message().c_str());
    QVERIFY(QString::fromStdString(result.message()).contains("fitted on"));
    QVERIFY(isSentence(result.message()));
  }
}

QTEST_APPLESS_MAIN(TestNormalisation)
#include "test_normalisation.moc"
