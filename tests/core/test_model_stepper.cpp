// Tests of Model::stepper(): the free run one sample at a time against Model::simulate for every
// model kind and structure, the zero-order hold of nk = 0, the rest state, independence from the
// model it came from, and no heap allocation per step.

#include <QTest>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <vector>

#include "common/random.h"
#include "model/narx.h"
#include "test_models.h"
#include "test_support.h"

using airmotor::Model;
using airmotor::ModelStepper;
using airmotor::NarxStructure;
using airmotor::Random;
using airmotor::TimeSeries;
using airmotor::test::Kind;
using airmotor::test::kindName;
using airmotor::test::makeModel;
using airmotor::test::plantRecord;

Q_DECLARE_METATYPE(NarxStructure)
Q_DECLARE_METATYPE(Kind)

// Every heap allocation of the process goes through malloc (operator new and Eigen's aligned
// allocator call it); counting them around a loop proves it allocates nothing. glibc only, and not
// under a sanitizer, which replaces malloc itself.
#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
#define AIRMOTOR_COUNT_MALLOC 1
namespace {
std::atomic<bool> countingMallocs{false};
std::atomic<long> mallocs{0};
}  // namespace
extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* malloc(std::size_t size) noexcept {
  if (countingMallocs.load(std::memory_order_relaxed))
    mallocs.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
#endif

namespace {

// Row k of data's inputs, one value per channel.
std::vector<double> inputsAt(const Eigen::MatrixXd& u, Eigen::Index k) {
  std::vector<double> row(static_cast<std::size_t>(u.cols()));
  for (Eigen::Index j = 0; j < u.cols(); ++j)
    row[std::size_t(j)] = u(k, j);
  return row;
}

// The stepper's free run over data from sample max(maxLag - 1, 0), with the recorded next
// inputs: out(k + 1) = step(u(k), u(k + 1)); the samples before the first prediction are NaN.
Eigen::VectorXd stepThrough(ModelStepper& stepper, const NarxStructure& s, const TimeSeries& data) {
  const Eigen::MatrixXd u = data.inputMatrix();
  const Eigen::Index first = std::max(s.maxLag() - 1, 0);
  Eigen::VectorXd out = Eigen::VectorXd::Constant(data.size(), std::nan(""));
  stepper.reset(data, first);
  for (Eigen::Index k = first; k + 1 < data.size(); ++k) {
    const std::vector<double> now = inputsAt(u, k);
    const std::vector<double> next = inputsAt(u, k + 1);
    out(k + 1) = stepper.step(now.data(), next.data());
  }
  return out;
}

// max |a(k) - b(k)| over k >= from, relative to max |b(k)|.
double relativeDifference(const Eigen::VectorXd& a, const Eigen::VectorXd& b, Eigen::Index from) {
  const Eigen::Index n = b.size() - from;
  const double scale = std::max(1e-300, b.tail(n).cwiseAbs().maxCoeff());
  return (a.tail(n) - b.tail(n)).cwiseAbs().maxCoeff() / scale;
}

}  // namespace

class TestModelStepper : public QObject {
  Q_OBJECT

 private slots:
  void reproducesSimulate_data();
  void reproducesSimulate();
  void holdsTheInputForNkZero_data();
  void holdsTheInputForNkZero();
  void restIsTheConstantHistory_data();
  void restIsTheConstantHistory();
  void outlivesItsModel();
  void allocatesNothingPerStep_data();
  void allocatesNothingPerStep();
};

void TestModelStepper::reproducesSimulate_data() {
  QTest::addColumn<Kind>("kind");
  QTest::addColumn<NarxStructure>("structure");
  const std::vector<NarxStructure> structures = {
      {0, 1, 0, 1}, {0, 2, 2, 1}, {1, 1, 1, 1}, {1, 2, 0, 1}, {2, 2, 1, 1},
      {2, 1, 0, 1}, {1, 2, 2, 1}, {2, 2, 2, 1}, {2, 1, 1, 2}, {1, 2, 0, 2},
  };
  for (Kind kind : {Kind::Mlp, Kind::Elman, Kind::Arx, Kind::Anfis}) {
    for (const NarxStructure& s : structures) {
      const QByteArray name = QByteArray(kindName(kind)) + " ny " + QByteArray::number(s.ny) +
                              " nu " + QByteArray::number(s.nu) + " nk " +
                              QByteArray::number(s.nk) + " inputs " + QByteArray::number(s.inputs);
      QTest::newRow(name.constData()) << kind << s;
    }
  }
}

// The truth is Model::simulate, which runs simulateNarx over the whole record.
void TestModelStepper::reproducesSimulate() {
  QFETCH(Kind, kind);
  QFETCH(NarxStructure, structure);
  Random random(17 + structure.ny + 3 * structure.nu + 7 * structure.nk);
  const TimeSeries data = plantRecord(random, 400, structure.inputs);
  const std::unique_ptr<Model> model = makeModel(kind, structure, data, 5);
  const Eigen::VectorXd expected = model->simulate(data);
  const std::unique_ptr<ModelStepper> stepper = model->stepper();
  const Eigen::VectorXd got = stepThrough(*stepper, structure, data);
  // The free run must move: a model stuck at a constant would pass trivially.
  const Eigen::Index from = std::max(structure.maxLag(), 1);
  const Eigen::VectorXd tail = expected.tail(data.size() - from);
  QVERIFY(tail.maxCoeff() - tail.minCoeff() > 1e-3 * tail.cwiseAbs().maxCoeff());
  const double difference = relativeDifference(got, expected, from);
  QVERIFY2(difference <= 1e-12, qPrintable(QString::number(difference)));
  // A second pass from the same reset gives the same run.
  QVERIFY(stepThrough(*stepper, structure, data).tail(data.size() - from) ==
          got.tail(data.size() - from));
}

void TestModelStepper::holdsTheInputForNkZero_data() {
  QTest::addColumn<Kind>("kind");
  for (Kind kind : {Kind::Mlp, Kind::Elman, Kind::Arx, Kind::Anfis})
    QTest::newRow(kindName(kind)) << kind;
}

// step(u) is step(u, u): with nk = 0 the held input stands in for u(k+1). The truth is simulate on
// the record whose input is held, u(k+1) = u(k), from the sample checked: a record that repeats
// row k at k + 1.
void TestModelStepper::holdsTheInputForNkZero() {
  QFETCH(Kind, kind);
  const NarxStructure s{2, 2, 0, 1};
  Random random(99);
  const TimeSeries data = plantRecord(random, 200, 1);
  const std::unique_ptr<Model> model = makeModel(kind, s, data, 3);
  const std::unique_ptr<ModelStepper> stepper = model->stepper();
  const Eigen::VectorXd u = data.u();
  for (Eigen::Index k : {Eigen::Index(5), Eigen::Index(40), Eigen::Index(120)}) {
    // The record up to k, then u(k) again at k + 1.
    Eigen::VectorXd held = u.head(k + 2);
    held(k + 1) = u(k);
    Eigen::VectorXd y = data.y().head(k + 2);
    auto record = TimeSeries::create(data.ts(), {{"u1", "V", held}}, {{"y", "rev/min", y}});
    QVERIFY(record.ok());
    const Eigen::VectorXd expected = model->simulate(*record);
    stepper->reset(*record, s.maxLag() - 1);
    double last = 0.0;
    for (Eigen::Index i = s.maxLag() - 1; i <= k; ++i)
      last = i < k ? stepper->step(&held(i), &held(i + 1)) : stepper->step(&held(i));
    QVERIFY2(std::abs(last - expected(k + 1)) <= 1e-12 * std::max(1.0, std::abs(expected(k + 1))),
             qPrintable(QString::number(last - expected(k + 1))));
  }
}

void TestModelStepper::restIsTheConstantHistory_data() {
  holdsTheInputForNkZero_data();
}

// reset(y, u) is the record whose every past sample is (u, y): for the NARX models exactly the
// record reset of a constant record; for the Elman network the hidden state is then at its fixed
// point, so that a model at its own steady state stays there.
void TestModelStepper::restIsTheConstantHistory() {
  QFETCH(Kind, kind);
  const NarxStructure s{2, 2, 1, 1};
  Random random(5);
  const TimeSeries data = plantRecord(random, 300, 1);
  const std::unique_ptr<Model> model = makeModel(kind, s, data, 11, 0.3);
  const std::unique_ptr<ModelStepper> stepper = model->stepper();
  const double u = 2.5;
  // Settle: the free run at constant input from an arbitrary start.
  stepper->reset(1.0, &u);
  double y = 0.0;
  for (int i = 0; i < 5000; ++i)
    y = stepper->step(&u);
  QVERIFY(std::isfinite(y));
  // From rest at the settled output, one step stays there.
  stepper->reset(y, &u);
  const double again = stepper->step(&u);
  QVERIFY2(std::abs(again - y) <= 1e-9 * std::max(1.0, std::abs(y)),
           qPrintable(QString::number(again - y)));
  if (kind == Kind::Elman) return;  // its record reset starts the hidden state at zero
  // The NARX models: rest is the record reset of the constant record.
  const Eigen::Index n = s.maxLag() + 2;
  auto record = TimeSeries::create(0.05, {{"u1", "V", Eigen::VectorXd::Constant(n, u)}},
                                   {{"y", "rev/min", Eigen::VectorXd::Constant(n, 0.7)}});
  QVERIFY(record.ok());
  stepper->reset(0.7, &u);
  const double fromRest = stepper->step(&u);
  stepper->reset(*record, s.maxLag() - 1);
  QCOMPARE(stepper->step(&u), fromRest);
}

void TestModelStepper::outlivesItsModel() {
  const NarxStructure s{2, 2, 1, 1};
  Random random(8);
  const TimeSeries data = plantRecord(random, 100, 1);
  for (Kind kind : {Kind::Mlp, Kind::Elman, Kind::Arx, Kind::Anfis}) {
    std::unique_ptr<Model> model = makeModel(kind, s, data, 2);
    const Eigen::VectorXd expected = model->simulate(data);
    const std::unique_ptr<ModelStepper> stepper = model->stepper();
    // Changed, then destroyed: the stepper keeps the parameters it was made with.
    model->setParameters(Eigen::VectorXd::Zero(model->parameterCount()));
    model.reset();
    const Eigen::VectorXd got = stepThrough(*stepper, s, data);
    QVERIFY2(relativeDifference(got, expected, s.maxLag()) <= 1e-12, kindName(kind));
  }
}

void TestModelStepper::allocatesNothingPerStep_data() {
  holdsTheInputForNkZero_data();
}

void TestModelStepper::allocatesNothingPerStep() {
#ifndef AIRMOTOR_COUNT_MALLOC
  // A plain QSKIP, not AIRMOTOR_SKIP (tests/test_skip.h): nothing is missing from the machine;
  // the asan preset, which scripts/test.sh also runs, replaces malloc itself.
  QSKIP("Counting allocations needs glibc without a sanitizer.");
#else
  QFETCH(Kind, kind);
  const NarxStructure s{2, 2, 1, 1};
  Random random(4);
  const TimeSeries data = plantRecord(random, 200, 1);
  const std::unique_ptr<Model> model = makeModel(kind, s, data, 9);
  const std::unique_ptr<ModelStepper> stepper = model->stepper();
  double u = 1.0;
  stepper->reset(0.0, &u);
  stepper->step(&u);  // per-thread scratch of the one-row evaluators is sized on the first call
  double sum = 0.0;
  mallocs = 0;
  countingMallocs = true;
  for (int k = 0; k < 1000; ++k) {
    u = 3.0 + 2.0 * std::sin(0.1 * k);
    sum += stepper->step(&u);
  }
  countingMallocs = false;
  QVERIFY(std::isfinite(sum));
  QCOMPARE(mallocs.load(), 0L);
#endif
}

QTEST_APPLESS_MAIN(TestModelStepper)
#include "test_model_stepper.moc"
