// Amplitude coverage (signal/coverage.h; issue 19): where a training record's values lay, and
// the share of a run spent elsewhere.
#include <QtTest>
#include <cmath>

#include "signal/coverage.h"

using namespace airmotor;

namespace {

// A PRBS-like record: u only at -850 and -650 counts, y spread over 0 .. 380.
TimeSeries twoLevelRecord() {
  const Eigen::Index n = 1000;
  Eigen::VectorXd u(n), y(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    u[k] = (k / 25) % 2 ? -850.0 : -650.0;
    y[k] = 380.0 * double(k % 100) / 99.0;
  }
  return TimeSeries::create(0.055, {{"u", "counts", u}}, {{"y", "rev/min", y}}).value();
}

}  // namespace

class TestCoverage : public QObject {
  Q_OBJECT

 private slots:
  void histogramsByHand() {
    const TrainingCoverage c = TrainingCoverage::of(twoLevelRecord());
    QCOMPARE(int(c.inputs.size()), 1);
    QCOMPARE(c.inputs[0].min, -850.0);
    QCOMPARE(c.inputs[0].max, -650.0);
    QCOMPARE(int(c.inputs[0].counts.size()), TrainingCoverage::kBins);
    QCOMPARE(c.inputs[0].counts.front(), 500LL);  // -850
    QCOMPARE(c.inputs[0].counts.back(), 500LL);   // -650: the top edge is in the last bin
    for (int b = 1; b + 1 < TrainingCoverage::kBins; ++b)
      QCOMPARE(c.inputs[0].counts[std::size_t(b)], 0LL);
    QCOMPARE(c.output.total(), 1000LL);
    QVERIFY(c.validate().empty());
  }

  // The truth: a run held at a constant input outside the training data is outside for
  // its whole length (share 1), one held where the data was is inside (share 0).
  void constantInputsInsideAndOutside_data() {
    QTest::addColumn<double>("u");
    QTest::addColumn<double>("y");
    QTest::addColumn<double>("share");
    QTest::newRow("beyond the range") << -900.0 << 100.0 << 1.0;
    QTest::newRow("between the two levels") << -700.0 << 100.0 << 1.0;
    QTest::newRow("at a level") << -650.0 << 100.0 << 0.0;
    QTest::newRow("output beyond its range") << -650.0 << 500.0 << 1.0;
  }
  void constantInputsInsideAndOutside() {
    QFETCH(double, u);
    QFETCH(double, y);
    QFETCH(double, share);
    const TrainingCoverage c = TrainingCoverage::of(twoLevelRecord());
    QCOMPARE(
        c.outsideShare(Eigen::MatrixXd::Constant(364, 1, u), Eigen::VectorXd::Constant(364, y)),
        share);
  }

  void aMixedRunCountsItsShare() {
    const TrainingCoverage c = TrainingCoverage::of(twoLevelRecord());
    Eigen::MatrixXd u(4, 1);
    u << -650, -700, -850, std::nan("");
    const Eigen::VectorXd y = Eigen::VectorXd::Constant(4, 100.0);
    QCOMPARE(c.outsideShare(u, y), 0.5);  // -700 and the NaN
    QVERIFY(std::isnan(TrainingCoverage{}.outsideShare(u, y)));
  }
};

QTEST_APPLESS_MAIN(TestCoverage)
#include "test_coverage.moc"
