// Tuning (issue 7): the FOPDT fit against exact first-order-plus-dead-time responses, Skogestad's
// SIMC rule against its formulas worked by hand, and the suggestions on a plant with a known
// FOPDT.
#include <QtTest>
#include <cmath>
#include <complex>
#include <deque>
#include <memory>
#include <numbers>
#include <stop_token>
#include <unsupported/Eigen/MatrixFunctions>

#include "control/relay.h"
#include "control/tuning.h"
#include "plant/linear_plant.h"

using namespace airmotor;

namespace {

// y(k+1) = a y(k) + b u(k - d): exactly the FOPDT K = b / (1 - a), tau = -ts / ln a, theta =
// d ts at the sampling instants of a step.
class DelayedFirstOrder : public Plant {
 public:
  DelayedFirstOrder(double a, double b, int d, double ts) : a_(a), b_(b), d_(d), ts_(ts) {
    reset(1);
  }
  std::string name() const override { return "delayed first order"; }
  double ts() const override { return ts_; }
  Status setTs(double) override { return Error{"fixed"}; }
  SignalInfo input() const override { return {"u", "V", -10.0, 10.0}; }
  SignalInfo output() const override { return {"y", "rev/min", -100.0, 100.0}; }
  double safeInput() const override { return 0.0; }
  void reset(std::uint64_t) override {
    y_ = 0.0;
    pending_.assign(static_cast<std::size_t>(d_), 0.0);
  }
  double measure() const override { return y_; }
  double step(double u) override {
    pending_.push_back(u);
    const double acting = pending_.front();
    pending_.pop_front();
    y_ = a_ * y_ + b_ * acting;
    return y_;
  }

 private:
  double a_, b_;
  int d_;
  double ts_, y_ = 0.0;
  std::deque<double> pending_;
};

std::function<Result<std::unique_ptr<Plant>>()> maker(double a, double b, int d, double ts) {
  return [=]() -> Result<std::unique_ptr<Plant>> {
    return std::unique_ptr<Plant>(std::make_unique<DelayedFirstOrder>(a, b, d, ts));
  };
}

// The same plant behind a dead band: inputs with |u| < band do nothing (a motor below breakaway).
class DeadBandFirstOrder : public DelayedFirstOrder {
 public:
  DeadBandFirstOrder(double a, double b, double band, double ts)
      : DelayedFirstOrder(a, b, 0, ts), band_(band) {}
  double step(double u) override { return DelayedFirstOrder::step(std::abs(u) < band_ ? 0.0 : u); }

 private:
  double band_;
};

// The margins by brute force, independently of piMargins' closed-form magnitude and phase:
// L(jw) in complex arithmetic on a fine log grid, its phase unwrapped from w -> 0.
LoopMargins marginsByComplexSweep(const Fopdt& m, const PiGains& g, double ts) {
  const double theta = m.deadTime + 0.5 * ts;
  const std::complex<double> j(0.0, 1.0);
  const auto L = [&](double w) {
    return (g.kp + g.ki / (j * w)) * m.gain * std::exp(-j * w * theta) /
           (j * w * m.timeConstant + 1.0);
  };
  LoopMargins out;
  out.gainMargin = std::numeric_limits<double>::infinity();
  double previousPhase = std::arg(L(1e-6)), unwrapped = previousPhase;
  double previousW = 1e-6, previousMag = std::abs(L(1e-6));
  bool crossed = false, phaseCrossed = false;
  for (double w = 1e-6; w < 1e4; w *= 1.0 + 1e-4) {
    const std::complex<double> l = L(w);
    double d = std::arg(l) - previousPhase;
    if (d > std::numbers::pi) d -= 2 * std::numbers::pi;
    if (d < -std::numbers::pi) d += 2 * std::numbers::pi;
    const double before = unwrapped;
    unwrapped += d;
    previousPhase = std::arg(l);
    if (!crossed && previousMag > 1.0 && std::abs(l) <= 1.0) {
      out.crossoverFrequency = w;
      out.phaseMargin = 180.0 + unwrapped * 180.0 / std::numbers::pi;
      crossed = true;
    }
    if (!phaseCrossed && before > -std::numbers::pi && unwrapped <= -std::numbers::pi) {
      out.phaseCrossoverFrequency = w;
      out.gainMargin = 1.0 / std::abs(l);
      phaseCrossed = true;
    }
    previousMag = std::abs(l);
    previousW = w;
    if (crossed && phaseCrossed) break;
  }
  (void)previousW;
  return out;
}

// gain / (s + 1)^3 discretised exactly for a zero-order-hold input at ts: the controllable
// canonical state space (A, B, C) through the matrix exponential of [[A, B], [0, 0]] ts gives
// Phi and Gamma; the denominator is (1 - p q^-1)^3, p = e^-ts, and the numerator follows from
// the first three Markov parameters h_k = C Phi^(k-1) Gamma (an impulse through the difference
// equation: b_0 = h_1, b_1 = h_2 + a_1 h_1, b_2 = h_3 + a_1 h_2 + a_2 h_1).
LinearCoefficients thirdOrderLag(double gain, double ts) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m.block<3, 3>(0, 0) << 0, 1, 0, 0, 0, 1, -1, -3, -3;
  m(2, 3) = 1.0;
  const Eigen::Matrix4d e = (m * ts).exp();
  const Eigen::Matrix3d phi = e.block<3, 3>(0, 0);
  const Eigen::Vector3d gamma = e.block<3, 1>(0, 3);
  const Eigen::RowVector3d c(gain, 0.0, 0.0);
  const double h1 = c * gamma, h2 = c * phi * gamma, h3 = c * phi * phi * gamma;
  const double p = std::exp(-ts);
  LinearCoefficients k;
  k.a = Eigen::Vector3d(-3.0 * p, 3.0 * p * p, -p * p * p);
  k.b = Eigen::Vector3d(h1, h2 + k.a(0) * h1, h3 + k.a(0) * h2 + k.a(1) * h1);
  k.nk = 1;
  return k;
}

