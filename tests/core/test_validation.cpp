// validateSet / validateModel's verdicts (issue 18, item 2, "Verdicts for free runs that are not
// predictions"): a free run that is not finite or leaves the estimation part's output range
// widened by one span on either side is flagged diverged and fails every correlation test with
// the reason; an ARX model reports its poles and whether it is stable; a good model is not
// flagged.

#include <QTest>
#include <cmath>
#include <complex>
#include <limits>
#include <string>

#include "common/random.h"
#include "model/arx.h"
#include "validate/validation.h"

using namespace airmotor;

namespace {

// A record of the stable system y(k) = 1.5 y(k-1) - 0.7 y(k-2) + 0.5 u(k-1) + 0.3 u(k-2) + c
// (poles 0.75 +- 0.371i) around 96 (a temperature in degC, as in the issue), driven by a white
// input in [0, 1), with equation noise of amplitude `noise`; `shift` is added to y after.
TimeSeries record(Eigen::Index n, std::uint64_t seed, double noise, double shift = 0.0) {
  Random random(seed);
  Eigen::VectorXd u(n), y(n);
  const double c = 96.0 * (1.0 - 1.5 + 0.7) - 0.8 * 0.5;  // steady state 96 at u = 0.5
  for (Eigen::Index k = 0; k < n; ++k) {
    u(k) = random.uniform();
    y(k) = k < 2 ? 96.0
                 : 1.5 * y(k - 1) - 0.7 * y(k - 2) + 0.5 * u(k - 1) + 0.3 * u(k - 2) + c +
                       noise * random.uniform(-1.0, 1.0);
  }
  y.array() += shift;
  auto made = TimeSeries::create(0.1, {{"u", "V", u}}, {{"y", "degC", y}});
  Q_ASSERT(made.ok());
  return *made;
}

// The ARX model y(k) = a y(k-1) + b u(k-1) + c in the normalised units of `estimation`.
ArxModel firstOrder(const TimeSeries& estimation, double a, double b, double c) {
  Eigen::VectorXd theta(3);
  theta << a, b, c;
  auto m = ArxModel::fromParts({1, 1, 1, 1}, Normalisation::fit(estimation), theta);
  Q_ASSERT(m.ok());
  return *m;
}

// The static model y(k) = level, whatever u: ny 0, nu 1, nk 0, b = 0 and c the level in the
// normalised units of `estimation`.
ArxModel constantAt(const TimeSeries& estimation, double level) {
  const Normalisation n = Normalisation::fit(estimation);
  Eigen::VectorXd theta(2);
  theta << 0.0, n.outputs[0].apply(level);
  auto m = ArxModel::fromParts({0, 1, 0, 1}, n, theta);
  Q_ASSERT(m.ok());
  return *m;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Every test of the suite failed, with a sentence saying why.
bool allFailedWithReason(const CorrelationSuite& suite) {
  for (std::size_t i = 0; i < suite.tests.size(); ++i) {
    const CorrelationTest& t = suite.tests[i];
    if (t.pass || t.failedBecause.empty() || t.kind != static_cast<CorrelationKind>(i))
      return false;
    if (!contains(t.failedBecause, "diverged")) return false;
  }
  return true;
}

bool noneOverruled(const CorrelationSuite& suite) {
  for (const CorrelationTest& t : suite.tests)
    if (!t.failedBecause.empty()) return false;
  return true;
}

}  // namespace

class TestValidation : public QObject {
  Q_OBJECT

 private slots:
  void widenedRangeIsOneSpanEitherSide() {
    Eigen::VectorXd y(4);
    y << 93.0, 100.0, std::nan(""), 95.0;
    const OutputRange r = OutputRange::widenedOf(y);
    QCOMPARE(r.low, 86.0);
    QCOMPARE(r.high, 107.0);
    QVERIFY(r.contains(86.0) && r.contains(107.0));
    QVERIFY(!r.contains(std::nextafter(107.0, 200.0)) && !r.contains(85.999));
    QVERIFY(!r.contains(std::nan("")));
    // A constant output has no scale: only a non-finite run can diverge.
    const OutputRange flat = OutputRange::widenedOf(Eigen::VectorXd::Constant(5, 3.0));
    QVERIFY(flat.contains(-1e300) && flat.contains(1e300));
    ValidationOptions o;
    o.freeRunRange = OutputRange{1.0, 0.0};
    QVERIFY(!o.validate().empty());
  }

