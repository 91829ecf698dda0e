// Tests of Levenberg-Marquardt training, its damping rule, the blocked accumulation of the normal
// equations and segmented training (issue: "Levenberg-Marquardt (the study's eq. 13-15)").

#include <QTest>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <stop_token>
#include <string>
#include <thread>
#include <vector>

#include "least_squares_problems.h"
#include "test_support.h"
#include "train/levenberg_marquardt.h"
#include "train/training_support.h"

using namespace airmotor;
using namespace airmotor::test;

namespace {

double relativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / std::max(b.norm(), std::numeric_limits<double>::min());
}

bool sameBits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() && (a.array() == b.array()).all();
}

/// One parameter, one residual, J = 1. Whether each trial step (an evaluation without Jacobian)
/// lowers the error is read from a script: 'a' halves the residual (the trainer must accept),
/// 'r' quadruples it and 'n' returns NaN (it must reject both).
class ScriptedLm : public TestProblem {
 public:
  explicit ScriptedLm(std::string script)
      : TestProblem(Eigen::VectorXd::Zero(1)), script_(script) {}
  Eigen::Index residualCount() const override { return 1; }

 protected:
  void compute(Eigen::Index, Eigen::Index, Eigen::VectorXd& r, Eigen::MatrixXd* j) const override {
    if (j) {
      (*j)(0, 0) = 1.0;
      r(0) = level_;
      return;
    }
    const char outcome = next_ < script_.size() ? script_[next_] : 'a';
    ++next_;
    if (outcome == 'a') level_ *= 0.5;
    r(0) = outcome == 'a' ? level_ : outcome == 'r' ? 4.0 * level_ : std::nan("");
  }

 private:
  std::string script_;
  mutable std::size_t next_ = 0;
  mutable double level_ = 1.0;
};

LevenbergMarquardtOptions exactOptions() {
  LevenbergMarquardtOptions o;
  o.minGradient = 0.0;
  o.maxEpochs = 1000;
  return o;
}

}  // namespace

class TestLevenbergMarquardt : public QObject {
  Q_OBJECT

 private slots:
  void stopReasonNames();
  void invalidOptions_data();
  void invalidOptions();

  void dampingRuleExact();
  void dampingInTheLoopExact();
  void maxMuWhenNoStepHelps();
  void evaluationBudgetCountsLikeMinpack_data();
  void evaluationBudgetCountsLikeMinpack();

  void accumulationMatchesOneBlock_data();
  void accumulationMatchesOneBlock();
  void accumulationUsesTheTeam();
  void normalProductThroughTheJacobian_data();
  void normalProductThroughTheJacobian();
  void sequentialProblemIsOneCall();

  void linearReachesNormalEquations();
  void bayesianRegularisationReachesMacKaysFixedPoint();
  void weightDecayReachesTheRidgeSolution();
  void nistCertified_data();
  void nistCertified();
  void rosenbrock();
  void trustRegionStopsOnMinStep();
  void firstRecordIsTheStart();
  void goalAndMinGradientStop();

  void validationStopRestoresBest();
  void validationPatience();
  void validationTrackerPatience();
  void cancelFromCallback();
  void cancelDuringEpoch();
  void deterministic();
  void nanAtStart();
  void nanJacobianAfterStep();

  void segmentsMerge();
  void segmentsTrainInTurn();
};

void TestLevenbergMarquardt::stopReasonNames() {
  QCOMPARE(std::string(stopReasonName(StopReason::MaxEpochs)), std::string("max_epochs"));
  QCOMPARE(std::string(stopReasonName(StopReason::Goal)), std::string("goal"));
  QCOMPARE(std::string(stopReasonName(StopReason::MinGradient)), std::string("min_gradient"));
  QCOMPARE(std::string(stopReasonName(StopReason::MaxMu)), std::string("max_mu"));
  QCOMPARE(std::string(stopReasonName(StopReason::ValidationChecks)),
           std::string("validation_checks"));
  QCOMPARE(std::string(stopReasonName(StopReason::Cancelled)), std::string("cancelled"));
  QCOMPARE(std::string(stopReasonName(StopReason::NumericalFailure)),
           std::string("numerical_failure"));
  QCOMPARE(std::string(stopReasonName(StopReason::MaxEvaluations)), std::string("max_evaluations"));
  QCOMPARE(std::string(stopReasonName(StopReason::InvalidOptions)), std::string("invalid_options"));
  QVERIFY(trainingFailed(StopReason::InvalidOptions) &&
          trainingFailed(StopReason::NumericalFailure));
  QVERIFY(!trainingFailed(StopReason::Cancelled) && !trainingFailed(StopReason::MaxEpochs));
}

void TestLevenbergMarquardt::invalidOptions_data() {
  QTest::addColumn<int>("field");
  QTest::addColumn<double>("value");
  QTest::addColumn<QString>("names");
  QTest::newRow("epochs") << 0 << -1.0 << "maxEpochs";
  QTest::newRow("goal") << 1 << -1.0 << "goal";
  QTest::newRow("mu") << 2 << 0.0 << "mu";
  QTest::newRow("decrease") << 3 << 1.0 << "muDecrease";
  QTest::newRow("increase") << 4 << 1.0 << "muIncrease";
  QTest::newRow("max") << 5 << 1e-4 << "muMax";
  QTest::newRow("fail") << 6 << 0.0 << "maxFail";
  QTest::newRow("block") << 7 << 0.0 << "blockRows";
  QTest::newRow("nan mu") << 2 << std::nan("") << "mu";
  QTest::newRow("evaluations") << 8 << -1.0 << "maxEvaluations";
}