std::function<Result<std::unique_ptr<Plant>>()> lagMaker(double gain, double ts) {
  return [=]() -> Result<std::unique_ptr<Plant>> {
    LinearPlantOptions o;
    o.input = {"u", "V", -10.0, 10.0};
    o.output = {"y", "V", -30.0, 30.0};
    Result<LinearPlant> p = LinearPlant::create(ts, thirdOrderLag(gain, ts), o);
    if (!p) return p.error();
    return std::unique_ptr<Plant>(std::make_unique<LinearPlant>(std::move(*p)));
  };
}

// The describing-function prediction for a relay of amplitude d and hysteresis eps around
// gain / (s + 1)^3: G(jw) = -1 / N(a), i.e. arg G(jw) = -3 atan w = -pi + asin(eps / a) with
// a = 4 d |G(jw)| / pi, |G(jw)| = gain / (1 + w^2)^(3/2); solved by bisection on w (without
// hysteresis the phase crossover w = sqrt 3). Returns {Ku = 4 d / (pi a), Pu = 2 pi / w}.
std::pair<double, double> describingFunctionPrediction(double gain, double d, double eps) {
  const auto a = [&](double w) {
    return 4.0 * d * gain / std::pow(1.0 + w * w, 1.5) / std::numbers::pi;
  };
  const auto f = [&](double w) {
    return std::numbers::pi - 3.0 * std::atan(w) - std::asin(std::min(1.0, eps / a(w)));
  };
  double lo = 1e-6, hi = std::sqrt(3.0);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > 0.0 ? lo : hi) = mid;
  }
  const double w = 0.5 * (lo + hi);
  return {4.0 * d / (std::numbers::pi * a(w)), 2.0 * std::numbers::pi / w};
}

// The exact symmetric limit cycle of that relay loop in continuous time, to tell the describing
// function's own error from the test's: with u = +d over a half period h from the state x0 at
// the switch (y = -eps, e = eps), x(h) = Phi(h) x0 + Gamma(h) d = -x0, so x0 = -(I + Phi(h))^-1
// Gamma(h) d, and h is the first root of C x0(h) + eps; a is the largest |y| within the half.
// Returns {4 d / (pi a), 2 h}.
std::pair<double, double> exactRelayCycle(double gain, double d, double eps) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m.block<3, 3>(0, 0) << 0, 1, 0, 0, 0, 1, -1, -3, -3;
  m(2, 3) = 1.0;
  const Eigen::RowVector3d c(gain, 0.0, 0.0);
  const auto start = [&](double h) {
    const Eigen::Matrix4d e = (m * h).exp();
    return Eigen::Vector3d(-(Eigen::Matrix3d::Identity() + e.block<3, 3>(0, 0)).inverse() *
                           e.block<3, 1>(0, 3) * d);
  };
  const auto f = [&](double h) { return c.dot(start(h)) + eps; };
  double lo = 0.05, hi = 0.06;
  while (f(lo) * f(hi) > 0.0) {
    lo = hi;
    hi += 0.01;
  }
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(lo) * f(mid) <= 0.0 ? hi : lo) = mid;
  }
  const double h = 0.5 * (lo + hi), dt = h / 20000.0;
  const Eigen::Matrix4d e = (m * dt).exp();
  Eigen::Vector3d x = start(h);
  double a = 0.0;
  for (int k = 0; k < 20000; ++k) {
    x = e.block<3, 3>(0, 0) * x + e.block<3, 1>(0, 3) * d;
    a = std::max(a, std::abs(c.dot(x)));
  }
  return {4.0 * d / (std::numbers::pi * a), 2.0 * h};
}

