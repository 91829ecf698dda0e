// Tests of ModelPlant (core/engine/plant/model_plant.h): the timing against an ARX's own difference
// equation, clamping to the limits and clipping to the training range, the rest state as a fixed
// point for every model kind, the default ranges, seeded noise, and the errors a user can cause.

#include <QTest>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/random.h"
#include "model/arx.h"
#include "plant/actuator.h"
#include "plant/air_motor.h"
#include "plant/model_plant.h"
#include "support/dense_truth.h"
#include "test_models.h"
#include "test_support.h"

using airmotor::Actuator;
using airmotor::AirMotor;
using airmotor::ArxModel;
using airmotor::Model;
using airmotor::ModelPlant;
using airmotor::ModelPlantOptions;
using airmotor::NarxStructure;
using airmotor::Normalisation;
using airmotor::Random;
using airmotor::Result;
using airmotor::TimeSeries;
using airmotor::test::isSentence;
using airmotor::test::Kind;
using airmotor::test::kindName;
using airmotor::test::makeModel;
using airmotor::test::plantRecord;
using airmotor::test::solveByLu;
using airmotor::test::vec;

Q_DECLARE_METATYPE(Kind)

namespace {

constexpr double kTs = 0.05;

ModelPlant makePlant(std::unique_ptr<Model> model, ModelPlantOptions options = {}) {
  if (options.ts == 0.0) options.ts = kTs;
  Result<ModelPlant> plant = ModelPlant::create(std::move(model), options);
  if (!plant) qFatal("%s", plant.message().c_str());
  return std::move(plant).value();
}

// An ARX model of structure s with the given coefficients in engineering units
// [a_1 .. a_ny, b_1 .. b_nu, c], normalised for inputs in [0, 6] and outputs in [-5, 5].
std::unique_ptr<ArxModel> arxModel(const NarxStructure& s, const Eigen::VectorXd& engineering) {
  Normalisation n;
  n.inputs = {{0.0, 6.0, -1.0, 1.0}};
  n.outputs = {{-5.0, 5.0, -1.0, 1.0}};
  // Normalised coefficients are those for which engineeringCoefficients() gives `engineering`:
  // the map is affine, so solve it from its values at the unit vectors.
  const Eigen::Index p = engineering.size();
  auto engineeringOf = [&](const Eigen::VectorXd& theta) {
    return ArxModel::fromParts(s, n, theta).value().engineeringCoefficients();
  };
  const Eigen::VectorXd t = engineeringOf(Eigen::VectorXd::Zero(p));
  Eigen::MatrixXd T(p, p);
  for (Eigen::Index i = 0; i < p; ++i)
    T.col(i) = engineeringOf(Eigen::VectorXd::Unit(p, i)) - t;
  const Eigen::VectorXd theta = solveByLu(T, engineering - t);
  return std::make_unique<ArxModel>(ArxModel::fromParts(s, n, theta).value());
}

}  // namespace

class TestModelPlant : public QObject {
  Q_OBJECT

 private slots:
  void followsTheArxEquationSampleBySample();
  void clampsToLimitsAndClipsToTrainingRange();
  void restIsAFixedPoint_data();
  void restIsAFixedPoint();
  void restIsTheArxSteadyState();
  void defaultsFromTheTrainingRanges();
  void anfisRangesAreItsInputRanges();
  void noiseIsSeeded();
  void setTsOnlyAtTheModelsSampleTime();
  void rejectsWhatCannotRun();
  void aRecordCarriesItsPlantsActuator();
  void malformedActuatorsNameTheKey_data();
  void malformedActuatorsNameTheKey();
  void theRecordedActuatorIsTheModelPlantsRange();
};