void TestLevenbergMarquardt::invalidOptions() {
  QFETCH(int, field);
  QFETCH(double, value);
  QFETCH(QString, names);
  LevenbergMarquardtOptions o;
  QVERIFY(o.validate().empty());
  switch (field) {
    case 0:
      o.maxEpochs = static_cast<int>(value);
      break;
    case 1:
      o.goal = value;
      break;
    case 2:
      o.mu = value;
      break;
    case 3:
      o.muDecrease = value;
      break;
    case 4:
      o.muIncrease = value;
      break;
    case 5:
      o.muMax = value;
      break;
    case 6:
      o.maxFail = static_cast<int>(value);
      break;
    case 8:
      o.maxEvaluations = static_cast<int>(value);
      break;
    default:
      o.blockRows = static_cast<Eigen::Index>(value);
      break;
  }
  const std::string message = o.validate();
  QVERIFY2(message.rfind(names.toStdString(), 0) == 0, message.c_str());
  // The trainer refuses them with the reason, and leaves the parameters alone.
  LinearProblem p = randomLinear(10, 2, 1);
  const TrainingSummary s = trainLevenbergMarquardt(p, nullptr, o);
  QCOMPARE(s.reason, StopReason::InvalidOptions);
  QVERIFY(isSentence(s.message));
  QVERIFY(s.message.find(message) != std::string::npos);
  QVERIFY(p.parameters().isZero(0.0));
}

void TestLevenbergMarquardt::dampingRuleExact() {
  LevenbergMarquardtOptions o;
  LmDamping d(o);
  QCOMPARE(d.mu(), 1e-3);
  double expected = 1e-3;
  // A forced sequence: every rejection multiplies by exactly muIncrease, every acceptance by
  // exactly muDecrease (bit for bit, not approximately).
  for (char step : std::string("rrararrrarraaar")) {
    if (step == 'r') {
      d.rejected();
      expected = expected * 10.0;
    } else {
      d.accepted();
      expected = expected * 0.1;
    }
    QVERIFY2(d.mu() == expected, std::to_string(d.mu()).c_str());
  }
  // Exhausted only once mu exceeds muMax.
  o.mu = 1.0;
  o.muMax = 100.0;
  LmDamping e(o);
  e.rejected();
  e.rejected();
  QCOMPARE(e.mu(), 100.0);
  QVERIFY(!e.exhausted());
  e.rejected();
  QVERIFY(e.exhausted());
  // The floor: mu never reaches 0, so a rejection can always raise it again.
  o.mu = 1e-19;
  LmDamping f(o);
  f.accepted();
  QCOMPARE(f.mu(), LmDamping::kMinMu);
  f.accepted();
  QCOMPARE(f.mu(), LmDamping::kMinMu);
  f.rejected();
  QVERIFY(f.mu() == LmDamping::kMinMu * 10.0);
}

void TestLevenbergMarquardt::dampingInTheLoopExact() {
  // Trials in order; each 'a' ends an epoch. NaN trials count as rejected.
  const std::string script = "araarrnaarrrraa";
  ScriptedLm p(script);
  LevenbergMarquardtOptions o = exactOptions();
  o.maxEpochs = static_cast<int>(std::count(script.begin(), script.end(), 'a'));
  const TrainingSummary s = trainLevenbergMarquardt(p, nullptr, o);
  QCOMPARE(s.reason, StopReason::MaxEpochs);
  QCOMPARE(s.epochs, o.maxEpochs);
  QCOMPARE(static_cast<int>(s.history.size()), o.maxEpochs + 1);

  double mu = o.mu;
  int epoch = 0;
  QVERIFY(s.history[0].mu == mu);
  for (char trial : script) {
    if (trial != 'a') {
      mu = mu * o.muIncrease;
      continue;
    }
    mu = mu * o.muDecrease;
    ++epoch;
    const EpochRecord& r = s.history[static_cast<std::size_t>(epoch)];
    QCOMPARE(r.epoch, epoch);
    QVERIFY2(r.mu == mu, (std::to_string(r.mu) + " != " + std::to_string(mu)).c_str());
    QCOMPARE(r.trainMse, std::pow(0.25, epoch));  // the residual halves each accepted epoch
  }
}

void TestLevenbergMarquardt::evaluationBudgetCountsLikeMinpack_data() {
  QTest::addColumn<int>("budget");
  QTest::addColumn<int>("epochs");
  // Script "rra" "ra" "a" "rrr": evaluation 1 is the start, 2-4 the first epoch's trials, ...
  QTest::newRow("start only") << 1 << 0;
  QTest::newRow("inside the first epoch") << 3 << 0;
  QTest::newRow("on the first acceptance") << 4 << 1;
  QTest::newRow("on a rejection") << 5 << 1;
  QTest::newRow("after three epochs") << 7 << 3;
  QTest::newRow("inside the last rejections") << 9 << 3;
}

void TestLevenbergMarquardt::evaluationBudgetCountsLikeMinpack() {
  // MINPACK's maxfev: the initial evaluation and every trial count; the run stops as soon as
  // the count reaches the budget, keeping an accepted last trial (lmder's info = 5).
  QFETCH(int, budget);
  QFETCH(int, epochs);
  ScriptedLm p("rraraarrrrrr");
  LevenbergMarquardtOptions o = exactOptions();
  o.maxEvaluations = budget;
  const TrainingSummary s = trainLevenbergMarquardt(p, nullptr, o);
  QCOMPARE(s.reason, StopReason::MaxEvaluations);
  QCOMPARE(s.epochs, epochs);
  QCOMPARE(s.history.back().trainMse, std::pow(0.25, epochs));
}