// What a plant was asked to do, over all the plants of a test (they share one log).
struct PlantLog {
  double uMin = std::numeric_limits<double>::infinity();
  double uMax = -std::numeric_limits<double>::infinity();
  double lastU = std::numeric_limits<double>::quiet_NaN();
  int steps = 0;
  bool safe = true;       // makeSafe() came after the last step
  int stopAfter = -1;     // request a stop after this many steps (cancellation mid-test)
  std::stop_source stop;  // the one the test hands to runRelayTest
};

class LoggedPlant : public Plant {
 public:
  LoggedPlant(std::unique_ptr<Plant> inner, std::shared_ptr<PlantLog> log)
      : inner_(std::move(inner)), log_(std::move(log)) {}
  std::string name() const override { return inner_->name(); }
  double ts() const override { return inner_->ts(); }
  Status setTs(double ts) override { return inner_->setTs(ts); }
  SignalInfo input() const override { return inner_->input(); }
  SignalInfo output() const override { return inner_->output(); }
  double safeInput() const override { return inner_->safeInput(); }
  void reset(std::uint64_t seed) override { inner_->reset(seed); }
  double measure() const override { return inner_->measure(); }
  double step(double u) override {
    log_->uMin = std::min(log_->uMin, u);
    log_->uMax = std::max(log_->uMax, u);
    log_->lastU = u;
    log_->safe = false;
    if (++log_->steps == log_->stopAfter) log_->stop.request_stop();
    return inner_->step(u);
  }
  SafeStop makeSafe() override {
    log_->safe = true;
    log_->lastU = inner_->safeInput();
    return inner_->makeSafe();
  }

 private:
  std::unique_ptr<Plant> inner_;
  std::shared_ptr<PlantLog> log_;
};

std::function<Result<std::unique_ptr<Plant>>()> logged(
    std::function<Result<std::unique_ptr<Plant>>()> make, std::shared_ptr<PlantLog> log) {
  return [=]() -> Result<std::unique_ptr<Plant>> {
    Result<std::unique_ptr<Plant>> p = make();
    if (!p) return p.error();
    return std::unique_ptr<Plant>(std::make_unique<LoggedPlant>(std::move(*p), log));
  };
}

}  // namespace

class TestTuning : public QObject {
  Q_OBJECT

 private slots:
  void fitRecoversAnExactFopdt_data() {
    QTest::addColumn<double>("theta");
    QTest::newRow("no delay") << 0.0;
    QTest::newRow("on the grid") << 0.3;
    QTest::newRow("between samples") << 0.237;
  }
  void fitRecoversAnExactFopdt() {
    QFETCH(double, theta);
    const double K = -1.7, tau = 0.8, ts = 0.01, du = 2.0;
    Eigen::VectorXd y(400);
    for (Eigen::Index k = 0; k < y.size(); ++k) {
      const double t = static_cast<double>(k) * ts - theta;
      y(k) = 5.0 + (t > 0 ? K * du * (1 - std::exp(-t / tau)) : 0.0);
    }
    Result<Fopdt> m = fitFopdt(y, ts, du);
    QVERIFY(m);
    QVERIFY2(std::abs(m->gain / K - 1) < 1e-4, std::to_string(m->gain).c_str());
    QVERIFY2(std::abs(m->timeConstant / tau - 1) < 1e-3, std::to_string(m->timeConstant).c_str());
    QVERIFY2(std::abs(m->deadTime - theta) < 1e-3, std::to_string(m->deadTime).c_str());
    QVERIFY(m->rmse < 1e-3);
  }

  void fitRejectsBadInput() {
    QVERIFY(!fitFopdt(Eigen::VectorXd::Zero(3), 0.1, 1.0));
    QVERIFY(!fitFopdt(Eigen::VectorXd::Zero(10), 0.1, 0.0));
    QVERIFY(!fitFopdt(Eigen::VectorXd::Zero(10), 0.0, 1.0));
  }

  // SIMC (Skogestad 2003): Kc = tau / (K (tauC + theta)), Ti = min(tau, 4 (tauC + theta)).
  void simcFormulas() {
    const Fopdt m{2.0, 10.0, 1.0, 0.0};
    PiGains g = simcPi(m);  // tauC = theta = 1: Kc = 10 / (2 * 2) = 2.5, Ti = min(10, 8) = 8
    QCOMPARE(g.kp, 2.5);
    QCOMPARE(g.ki, 2.5 / 8.0);
    g = simcPi(m, 5.0);  // Kc = 10 / (2 * 6), Ti = min(10, 24) = 10
    QCOMPARE(g.kp, 10.0 / 12.0);
    QCOMPARE(g.ki, 10.0 / 12.0 / 10.0);
    const Fopdt negative{-0.5, 2.0, 0.2, 0.0};
    g = simcPi(negative);  // Kc = 2 / (-0.5 * 0.4) = -10, Ti = min(2, 1.6) = 1.6
    QCOMPARE(g.kp, -10.0);
    QCOMPARE(g.ki, -10.0 / 1.6);
    // Sampled at ts = 0.2: theta_eff = 1.1, tauC = 1.1: Kc = 10 / (2 * 2.2), Ti = min(10, 8.8).
    g = simcPi(m, 0.0, 0.2);
    QCOMPARE(g.kp, 10.0 / 4.4);
    QCOMPARE(g.ki, 10.0 / 4.4 / 8.8);
    QCOMPARE(std::string(tuningMethodName(TuningMethod::Itae)), std::string("itae"));
    QVERIFY(parseTuningMethod("simc") == TuningMethod::Simc);
    QVERIFY(!parseTuningMethod("zn"));
  }

