// Tests of gradient-descent training: traingd, momentum (traingdm) and the adaptive learning
// rate (traingda) (issue: "Gradient descent (traingd) and adaptive learning rate").

#include <QTest>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stop_token>
#include <string>
#include <utility>
#include <vector>

#include "least_squares_problems.h"
#include "support/dense_truth.h"
#include "test_support.h"
#include "train/gradient_descent.h"

using namespace airmotor;
using namespace airmotor::test;

namespace {

double relativeError(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).norm() / std::max(b.norm(), std::numeric_limits<double>::min());
}

/// grad MSE = 2 A'(A w - b) / N, the gradient the trainer follows.
Eigen::VectorXd mseGradient(const LinearProblem& p, const Eigen::VectorXd& w) {
  return (2.0 / static_cast<double>(p.a().rows())) * (p.a().transpose() * (p.a() * w - p.b()));
}

/// Largest eigenvalue of the MSE Hessian 2 A'A / N: steps below 2 / L are stable.
double lipschitz(const LinearProblem& p) {
  const Eigen::MatrixXd h = (2.0 / static_cast<double>(p.a().rows())) * p.a().transpose() * p.a();
  return symmetricEigen(h).values.maxCoeff();
}

/// One parameter, one residual, J = 1. Evaluation k >= 1 (the trial step of epoch k) returns a
/// residual whose squared error is factor_k times the current one (NaN factor: NaN); `kept`
/// says whether the trainer must keep that step, which makes it the current one.
struct Trial {
  double factor;
  bool kept;
};

class ScriptedGd : public TestProblem {
 public:
  explicit ScriptedGd(std::vector<Trial> script)
      : TestProblem(Eigen::VectorXd::Zero(1)), script_(std::move(script)) {}
  Eigen::Index residualCount() const override { return 1; }
  mutable std::vector<double> evaluatedAt;  // the parameter of every evaluation

 protected:
  void compute(Eigen::Index, Eigen::Index, Eigen::VectorXd& r, Eigen::MatrixXd* j) const override {
    evaluatedAt.push_back(w_(0));
    (*j)(0, 0) = 1.0;
    if (evaluations_ == 0) {
      r(0) = current_;
    } else {
      const Trial t = script_[std::min(evaluations_ - 1, script_.size() - 1)];
      r(0) = std::sqrt(t.factor) * current_;
      if (t.kept) current_ = r(0);
    }
    ++evaluations_;
  }

 private:
  std::vector<Trial> script_;
  mutable std::size_t evaluations_ = 0;
  mutable double current_ = 1.0;
};

}  // namespace

class TestGradientDescent : public QObject {
  Q_OBJECT

 private slots:
  void invalidOptions_data();
  void invalidOptions();
  void oneEpochIsTheMseGradientStep();
  void convergesToClosedForm_data();
  void convergesToClosedForm();
  void momentumRecurrence();
  void adaptiveRateRuleExact();
  void divergenceIsNumericalFailure();
  void nanAtStart();
  void validationStopRestoresBest();
  void cancelFromCallback();
  void deterministic();
};

void TestGradientDescent::invalidOptions_data() {
  QTest::addColumn<int>("field");
  QTest::addColumn<double>("value");
  QTest::addColumn<QString>("names");
  QTest::newRow("rate") << 0 << 0.0 << "learningRate";
  QTest::newRow("increase") << 1 << 0.9 << "rateIncrease";
  QTest::newRow("decrease") << 2 << 1.0 << "rateDecrease";
  QTest::newRow("ratio") << 3 << 0.99 << "maxErrorRatio";
  QTest::newRow("momentum") << 4 << 1.0 << "momentum";
  QTest::newRow("gradient") << 5 << -1.0 << "minGradient";
  QTest::newRow("threads") << 6 << -1.0 << "threads";
}

void TestGradientDescent::invalidOptions() {
  QFETCH(int, field);
  QFETCH(double, value);
  QFETCH(QString, names);
  GradientDescentOptions o;
  QVERIFY(o.validate().empty());
  switch (field) {
    case 0:
      o.learningRate = value;
      break;
    case 1:
      o.rateIncrease = value;
      break;
    case 2:
      o.rateDecrease = value;
      break;
    case 3:
      o.maxErrorRatio = value;
      break;
    case 4:
      o.momentum = value;
      break;
    case 5:
      o.minGradient = value;
      break;
    default:
      o.threads = static_cast<int>(value);
      break;
  }
  const std::string message = o.validate();
  QVERIFY2(message.rfind(names.toStdString(), 0) == 0, message.c_str());
  LinearProblem p = randomLinear(10, 2, 1);
  const TrainingSummary s = trainGradientDescent(p, nullptr, o);
  QCOMPARE(s.reason, StopReason::InvalidOptions);
  QVERIFY(isSentence(s.message));
  QVERIFY(p.parameters().isZero(0.0));
}