void TestLevenbergMarquardt::maxMuWhenNoStepHelps() {
  ScriptedLm p(std::string(100, 'r'));
  const LevenbergMarquardtOptions o = exactOptions();
  const TrainingSummary s = trainLevenbergMarquardt(p, nullptr, o);
  QCOMPARE(s.reason, StopReason::MaxMu);
  QCOMPARE(s.epochs, 0);
  QCOMPARE(s.history.size(), std::size_t(1));
  QVERIFY(isSentence(s.message));
  QVERIFY(p.parameters().isZero(0.0));  // the start, untouched
  // Trials: one per mu value from 1e-3 up to the last one <= muMax.
  int trials = 0;
  for (double mu = o.mu; mu <= o.muMax; mu *= o.muIncrease)
    ++trials;
  QCOMPARE(trials, 14);
  QCOMPARE(p.calls(), 1 + trials);  // the start's normal equations, then the trials
}

void TestLevenbergMarquardt::accumulationMatchesOneBlock_data() {
  QTest::addColumn<qlonglong>("blockRows");
  QTest::addColumn<int>("threads");
  for (qlonglong block : {1, 7, 100, 5000, 100000})
    for (int threads : {1, 2, 3})
      QTest::addRow("block %lld, %d threads", block, threads) << block << threads;
}

void TestLevenbergMarquardt::accumulationMatchesOneBlock() {
  QFETCH(qlonglong, blockRows);
  QFETCH(int, threads);
  TanhSum p(5000);
  // The truth: the whole Jacobian at once.
  Eigen::VectorXd r;
  Eigen::MatrixXd j;
  p.evaluate(0, p.residualCount(), r, &j);
  const Eigen::MatrixXd jtj = j.transpose() * j;
  const Eigen::VectorXd jtr = j.transpose() * r;

  RowAccumulator accumulator(blockRows, threads);
  const Accumulation a = accumulator.accumulate(p, Accumulate::NormalEquations);
  QVERIFY(!a.cancelled);
  QVERIFY(a.finite());
  QVERIFY(relativeError(a.jtj, jtj) < 1e-12);
  QVERIFY(relativeError(a.jtr, jtr) < 1e-12);
  QVERIFY(std::abs(a.sse - r.squaredNorm()) < 1e-12 * r.squaredNorm());
  QVERIFY(a.jtj == a.jtj.transpose());

  // Bit-identical for any team size (fixed partitions), and the lighter modes agree.
  RowAccumulator alone(blockRows, 1);
  const Accumulation b = alone.accumulate(p, Accumulate::NormalEquations);
  QVERIFY(b.jtj == a.jtj && b.jtr == a.jtr && b.sse == a.sse);
  const Accumulation again = accumulator.accumulate(p, Accumulate::NormalEquations);  // reused
  QVERIFY(again.jtj == a.jtj && again.jtr == a.jtr && again.sse == a.sse);
  const Accumulation g = accumulator.accumulate(p, Accumulate::Gradient);
  QVERIFY(g.jtr == a.jtr && g.sse == a.sse && g.jtj.size() == 0);
  const Accumulation e = accumulator.accumulate(p, Accumulate::Sse);
  QVERIFY(std::abs(e.sse - a.sse) < 1e-13 * a.sse && e.jtr.size() == 0);
}

void TestLevenbergMarquardt::accumulationUsesTheTeam() {
  TanhSum p(5000);
  // Always: the members run even when the machine is busy (the test run's other tests).
  RowAccumulator accumulator(256, 2, TeamSharing::Always);
  QCOMPARE(accumulator.threads(), 2);
  (void)accumulator.accumulate(p, Accumulate::NormalEquations);
  QCOMPARE(p.threadsSeen(), std::size_t(2));
  // A stop requested before the first block: nothing is evaluated and the sums say so.
  std::stop_source source;
  source.request_stop();
  const int before = p.calls();
  const Accumulation a = accumulator.accumulate(p, Accumulate::NormalEquations, source.get_token());
  QVERIFY(a.cancelled);
  QCOMPARE(p.calls(), before);
  // An exception from evaluate() on either thread reaches the caller; the team survives it.
  p.onEvaluate = [](Eigen::Index begin, Eigen::Index, bool) {
    if (begin >= 2500) throw std::runtime_error("evaluate failed");
  };
  QVERIFY_THROWS_EXCEPTION(std::runtime_error,
                           (void)accumulator.accumulate(p, Accumulate::NormalEquations));
  p.onEvaluate = nullptr;
  QVERIFY(accumulator.accumulate(p, Accumulate::NormalEquations).finite());
}

void TestLevenbergMarquardt::normalProductThroughTheJacobian_data() {
  QTest::addColumn<qlonglong>("blockRows");
  QTest::addColumn<int>("threads");
  for (qlonglong block : {7, 300, 100000})
    for (int threads : {1, 2, 3})
      QTest::addRow("block %lld, %d threads", block, threads) << block << threads;
}