  // On a plant that is an FOPDT, the suggestion is SIMC of the true model.
  void simcOnAKnownPlant() {
    const double ts = 0.02, a = std::exp(-ts / 0.5), b = 3.0 * (1 - a);  // K = 3, tau = 0.5
    TuningRequest request;
    request.setpoint = 6.0;
    request.duration = 4.0;
    request.limits = {-10.0, 10.0};
    Result<TuningResult> r = suggestPiGains(maker(a, b, 5, ts), request);  // theta = 0.1 s
    QVERIFY2(r, r ? "" : r.error().message.c_str());
    QVERIFY2(std::abs(r->model.gain / 3.0 - 1) < 1e-3, std::to_string(r->model.gain).c_str());
    QVERIFY(std::abs(r->model.timeConstant / 0.5 - 1) < 1e-2);
    QVERIFY(std::abs(r->model.deadTime - 0.1) < 2e-3);
    // 6 / K, from outputs settled to e^(-3.2 / 0.5) = 0.2 %
    QVERIFY2(std::abs(r->operatingInput - 2.0) < 5e-3, std::to_string(r->operatingInput).c_str());
    const PiGains exact = simcPi({3.0, 0.5, 0.1, 0.0}, 0.0, ts);
    QVERIFY(std::abs(r->gains.kp / exact.kp - 1) < 2e-2);
    QVERIFY(std::abs(r->gains.ki / exact.ki - 1) < 2e-2);
    QVERIFY(r->summary.find("SIMC") == 0);
    QVERIFY(std::isfinite(r->itae) && r->overshootPercent < 30.0);
  }

  void itaeImprovesOnSimcWithinTheBound() {
    const double ts = 0.02, a = std::exp(-ts / 0.5), b = -2.0 * (1 - a);  // K = -2
    TuningRequest request;
    request.setpoint = 4.0;
    request.duration = 4.0;
    request.limits = {-3.0, 3.0};
    Result<TuningResult> simc = suggestPiGains(maker(a, b, 3, ts), request);
    QVERIFY(simc);
    QVERIFY(simc->gains.kp < 0 && simc->gains.ki < 0);
    request.method = TuningMethod::Itae;
    request.overshootMax = 5.0;
    Result<TuningResult> itae = suggestPiGains(maker(a, b, 3, ts), request);
    QVERIFY2(itae, itae ? "" : itae.error().message.c_str());
    QVERIFY(itae->gains.kp < 0 && itae->gains.ki < 0);
    QVERIFY2(itae->overshootPercent <= 5.0, std::to_string(itae->overshootPercent).c_str());
    if (simc->overshootPercent <= 5.0)
      QVERIFY2(itae->itae <= simc->itae,
               (std::to_string(itae->itae) + " vs " + std::to_string(simc->itae)).c_str());
    QVERIFY(itae->evaluations <= request.maxEvaluations + 3);
  }

  // Issue 23, item 5: the margins a PID tuner shows. Ti = tau cancels the plant's pole and
  // leaves L = kp K e^(-theta s) / (tau s): crossover kp K / tau, phase margin 90 deg - theta wc,
  // gain margin pi tau / (2 theta kp K). SIMC's tight rule (tauC = theta) then gives Skogestad's
  // published 3.14 and 61.4 deg.
  void marginsMatchTheClosedForm() {
    const Fopdt model{2.0, 3.0, 0.5, 0.0};
    const double kp = 0.7;
    Result<LoopMargins> m = piMargins(model, {kp, kp / 3.0}, 0.0);
    QVERIFY2(m, m ? "" : m.error().message.c_str());
    const double wc = kp * 2.0 / 3.0;
    QVERIFY(std::abs(m->crossoverFrequency / wc - 1) < 1e-12);
    QVERIFY(std::abs(m->phaseMargin - (90.0 - 0.5 * wc * 180.0 / std::numbers::pi)) < 1e-9);
    QVERIFY(std::abs(m->phaseCrossoverFrequency / (std::numbers::pi / (2 * 0.5)) - 1) < 1e-12);
    QVERIFY(std::abs(m->gainMargin / (std::numbers::pi * 3.0 / (2 * 0.5 * kp * 2.0)) - 1) < 1e-12);
    // SIMC tight on an FOPDT with tau <= 8 theta (so Ti = tau); negative gain as the motor's.
    const Fopdt motorLike{-1.5, 2.0, 0.4, 0.0};
    const PiGains simc = simcPi(motorLike, 0.0, 0.0);
    Result<LoopMargins> s = piMargins(motorLike, simc, 0.0);
    QVERIFY(s);
    QVERIFY2(std::abs(s->gainMargin - std::numbers::pi) < 1e-9,
             std::to_string(s->gainMargin).c_str());
    QVERIFY2(std::abs(s->phaseMargin - (90.0 - 90.0 / std::numbers::pi)) < 1e-9,
             std::to_string(s->phaseMargin).c_str());  // 61.35 deg
  }

