// Tuning (issue 7): the FOPDT fit against exact first-order-plus-dead-time responses, Skogestad's
// SIMC rule against its formulas worked by hand, and the suggestions on a plant with a known
// FOPDT.
#include <QtTest>
#include <cmath>
#include <complex>
#include <deque>
#include <memory>
#include <numbers>

#include "control/tuning.h"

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
};

QTEST_APPLESS_MAIN(TestTuning)
#include "test_tuning.moc"