// y(k+1) = 0.5 y(k) - 0.2 y(k-1) + 0.8 u(k) + 0.3 u(k-1) + 0.1 (nk = 1): step(u(k)) returns
// y(k+1) from u(k) at once; with nk = 2, u(k) shows one sample later.
void TestModelPlant::followsTheArxEquationSampleBySample() {
  for (int nk : {1, 2}) {
    const NarxStructure s{2, 2, nk, 1};
    const Eigen::VectorXd theta = vec({0.5, -0.2, 0.8, 0.3, 0.1});
    ModelPlant plant = makePlant(arxModel(s, theta));
    // Rest at u = 0 (the limits are the training range 0 .. 6): y = 0.1 / (1 - 0.3).
    QCOMPARE(plant.safeInput(), 0.0);
    const double rest = 0.1 / 0.7;
    QVERIFY(std::abs(plant.measure() - rest) < 1e-9);
    std::vector<double> y{plant.measure(), plant.measure()};  // y(k), y(k-1)
    std::vector<double> u{0.0, 0.0, 0.0};                     // u(k), u(k-1), u(k-2)
    Random random(3);
    for (int k = 0; k < 50; ++k) {
      u.insert(u.begin(), random.uniform(0.0, 6.0));
      u.pop_back();
      const double expected =
          0.5 * y[0] - 0.2 * y[1] + 0.8 * u[std::size_t(nk - 1)] + 0.3 * u[std::size_t(nk)] + 0.1;
      const double got = plant.step(u[0]);
      QVERIFY2(std::abs(got - expected) <= 1e-12 * std::max(1.0, std::abs(expected)),
               qPrintable(QString("nk %1, k %2: %3 vs %4").arg(nk).arg(k).arg(got).arg(expected)));
      QCOMPARE(plant.measure(), got);
      y.insert(y.begin(), got);
      y.pop_back();
    }
  }
}

void TestModelPlant::clampsToLimitsAndClipsToTrainingRange() {
  Random random(21);
  const TimeSeries data = plantRecord(random, 300, 1, 1.0, 5.0);
  const NarxStructure s{2, 2, 1, 1};
  const double lo = data.u().minCoeff(), hi = data.u().maxCoeff();
  for (Kind kind : {Kind::Mlp, Kind::Arx, Kind::Anfis}) {
    // Limits wider than the training range: a u beyond it gives exactly the clipped u's output.
    ModelPlantOptions wide;
    wide.input = {"u", "V", -10.0, 10.0};
    wide.restInput = 3.0;
    ModelPlant a = makePlant(makeModel(kind, s, data, 1, 0.5), wide);
    ModelPlant b = makePlant(makeModel(kind, s, data, 1, 0.5), wide);
    QCOMPARE(a.modelInputMin(), lo);
    QCOMPARE(a.modelInputMax(), hi);
    for (double u : {9.0, -4.0, 100.0, 3.0, -100.0, std::nan("")}) {
      const double clipped = std::isnan(u) ? 3.0 : std::clamp(u, lo, hi);
      QCOMPARE(a.step(u), b.step(clipped));
    }
    // Limits narrower than the training range: step() clamps to them first.
    ModelPlantOptions narrow;
    narrow.input = {"u", "V", 2.0, 4.0};
    ModelPlant c = makePlant(makeModel(kind, s, data, 1, 0.5), narrow);
    ModelPlant d = makePlant(makeModel(kind, s, data, 1, 0.5), narrow);
    QCOMPARE(c.safeInput(), 2.0);  // the limit nearest to zero
    for (double u : {4.5, 1.0, 1e9, 3.0})
      QCOMPARE(c.step(u), d.step(std::clamp(u, 2.0, 4.0)));
  }
}

void TestModelPlant::restIsAFixedPoint_data() {
  QTest::addColumn<Kind>("kind");
  for (Kind kind : {Kind::Mlp, Kind::Elman, Kind::Arx, Kind::Anfis})
    QTest::newRow(kindName(kind)) << kind;
}

