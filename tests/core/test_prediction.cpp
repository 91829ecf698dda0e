// Tests of predictAhead (k-step-ahead prediction) against independent truths: horizon 1 is the
// one-step-ahead prediction and a horizon past the record the free run, for every model kind; an
// ARX model's k-step predictor worked out by hand from its difference equation; a fresh stepper
// per prediction (the definition, without the carried state an Elman stepper reuses); and the
// horizon list's parser.

#include <QTest>
#include <cmath>
#include <memory>
#include <vector>

#include "common/random.h"
#include "model/arx.h"
#include "test_models.h"
#include "validate/prediction.h"

using namespace airmotor;
using airmotor::test::Kind;
using airmotor::test::kindName;
using airmotor::test::makeModel;
using airmotor::test::plantRecord;

Q_DECLARE_METATYPE(Kind)

namespace {

// max |a(k) - b(k)| over k >= from, relative to max(1, max |b(k)|).
double relativeDifference(const Eigen::VectorXd& a, const Eigen::VectorXd& b, Eigen::Index from) {
  const Eigen::Index n = b.size() - from;
  const double scale = std::max(1.0, b.tail(n).cwiseAbs().maxCoeff());
  return (a.tail(n) - b.tail(n)).cwiseAbs().maxCoeff() / scale;
}

}  // namespace

class TestPrediction : public QObject {
  Q_OBJECT

 private slots:
  void theEndsAreOneStepAheadAndTheFreeRun_data() {
    QTest::addColumn<Kind>("kind");
    QTest::addColumn<int>("ny");
    QTest::addColumn<int>("nk");
    for (Kind kind : {Kind::Mlp, Kind::Elman, Kind::Arx, Kind::Anfis}) {
      QTest::addRow("%s ny2 nk1", kindName(kind)) << kind << 2 << 1;
      QTest::addRow("%s ny1 nk0", kindName(kind)) << kind << 1 << 0;
    }
  }
  void theEndsAreOneStepAheadAndTheFreeRun() {
    QFETCH(Kind, kind);
    QFETCH(int, ny);
    QFETCH(int, nk);
    Random random(7);
    const TimeSeries data = plantRecord(random, 300, 1);
    NarxStructure s;
    s.ny = ny;
    s.nu = 2;
    s.nk = nk;
    const std::unique_ptr<Model> model = makeModel(kind, s, data, 3, 0.5);
    const Eigen::Index n = data.size(), lags = s.maxLag();
    Result<Eigen::MatrixXd> p = predictAhead(*model, data, {1, int(n), kFreeRunHorizon, 5});
    QVERIFY2(p.ok(), p.ok() ? "" : p.message().c_str());
    QCOMPARE(p->rows(), n);
    QCOMPARE(p->cols(), Eigen::Index(4));
    const Eigen::VectorXd osa = model->predictOsa(data), mpo = model->simulate(data);
    for (Eigen::Index c = 0; c < 4; ++c)  // the initial conditions: the measured outputs
      QCOMPARE(Eigen::VectorXd(p->col(c).head(lags)), Eigen::VectorXd(data.y().head(lags)));
    QVERIFY2(relativeDifference(p->col(0), osa, lags) <= 1e-12,
             qPrintable(QString::number(relativeDifference(p->col(0), osa, lags))));
    QVERIFY2(relativeDifference(p->col(1), mpo, lags) <= 1e-12,
             qPrintable(QString::number(relativeDifference(p->col(1), mpo, lags))));
    QVERIFY2(relativeDifference(p->col(2), mpo, lags) <= 1e-12,
             qPrintable(QString::number(relativeDifference(p->col(2), mpo, lags))));
    // In between: neither end (the record is not linear enough for them to agree).
    QVERIFY(relativeDifference(p->col(3), osa, lags) > 1e-6);
    QVERIFY(relativeDifference(p->col(3), mpo, lags) > 1e-6);
  }