  // Without the cancellation the phase is not monotone; the margins equal a brute-force sweep
  // of L(jw) in complex arithmetic (to the sweep's resolution).
  void marginsMatchAComplexSweep_data() {
    QTest::addColumn<double>("kp");
    QTest::addColumn<double>("ki");
    QTest::addColumn<double>("ts");
    QTest::newRow("slow integral") << 0.3 << 0.02 << 0.0;
    QTest::newRow("fast integral") << 0.2 << 0.6 << 0.05;
    QTest::newRow("tight, sampled") << 1.1 << 0.9 << 0.1;
  }
  void marginsMatchAComplexSweep() {
    QFETCH(double, kp);
    QFETCH(double, ki);
    QFETCH(double, ts);
    const Fopdt model{1.8, 1.2, 0.15, 0.0};
    Result<LoopMargins> m = piMargins(model, {kp, ki}, ts);
    QVERIFY2(m, m ? "" : m.error().message.c_str());
    const LoopMargins sweep = marginsByComplexSweep(model, {kp, ki}, ts);
    QVERIFY2(std::abs(m->crossoverFrequency / sweep.crossoverFrequency - 1) < 1e-3,
             qPrintable(QString("%1 %2").arg(m->crossoverFrequency).arg(sweep.crossoverFrequency)));
    QVERIFY2(std::abs(m->phaseMargin - sweep.phaseMargin) < 5e-2,
             qPrintable(QString("%1 %2").arg(m->phaseMargin).arg(sweep.phaseMargin)));
    QVERIFY2(std::abs(m->gainMargin / sweep.gainMargin - 1) < 1e-3,
             qPrintable(QString("%1 %2").arg(m->gainMargin).arg(sweep.gainMargin)));
  }

  void marginsRefusePositiveFeedbackAndNeedADelayForAGainMargin() {
    QVERIFY(!piMargins({2.0, 1.0, 0.1, 0.0}, {-0.5, -0.2}, 0.0));  // kp K < 0
    Result<LoopMargins> noDelay = piMargins({2.0, 1.0, 0.0, 0.0}, {0.5, 0.2}, 0.0);
    QVERIFY(noDelay);
    QVERIFY(std::isinf(noDelay->gainMargin) && std::isinf(noDelay->phaseCrossoverFrequency));
    QVERIFY(noDelay->phaseMargin > 0.0 && noDelay->phaseMargin < 180.0);
  }

  // The preview is the loop on the plant itself: its metrics are a run's, and a limit inside
  // the plant's dead band is named before anything is applied.
  void previewRunsTheLoopAndNamesALimitBelowBreakaway() {
    const double ts = 0.02, a = std::exp(-ts / 0.5), b = 3.0 * (1 - a);
    TuningRequest request;
    request.setpoint = 6.0;
    request.duration = 4.0;
    request.limits = {-10.0, 10.0};
    Result<TuningResult> r = suggestPiGains(maker(a, b, 5, ts), request);
    QVERIFY(r);
    QCOMPARE(r->ts, ts);
    Result<GainPreview> p = previewPiGains(maker(a, b, 5, ts), request, r->gains, r->model, r->ts);
    QVERIFY2(p, p ? "" : p.error().message.c_str());
    QCOMPARE(p->run.y.size(), Eigen::Index(200));
    QVERIFY2(std::abs(p->run.metrics.itae - r->itae) <= 1e-12 * r->itae,
             qPrintable(QString("%1 %2").arg(p->run.metrics.itae).arg(r->itae)));
    QVERIFY(p->margins);
    QVERIFY2(p->warnings.empty(), p->warnings.empty() ? "" : p->warnings.front().c_str());
    QVERIFY(!p->neverMoved && !p->smallMargins && !p->unsettled);
    // The same gains with |u| <= 3 on a plant that needs |u| >= 5 to move.
    const auto deadBand = [=]() -> Result<std::unique_ptr<Plant>> {
      return std::unique_ptr<Plant>(std::make_unique<DeadBandFirstOrder>(a, b, 5.0, ts));
    };
    request.limits = {-3.0, 3.0};
    Result<GainPreview> stuck = previewPiGains(deadBand, request, r->gains, r->model, r->ts);
    QVERIFY(stuck);
    QVERIFY(!stuck->warnings.empty());
    QVERIFY2(stuck->warnings.front().find("breakaway") != std::string::npos,
             stuck->warnings.front().c_str());
    QVERIFY(stuck->neverMoved);  // the condition the Control dock words in its language
    // And the suggestion itself says so instead of a bare "cannot be reached".
    Result<TuningResult> none = suggestPiGains(deadBand, request);
    QVERIFY(!none);
    QVERIFY2(none.error().message.find("breakaway") != std::string::npos,
             none.error().message.c_str());
  }