void TestModelPlant::restIsAFixedPoint() {
  QFETCH(Kind, kind);
  Random random(30);
  const TimeSeries data = plantRecord(random, 300, 1);
  for (const NarxStructure& s : {NarxStructure{2, 2, 1, 1}, NarxStructure{1, 2, 0, 1}}) {
    ModelPlantOptions options;
    options.restInput = 1.5;
    ModelPlant plant = makePlant(makeModel(kind, s, data, 4, 0.4), options);
    QVERIFY(plant.restSettled());
    const double y0 = plant.measure();
    QCOMPARE(y0, plant.restOutput());
    for (int k = 0; k < 2000; ++k) {
      const double y = plant.step(1.5);
      QVERIFY2(std::abs(y - y0) <= 1e-9 * std::max(1.0, std::abs(y0)),
               qPrintable(QString("k %1: %2 vs %3").arg(k).arg(y, 0, 'g', 17).arg(y0, 0, 'g', 17)));
    }
    // Away and back: the same rest again (a stable model forgets the excursion).
    for (int k = 0; k < 20; ++k)
      plant.step(4.0);
    double y = 0.0;
    for (int k = 0; k < 3000; ++k)
      y = plant.step(1.5);
    QVERIFY2(std::abs(y - y0) <= 1e-8 * std::max(1.0, std::abs(y0)),
             qPrintable(QString::number(y - y0)));
  }
}

// The steady state of y(k) = sum a_i y(k-i) + sum b_i u(k-nk-i+1) + c is (sum b u + c) / (1 - sum
// a).
void TestModelPlant::restIsTheArxSteadyState() {
  const NarxStructure s{2, 3, 2, 1};
  const Eigen::VectorXd theta = vec({1.2, -0.5, 0.4, -0.1, 0.3, -0.2});
  ModelPlantOptions options;
  options.restInput = 2.0;
  ModelPlant plant = makePlant(arxModel(s, theta), options);
  const double expected = (0.6 * 2.0 - 0.2) / (1.0 - 0.7);
  QVERIFY2(std::abs(plant.restOutput() - expected) <= 1e-9,
           qPrintable(QString::number(plant.restOutput() - expected)));
  QVERIFY(plant.restSettled());
}

void TestModelPlant::defaultsFromTheTrainingRanges() {
  Random random(40);
  const TimeSeries data = plantRecord(random, 300, 1, 2.0, 8.0);
  const NarxStructure s{2, 2, 1, 1};
  ModelPlant plant = makePlant(makeModel(Kind::Mlp, s, data, 1, 0.5));
  const double ulo = data.u().minCoeff(), uhi = data.u().maxCoeff();
  const double ylo = data.y().minCoeff(), yhi = data.y().maxCoeff();
  QCOMPARE(plant.input().min, ulo);
  QCOMPARE(plant.input().max, uhi);
  QCOMPARE(plant.input().name, std::string("u"));
  QCOMPARE(plant.output().name, std::string("y"));
  QCOMPARE(plant.output().min, ylo - 0.5 * (yhi - ylo));
  QCOMPARE(plant.output().max, yhi + 0.5 * (yhi - ylo));
  // No zero in 2 .. 8: the end nearest to zero.
  QCOMPARE(plant.safeInput(), ulo);
  QCOMPARE(plant.name(), std::string("model:narx-mlp"));
  QCOMPARE(plant.ts(), kTs);
  // A range that holds zero rests at zero.
  Random other(41);
  ModelPlant centred = makePlant(makeModel(Kind::Arx, s, plantRecord(other, 300, 1, -3.0, 5.0), 1));
  QCOMPARE(centred.safeInput(), 0.0);
  QCOMPARE(centred.name(), std::string("model:arx"));
  ModelPlantOptions named;
  named.name = "bench";
  named.input = {"command", "counts", 0.0, 10.0};
  named.output = {"speed", "rev/min", -1.0, 1.0};
  ModelPlant given = makePlant(makeModel(Kind::Arx, s, data, 1), named);
  QCOMPARE(given.name(), std::string("bench"));
  QCOMPARE(given.input().unit, std::string("counts"));
  QCOMPARE(given.input().max, 10.0);
  QCOMPARE(given.output().min, -1.0);
  QCOMPARE(given.safeInput(), 0.0);
  QCOMPARE(given.modelInputMin(), ulo);  // still clipped to the training range
}