void TestLevenbergMarquardt::normalProductThroughTheJacobian() {
  QFETCH(qlonglong, blockRows);
  QFETCH(int, threads);
  TanhSum p(5000);
  Eigen::VectorXd r;
  Eigen::MatrixXd j;
  p.evaluate(0, p.residualCount(), r, &j);
  const Eigen::VectorXd d = (Eigen::VectorXd(6) << 1.0, -2.0, 0.5, 3.0, -0.25, 1.5).finished();
  const Eigen::VectorXd truth = j.transpose() * (j * d);

  RowAccumulator accumulator(blockRows, threads);
  (void)accumulator.accumulate(p, Accumulate::NormalEquations);
  const int calls = p.calls();
  const Eigen::VectorXd kept = accumulator.normalProduct(p, d);
  QCOMPARE(p.calls(), calls);  // the Jacobian of the accumulation was kept
  QVERIFY(relativeError(kept, truth) < 1e-13);

  // Another problem with the same rows (not the one accumulated): evaluated again, same bits.
  TanhSum other(5000);
  const Eigen::VectorXd evaluated = accumulator.normalProduct(other, d);
  QVERIFY(other.calls() > 0);
  QVERIFY(evaluated == kept);
  // Other parameters: evaluated at them, not from the kept blocks.
  Eigen::VectorXd moved = p.parameters();
  moved(0) += 0.1;
  p.setParameters(moved);
  Eigen::MatrixXd jMoved;
  p.evaluate(0, p.residualCount(), r, &jMoved);
  QVERIFY(relativeError(accumulator.normalProduct(p, d), jMoved.transpose() * (jMoved * d)) <
          1e-13);
  // Lighter accumulations in between do not drop the kept blocks.
  TanhSum q(5000);
  RowAccumulator one(blockRows, 1);
  (void)one.accumulate(q, Accumulate::NormalEquations);
  (void)one.accumulate(q, Accumulate::Sse);
  (void)one.accumulate(q, Accumulate::Gradient);
  const int before = q.calls();
  QVERIFY(one.normalProduct(q, d) == kept);  // and the same bits on one thread
  QCOMPARE(q.calls(), before);
}

void TestLevenbergMarquardt::sequentialProblemIsOneCall() {
  // A recurrent problem must be evaluated in one call over all rows.
  class Sequential : public LinearProblem {
   public:
    using LinearProblem::LinearProblem;
    bool rowsIndependent() const override { return false; }
  };
  LinearProblem source = randomLinear(3000, 4, 7);
  Sequential p(source.a(), source.b(), Eigen::VectorXd::Zero(4));
  p.onEvaluate = [&](Eigen::Index begin, Eigen::Index end, bool) {
    QCOMPARE(begin, Eigen::Index(0));
    QCOMPARE(end, Eigen::Index(3000));
  };
  QCOMPARE(usefulThreads(4, p), 1);
  RowAccumulator accumulator(16, 2);
  const Accumulation a = accumulator.accumulate(p, Accumulate::NormalEquations);
  QCOMPARE(p.calls(), 1);
  QVERIFY(relativeError(a.jtj, p.a().transpose() * p.a()) < 1e-12);
  LevenbergMarquardtOptions o;
  o.blockRows = 16;
  const TrainingSummary s = trainLevenbergMarquardt(p, nullptr, o);
  QVERIFY(relativeError(p.parameters(), p.solution()) < 1e-8);
  QVERIFY(s.epochs > 0);
}

void TestLevenbergMarquardt::linearReachesNormalEquations() {
  LinearProblem p = randomLinear(40, 5, 3);
  const TrainingSummary s = trainLevenbergMarquardt(p, nullptr, exactOptions());
  // Not to 1e-15: near the minimum a step of relative size d changes the SSE by O(d^2), so
  // steps below ~sqrt(eps) cannot show a decrease and are rejected (MATLAB's rule too).
  QVERIFY2(relativeError(p.parameters(), p.solution()) < 1e-8,
           QByteArray::number(relativeError(p.parameters(), p.solution())).constData());
  // It ends because no step lowers the error any further, or the gradient vanished.
  QVERIFY(s.reason == StopReason::MaxMu || s.reason == StopReason::MinGradient);
}

// Issue 18: trainbr on a linear model, where the Gauss-Newton Hessian is exact and MacKay's
// evidence framework has a closed form. At the end, with the final alpha and beta: the weights
// are the posterior mode w = (beta A'A + alpha I)^-1 beta A'b, the effective number of
// parameters is gamma = sum_i beta l_i / (beta l_i + alpha) over the eigenvalues l_i of A'A
// (computed here by an independent symmetric eigensolver), and alpha = gamma / (2 ||w||^2),
// beta = (N - gamma) / (2 SSE) hold.
void TestLevenbergMarquardt::bayesianRegularisationReachesMacKaysFixedPoint() {
  // b = A w_true + noise (pure noise would rightly drive alpha to infinity: no evidence of w).
  const LinearProblem shape = randomLinear(40, 5, 3);
  Random random(17);
  Eigen::VectorXd truth(5);
  truth << 1.0, -2.0, 0.5, 3.0, -1.0;
  Eigen::VectorXd b = shape.a() * truth;
  for (Eigen::Index i = 0; i < b.size(); ++i)
    b(i) += random.uniform(-0.5, 0.5);
  LinearProblem p(shape.a(), b, Eigen::VectorXd::Zero(5));
  LevenbergMarquardtOptions o = exactOptions();
  o.bayesian = true;
  o.maxEpochs = 2000;
  const TrainingSummary s = trainLevenbergMarquardt(p, nullptr, o);
  QVERIFY2(!trainingFailed(s.reason), s.message.c_str());
  const double alpha = s.alpha, beta = s.beta, gamma = s.effectiveParameters;
  qInfo("%s after %d epochs: alpha %.10g beta %.10g gamma %.10g", s.message.c_str(), s.epochs,
        alpha, beta, gamma);
  QVERIFY2(alpha > 0.0 && beta > 0.0 && gamma > 0.0 && gamma < 5.0,
           qPrintable(QString("alpha %1 beta %2 gamma %3").arg(alpha).arg(beta).arg(gamma)));
  const Eigen::MatrixXd ata = p.a().transpose() * p.a();
  const Eigen::VectorXd l = symmetricEigen(ata).values;
  double gammaTruth = 0.0;
  for (Eigen::Index i = 0; i < l.size(); ++i)
    gammaTruth += beta * l(i) / (beta * l(i) + alpha);
  Eigen::MatrixXd h = beta * ata;
  h.diagonal().array() += alpha;
  const Eigen::VectorXd mode = solveSymmetric(h, beta * p.a().transpose() * p.b());
  const Eigen::VectorXd w = p.parameters();
  const double sse = (p.a() * w - p.b()).squaredNorm();
  QVERIFY2(relativeError(w, mode) < 1e-7, qPrintable(QString::number(relativeError(w, mode))));
  QVERIFY2(std::abs(gamma - gammaTruth) < 1e-7 * gammaTruth,
           qPrintable(QString("gamma %1, MacKay's %2").arg(gamma).arg(gammaTruth)));
  QVERIFY2(std::abs(alpha - gammaTruth / (2.0 * w.squaredNorm())) < 1e-6 * alpha,
           qPrintable(QString::number(alpha)));
  QVERIFY2(std::abs(beta - (40.0 - gammaTruth) / (2.0 * sse)) < 1e-6 * beta,
           qPrintable(QString::number(beta)));
  // Regularised: the weights are shrunk from the least-squares solution.
  QVERIFY(w.norm() < p.solution().norm());
  // Not with the trust region, and not together with a fixed weight decay.
  o.strategy = LmStrategy::TrustRegion;
  QVERIFY(!o.validate().empty());
  o.strategy = LmStrategy::Trainlm;
  o.weightDecay = 0.1;
  QVERIFY(!o.validate().empty());
}