  void unreachableSetpointIsAnError() {
    const double ts = 0.02, a = std::exp(-ts / 0.5), b = 1.0 * (1 - a);
    TuningRequest request;
    request.setpoint = 50.0;  // K = 1, |u| <= 10
    request.duration = 3.0;
    request.limits = {-10.0, 10.0};
    Result<TuningResult> r = suggestPiGains(maker(a, b, 0, ts), request);
    QVERIFY(!r);
    QVERIFY2(r.error().message.find("cannot be reached") != std::string::npos,
             r.error().message.c_str());
  }

  void cancelStops() {
    std::stop_source source;
    source.request_stop();
    TuningRequest request;
    request.setpoint = 1.0;
    request.duration = 1.0;
    request.limits = {-10.0, 10.0};
    Result<TuningResult> r = suggestPiGains(maker(0.9, 0.1, 0, 0.01), request, source.get_token());
    QVERIFY(!r);
    QVERIFY(r.error().message.find("cancelled") != std::string::npos);
  }
  // Relay auto-tuning, truth 1: on gain / (s + 1)^3 (exactly ZOH-discretised at 10 ms) the
  // relay's limit cycle is where the describing function puts it, G(jw) = -1 / N(a) with N(a) =
  // 4 d / (pi a) (sqrt(1 - (eps / a)^2) - j eps / a) (Astrom and Hagglund 1984).
  void relayMatchesTheDescribingFunction_data() {
    QTest::addColumn<double>("eps");
    QTest::newRow("no hysteresis") << 0.0;
    QTest::newRow("hysteresis 0.05") << 0.05;
  }
  void relayMatchesTheDescribingFunction() {
    QFETCH(double, eps);
    const double gain = 2.0, ts = 0.01, d = 1.0;
    QVERIFY(std::abs(thirdOrderLag(gain, ts).steadyState(1.0) / gain - 1.0) < 1e-9);
    RelayOptions o;
    o.setpoint = 0.0;
    o.bias = 0.0;
    o.amplitude = d;
    o.hysteresis = eps;
    o.adaptBias = false;
    o.settle = 15.0;  // the gain step settles to e^-15 (1 + 15 + 15^2 / 2) = 5e-5
    o.limits = {-5.0, 5.0};
    Result<RelayResult> r = runRelayTest(lagMaker(gain, ts), o);
    QVERIFY2(r, r ? "" : r.message().c_str());
    const auto [ku, pu] = describingFunctionPrediction(gain, d, eps);
    const auto [kuExact, puExact] = exactRelayCycle(gain, d, eps);
    qInfo(
        "relay on 2/(s+1)^3, d = 1, eps = %g: Ku %.5g measured, %.5g predicted (%+.2f %%), "
        "%.5g for the exact cycle; Pu %.5g s measured, %.5g s predicted (%+.2f %%), %.5g s for "
        "the exact cycle",
        eps, r->ultimateGain, ku, 100.0 * (r->ultimateGain / ku - 1.0), kuExact, r->ultimatePeriod,
        pu, 100.0 * (r->ultimatePeriod / pu - 1.0), puExact);
    // The sampled relay switches up to a sample late (10 ms): about 1 % off the exact cycle.
    QVERIFY(std::abs(r->ultimateGain / kuExact - 1.0) < 0.015);
    QVERIFY(std::abs(r->ultimatePeriod / puExact - 1.0) < 0.01);
    QVERIFY2(std::abs(r->ultimateGain / ku - 1.0) < 0.05, std::to_string(r->ultimateGain).c_str());
    QVERIFY2(std::abs(r->ultimatePeriod / pu - 1.0) < 0.05,
             std::to_string(r->ultimatePeriod).c_str());
    QVERIFY2(std::abs(r->processGain / gain - 1.0) < 1e-3, std::to_string(r->processGain).c_str());
    QCOMPARE(r->cycles, 4);
    QCOMPARE(r->amplitude, d);
    QCOMPARE(r->hysteresis, eps);
    QCOMPARE(r->bias, 0.0);
    QCOMPARE(r->y.size(), r->t.size());
    QCOMPARE(r->u.size(), r->t.size());
    QVERIFY(r->summary.find("Ku = ") != std::string::npos);
  }