// An ANFIS works in engineering units: its ranges, not its (identity) normalisation, are what it
// was trained on.
void TestModelPlant::anfisRangesAreItsInputRanges() {
  Random random(50);
  const TimeSeries data = plantRecord(random, 300, 1, 1.0, 4.0);
  const NarxStructure s{1, 2, 1, 1};
  std::unique_ptr<Model> model = makeModel(Kind::Anfis, s, data, 2, 0.5);
  auto& anfis = static_cast<airmotor::NarxAnfis&>(*model).anfis();
  // Regressors y(k-1), u(k-1), u(k-2): the input lags' ranges intersect in 1.5 .. 3.5.
  QVERIFY(anfis.setRanges(vec({-2.0, 1.0, 1.5}), vec({6.0, 3.5, 4.0})).ok());
  ModelPlant plant = makePlant(std::move(model));
  QCOMPARE(plant.modelInputMin(), 1.5);
  QCOMPARE(plant.modelInputMax(), 3.5);
  QCOMPARE(plant.input().min, 1.5);
  QCOMPARE(plant.output().min, -6.0);
  QCOMPARE(plant.output().max, 10.0);
  QCOMPARE(plant.safeInput(), 1.5);
}

void TestModelPlant::noiseIsSeeded() {
  Random random(60);
  const TimeSeries data = plantRecord(random, 300, 1);
  ModelPlantOptions options;
  options.noise = 0.5;
  options.restInput = 2.0;
  ModelPlant plant = makePlant(makeModel(Kind::Arx, NarxStructure{2, 2, 1, 1}, data, 1), options);
  bool measured = true;  // measure() is what step() returned
  const auto run = [&](std::uint64_t seed) {
    plant.reset(seed);
    Eigen::VectorXd y(4001);
    y(0) = plant.measure();
    for (Eigen::Index k = 1; k < y.size(); ++k) {
      y(k) = plant.step(2.0);
      measured = measured && plant.measure() == y(k);
    }
    return y;
  };
  const Eigen::VectorXd first = run(7);
  QVERIFY(run(7) == first);
  QVERIFY(run(8) != first);
  QVERIFY(measured);
  // White noise of the given std about the rest output.
  const Eigen::VectorXd e = first.array() - plant.restOutput();
  const double mean = e.mean();
  const double std = std::sqrt((e.array() - mean).square().mean());
  QVERIFY2(std::abs(mean) < 4 * 0.5 / std::sqrt(4001.0), qPrintable(QString::number(mean)));
  QVERIFY2(std::abs(std - 0.5) < 0.03, qPrintable(QString::number(std)));
  const double lag1 =
      (e.head(4000).array() - mean).cwiseProduct(e.tail(4000).array() - mean).mean();
  QVERIFY2(std::abs(lag1) / (std * std) < 0.07, qPrintable(QString::number(lag1)));
  // Without noise the measurement is the model's output itself.
  ModelPlant quiet = makePlant(makeModel(Kind::Arx, NarxStructure{2, 2, 1, 1}, data, 1));
  quiet.reset(3);
  const double y = quiet.measure();
  quiet.reset(4);
  QCOMPARE(quiet.measure(), y);
}

void TestModelPlant::setTsOnlyAtTheModelsSampleTime() {
  Random random(70);
  ModelPlant plant =
      makePlant(makeModel(Kind::Arx, NarxStructure{1, 1, 1, 1}, plantRecord(random, 200, 1), 1));
  QVERIFY(plant.setTs(kTs).ok());
  const airmotor::Status st = plant.setTs(0.1);
  QVERIFY(!st.ok());
  QVERIFY2(isSentence(st.message()), st.message().c_str());
  QVERIFY2(st.message().find("0.05") != std::string::npos, st.message().c_str());
  QVERIFY2(st.message().find("0.1") != std::string::npos, st.message().c_str());
  QCOMPARE(plant.ts(), kTs);
}