// A fixed weight decay lambda: the minimum of SSE + lambda ||w||^2 on a linear problem is the
// ridge solution (A'A + lambda I)^-1 A'b.
void TestLevenbergMarquardt::weightDecayReachesTheRidgeSolution() {
  LinearProblem p = randomLinear(40, 5, 4);
  LevenbergMarquardtOptions o = exactOptions();
  o.weightDecay = 3.0;
  const TrainingSummary s = trainLevenbergMarquardt(p, nullptr, o);
  QVERIFY2(!trainingFailed(s.reason), s.message.c_str());
  Eigen::MatrixXd h = p.a().transpose() * p.a();
  h.diagonal().array() += 3.0;
  const Eigen::VectorXd ridge = solveSymmetric(h, p.a().transpose() * p.b());
  QVERIFY2(relativeError(p.parameters(), ridge) < 1e-8,
           qPrintable(QString::number(relativeError(p.parameters(), ridge))));
  QCOMPARE(s.effectiveParameters, -1.0);
}

void TestLevenbergMarquardt::nistCertified_data() {
  // NIST StRD nonlinear regression, https://www.itl.nist.gov/div898/strd/nls/nls_main.shtml:
  // certified parameters and residual sum of squares, from both official starts.
  const std::vector<double> misraX{77.6,  114.9, 141.1, 190.8, 239.9, 289.0, 332.8,
                                   378.4, 434.8, 477.3, 536.8, 593.1, 689.1, 760.0};
  const std::vector<double> misraY{10.07, 14.73, 17.94, 23.93, 29.61, 35.18, 40.02,
                                   44.82, 50.76, 55.05, 61.01, 66.40, 75.47, 81.78};
  const std::vector<double> boxX{1, 2, 3, 5, 7, 10};
  const std::vector<double> boxY{109, 149, 149, 191, 213, 224};
  QTest::addColumn<std::vector<double>>("x");
  QTest::addColumn<std::vector<double>>("y");
  QTest::addColumn<Eigen::VectorXd>("start");
  QTest::addColumn<Eigen::VectorXd>("certified");
  QTest::addColumn<double>("rss");
  const Eigen::VectorXd misra = vec({2.3894212918E+02, 5.5015643181E-04});
  const Eigen::VectorXd box = vec({2.1380940889E+02, 5.4723748542E-01});
  QTest::newRow("Misra1a start 1")
      << misraX << misraY << vec({500, 1e-4}) << misra << 1.2455138894E-01;
  QTest::newRow("Misra1a start 2")
      << misraX << misraY << vec({250, 5e-4}) << misra << 1.2455138894E-01;
  QTest::newRow("BoxBOD start 1") << boxX << boxY << vec({1, 1}) << box << 1.1680088766E+03;
  QTest::newRow("BoxBOD start 2") << boxX << boxY << vec({100, 0.75}) << box << 1.1680088766E+03;
}

void TestLevenbergMarquardt::nistCertified() {
  QFETCH(std::vector<double>, x);
  QFETCH(std::vector<double>, y);
  QFETCH(Eigen::VectorXd, start);
  QFETCH(Eigen::VectorXd, certified);
  QFETCH(double, rss);
  for (LmStrategy strategy : {LmStrategy::Trainlm, LmStrategy::TrustRegion}) {
    SaturationCurve p(x, y, start);
    LevenbergMarquardtOptions o = exactOptions();
    o.strategy = strategy;
    o.stepTolerance = 1e-14;
    const TrainingSummary s = trainLevenbergMarquardt(p, nullptr, o);
    const Eigen::VectorXd w = p.parameters();
    for (Eigen::Index i = 0; i < w.size(); ++i)
      QVERIFY2(std::abs(w(i) - certified(i)) < 1e-7 * std::abs(certified(i)),
               (std::string(lmStrategyName(strategy)) + ": " + std::to_string(w(i)) + " after " +
                std::to_string(s.epochs) + " epochs, " + s.message)
                   .c_str());
    const double sse = s.history.back().trainMse * static_cast<double>(x.size());
    QVERIFY(std::abs(sse - rss) < 1e-8 * rss);
  }
}