  // Truth 2: the rules are their formulas, and the relay's FOPDT passes through the ultimate
  // point, checked in complex arithmetic.
  void relayRulesAndModel() {
    RelayResult r;
    r.ultimateGain = 2.5;
    r.ultimatePeriod = 4.0;
    r.processGain = 1.5;
    Result<Fopdt> m = relayFopdt(r.processGain, r.ultimateGain, r.ultimatePeriod);
    QVERIFY2(m, m ? "" : m.message().c_str());
    r.model = *m;
    const double ts = 0.05;
    PiGains g = relayPiGains(r, RelayRule::ZieglerNichols, ts);
    QCOMPARE(g.kp, 0.45 * 2.5);
    QCOMPARE(g.ki, 0.45 * 2.5 / (4.0 / 1.2));
    g = relayPiGains(r, RelayRule::TyreusLuyben, ts);
    QCOMPARE(g.kp, 2.5 / 3.2);
    QCOMPARE(g.ki, 2.5 / 3.2 / (2.2 * 4.0));
    g = relayPiGains(r, RelayRule::Simc, ts, 0.7);
    QCOMPARE(g.kp, simcPi(*m, 0.7, ts).kp);
    QCOMPARE(g.ki, simcPi(*m, 0.7, ts).ki);
    const std::complex<double> j(0.0, 1.0);
    const auto G = [&](const Fopdt& f, double w) {
      return f.gain * std::exp(-j * w * f.deadTime) / (j * w * f.timeConstant + 1.0);
    };
    const double wu = 2.0 * std::numbers::pi / r.ultimatePeriod;
    QVERIFY(std::abs(std::abs(G(*m, wu)) * r.ultimateGain - 1.0) < 1e-12);
    QVERIFY(std::abs(G(*m, wu) * r.ultimateGain + 1.0) < 1e-12);  // arg = -pi
    QVERIFY(m->timeConstant > 0.0 && m->deadTime > 0.0);
    // Reverse acting: the same lag and delay, negative gains from every rule.
    RelayResult mirror = r;
    mirror.processGain = -1.5;
    Result<Fopdt> mm = relayFopdt(mirror.processGain, r.ultimateGain, r.ultimatePeriod);
    QVERIFY(mm);
    mirror.model = *mm;
    QCOMPARE(mm->timeConstant, m->timeConstant);
    QCOMPARE(mm->deadTime, m->deadTime);
    QVERIFY(std::abs(G(*mm, wu) * r.ultimateGain - 1.0) < 1e-12);  // arg(G / sign K) = -pi
    for (RelayRule rule : {RelayRule::ZieglerNichols, RelayRule::TyreusLuyben, RelayRule::Simc}) {
      const PiGains a = relayPiGains(r, rule, ts), b = relayPiGains(mirror, rule, ts);
      QCOMPARE(b.kp, -a.kp);
      QCOMPARE(b.ki, -a.ki);
      QVERIFY(a.kp > 0.0 && a.ki > 0.0);
      QCOMPARE(parseRelayRule(relayRuleName(rule)), std::optional<RelayRule>(rule));
    }
    QVERIFY(!parseRelayRule("itae"));
    Result<Fopdt> none = relayFopdt(0.3, 2.5, 4.0);  // |K| Ku = 0.75
    QVERIFY(!none);
    QVERIFY2(none.message().find("|K| Ku") != std::string::npos, none.message().c_str());
    QVERIFY(!relayFopdt(1.0, 0.0, 4.0));
  }