void TestModelPlant::rejectsWhatCannotRun() {
  Random random(80);
  const TimeSeries one = plantRecord(random, 300, 1);
  const TimeSeries two = plantRecord(random, 300, 2);
  const NarxStructure s{1, 1, 1, 1};
  const auto fails = [](std::unique_ptr<Model> model, ModelPlantOptions o, const char* word) {
    Result<ModelPlant> plant = ModelPlant::create(std::move(model), o);
    QVERIFY(!plant.ok());
    QVERIFY2(isSentence(plant.message()), plant.message().c_str());
    QVERIFY2(plant.message().find(word) != std::string::npos, plant.message().c_str());
  };
  ModelPlantOptions ok;
  ok.ts = kTs;
  fails(makeModel(Kind::Arx, NarxStructure{1, 1, 1, 2}, two, 1), ok, "2 input");
  fails(nullptr, ok, "model");
  ModelPlantOptions o = ok;
  o.ts = 0.0;
  fails(makeModel(Kind::Arx, s, one, 1), o, "ts");
  o = ok;
  o.noise = -1.0;
  fails(makeModel(Kind::Arx, s, one, 1), o, "noise");
  o = ok;
  o.input = {"u", "", 5.0, 1.0};
  fails(makeModel(Kind::Arx, s, one, 1), o, "input limits");
  o = ok;
  o.output = {"y", "", 1.0, std::nan("")};
  fails(makeModel(Kind::Arx, s, one, 1), o, "output range");
  o = ok;
  o.restInput = 100.0;
  fails(makeModel(Kind::Arx, s, one, 1), o, "rest input");
  // y(k) = 1.5 y(k-1) + ..: the free run runs away from any start but the exact steady state.
  fails(arxModel(s, vec({1.5, 0.5, 0.2})), ok, "rest output");
  // An ANFIS without ranges does not know its training input range.
  std::unique_ptr<Model> anfis = makeModel(Kind::Anfis, s, one, 1);
  auto& a = static_cast<airmotor::NarxAnfis&>(*anfis).anfis();
  const double inf = std::numeric_limits<double>::infinity();
  QVERIFY(a.setRanges(vec({-inf, -inf}), vec({inf, inf})).ok());
  std::unique_ptr<Model> copy = anfis->clone();
  fails(std::move(anfis), ok, "input limits");
  o = ok;
  o.input = {"u", "V", 0.0, 6.0};
  Result<ModelPlant> given = ModelPlant::create(std::move(copy), o);
  QVERIFY2(given.ok(), given.ok() ? "" : given.message().c_str());
  QCOMPARE(given->modelInputMax(), 6.0);
  QVERIFY(std::isfinite(given->output().min) && given->output().min < given->output().max);
}

// Issue 19: a record made from a plant carries the plant's actuator (range and rest, written
// exactly), and keeps it through slicing; a record without one has none.
void TestModelPlant::aRecordCarriesItsPlantsActuator() {
  const AirMotor motor = AirMotor::fromPreset("low").value();
  QVERIFY(airmotor::actuatorOf(motor) == (Actuator{-2048.0, 2047.0, 0.0}));
  Random random(5);
  const TimeSeries data = plantRecord(random, 100, 1);
  QVERIFY(!airmotor::actuatorOf(data));
  const TimeSeries recorded = airmotor::withActuatorOf(data, motor);
  QCOMPARE(recorded.metadata().at("actuator.min"), std::string("-2048"));
  QCOMPARE(recorded.metadata().at("actuator.max"), std::string("2047"));
  QCOMPARE(recorded.metadata().at("actuator.rest"), std::string("0"));
  QVERIFY(airmotor::actuatorOf(recorded.slice(50, 20)) == (Actuator{-2048.0, 2047.0, 0.0}));
  // Shortest round trip: 0.1 is written "0.1" and reads back as the same double.
  const Actuator odd{-1.0 / 3.0, 0.1, 0.1};
  const TimeSeries exact = airmotor::withActuator(data, odd);
  QCOMPARE(exact.metadata().at("actuator.max"), std::string("0.1"));
  QVERIFY(airmotor::actuatorOf(exact) == odd);
}