void TestLevenbergMarquardt::rosenbrock() {
  for (LmStrategy strategy : {LmStrategy::Trainlm, LmStrategy::TrustRegion}) {
    Rosenbrock p(vec({-1.2, 1.0}));
    LevenbergMarquardtOptions o = exactOptions();
    o.strategy = strategy;
    o.stepTolerance = 1e-14;
    const TrainingSummary s = trainLevenbergMarquardt(p, nullptr, o);
    QVERIFY2((p.parameters() - vec({1.0, 1.0})).norm() < 1e-10, s.message.c_str());
  }
}

void TestLevenbergMarquardt::trustRegionStopsOnMinStep() {
  // A consistent linear system: once solved, every further step is rejected as too small to
  // matter and the radius collapses (no mu_max with this strategy), or the refined step solves
  // it so exactly that the gradient is 0 (seen with the asan build's rounding).
  LinearProblem p = randomLinear(40, 3, 8);
  LevenbergMarquardtOptions o = exactOptions();
  o.strategy = LmStrategy::TrustRegion;
  const TrainingSummary s = trainLevenbergMarquardt(p, nullptr, o);
  QVERIFY2(s.reason == StopReason::MinStep || s.reason == StopReason::Goal ||
               (s.reason == StopReason::MinGradient && s.history.back().gradientNorm == 0.0),
           s.message.c_str());
  QVERIFY(relativeError(p.parameters(), p.solution()) < 1e-10);
  QCOMPARE(std::string(stopReasonName(StopReason::MinStep)), std::string("min_step"));
  QCOMPARE(std::string(lmStrategyName(LmStrategy::TrustRegion)), std::string("trust-region"));
}

void TestLevenbergMarquardt::firstRecordIsTheStart() {
  LinearProblem p = randomLinear(30, 3, 5);
  const Eigen::VectorXd r0 = -p.b();  // r = A 0 - b
  LevenbergMarquardtOptions o;
  o.maxEpochs = 2;
  std::vector<int> epochs;
  const TrainingSummary s = trainLevenbergMarquardt(
      p, nullptr, o, [&](const EpochRecord& r) { epochs.push_back(r.epoch); });
  QCOMPARE(epochs, (std::vector<int>{0, 1, 2}));
  QCOMPARE(s.reason, StopReason::MaxEpochs);
  QCOMPARE(s.bestEpoch, 2);
  const EpochRecord& first = s.history.front();
  QCOMPARE(first.trainMse, r0.squaredNorm() / 30.0);
  QCOMPARE(first.gradientNorm, (p.a().transpose() * r0).norm());  // ||J'r||, gradient of SSE/2
  QCOMPARE(first.validationMse, -1.0);
  for (std::size_t i = 1; i < s.history.size(); ++i) {
    QVERIFY(s.history[i].trainMse < s.history[i - 1].trainMse);
    QVERIFY(s.history[i].elapsed >= s.history[i - 1].elapsed);
  }
}

void TestLevenbergMarquardt::goalAndMinGradientStop() {
  LinearProblem p = randomLinear(30, 3, 5);
  const double optimum = (p.a() * p.solution() - p.b()).squaredNorm() / 30.0;
  const double start = p.b().squaredNorm() / 30.0;
  LevenbergMarquardtOptions o;
  o.goal = optimum + 1e-3 * (start - optimum);
  TrainingSummary s = trainLevenbergMarquardt(p, nullptr, o);
  QCOMPARE(s.reason, StopReason::Goal);
  QVERIFY(s.history.back().trainMse <= o.goal);
  QVERIFY(s.history[s.history.size() - 2].trainMse > o.goal);

  p.setParameters(Eigen::VectorXd::Zero(3));
  o.goal = 0.0;
  o.minGradient = 1e-3;
  s = trainLevenbergMarquardt(p, nullptr, o);
  QCOMPARE(s.reason, StopReason::MinGradient);
  QVERIFY(s.history.back().gradientNorm <= 1e-3);
  QVERIFY(isSentence(s.message));
}

void TestLevenbergMarquardt::validationStopRestoresBest() {
  // Training pulls w from 0 straight to (1, 1) (J'J = I, so every step is along the line);
  // the validation minimum lies 5 % of the way, so its error falls, then rises for good.
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(2, 2);
  LinearProblem train(identity, vec({1, 1}), Eigen::VectorXd::Zero(2));
  LinearProblem validation(identity, vec({0.05, 0.05}), Eigen::VectorXd::Zero(2));
  LevenbergMarquardtOptions o;
  o.mu = 100.0;        // small steps at first ...
  o.muDecrease = 0.5;  // ... growing slowly
  std::vector<Eigen::VectorXd> weights;
  const TrainingSummary s = trainLevenbergMarquardt(
      train, &validation, o, [&](const EpochRecord&) { weights.push_back(train.parameters()); });

  QCOMPARE(s.reason, StopReason::ValidationChecks);
  std::size_t best = 0;
  for (std::size_t i = 1; i < s.history.size(); ++i)
    if (s.history[i].validationMse < s.history[best].validationMse) best = i;
  QVERIFY(best > 0);
  QCOMPARE(s.bestEpoch, static_cast<int>(best));
  QCOMPARE(s.epochs, s.bestEpoch + o.maxFail);
  for (std::size_t i = best + 1; i < s.history.size(); ++i)
    QVERIFY(s.history[i].validationMse > s.history[i - 1].validationMse);
  QVERIFY(sameBits(train.parameters(), weights[best]));
  QVERIFY(sameBits(validation.parameters(), weights[best]));
  QVERIFY(isSentence(s.message));
}