  // The definition, a fresh stepper for every prediction (no state carried from one reset to
  // the next): y(t | t - k) from reset(data, max(t - k, maxLag - 1)) and k steps or fewer.
  void everyPredictionIsAFreshRunFromItsStart_data() {
    QTest::addColumn<Kind>("kind");
    for (Kind kind : {Kind::Mlp, Kind::Elman, Kind::Arx, Kind::Anfis})
      QTest::addRow("%s", kindName(kind)) << kind;
  }
  void everyPredictionIsAFreshRunFromItsStart() {
    QFETCH(Kind, kind);
    Random random(11);
    const TimeSeries data = plantRecord(random, 120, 2);
    NarxStructure s;
    s.ny = 2;
    s.nu = 2;
    s.nk = 1;
    s.inputs = 2;
    const std::unique_ptr<Model> model = makeModel(kind, s, data, 5, 0.7);
    const std::vector<int> horizons = {3, 10};
    Result<Eigen::MatrixXd> p = predictAhead(*model, data, horizons);
    QVERIFY(p.ok());
    const Eigen::MatrixXd u = data.inputMatrix();
    const Eigen::Index first = s.maxLag() - 1;
    for (std::size_t c = 0; c < horizons.size(); ++c) {
      for (Eigen::Index t = s.maxLag(); t < data.size(); t += 7) {
        std::unique_ptr<ModelStepper> fresh = model->stepper();
        const Eigen::Index start = std::max(t - horizons[c], first);
        fresh->reset(data, start);
        double y = 0.0;
        for (Eigen::Index k = start; k < t; ++k) {
          const double now[] = {u(k, 0), u(k, 1)}, next[] = {u(k + 1, 0), u(k + 1, 1)};
          y = fresh->step(now, next);
        }
        QVERIFY2(std::abs((*p)(t, Eigen::Index(c)) - y) <= 1e-12 * std::max(1.0, std::abs(y)),
                 qPrintable(QStringLiteral("k %1, t %2: %3 against %4")
                                .arg(horizons[c])
                                .arg(t)
                                .arg((*p)(t, Eigen::Index(c)), 0, 'g', 17)
                                .arg(y, 0, 'g', 17)));
      }
    }
  }

  // An ARX model in unscaled units: the k-step predictor is the difference equation run from
  // the measured outputs, by hand.
  void anArxPredictorByHand() {
    Random random(3);
    const TimeSeries data = plantRecord(random, 200, 1);
    NarxStructure s;
    s.ny = 2;
    s.nu = 2;
    s.nk = 1;
    Normalisation identity;
    identity.inputs = {MinMaxScaling{}};
    identity.outputs = {MinMaxScaling{}};
    const double a1 = 0.5, a2 = -0.2, b1 = 0.7, b2 = 0.3, c = 0.1;
    Result<ArxModel> arx =
        ArxModel::fromParts(s, identity, (Eigen::VectorXd(5) << a1, a2, b1, b2, c).finished());
    QVERIFY(arx.ok());
    const int k = 4;
    Result<Eigen::MatrixXd> p = predictAhead(*arx, data, {k});
    QVERIFY(p.ok());
    const Eigen::VectorXd& y = data.y();
    const Eigen::VectorXd& u = data.inputs()[0].values;
    for (Eigen::Index t = 2; t < data.size(); ++t) {
      const Eigen::Index start = std::max<Eigen::Index>(t - k, 1);  // y up to y(start) measured
      std::vector<double> h(std::size_t(t + 1), 0.0);
      for (Eigen::Index i = 0; i <= start; ++i)
        h[std::size_t(i)] = y(i);
      for (Eigen::Index i = start + 1; i <= t; ++i)
        h[std::size_t(i)] = a1 * h[std::size_t(i - 1)] + a2 * h[std::size_t(i - 2)] +
                            b1 * u(i - 1) + b2 * u(i - 2) + c;
      QVERIFY2(std::abs((*p)(t, 0) - h[std::size_t(t)]) <=
                   1e-12 * std::max(1.0, std::abs(h[std::size_t(t)])),
               qPrintable(QStringLiteral("t %1").arg(t)));
    }
  }

  void horizonsAreParsed() {
    Result<std::vector<int>> h = parseHorizons("1,5,10,mpo");
    QVERIFY(h.ok());
    QCOMPARE(*h, (std::vector<int>{1, 5, 10, kFreeRunHorizon}));
    QCOMPARE(horizonName(kFreeRunHorizon), std::string("mpo"));
    QCOMPARE(horizonName(10), std::string("10"));
    for (const char* bad : {"0", "-1", "1,,2", "x", "1.5", "", "3,3", "mpo,mpo"}) {
      Result<std::vector<int>> r = parseHorizons(bad);
      QVERIFY2(!r.ok(), bad);
    }
    QVERIFY(QString::fromStdString(parseHorizons("1,x").message()).contains("'x'"));
    Random random(1);
    const TimeSeries data = plantRecord(random, 50, 1);
    QVERIFY(!predictAhead(*makeModel(Kind::Arx, NarxStructure{}, data, 1), data, {-2}).ok());
  }
};

QTEST_APPLESS_MAIN(TestPrediction)
#include "test_prediction.moc"