void TestGradientDescent::oneEpochIsTheMseGradientStep() {
  // The objective is the MSE: w1 = w0 - lr * 2 J'r / N, and the gradient norm reported is
  // ||2 J'r / N||.
  LinearProblem p = randomLinear(50, 3, 2);
  const Eigen::VectorXd w0 = Eigen::VectorXd::Zero(3);
  GradientDescentOptions o;
  o.maxEpochs = 1;
  o.learningRate = 0.1;
  const TrainingSummary s = trainGradientDescent(p, nullptr, o);
  QCOMPARE(s.reason, StopReason::MaxEpochs);
  QCOMPARE(s.epochs, 1);
  const Eigen::VectorXd g0 = mseGradient(p, w0);
  QVERIFY(relativeError(p.parameters(), w0 - 0.1 * g0) < 1e-14);
  QVERIFY(std::abs(s.history[0].gradientNorm - g0.norm()) < 1e-14 * g0.norm());
  QCOMPARE(s.history[0].trainMse, p.b().squaredNorm() / 50.0);
  QCOMPARE(s.history[0].mu, 0.1);  // the learning rate
}

void TestGradientDescent::convergesToClosedForm_data() {
  QTest::addColumn<bool>("adaptive");
  QTest::addColumn<double>("momentum");
  QTest::newRow("traingd") << false << 0.0;
  QTest::newRow("traingdm") << false << 0.9;
  QTest::newRow("traingda") << true << 0.0;
  QTest::newRow("traingdx") << true << 0.5;
}

void TestGradientDescent::convergesToClosedForm() {
  QFETCH(bool, adaptive);
  QFETCH(double, momentum);
  LinearProblem p = randomLinear(60, 4, 4);
  GradientDescentOptions o;
  o.adaptive = adaptive;
  o.momentum = momentum;
  o.learningRate = 1.0 / lipschitz(p);
  // With momentum, the traingda rule lets the rate grow past the stable range and then accepts
  // a slow divergence (< 4 % per epoch) for ever; accept no increase at all here.
  if (adaptive && momentum > 0.0) o.maxErrorRatio = 1.0;
  o.maxEpochs = 100000;
  // Not much lower: the adaptive rule compares errors, which stop changing once the gradient
  // is ~1e-9 here (the SSE is flat to rounding, which depends on whether the products use FMA),
  // and the rate then collapses.
  o.minGradient = 1e-8;
  const TrainingSummary s = trainGradientDescent(p, nullptr, o);
  QCOMPARE(s.reason, StopReason::MinGradient);
  QVERIFY2(relativeError(p.parameters(), p.solution()) < 1e-7, s.message.c_str());
  QVERIFY(s.history.back().gradientNorm <= 1e-8);
}

void TestGradientDescent::momentumRecurrence() {
  // traingdm: v = mc v - (1 - mc) lr grad, w += v, from v = 0.
  LinearProblem p = randomLinear(40, 3, 6);
  GradientDescentOptions o;
  o.momentum = 0.5;
  o.learningRate = 0.2;
  o.maxEpochs = 4;
  std::vector<Eigen::VectorXd> weights;
  (void)trainGradientDescent(p, nullptr, o,
                             [&](const EpochRecord&) { weights.push_back(p.parameters()); });
  QCOMPARE(weights.size(), std::size_t(5));
  Eigen::VectorXd w = Eigen::VectorXd::Zero(3), v = Eigen::VectorXd::Zero(3);
  for (std::size_t k = 1; k < weights.size(); ++k) {
    v = 0.5 * v - 0.5 * 0.2 * mseGradient(p, w);
    w += v;
    QVERIFY2(relativeError(weights[k], w) < 1e-13, std::to_string(k).c_str());
  }
}

void TestGradientDescent::adaptiveRateRuleExact() {
  const double nan = std::nan("");
  // Lower: rate * 1.05; equal or up to 4 % higher: kept, rate unchanged; more than 4 % higher
  // or NaN: rejected, rate * 0.7.
  const std::vector<Trial> script{{0.5, true},  {1.0, true},  {1.039, true}, {1.041, false},
                                  {nan, false}, {0.9, true},  {2.0, false},  {0.25, true},
                                  {1.5, false}, {0.999, true}};
  ScriptedGd p(script);
  GradientDescentOptions o;
  o.adaptive = true;
  o.minGradient = 0.0;
  o.maxEpochs = static_cast<int>(script.size());
  const TrainingSummary s = trainGradientDescent(p, nullptr, o);
  QCOMPARE(s.reason, StopReason::MaxEpochs);
  QCOMPARE(s.history.size(), script.size() + 1);

  double rate = o.learningRate, residual = 1.0, w = 0.0;
  QVERIFY(s.history[0].mu == rate);
  for (std::size_t k = 0; k < script.size(); ++k) {
    // The step of epoch k + 1 starts from the last kept point with the current rate.
    const double g = 2.0 * residual;  // 2 J'r / N with J = 1, N = 1
    const double trial = w - rate * g;
    QVERIFY2(p.evaluatedAt[k + 1] == trial, std::to_string(k).c_str());
    const Trial t = script[k];
    if (!t.kept) {
      rate = rate * 0.7;
    } else {
      if (t.factor < 1.0) rate = rate * 1.05;
      residual = std::sqrt(t.factor) * residual;
      w = trial;
    }
    const double sse = residual * residual;
    const EpochRecord& r = s.history[k + 1];
    QCOMPARE(r.epoch, static_cast<int>(k + 1));
    QVERIFY2(r.mu == rate, (std::to_string(k) + ": " + std::to_string(r.mu)).c_str());
    QVERIFY(std::abs(r.trainMse - sse) <= 1e-15 * sse);
    if (!t.kept) QVERIFY(r.trainMse == s.history[k].trainMse);  // a rejected step changes nothing
  }
  QCOMPARE(p.parameters()(0), w);
}