void TestLevenbergMarquardt::validationPatience() {
  // The problem of validationStopRestoresBest: with patience 3 the run goes on to epoch
  // best + max(maxFail, ceil(3 best)) (the error never falls again) and still keeps the best.
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(2, 2);
  LinearProblem train(identity, vec({1, 1}), Eigen::VectorXd::Zero(2));
  LinearProblem validation(identity, vec({0.05, 0.05}), Eigen::VectorXd::Zero(2));
  LevenbergMarquardtOptions o;
  o.mu = 100.0;
  o.muDecrease = 0.9;  // slower still, so that the best epoch is late enough to count
  o.minGradient = 0.0;
  o.patience = 3.0;
  std::vector<Eigen::VectorXd> weights;
  const TrainingSummary s = trainLevenbergMarquardt(
      train, &validation, o, [&](const EpochRecord&) { weights.push_back(train.parameters()); });

  QCOMPARE(s.reason, StopReason::ValidationChecks);
  QVERIFY2(3 * s.bestEpoch > o.maxFail, qPrintable(QString::number(s.bestEpoch)));
  QCOMPARE(s.epochs, s.bestEpoch + static_cast<int>(std::ceil(3.0 * s.bestEpoch)));
  QVERIFY(sameBits(train.parameters(), weights[static_cast<std::size_t>(s.bestEpoch)]));
  QVERIFY(isSentence(s.message));
}

void TestLevenbergMarquardt::validationTrackerPatience() {
  // A held-out error that stalls after epoch 10 and falls again at epoch 29: after 6 checks
  // (MATLAB) the run ends at 16; with patience 1 it waits max(6, 10) epochs and misses the
  // fall too; with patience 2 it waits 20, sees the fall and then waits 2 x 29 = 58 more.
  const Eigen::VectorXd w = Eigen::VectorXd::Zero(1);
  auto run = [&](double patience) {
    ValidationTracker checks(6, patience);
    int epoch = 0;
    for (; epoch <= 200 && !checks.exhausted(); ++epoch)
      checks.observe(epoch,
                     epoch <= 10  ? 1.0 / (epoch + 1)
                     : epoch < 29 ? 0.5
                                  : 0.01 + 1e-5 * (epoch - 29),
                     w);
    return std::pair{epoch - 1, checks.bestEpoch()};
  };
  QCOMPARE(run(0.0), std::make_pair(16, 10));
  QCOMPARE(run(1.0), std::make_pair(20, 10));
  QCOMPARE(run(2.0), std::make_pair(29 + 58, 29));
}

void TestLevenbergMarquardt::cancelFromCallback() {
  // Stop requested from the callback of epoch 3: epochs == 3 exactly, with epoch 3's weights.
  Rosenbrock p(vec({-1.2, 1.0}));
  std::stop_source source;
  Eigen::VectorXd third;
  const TrainingSummary s = trainLevenbergMarquardt(
      p, nullptr, exactOptions(),
      [&](const EpochRecord& r) {
        if (r.epoch == 3) {
          third = p.parameters();
          source.request_stop();
        }
      },
      source.get_token());
  QCOMPARE(s.reason, StopReason::Cancelled);
  QCOMPARE(s.epochs, 3);
  QCOMPARE(s.history.back().epoch, 3);
  QVERIFY(sameBits(p.parameters(), third));
}

void TestLevenbergMarquardt::cancelDuringEpoch() {
  // Stop requested inside a trial step of epoch e (from the problem itself): the run ends within
  // that epoch, with epochs == e - 1 and epoch e - 1's weights.
  Rosenbrock p(vec({-1.2, 1.0}));
  std::stop_source source;
  std::vector<Eigen::VectorXd> weights;
  int trials = 0, epochAtStop = -1;
  p.onEvaluate = [&](Eigen::Index, Eigen::Index, bool jacobian) {
    if (!jacobian && ++trials == 5) {
      epochAtStop = static_cast<int>(weights.size());  // epochs 0 .. e-1 were reported
      source.request_stop();
    }
  };
  const TrainingSummary s = trainLevenbergMarquardt(
      p, nullptr, exactOptions(), [&](const EpochRecord&) { weights.push_back(p.parameters()); },
      source.get_token());
  QCOMPARE(s.reason, StopReason::Cancelled);
  QVERIFY(epochAtStop > 0);
  QCOMPARE(s.epochs, epochAtStop - 1);
  QCOMPARE(static_cast<int>(weights.size()), epochAtStop);
  QVERIFY(sameBits(p.parameters(), weights.back()));
}

void TestLevenbergMarquardt::deterministic() {
  auto run = [](int threads, Eigen::VectorXd& w) {
    TanhSum p(5000);
    LevenbergMarquardtOptions o;
    o.maxEpochs = 25;
    o.blockRows = 300;
    o.threads = threads;
    TrainingSummary s = trainLevenbergMarquardt(p, nullptr, o);
    w = p.parameters();
    return s;
  };
  Eigen::VectorXd w1, w2, w3, w4;
  const TrainingSummary a = run(2, w1), b = run(2, w2), c = run(1, w3);
  QVERIFY(a.history.back().trainMse < 0.1 * a.history.front().trainMse);
  QVERIFY(sameBits(w1, w2));
  QVERIFY(sameBits(w1, w3));  // the thread count does not change a bit
  {
    // With more runnable threads than cores the team's caller does every member's part in turn
    // (training.cpp, coresToSpare): the same bits again.
    std::atomic<bool> busy{true};
    std::vector<std::jthread> load;
    for (unsigned i = 0; i < std::max(1u, std::thread::hardware_concurrency()) + 2; ++i)
      load.emplace_back([&busy] {
        while (busy.load(std::memory_order_relaxed)) {
        }
      });
    run(2, w4);
    busy = false;
  }
  QVERIFY(sameBits(w1, w4));
  QCOMPARE(a.history.size(), c.history.size());
  for (std::size_t i = 0; i < a.history.size(); ++i) {
    QVERIFY(a.history[i].trainMse == b.history[i].trainMse);
    QVERIFY(a.history[i].trainMse == c.history[i].trainMse);
    QVERIFY(a.history[i].mu == c.history[i].mu);
  }
}