void TestModelPlant::malformedActuatorsNameTheKey_data() {
  QTest::addColumn<QString>("min");
  QTest::addColumn<QString>("max");
  QTest::addColumn<QString>("rest");
  QTest::addColumn<QString>("key");
  QTest::addColumn<QString>("what");
  // An empty cell leaves the key out.
  QTest::newRow("rest missing") << "-1"
                                << "1"
                                << ""
                                << "actuator.rest"
                                << "is missing";
  QTest::newRow("min missing") << ""
                               << "1"
                               << "0"
                               << "actuator.min"
                               << "is missing";
  QTest::newRow("not a number") << "-1"
                                << "one"
                                << "0"
                                << "actuator.max"
                                << "'one' is not a finite number";
  QTest::newRow("trailing text") << "-1"
                                 << "1V"
                                 << "0"
                                 << "actuator.max"
                                 << "'1V'";
  QTest::newRow("nan") << "nan"
                       << "1"
                       << "0"
                       << "actuator.min"
                       << "not a finite number";
  QTest::newRow("infinite") << "-1"
                            << "inf"
                            << "0"
                            << "actuator.max"
                            << "not a finite number";
  QTest::newRow("min = max") << "1"
                             << "1"
                             << "1"
                             << "actuator.min"
                             << "must lie below";
  QTest::newRow("rest outside") << "-1"
                                << "1"
                                << "1.5"
                                << "actuator.rest"
                                << "actuator.rest 1.5 lies outside [-1, 1]";
}

void TestModelPlant::malformedActuatorsNameTheKey() {
  QFETCH(QString, min);
  QFETCH(QString, max);
  QFETCH(QString, rest);
  QFETCH(QString, key);
  QFETCH(QString, what);
  std::map<std::string, std::string> metadata{{"source", "test"}};
  for (auto [name, value] :
       {std::pair{"actuator.min", min}, {"actuator.max", max}, {"actuator.rest", rest}})
    if (!value.isEmpty()) metadata[name] = value.toStdString();
  std::string faulty;
  Result<std::optional<Actuator>> a = airmotor::readActuator(metadata, &faulty);
  QVERIFY(!a.ok());
  QCOMPARE(QString::fromStdString(faulty), key);
  QVERIFY2(QString::fromStdString(a.message()).contains(what), a.message().c_str());
  QVERIFY2(QString::fromStdString(a.message()).contains(key), a.message().c_str());
  // A record with such metadata has no actuator (the file readers refuse it before).
  TimeSeries series;
  for (const auto& [k, v] : metadata)
    series = series.withMetadata(k, v);
  QVERIFY(!airmotor::actuatorOf(series));
}

// With the recorded actuator a model plant has the plant's range and rest, whatever its training
// range; the model still sees only its training range (u clipped to it). Without one, the
// training range is the actuator (the behaviour of older model files).
void TestModelPlant::theRecordedActuatorIsTheModelPlantsRange() {
  Random random(8);
  const TimeSeries data = plantRecord(random, 300, 1, 1.0, 5.0);
  const NarxStructure s{2, 2, 1, 1};
  const double lo = data.u().minCoeff(), hi = data.u().maxCoeff();
  for (Kind kind : {Kind::Mlp, Kind::Arx, Kind::Anfis}) {
    ModelPlantOptions recorded;
    recorded.setActuator({-10.0, 10.0, 0.0});
    ModelPlant a = makePlant(makeModel(kind, s, data, 1, 0.5), recorded);
    QCOMPARE(a.input().min, -10.0);
    QCOMPARE(a.input().max, 10.0);
    QCOMPARE(a.safeInput(), 0.0);
    QCOMPARE(a.modelInputMin(), lo);
    QCOMPARE(a.modelInputMax(), hi);
    ModelPlant b = makePlant(makeModel(kind, s, data, 1, 0.5));
    QCOMPARE(b.input().min, lo);
    QCOMPARE(b.input().max, hi);
    QCOMPARE(b.safeInput(), lo);  // the end of the training range nearest to zero
    // At rest a holds 0, clipped to the training range: b's rest at lo.
    QCOMPARE(a.restOutput(), b.restOutput());
    for (double u : {7.0, 3.0, -9.0, 2.0})
      QCOMPARE(a.step(u), b.step(std::clamp(u, lo, hi)));
  }
}

QTEST_APPLESS_MAIN(TestModelPlant)
#include "test_model_plant.moc"