  // Truth 3: the relay asks nothing outside its limits, leaves the plant safe, and ends with a
  // sentence when there is nothing to measure or it is stopped.
  void relayKeepsItsLimitsAndStopsCleanly() {
    const double ts = 0.02, a = std::exp(-ts / 0.5), b = 3.0 * (1 - a);  // K = 3, tau = 0.5
    auto log = std::make_shared<PlantLog>();
    RelayOptions o;
    o.setpoint = 3.0;  // u = 1
    o.limits = {-2.0, 4.0};
    o.settle = 4.0;
    int samples = 0;
    o.sample = [&](double, double r, double, double) {
      ++samples;
      QCOMPARE(r, 3.0);
    };
    Result<RelayResult> r = runRelayTest(logged(maker(a, b, 5, ts), log), o);  // theta = 0.1 s
    QVERIFY2(r, r ? "" : r.message().c_str());
    QCOMPARE(Eigen::Index(samples), r->t.size());
    QVERIFY(r->u.minCoeff() >= -2.0 && r->u.maxCoeff() <= 4.0);
    QVERIFY(log->uMin >= -2.0 && log->uMax <= 4.0);
    QVERIFY(log->safe);
    QCOMPARE(log->lastU, 0.0);
    QCOMPARE(r->loop.end, LoopEnd::Completed);
    QCOMPARE(r->amplitude, 0.6);              // 10 % of the range
    QVERIFY(std::abs(r->bias - 1.0) < 0.05);  // the map's u for r, kept by adaptation
    QVERIFY(std::abs(r->processGain / 3.0 - 1.0) < 1e-3);
    QVERIFY(r->hysteresis > 0.0 && r->hysteresis < 0.1);  // 0.2 % of the map's 18
    // The mean of u over the measured cycles is where the plant holds r: 1.
    QVERIFY(r->u.tail(r->u.size() / 3).mean() > 0.8 && r->u.tail(r->u.size() / 3).mean() < 1.2);

    // No delay and a hysteresis wider than K d: y can never cross r +- eps.
    auto quiet = std::make_shared<PlantLog>();
    RelayOptions n;
    n.bias = 0.0;
    n.amplitude = 1.0;
    n.hysteresis = 2.0;
    n.maxDuration = 3.0;
    n.settle = 1.0;
    n.limits = {-10.0, 10.0};
    Result<RelayResult> never = runRelayTest(logged(maker(a, b / 3.0, 0, ts), quiet), n);
    QVERIFY(!never);
    QVERIFY2(never.message().find("No sustained oscillation within the 3 s") == 0,
             never.message().c_str());
    QVERIFY2(never.message().find("switched 0 times") != std::string::npos,
             never.message().c_str());
    QVERIFY2(never.message().find("never crossed") != std::string::npos, never.message().c_str());
    QCOMPARE(quiet->steps, 50 + 50 + 150);  // gain step, hold, maxDuration: and no more
    QVERIFY(quiet->safe);

    // The setpoint out of reach of the static map.
    RelayOptions far = o;
    far.setpoint = 50.0;
    Result<RelayResult> out = runRelayTest(maker(a, b, 5, ts), far);
    QVERIFY(!out);
    QVERIFY2(out.message().find("cannot be reached") != std::string::npos, out.message().c_str());

    // Cancelled before it starts, and in the middle of the relay (on the plant's state: after
    // the 100 samples of the two holds and 100 of the relay).
    std::stop_source before;
    before.request_stop();
    Result<RelayResult> c = runRelayTest(maker(a, b, 5, ts), o, before.get_token());
    QVERIFY(!c);
    QVERIFY2(c.message().find("cancelled") != std::string::npos, c.message().c_str());
    auto midway = std::make_shared<PlantLog>();
    midway->stopAfter = 200;
    RelayOptions m = n;
    m.hysteresis = 0.0;
    Result<RelayResult> mid =
        runRelayTest(logged(maker(a, b, 5, ts), midway), m, midway->stop.get_token());
    QVERIFY(!mid);
    QVERIFY2(mid.message().find("cancelled") != std::string::npos, mid.message().c_str());
    QCOMPARE(midway->steps, 200);
    QVERIFY(midway->safe);
  }

  // Truth 4: a reverse-acting plant is the mirror of its forward twin: the same Ku and Pu, and
  // gains of the opposite sign.
  void relayOnAReverseActingPlant() {
    RelayOptions o;
    o.hysteresis = 0.05;
    o.amplitude = 1.0;
    o.settle = 15.0;
    o.limits = {-5.0, 5.0};
    Result<RelayResult> forward = runRelayTest(lagMaker(2.0, 0.01), o);
    Result<RelayResult> reverse = runRelayTest(lagMaker(-2.0, 0.01), o);
    QVERIFY2(forward, forward ? "" : forward.message().c_str());
    QVERIFY2(reverse, reverse ? "" : reverse.message().c_str());
    QVERIFY(forward->processGain > 0.0 && reverse->processGain < 0.0);
    QVERIFY(std::abs(reverse->processGain / forward->processGain + 1.0) < 1e-12);
    QVERIFY(std::abs(reverse->ultimateGain / forward->ultimateGain - 1.0) < 1e-12);
    QVERIFY(std::abs(reverse->ultimatePeriod / forward->ultimatePeriod - 1.0) < 1e-12);
    QVERIFY(std::abs(reverse->bias - forward->bias) < 1e-12);
    QVERIFY(reverse->u.isApprox(forward->u));
    for (RelayRule rule : {RelayRule::ZieglerNichols, RelayRule::TyreusLuyben, RelayRule::Simc}) {
      const PiGains f = relayPiGains(*forward, rule, 0.01), b = relayPiGains(*reverse, rule, 0.01);
      QVERIFY(f.kp > 0.0 && f.ki > 0.0 && b.kp < 0.0 && b.ki < 0.0);
      QVERIFY(std::abs(b.kp / f.kp + 1.0) < 1e-12);
      QVERIFY(std::abs(b.ki / f.ki + 1.0) < 1e-12);
    }
  }
};

QTEST_APPLESS_MAIN(TestTuning)
#include "test_tuning.moc"