void TestLevenbergMarquardt::nanAtStart() {
  // b2 = NaN: the error is not finite at the start.
  SaturationCurve p({1, 2, 3}, {1, 2, 3}, vec({1.0, std::nan("")}));
  const TrainingSummary s = trainLevenbergMarquardt(p, nullptr, LevenbergMarquardtOptions{});
  QCOMPARE(s.reason, StopReason::NumericalFailure);
  QCOMPARE(s.epochs, 0);
  QVERIFY(isSentence(s.message));
  QCOMPARE(p.parameters()(0), 1.0);
}

void TestLevenbergMarquardt::nanJacobianAfterStep() {
  // The residuals stay finite, but the Jacobian turns NaN once w(0) > 0.5: the step into that
  // region is accepted by its error, then its normal equations fail. The epoch-before weights
  // are kept.
  class Poisoned : public LinearProblem {
   public:
    using LinearProblem::LinearProblem;

   protected:
    void compute(Eigen::Index begin, Eigen::Index end, Eigen::VectorXd& r,
                 Eigen::MatrixXd* j) const override {
      LinearProblem::compute(begin, end, r, j);
      if (j && w_(0) > 0.5) j->setConstant(std::nan(""));
    }
  };
  Poisoned p(Eigen::MatrixXd::Identity(2, 2), vec({1, 1}), Eigen::VectorXd::Zero(2));
  LevenbergMarquardtOptions o;
  o.mu = 3.0;  // first step 1/4 of the way, the second past 0.5
  std::vector<Eigen::VectorXd> weights;
  const TrainingSummary s = trainLevenbergMarquardt(
      p, nullptr, o, [&](const EpochRecord&) { weights.push_back(p.parameters()); });
  QCOMPARE(s.reason, StopReason::NumericalFailure);
  QVERIFY(isSentence(s.message));
  QCOMPARE(s.epochs, 1);
  QVERIFY(sameBits(p.parameters(), weights.back()));
  QVERIFY(p.parameters().allFinite());
}

void TestLevenbergMarquardt::segmentsMerge() {
  auto fake = [](int epochs, StopReason reason, int best) {
    TrainingSummary s;
    s.reason = reason;
    s.message = std::to_string(epochs);
    s.epochs = epochs;
    s.bestEpoch = best;
    s.seconds = 1.0;
    for (int e = 0; e <= epochs; ++e)
      s.history.push_back({e, 1.0, -1.0, 0.0, 0.0, 0.5 * e});
    return s;
  };
  std::vector<int> calls, budgets;
  TrainingSummary m = trainInSegments(3, 4, [&](int segment, int epochs) {
    calls.push_back(segment);
    budgets.push_back(epochs);
    return fake(segment == 1 ? 2 : 4, segment == 1 ? StopReason::Goal : StopReason::MaxEpochs, 1);
  });
  QCOMPARE(calls, (std::vector<int>{0, 1, 2}));  // a goal ends only its own segment
  QCOMPARE(budgets, (std::vector<int>{4, 4, 4}));
  QCOMPARE(m.epochs, 10);
  QCOMPARE(m.bestEpoch, 6 + 1);
  QCOMPARE(m.seconds, 3.0);
  QCOMPARE(m.reason, StopReason::MaxEpochs);
  QCOMPARE(m.history.size(), std::size_t(11));
  for (std::size_t i = 0; i < m.history.size(); ++i)
    QCOMPARE(m.history[i].epoch, int(i));
  QCOMPARE(m.history[5].elapsed, 1.0 + 0.5);  // segment 2's first epoch, after 1 s

  calls.clear();
  m = trainInSegments(3, 4, [&](int segment, int) {
    calls.push_back(segment);
    return fake(1, segment == 1 ? StopReason::Cancelled : StopReason::MaxEpochs, 1);
  });
  QCOMPARE(calls, (std::vector<int>{0, 1}));  // cancelling ends the whole run
  QCOMPARE(m.reason, StopReason::Cancelled);
  QCOMPARE(m.epochs, 2);
}

void TestLevenbergMarquardt::segmentsTrainInTurn() {
  // Two halves of one linear problem trained in turn, parameters carried over by the caller.
  LinearProblem whole = randomLinear(200, 3, 11);
  LinearProblem first(whole.a().topRows(100), whole.b().head(100), Eigen::VectorXd::Zero(3));
  LinearProblem second(whole.a().bottomRows(100), whole.b().tail(100), Eigen::VectorXd::Zero(3));
  LinearProblem* parts[] = {&first, &second};
  Eigen::VectorXd w = Eigen::VectorXd::Zero(3);
  const TrainingSummary s = trainInSegments(2, 30, [&](int segment, int epochs) {
    LinearProblem& p = *parts[segment];
    p.setParameters(w);
    LevenbergMarquardtOptions o = exactOptions();
    o.maxEpochs = epochs;
    TrainingSummary part = trainLevenbergMarquardt(p, nullptr, o);
    w = p.parameters();
    return part;
  });
  QVERIFY(s.epochs > 0);
  // The last segment's least-squares solution is where it ends.
  QVERIFY(relativeError(w, second.solution()) < 1e-8);
}

QTEST_APPLESS_MAIN(TestLevenbergMarquardt)
#include "test_levenberg_marquardt.moc"