void TestGradientDescent::divergenceIsNumericalFailure() {
  // A learning rate 1000 times the stable limit: the error overflows; the last finite
  // parameters are kept.
  LinearProblem p = randomLinear(30, 3, 8);
  GradientDescentOptions o;
  o.learningRate = 1000.0 / lipschitz(p);
  o.maxEpochs = 10000;
  std::vector<Eigen::VectorXd> weights;
  const TrainingSummary s = trainGradientDescent(
      p, nullptr, o, [&](const EpochRecord&) { weights.push_back(p.parameters()); });
  QCOMPARE(s.reason, StopReason::NumericalFailure);
  QVERIFY(isSentence(s.message));
  QVERIFY(p.parameters().allFinite());
  QVERIFY(p.parameters() == weights.back());
  QCOMPARE(s.epochs, static_cast<int>(weights.size()) - 1);
}

void TestGradientDescent::nanAtStart() {
  LinearProblem p = randomLinear(10, 2, 1);
  p.setParameters(vec({1.0, std::nan("")}));
  const TrainingSummary s = trainGradientDescent(p, nullptr, GradientDescentOptions{});
  QCOMPARE(s.reason, StopReason::NumericalFailure);
  QCOMPARE(s.epochs, 0);
  QVERIFY(isSentence(s.message));
}

void TestGradientDescent::validationStopRestoresBest() {
  // grad MSE = w - (1, 1): with lr = 0.05, w_k = 1 - 0.95^k along the diagonal; the validation
  // minimum at 0.3 is passed near epoch 7, then the validation error rises for good.
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(2, 2);
  LinearProblem train(identity, vec({1, 1}), Eigen::VectorXd::Zero(2));
  LinearProblem validation(identity, vec({0.3, 0.3}), Eigen::VectorXd::Zero(2));
  GradientDescentOptions o;
  o.learningRate = 0.05;
  std::vector<Eigen::VectorXd> weights;
  const TrainingSummary s = trainGradientDescent(
      train, &validation, o, [&](const EpochRecord&) { weights.push_back(train.parameters()); });
  QCOMPARE(s.reason, StopReason::ValidationChecks);
  QCOMPARE(s.bestEpoch, 7);
  QCOMPARE(s.epochs, 7 + o.maxFail);
  QVERIFY(train.parameters() == weights[7]);
  QVERIFY(validation.parameters() == weights[7]);
  QVERIFY(std::abs(train.parameters()(0) - (1.0 - std::pow(0.95, 7))) < 1e-14);
}

void TestGradientDescent::cancelFromCallback() {
  LinearProblem p = randomLinear(30, 3, 9);
  std::stop_source source;
  const TrainingSummary s = trainGradientDescent(
      p, nullptr, GradientDescentOptions{},
      [&](const EpochRecord& r) {
        if (r.epoch == 3) source.request_stop();
      },
      source.get_token());
  QCOMPARE(s.reason, StopReason::Cancelled);
  QCOMPARE(s.epochs, 3);
  QCOMPARE(s.history.size(), std::size_t(4));
}

void TestGradientDescent::deterministic() {
  auto run = [](int threads) {
    TanhSum p(5000);
    GradientDescentOptions o;
    o.adaptive = true;
    o.momentum = 0.3;
    o.learningRate = 0.5;
    o.maxEpochs = 60;
    o.blockRows = 500;
    o.threads = threads;
    const TrainingSummary s = trainGradientDescent(p, nullptr, o);
    return std::make_pair(p.parameters(), s.history.back().trainMse);
  };
  const auto a = run(2), b = run(2), c = run(1);
  QVERIFY(a.first == b.first && a.second == b.second);
  QVERIFY(a.first == c.first && a.second == c.second);
}

QTEST_APPLESS_MAIN(TestGradientDescent)
#include "test_gradient_descent.moc"