  void unstableArxFreeRunDivergesAndFailsEveryTest() {
    // y(k) = 1.2 y(k-1) + u(k-1) in normalised units: the pole 1.2, a free run that grows as
    // 1.2^k (finite over 400 samples: about 1e31 at most) while one step ahead stays near y.
    const TimeSeries estimation = record(400, 1, 0.05);
    const TimeSeries test = record(400, 2, 0.05);
    const ArxModel model = firstOrder(estimation, 1.2, 1.0, 0.0);
    Result<ModelValidation> v = validateModel(model, estimation, test);
    QVERIFY(v.ok());
    QVERIFY(v->poles.has_value());
    QCOMPARE(v->poles->poles.size(), std::size_t(1));
    QVERIFY(std::abs(v->poles->poles[0] - std::complex<double>(1.2, 0.0)) <= 1e-12);
    QVERIFY(!v->poles->stable);
    QVERIFY(contains(v->poles->verdict, "unstable") && contains(v->poles->verdict, "1.2"));
    QVERIFY(v->anyDiverged());

    // The range, computed here from the estimation record: [ymin - span, ymax + span].
    const double lo = estimation.y().minCoeff(), hi = estimation.y().maxCoeff();
    const double low = lo - (hi - lo), high = hi + (hi - lo);
    for (const SetValidation* set : {&v->estimation, &v->test}) {
      const PredictionValidation& mpo = set->mpo;
      QVERIFY(mpo.ok());  // finite: the metrics are there, and huge
      QVERIFY(mpo.diverged);
      QVERIFY(mpo.prediction.allFinite());
      Eigen::Index first = set->from;
      while (first < mpo.prediction.size() && mpo.prediction(first) >= low &&
             mpo.prediction(first) <= high)
        ++first;
      QVERIFY2(contains(mpo.verdict, "at sample " + std::to_string(first) + " "),
               mpo.verdict.c_str());
      QVERIFY(mpo.metrics.rmse > 1e6 * (hi - lo));
      QVERIFY(allFailedWithReason(mpo.tests));
      QVERIFY(!mpo.tests.allPass());
      // The values were computed all the same (the plots show them).
      QCOMPARE(mpo.tests.test(CorrelationKind::Ue).values.size(), std::size_t(41));
      // One step ahead it is no prediction to be proud of, but it did not diverge.
      QVERIFY(set->osa.ok() && !set->osa.diverged && set->osa.verdict.empty());
      QVERIFY(noneOverruled(set->osa.tests));
    }
  }

  void nonFiniteFreeRunDivergesAndFailsEveryTest() {
    // The pole 1000: the free run overflows to infinity within ~110 samples.
    const TimeSeries estimation = record(400, 3, 0.05);
    const ArxModel model = firstOrder(estimation, 1000.0, 1.0, 0.0);
    Result<ModelValidation> v = validateModel(model, estimation, record(400, 4, 0.05));
    QVERIFY(v.ok());
    for (const SetValidation* set : {&v->estimation, &v->test}) {
      QVERIFY(!set->mpo.ok());
      QVERIFY(contains(set->mpo.error, "not finite"));
      QVERIFY(set->mpo.diverged);
      QCOMPARE(set->mpo.verdict, set->mpo.error);
      QVERIFY(allFailedWithReason(set->mpo.tests));
      QVERIFY(set->mpo.tests.tests[0].values.empty());
    }
    QVERIFY(!v->poles->stable);
  }

  void rangeIsTheEstimationPartsWidenedByOneSpan() {
    const TimeSeries estimation = record(400, 5, 0.05);
    const double lo = estimation.y().minCoeff(), hi = estimation.y().maxCoeff();
    const double span = hi - lo;
    const auto mpoOf = [&](double level, const TimeSeries& test) {
      Result<ModelValidation> v = validateModel(constantAt(estimation, level), estimation, test);
      Q_ASSERT(v.ok());
      return std::pair{v->estimation.mpo, v->test.mpo};
    };
    // Just inside and just outside the widened range, above and below, on the estimation part.
    QVERIFY(!mpoOf(hi + 0.99 * span, estimation).first.diverged);
    QVERIFY(!mpoOf(lo - 0.99 * span, estimation).first.diverged);
    const auto above = mpoOf(hi + 1.01 * span, estimation).first;
    QVERIFY(above.diverged && above.ok());
    QVERIFY(allFailedWithReason(above.tests));
    QVERIFY(mpoOf(lo - 1.01 * span, estimation).first.diverged);
    // The test part is judged by the estimation part's range, not its own: a test record three
    // spans higher, predicted at its own level, is outside; one predicted inside the estimation
    // range is not flagged, however badly it fits.
    const TimeSeries higher = record(400, 6, 0.05, 3.0 * span);
    const double itsLevel = higher.y().mean();
    QVERIFY(itsLevel > hi + 1.5 * span);
    QVERIFY(mpoOf(itsLevel, higher).second.diverged);
    const auto inside = mpoOf(hi + 0.5 * span, higher).second;
    QVERIFY(!inside.diverged && inside.verdict.empty() && noneOverruled(inside.tests));
    // validateSet alone judges by its record's own range.
    Result<SetValidation> alone = validateSet(constantAt(estimation, itsLevel), higher);
    QVERIFY(alone.ok());
    QVERIFY(!alone->mpo.diverged);
  }

  void goodModelIsNotFlagged() {
    // ARX fitted on the true structure: stable, its poles the system's, nothing diverged.
    const TimeSeries estimation = record(1000, 7, 0.05);
    const TimeSeries test = record(1000, 8, 0.05);
    auto fitted = ArxModel::fit({2, 2, 1, 1}, estimation);
    QVERIFY(fitted.ok());
    Result<ModelValidation> v = validateModel(*fitted, estimation, test);
    QVERIFY(v.ok());
    QVERIFY(!v->anyDiverged());
    for (const PredictionValidation* p :
         {&v->estimation.osa, &v->estimation.mpo, &v->test.osa, &v->test.mpo}) {
      QVERIFY(p->ok() && !p->diverged && p->verdict.empty());
      QVERIFY(noneOverruled(p->tests));
    }
    QVERIFY(v->poles && v->poles->stable && v->poles->verdict.empty());
    QCOMPARE(v->poles->poles.size(), std::size_t(2));
    const std::complex<double> truth(0.75, std::sqrt(0.7 - 0.75 * 0.75));
    QVERIFY(std::abs(v->poles->poles[0] - truth) < 0.02);
    QVERIFY(std::abs(v->poles->poles[1] - std::conj(truth)) < 0.02);
    // With the equation error white, the free run follows the record closely.
    QVERIFY(v->test.mpo.metrics.fitPercent > 80.0);
  }
};

QTEST_APPLESS_MAIN(TestValidation)
#include "test_validation.moc"
