// The PI controller, its anti-windup, the limit stage and the closed loop (issue 7), against
// independent computations: the z-domain closed loop, the integral as a running sum, random
// loops for the limits, and the increments that make a transfer bumpless.
#include <QtTest>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "common/random.h"
#include "control/closed_loop.h"
#include "control/gain_schedule.h"
#include "control/pi_controller.h"
#include "control/reversal.h"
#include "control/setpoint_profile.h"
#include "control/step_metrics.h"

using namespace airmotor;

namespace {

// y(k+1) = a y(k) + b u(k) with an input range [lo, hi] (wide by default: no saturation).
class Linear1 : public Plant {
 public:
  double a = 0.9, b = 0.5, lo = -1e9, hi = 1e9, ts_ = 0.01, y_ = 0.0;
  std::string name() const override { return "linear first order"; }
  double ts() const override { return ts_; }
  Status setTs(double ts) override {
    ts_ = ts;
    return {};
  }
  SignalInfo input() const override { return {"u", "V", lo, hi}; }
  SignalInfo output() const override { return {"y", "V", -1e9, 1e9}; }
  double safeInput() const override { return 0.0; }
  void reset(std::uint64_t) override { y_ = 0.0; }
  double measure() const override { return y_; }
  double step(double u) override {
    y_ = a * y_ + b * u;
    return y_;
  }
};

// A plant turning both ways whose sensor reads only the magnitude (an F2V): x(k+1) = a x(k) +
// b u(k) with a dead band |u| <= d that does not move it, y = |x|.
class Reversible : public Plant {
 public:
  double a = 0.95, b = 0.4, d = 0.0, ts_ = 0.01, x_ = 0.0;
  std::string name() const override { return "reversible"; }
  double ts() const override { return ts_; }
  Status setTs(double ts) override {
    ts_ = ts;
    return {};
  }
  SignalInfo input() const override { return {"u", "V", -1e9, 1e9}; }
  SignalInfo output() const override { return {"y", "V", 0.0, 1e9}; }
  double safeInput() const override { return 0.0; }
  void reset(std::uint64_t) override { x_ = 0.0; }
  double measure() const override { return std::abs(x_); }
  double step(double u) override {
    const double drive = std::abs(u) <= d ? 0.0 : u - (u > 0 ? d : -d);
    x_ = a * x_ + b * drive;
    return std::abs(x_);
  }
};

PiOptions piOptions(double kp, double ki, double ts, double lo = -1e300, double hi = 1e300) {
  PiOptions o;
  o.kp = kp;
  o.ki = ki;
  o.ts = ts;
  o.uMin = lo;
  o.uMax = hi;
  return o;
}

ClosedLoopOptions stepTo(double r, double duration) {
  ClosedLoopOptions o;
  o.duration = duration;
  o.setpoint = [r](double) { return r; };
  return o;
}

}  // namespace

class TestPiController : public QObject {
  Q_OBJECT

 private slots:
  void names() {
    QCOMPARE(std::string(antiWindupName(AntiWindup::BackCalculation)), std::string("backcalc"));
    QVERIFY(parseAntiWindup("clamp") == AntiWindup::Clamp);
    QVERIFY(parseAntiWindup("none") == AntiWindup::None);
    QVERIFY(!parseAntiWindup("Clamp").has_value());
  }

  void invalidOptions() {
    QVERIFY(piOptions(1, 1, 0.1).validate().empty());
    QVERIFY(piOptions(1, -1, 0.1).validate().find("same sign") != std::string::npos);
    QVERIFY(piOptions(1, 1, 0.0).validate().find("ts") != std::string::npos);
    QVERIFY(piOptions(1, 1, 0.1, 2, 1).validate().find("uMin") != std::string::npos);
    PiOptions o = piOptions(1, 1, 0.1);
    o.tt = -1;
    QVERIFY(o.validate().find("tt") != std::string::npos);
  }

  // Without saturation the loop is linear: C(z) = Kp + Ki Ts z / (z - 1) around
  // G(z) = b / (z - a) gives, for a step r = R from k = 0,
  //   y(k) = -(b c1 - 1 - a) y(k-1) - (a - b Kp) y(k-2) + b c1 r(k-1) - b Kp r(k-2),
  // c1 = Kp + Ki Ts: the closed loop's own difference equation, derived by hand.
  void linearLoopEqualsZDomain_data() {
    QTest::addColumn<double>("kp");
    QTest::addColumn<double>("ki");
    QTest::addColumn<int>("form");
    QTest::newRow("position") << 0.8 << 5.0 << 0;
    QTest::newRow("velocity") << 0.8 << 5.0 << 1;
    QTest::newRow("oscillatory") << 2.5 << 40.0 << 0;
    QTest::newRow("P only") << 1.2 << 0.0 << 0;
  }
  void linearLoopEqualsZDomain() {
    QFETCH(double, kp);
    QFETCH(double, ki);
    QFETCH(int, form);
    Linear1 plant;
    PiOptions o = piOptions(kp, ki, plant.ts_);
    o.form = form ? PiForm::Velocity : PiForm::Position;
    PiController pi(o);
    const double R = 3.0;
    const ClosedLoopRun run = runClosedLoop(plant, pi, stepTo(R, 3.0));
    QCOMPARE(run.loop.end, LoopEnd::Completed);
    QCOMPARE(run.y.size(), Eigen::Index(300));
    const double a = plant.a, b = plant.b, c1 = kp + ki * plant.ts_;
    double y1 = 0.0, y2 = 0.0;  // y(k-1), y(k-2)
    double worst = 0.0;
    for (Eigen::Index k = 0; k < run.y.size(); ++k) {
      const double r1 = k >= 1 ? R : 0.0, r2 = k >= 2 ? R : 0.0;
      const double yk =
          k == 0 ? 0.0 : -(b * c1 - 1 - a) * y1 - (a - b * kp) * y2 + b * c1 * r1 - b * kp * r2;
      worst = std::max(worst, std::abs(run.y(k) - yk) / std::max(1.0, std::abs(yk)));
      y2 = y1;
      y1 = yk;
    }
    QVERIFY2(worst < 1e-12, std::to_string(worst).c_str());
    QCOMPARE(run.metrics.timeSaturated, 0.0);
  }

  // The study's eq. 22-24 literally: u(k) = Kp e(k) + Ki Ts sum_{i<=k} e(i), here computed
  // from the recorded errors. With saturation and no anti-windup the integral keeps summing.
  void windupIsTheRunningSum() {
    Linear1 plant;
    PiOptions o = piOptions(0.5, 8.0, plant.ts_, -0.4, 0.4);
    PiController pi(o);
    double sum = 0.0, worst = 0.0;
    ClosedLoopOptions c = stepTo(2.0, 2.0);
    c.sink = [&](double, double r, double y, double u, double uUnsat) -> Status {
      sum += r - y;
      const double expected = o.kp * (r - y) + o.ki * o.ts * sum;
      worst = std::max(worst, std::abs(uUnsat - expected));
      if (u < -0.4 || u > 0.4) return Error{"u left the limits"};
      return {};
    };
    const ClosedLoopRun run = runClosedLoop(plant, pi, c);
    QCOMPARE(run.loop.end, LoopEnd::Completed);
    QVERIFY2(worst < 1e-9, std::to_string(worst).c_str());
    QVERIFY(run.metrics.timeSaturated > 0.1);
    QVERIFY(std::abs(pi.state() - o.ki * o.ts * sum) < 1e-9);
  }

  // Saturation with windup overshoots; each anti-windup reduces the overshoot.
  void antiWindupReducesOvershoot() {
    double overshoot[3];
    int i = 0;
    for (AntiWindup mode : {AntiWindup::None, AntiWindup::Clamp, AntiWindup::BackCalculation}) {
      Linear1 plant;
      PiOptions o = piOptions(0.3, 6.0, plant.ts_, -0.5, 0.5);
      o.antiWindup = mode;
      PiController pi(o);
      const ClosedLoopRun run = runClosedLoop(plant, pi, stepTo(2.0, 6.0));
      QCOMPARE(run.loop.end, LoopEnd::Completed);
      QVERIFY(run.u.maxCoeff() <= 0.5 && run.u.minCoeff() >= -0.5);
      QVERIFY2(std::abs(run.metrics.steadyStateError) < 1e-3,
               std::to_string(run.metrics.steadyStateError).c_str());
      overshoot[i++] = run.metrics.overshootPercent;
    }
    QVERIFY2(overshoot[0] > 15.0, std::to_string(overshoot[0]).c_str());
    QVERIFY2(overshoot[1] < 0.5 * overshoot[0], std::to_string(overshoot[1]).c_str());
    QVERIFY2(overshoot[2] < 0.5 * overshoot[0], std::to_string(overshoot[2]).c_str());
  }

  // Back-calculation: I(k) = I(k-1) + Ki Ts e + Ts / Tt (u - v), step by step.
  void backCalculationEquation() {
    PiOptions o = piOptions(0.4, 3.0, 0.05);
    o.antiWindup = AntiWindup::BackCalculation;
    o.tt = 0.2;
    PiController pi(o);
    double integral = 0.0;
    const double ys[] = {0.0, 0.3, 0.9, 1.4, 1.1};
    for (double y : ys) {
      const double e = 1.0 - y;
      const double v = pi.output(1.0, y);
      QVERIFY(std::abs(v - (o.kp * e + integral + o.ki * o.ts * e)) < 1e-15);
      const double u = std::clamp(v, -0.2, 0.2);
      pi.applied(u);
      integral += o.ki * o.ts * e + o.ts / o.tt * (u - v);
      QVERIFY(std::abs(pi.state() - integral) < 1e-15);
    }
    QCOMPARE(o.trackingTime(), 0.2);
    o.tt = 0.0;
    QCOMPARE(o.trackingTime(), 0.5 * o.kp / o.ki);
  }

  void formsAgreeWithoutLimits() {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> any(-2.0, 2.0);
    PiOptions o = piOptions(0.7, 2.0, 0.02);
    o.setpointWeight = 0.6;
    o.initialOutput = 0.25;
    PiController position(o);
    o.form = PiForm::Velocity;
    PiController velocity(o);
    for (int k = 0; k < 500; ++k) {
      const double r = k < 250 ? 1.0 : -0.5, y = any(rng);
      const double vp = position.output(r, y), vv = velocity.output(r, y);
      QVERIFY2(std::abs(vp - vv) < 1e-11, std::to_string(vp - vv).c_str());
      position.applied(vp);
      velocity.applied(vv);
      if (k == 300) {  // a gain change on the fly keeps them equal too
        position.setGains(1.1, 0.5);
        velocity.setGains(1.1, 0.5);
      }
    }
  }

  // No bump: after a gain change or a switch from manual, the first increment of u is the
  // velocity-form increment Kp (p(k) - p(k-1)) + Ki Ts e(k), which has no jump in it.
  void bumplessTransfer() {
    for (int form = 0; form < 2; ++form) {
      PiOptions o = piOptions(0.5, 2.0, 0.05);
      o.form = form ? PiForm::Velocity : PiForm::Position;
      o.setpointWeight = 0.5;
      PiController pi(o);
      double lastU = 0.0, lastP = 0.0;
      for (int k = 0; k < 60; ++k) {
        const double r = 1.0, y = 0.4 + 0.01 * k;
        if (k == 20) pi.setGains(2.0, 6.0);
        if (k == 35) pi.setManual(0.9);
        if (k == 45) pi.setAutomatic();
        const double v = pi.output(r, y);
        const double p = 0.5 * r - y;
        const PiOptions& now = pi.options();
        if (k == 20 || k == 45) {
          const double increment = now.kp * (p - lastP) + now.ki * now.ts * (r - y);
          QVERIFY2(std::abs(v - lastU - increment) < 1e-12,
                   (std::to_string(form) + ": " + std::to_string(v - lastU)).c_str());
        }
        if (k >= 35 && k < 45) QCOMPARE(v, 0.9);
        pi.applied(v);
        lastU = v;
        lastP = p;
      }
    }
  }

  // Property: whatever the gains, setpoints, plant, limits, rate limit, mode changes and
  // manual values, the applied u never leaves the limits nor moves faster than the rate.
  void uNeverLeavesItsLimits() {
    std::mt19937_64 rng(2026);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int saturatedRuns = 0;
    for (int run = 0; run < 3000; ++run) {
      Linear1 plant;
      plant.a = -1.2 + 2.4 * unit(rng);  // unstable ones too
      plant.b = (unit(rng) - 0.5) * 4.0;
      const double lo = -5.0 * unit(rng), hi = lo + 0.01 + 5.0 * unit(rng);
      const double sign = unit(rng) < 0.5 ? -1.0 : 1.0;
      PiOptions o = piOptions(sign * 10.0 * unit(rng), sign * 100.0 * unit(rng), 0.01, lo, hi);
      o.form = unit(rng) < 0.5 ? PiForm::Position : PiForm::Velocity;
      o.antiWindup = static_cast<AntiWindup>(run % 3);
      o.setpointWeight = unit(rng);
      o.filterTime = unit(rng) < 0.5 ? 0.0 : 0.05 * unit(rng);
      PiController pi(o);
      ClosedLoopOptions c;
      c.duration = 0.5;
      const double r1 = 20.0 * (unit(rng) - 0.5), r2 = 20.0 * (unit(rng) - 0.5);
      c.setpoint = [=](double t) { return t < 0.25 ? r1 : r2; };
      c.rateLimit = unit(rng) < 0.3 ? 50.0 * unit(rng) + 0.1 : 0.0;
      std::vector<double> wild(50);
      for (double& w : wild)
        w = 1e6 * (unit(rng) - 0.5);
      c.beforeSample = [&](Eigen::Index k, double, PiController& ctl, double& r) {
        if (k % 7 == 3) ctl.setGains(sign * 50.0 * unit(rng), sign * 500.0 * unit(rng));
        if (k % 11 == 5) ctl.setManual(wild[static_cast<std::size_t>(k) % wild.size()]);
        if (k % 11 == 8) ctl.setAutomatic();
        if (k % 13 == 0) r *= 100.0;
      };
      const ClosedLoopRun out = runClosedLoop(plant, pi, c);
      if (out.loop.end != LoopEnd::Completed) {
        // An unstable loop may overflow y: the loop stops with a named failure, never a
        // forbidden u; the samples so far still obey the limits.
        QVERIFY(!out.loop.message.empty());
      }
      for (Eigen::Index k = 0; k < out.u.size(); ++k) {
        QVERIFY2(out.u(k) >= lo && out.u(k) <= hi, std::to_string(out.u(k)).c_str());
        if (c.rateLimit > 0.0) {
          const double previous = k == 0 ? std::clamp(0.0, lo, hi) : out.u(k - 1);
          if (k > 0 || (0.0 >= lo && 0.0 <= hi))
            QVERIFY(std::abs(out.u(k) - previous) <= c.rateLimit * 0.01 * (1 + 1e-12) + 1e-12);
        }
      }
      if (out.metrics.timeSaturated > 0.0) ++saturatedRuns;
    }
    QVERIFY(saturatedRuns > 1000);  // the property was exercised at the limits
  }

  void limitTexts() {
    const SignalInfo counts{"u", "counts", -2048.0, 2047.0};
    Result<InputRange> share = parseLimit("33%", counts, 0.0);
    QVERIFY(share);
    QCOMPARE(share->min, -0.33 * 2048.0);
    QCOMPARE(share->max, 0.33 * 2047.0);
    const SignalInfo region{"u", "counts", -850.0, -650.0};
    share = parseLimit("33%", region, -650.0);
    QVERIFY(share);
    QCOMPARE(share->min, -650.0 - 0.33 * 200.0);
    QCOMPARE(share->max, -650.0);
    Result<InputRange> absolute = parseLimit("700", region, -650.0);
    QVERIFY(absolute);
    QCOMPARE(absolute->min, -700.0);
    QCOMPARE(absolute->max, -650.0);
    Result<InputRange> range = parseLimit("-800:-700", region, -650.0);
    QVERIFY(range);
    QCOMPARE(range->min, -800.0);
    QCOMPARE(range->max, -700.0);
    for (const char* bad : {"", "x", "0", "-5", "120%", "0%", "3:1", "100", "a:b"}) {
      const Result<InputRange> r = parseLimit(bad, region, -650.0);
      QVERIFY2(!r, bad);
      QVERIFY(r.error().message.find("--limit") == 0);
    }
  }

  // Step metrics of a sampled second-order step response against its closed forms:
  // overshoot exp(-pi z / sqrt(1 - z^2)), peak time pi / wd.
  void stepMetricsClosedForm() {
    const double zeta = 0.3, wn = 4.0, wd = wn * std::sqrt(1 - zeta * zeta), ts = 1e-4;
    const Eigen::Index n = 100000;
    Eigen::VectorXd r = Eigen::VectorXd::Constant(n, 1.0), y(n), u = Eigen::VectorXd::Zero(n);
    for (Eigen::Index k = 0; k < n; ++k) {
      const double t = static_cast<double>(k) * ts;
      y(k) = 1 - std::exp(-zeta * wn * t) *
                     (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
    }
    const StepMetrics m = stepMetrics(r, y, u, u, ts);
    const double overshoot = 100.0 * std::exp(-M_PI * zeta / std::sqrt(1 - zeta * zeta));
    QVERIFY2(std::abs(m.overshootPercent - overshoot) < 1e-3,
             std::to_string(m.overshootPercent).c_str());
    QVERIFY(std::abs(m.peakTime - M_PI / wd) <= ts);
    // Settling: the envelope bound exp(-z wn t) / sqrt(1 - z^2) = 0.02 is an upper bound; the
    // true 2 % time lies below it and after the peak.
    const double envelope = -std::log(0.02 * std::sqrt(1 - zeta * zeta)) / (zeta * wn);
    QVERIFY(m.settlingTime < envelope && m.settlingTime > M_PI / wd);
    QVERIFY(std::abs(m.steadyStateError) < 1e-4);  // e^(-1.2 t) at t = 9 .. 10 s
    // IAE of e = 1 - y against the trapezoid-free sum computed here.
    double iae = 0.0;
    for (Eigen::Index k = 0; k < n; ++k)
      iae += std::abs(1.0 - y(k)) * ts;
    QCOMPARE(m.iae, iae);
    QCOMPARE(m.timeSaturated, 0.0);
  }

  void stepMetricsDownwardAndUnsettled() {
    // A step down: the shares are taken in the step's direction.
    Eigen::VectorXd r = Eigen::VectorXd::Constant(5, -2.0), y(5), u(5), v(5);
    y << 0.0, -1.0, -2.4, -2.1, -2.0;
    u << 1, 1, 1, 0.5, 0.5;
    v << 3, 3, 1, 0.5, 0.5;
    const StepMetrics m = stepMetrics(r, y, u, v, 0.5);
    QCOMPARE(m.overshootPercent, 20.0);
    QCOMPARE(m.peakTime, 1.0);
    QCOMPARE(m.settlingTime, 2.0);
    QCOMPARE(m.timeSaturated, 1.0);
    QCOMPARE(m.totalVariation, 0.5);
    QCOMPARE(m.maxAbsU, 1.0);
    y << 0.0, -1.0, -1.5, -1.6, -1.7;  // never within 2 % and never at 90 %
    const StepMetrics n = stepMetrics(r, y, u, v, 0.5);
    QVERIFY(std::isnan(n.settlingTime));
    QVERIFY(std::isnan(n.riseTime));
    QCOMPARE(n.overshootPercent, 0.0);
  }

  // Issue 23: a limit cycle is found and measured; a damped ringing, noise inside the settling
  // band and a settled response are not oscillations; a response that never moves says so.
  void sustainedOscillationIsNamed() {
    const double ts = 0.01, amplitude = 15.0, period = 1.3;  // 200 rev/min step, +-15, 1.3 s
    const Eigen::Index n = 3000;                             // 30 s
    Eigen::VectorXd r = Eigen::VectorXd::Constant(n, 200.0), y(n), u = Eigen::VectorXd::Zero(n);
    for (Eigen::Index k = 0; k < n; ++k) {
      const double t = static_cast<double>(k) * ts;
      y(k) = 200.0 * (1.0 - std::exp(-t / 0.5)) + amplitude * std::sin(2.0 * M_PI * t / period);
    }
    StepMetrics m = stepMetrics(r, y, u, u, ts);
    QVERIFY2(std::abs(m.oscillationAmplitude - amplitude) < 0.05,
             qPrintable(QString::number(m.oscillationAmplitude)));
    QVERIFY2(std::abs(m.oscillationPeriod - period) < 2 * ts,
             qPrintable(QString::number(m.oscillationPeriod)));
    QVERIFY(std::isnan(m.settlingTime));
    std::vector<std::string> verdicts = stepVerdicts(m);
    QCOMPARE(int(verdicts.size()), 1);
    QCOMPARE(verdicts[0], std::string("sustained oscillation of +-15 with a period of 1.3 s"));

    // Ringing that dies out (time constant 2 s): its last 40 % swings far less than the first.
    for (Eigen::Index k = 0; k < n; ++k) {
      const double t = static_cast<double>(k) * ts;
      y(k) = 200.0 - 100.0 * std::exp(-t / 2.0) * std::cos(2.0 * M_PI * t / period);
    }
    m = stepMetrics(r, y, u, u, ts);
    QCOMPARE(m.oscillationAmplitude, 0.0);
    QVERIFY(std::isnan(m.oscillationPeriod));
    // Noise of +-1 rev/min (inside the 2 % band of 4 rev/min) about the setpoint.
    Random random(3);
    for (Eigen::Index k = 0; k < n; ++k)
      y(k) = k < 100 ? 2.0 * double(k) : 200.0 + random.uniform(-1.0, 1.0);
    m = stepMetrics(r, y, u, u, ts);
    QCOMPARE(m.oscillationAmplitude, 0.0);
    QVERIFY(stepVerdicts(m).empty());
    // A motor that never moves: 0.5 % of the step at most.
    for (Eigen::Index k = 0; k < n; ++k)
      y(k) = 1.0 - std::exp(-static_cast<double>(k) * ts);
    m = stepMetrics(r, y, u, u, ts);
    QVERIFY(std::abs(m.peakResponsePercent - 100.0 * y(n - 1) / 200.0) < 1e-12);
    QCOMPARE(m.overshootPercent, 0.0);
    verdicts = stepVerdicts(m);
    QCOMPARE(int(verdicts.size()), 1);
    QCOMPARE(verdicts[0], std::string("never reached 10 % of the step (at most 0.5 %)"));
  }

  void realtimeRunReportsJitter() {
    Linear1 plant;
    plant.ts_ = 0.005;
    PiController pi(piOptions(0.5, 1.0, plant.ts_));
    ClosedLoopOptions c = stepTo(1.0, 0.1);
    c.realtime = true;
    const ClosedLoopRun run = runClosedLoop(plant, pi, c);
    QCOMPARE(run.loop.end, LoopEnd::Completed);
    QVERIFY(run.loop.wallSeconds >= 0.095);
    QVERIFY(run.loop.jitter.p50 <= run.loop.jitter.p99);
    QVERIFY(run.loop.jitter.p99 <= run.loop.jitter.max);
    QVERIFY(run.loop.latency.max == run.loop.maxLatency);
  }

  // Issue 17: a duration that asks for more samples than a run holds (a fuzzed 1e-9 s sample
  // time once asked for 1e10, reserved up front) is refused before the run, the plant left safe.
  // Issue 25: a schedule of one point is the plain PI, bit for bit, whatever it is scheduled on.
  void aSingleRegionScheduleIsThePlainPi() {
    for (const ScheduleVariable variable :
         {ScheduleVariable::Setpoint, ScheduleVariable::Measurement})
      for (const ScheduleBlend blend : {ScheduleBlend::Switched, ScheduleBlend::Interpolated}) {
        PiOptions o = piOptions(0.8, 6.0, 0.01, -3.0, 3.0);
        o.antiWindup = AntiWindup::Clamp;
        ClosedLoopOptions c = stepTo(0.0, 2.0);
        c.setpoint = [](double t) { return t < 1.0 ? 4.0 : -2.0; };
        c.rateLimit = 40.0;
        Linear1 plain;
        PiController a(o);
        const ClosedLoopRun expected = runClosedLoop(plain, a, c);
        GainSchedule schedule;
        schedule.points = {{"only", 1.0, 0.8, 6.0}};
        schedule.variable = variable;
        schedule.blend = blend;
        QVERIFY(schedule.validate().empty());
        GainScheduler scheduler(schedule, {-3.0, 3.0});
        c.scheduler = &scheduler;
        Linear1 scheduledPlant;
        PiController b(o);
        const ClosedLoopRun got = runClosedLoop(scheduledPlant, b, c);
        QVERIFY(expected.u.size() == 200 && got.u.size() == 200);
        QVERIFY(expected.metrics.timeSaturated > 0.0);  // the limits took part
        for (Eigen::Index k = 0; k < got.u.size(); ++k) {
          QCOMPARE(got.u(k), expected.u(k));  // exact: no tolerance
          QCOMPARE(got.y(k), expected.y(k));
          QCOMPARE(got.region(k), 0);
        }
      }
  }

  // The gains at each operating point are the table's; between them a switched schedule holds
  // the band's (split at up_to or halfway, left only past the hysteresis), an interpolated one
  // is linear in the variable.
  void scheduledGainsAreTheTables() {
    GainSchedule s;
    s.points = {{"low", 100.0, -1.0, -2.0, -900.0, -600.0, 300.0},
                {"medium", 400.0, -2.0, -6.0},
                {"high", 600.0, -8.0, -40.0, -2047.0, -1000.0}};
    QVERIFY2(s.validate().empty(), s.validate().c_str());
    QCOMPARE(s.boundary(0), 300.0);  // up_to
    QCOMPARE(s.boundary(1), 500.0);  // halfway to 600
    const InputRange whole{-2047.0, 0.0};
    for (const ScheduleBlend blend : {ScheduleBlend::Switched, ScheduleBlend::Interpolated}) {
      s.blend = blend;
      GainScheduler g(s, whole);
      for (std::size_t i = 0; i < s.points.size(); ++i) {
        const ScheduledGains at = g.at(s.points[i].at);
        QCOMPARE(at.kp, s.points[i].kp);
        QCOMPARE(at.ki, s.points[i].ki);
        QCOMPARE(at.region, int(i));
      }
      const ScheduledGains medium = g.at(400.0);
      QCOMPARE(medium.limits.min, -2047.0);  // no range of its own: the loop's
      QCOMPARE(medium.limits.max, 0.0);
    }
    s.blend = ScheduleBlend::Interpolated;
    GainScheduler linear(s, whole);
    const ScheduledGains mid = linear.at(250.0);  // halfway from low to medium
    QCOMPARE(mid.kp, -1.5);
    QCOMPARE(mid.ki, -4.0);
    QCOMPARE(mid.limits.min, 0.5 * (-900.0 - 2047.0));
    QCOMPARE(mid.limits.max, 0.5 * (-600.0 + 0.0));
    QCOMPARE(linear.at(-50.0).kp, -1.0);  // held beyond the ends
    QCOMPARE(linear.at(900.0).kp, -8.0);
    s.blend = ScheduleBlend::Switched;
    s.hysteresis = 10.0;
    GainScheduler switched(s, whole);
    QCOMPARE(switched.at(299.0).region, 0);
    QCOMPARE(switched.at(305.0).region, 0);  // past 300 but within the hysteresis
    QCOMPARE(switched.at(311.0).region, 1);
    QCOMPARE(switched.at(295.0).region, 1);  // back below, within the hysteresis
    QCOMPARE(switched.at(289.0).region, 0);
    QCOMPARE(switched.at(1e6).region, 2);
    QCOMPARE(switched.at(1e6).limits.max, -1000.0);
  }

  void badSchedulesAreNamed() {
    GainSchedule s;
    QVERIFY(!s.validate().empty());
    s.points = {{"a", 1.0, 1.0, 2.0}, {"b", 1.0, 1.0, 2.0}};
    QVERIFY2(s.validate().find("points[1].at") != std::string::npos, s.validate().c_str());
    s.points[1].at = 2.0;
    s.points[1].ki = -2.0;
    QVERIFY2(s.validate().find("points[1].ki") != std::string::npos, s.validate().c_str());
    s.points[1] = {"b", 2.0, -1.0, -2.0};
    QVERIFY2(s.validate().find("points[1].kp") != std::string::npos, s.validate().c_str());
    s.points[1] = {"b", 2.0, 1.0, 2.0, 5.0, 4.0};
    QVERIFY2(s.validate().find("points[1].u_min") != std::string::npos, s.validate().c_str());
    s.points[1] = {"b", 2.0, 1.0, 2.0};
    s.points[0].upTo = 3.0;
    QVERIFY2(s.validate().find("points[0].up_to") != std::string::npos, s.validate().c_str());
  }

  // A switch is bumpless: at the sample where the region changes, u moves by the new gains'
  // velocity-form increment Kp (p(k) - p(k-1)) + Ki Ts e(k), as if those gains had always run
  // (PiController::setGains moves the proportional change into the integral), never by the
  // change of Kp times the error; with a rate limit no step exceeds rate Ts. And the limit
  // stage takes each region's range.
  void switchesAreBumplessAndKeepEachRegionsRange() {
    GainSchedule s;
    s.variable = ScheduleVariable::Measurement;
    s.points = {{"slow", 0.0, 0.2, 1.0, -2.0, 2.0}, {"fast", 2.0, 1.5, 9.0, -6.0, 6.0}};
    GainScheduler scheduler(s, {-10.0, 10.0});
    const double ts = 0.01;
    for (const double rate : {0.0, 30.0}) {
      scheduler.reset();
      Linear1 plant;
      PiController pi(piOptions(0.2, 1.0, ts, -10.0, 10.0));
      ClosedLoopOptions c = stepTo(3.0, 3.0);
      c.rateLimit = rate;
      c.scheduler = &scheduler;
      const ClosedLoopRun run = runClosedLoop(plant, pi, c);
      int switches = 0, checked = 0;
      for (Eigen::Index k = 1; k < run.u.size(); ++k) {
        const ScheduledPoint& p = s.points[static_cast<std::size_t>(run.region(k))];
        QVERIFY(run.u(k) >= p.uMin && run.u(k) <= p.uMax);
        if (rate > 0.0) QVERIFY(std::abs(run.u(k) - run.u(k - 1)) <= rate * ts * (1 + 1e-12));
        if (run.region(k) == run.region(k - 1)) continue;
        ++switches;
        if (rate > 0.0 || run.u(k) != run.uUnsat(k) || run.u(k - 1) != run.uUnsat(k - 1)) continue;
        const double e = run.r(k) - run.y(k);
        const double increment =
            p.kp * ((run.r(k) - run.y(k)) - (run.r(k - 1) - run.y(k - 1))) + p.ki * ts * e;
        QVERIFY2(std::abs(run.u(k) - run.u(k - 1) - increment) < 1e-9,
                 qPrintable(QString("%1 vs %2").arg(run.u(k) - run.u(k - 1)).arg(increment)));
        // What a switch without the integral's correction would add: (Kp_new - Kp_old) p(k-1).
        QVERIFY(std::abs((p.kp - 0.2) * (run.r(k - 1) - run.y(k - 1))) > 1e-3);
        ++checked;
      }
      QVERIFY2(switches >= 1, qPrintable(QString::number(switches)));
      if (rate == 0.0) QCOMPARE(checked, switches);
      QCOMPARE(run.region(0), 0);
      QCOMPARE(run.region(run.region.size() - 1), 1);
      QVERIFY(std::abs(run.y.tail(20).mean() - 3.0) < 0.05);
    }
  }

  void profileTexts() {
    Result<SetpointProfile> step = parseSetpointProfile("250");
    QVERIFY(step.ok());
    QCOMPARE(step->at(0.0), 250.0);
    QCOMPARE(step->at(99.0), 250.0);
    QCOMPARE(step->end, 0.0);
    Result<SetpointProfile> steps = parseSetpointProfile("steps:0=100,2=300,5=-50");
    QVERIFY(steps.ok());
    QCOMPARE(steps->at(1.999), 100.0);
    QCOMPARE(steps->at(2.0), 300.0);
    QCOMPARE(steps->at(7.0), -50.0);
    Result<SetpointProfile> ramp = parseSetpointProfile("ramp:0=0,4=200,6=200");
    QVERIFY(ramp.ok());
    QCOMPARE(ramp->at(1.0), 50.0);
    QCOMPARE(ramp->at(5.0), 200.0);
    Result<SetpointProfile> stairs = parseSetpointProfile("staircase:190,450,610/8");
    QVERIFY(stairs.ok());
    QCOMPARE(stairs->end, 24.0);
    QCOMPARE(stairs->at(7.99), 190.0);
    QCOMPARE(stairs->at(8.0), 450.0);
    QCOMPARE(stairs->at(23.0), 610.0);
    for (const char* bad : {"", "fast", "steps:1=100", "steps:0=1,0=2", "ramp:0=a", "staircase:1,2",
                            "staircase:1,2/0", "staircase:1,x/2"}) {
      Result<SetpointProfile> p = parseSetpointProfile(bad);
      QVERIFY2(!p.ok(), bad);
      QVERIFY2(p.message().find(std::string("'") + bad + "'") != std::string::npos,
               p.message().c_str());
    }
  }

  // Each step of a profile is measured from its own start: r = 1 then 3 from sample 10, y = r
  // two samples late (ts = 0.1): each step's error is its size for two samples, so its ITAE is
  // 0 x size x 0.1 + 0.1 x size x 0.1.
  void profileStepsAreMeasuredFromTheirStart() {
    const double ts = 0.1;
    Eigen::VectorXd r(20), y(20);
    for (Eigen::Index k = 0; k < 20; ++k) {
      r(k) = k < 10 ? 1.0 : 3.0;
      y(k) = k < 2 ? 0.0 : (k - 2 < 10 ? 1.0 : 3.0);
    }
    const std::vector<ProfileStep> steps = profileSteps(r, y, {}, {}, ts);
    QCOMPARE(steps.size(), std::size_t(2));
    QCOMPARE(steps[0].from, Eigen::Index(0));
    QCOMPARE(steps[1].from, Eigen::Index(10));
    QCOMPARE(steps[1].t, 1.0);
    QCOMPARE(steps[0].fromValue, 0.0);
    QCOMPARE(steps[1].fromValue, 1.0);
    QCOMPARE(steps[1].toValue, 3.0);
    QVERIFY(std::abs(steps[0].metrics.itae - 0.01) < 1e-12);
    QVERIFY(std::abs(steps[1].metrics.itae - 0.02) < 1e-12);
    QCOMPARE(steps[1].metrics.overshootPercent, 0.0);
    // A ramp is one step, from its start to the end of the hold after it.
    Eigen::VectorXd ramp(30);
    for (Eigen::Index k = 0; k < 30; ++k)
      ramp(k) = k < 5 ? 0.0 : (k < 15 ? double(k - 5) : 10.0);
    QCOMPARE(profileSteps(ramp, ramp, {}, {}, ts).size(), std::size_t(2));
  }

  // Issue 25: whatever the gains, dead band, profile and settings, the direction switch never
  // drives the other side of the bridge without first resting it for stopTime with the shaft
  // still; |u - rest| never exceeds the limit; and a reversal gets there.
  void theBridgeNeverChangesSideWithoutRestingStopped() {
    std::mt19937_64 rng(25);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int reversals = 0;
    for (int run = 0; run < 500; ++run) {
      Reversible plant;
      plant.a = 0.8 + 0.19 * unit(rng);
      plant.b = 0.05 + unit(rng);
      plant.d = 2.0 * unit(rng);
      ReversalOptions o;
      o.limit = plant.d + 0.5 + 10.0 * unit(rng);
      o.deadBand = unit(rng) < 0.5 ? 0.0 : std::min(plant.d * 1.2 * unit(rng), o.limit * 0.9);
      o.stopSpeed = 0.05 + 0.5 * unit(rng);
      o.stopTime = unit(rng) < 0.2 ? 0.0 : 0.2 * unit(rng);
      o.zeroBand = unit(rng) < 0.5 ? 0.0 : 0.3 * unit(rng);
      DirectionSwitch direction(o, plant.ts());
      PiOptions signedOptions = piOptions(-5.0 * unit(rng), -40.0 * unit(rng), plant.ts());
      signedOptions.antiWindup = static_cast<AntiWindup>(run % 3);
      PiController pi(reversalPiOptions(signedOptions, o));
      std::vector<double> levels(6);
      for (double& level : levels)
        level = 10.0 * (unit(rng) - 0.5);
      ClosedLoopOptions c;
      c.duration = 3.0;
      c.setpoint = [&](double t) { return levels[std::min<std::size_t>(5, std::size_t(t / 0.5))]; };
      c.rateLimit = unit(rng) < 0.3 ? 100.0 * unit(rng) + 1.0 : 0.0;
      c.reversal = &direction;
      const ClosedLoopRun out = runClosedLoop(plant, pi, c);
      QCOMPARE(out.loop.end, LoopEnd::Completed);
      const auto restSamples = std::max<Eigen::Index>(
          1, static_cast<Eigen::Index>(std::ceil(o.stopTime / plant.ts() - 1e-9)));
      Eigen::Index lastDriven = -1, restRun = 0;
      for (Eigen::Index k = 0; k < out.u.size(); ++k) {
        QVERIFY(std::abs(out.u(k)) <= o.limit * (1 + 1e-12));
        if (out.u(k) == 0.0) {
          restRun = std::abs(out.y(k)) <= o.stopSpeed ? restRun + 1 : 0;
          continue;
        }
        if (lastDriven >= 0 && (out.u(k) > 0.0) != (out.u(lastDriven) > 0.0)) {
          ++reversals;
          // At rest with the shaft still for stopTime just before, and still now.
          QVERIFY2(
              restRun >= restSamples,
              qPrintable(
                  QString("run %1 k %2: %3 of %4").arg(run).arg(k).arg(restRun).arg(restSamples)));
          QVERIFY(std::abs(out.y(k)) <= o.stopSpeed);
        }
        // y is signed by the side that drove: the same sign as u while driving.
        QVERIFY2(out.y(k) == 0.0 || (out.y(k) > 0.0) == (out.u(k) > 0.0),
                 qPrintable(QString("run %1 k %2: y %3 u %4 u(k-1) %5 r %6 rate %7")
                                .arg(run)
                                .arg(k)
                                .arg(out.y(k))
                                .arg(out.u(k))
                                .arg(k > 0 ? out.u(k - 1) : 0.0)
                                .arg(out.r(k))
                                .arg(c.rateLimit)));
        lastDriven = k;
        restRun = 0;
      }
    }
    QVERIFY2(reversals > 200,
             qPrintable(QString::number(reversals)));  // the property was exercised
  }

  void aReversalReachesTheOtherSide() {
    Reversible plant;
    plant.d = 1.0;
    ReversalOptions o;
    o.limit = 20.0;
    o.deadBand = 1.0;
    o.stopSpeed = 0.05;
    o.stopTime = 0.1;
    DirectionSwitch direction(o, plant.ts());
    PiController pi(reversalPiOptions(piOptions(0.05, 0.5, plant.ts()), o));
    ClosedLoopOptions c;
    c.duration = 6.0;
    c.setpoint = [](double t) { return t < 3.0 ? 4.0 : -4.0; };
    c.reversal = &direction;
    const ClosedLoopRun out = runClosedLoop(plant, pi, c);
    QVERIFY(std::abs(out.y.segment(250, 50).mean() - 4.0) < 0.02);
    QVERIFY(std::abs(out.y.tail(50).mean() + 4.0) < 0.02);
    QVERIFY(out.stuckSeconds >= 0.1 && out.stuckSeconds < 1.0);
    QCOMPARE(direction.side(), -1);
    // Without the dead band's compensation the PI has to wind through it: stuck for longer.
    Reversible again;
    again.d = 1.0;
    o.deadBand = 0.0;
    DirectionSwitch uncompensated(o, again.ts());
    PiController plain(reversalPiOptions(piOptions(0.05, 0.5, again.ts()), o));
    c.reversal = &uncompensated;
    const ClosedLoopRun slow = runClosedLoop(again, plain, c);
    QVERIFY2(slow.stuckSeconds > out.stuckSeconds,
             qPrintable(QString("%1 vs %2").arg(slow.stuckSeconds).arg(out.stuckSeconds)));
  }

  void aRunBeyondTheSampleLimitIsRefused() {
    Linear1 plant;
    plant.ts_ = 1e-6;
    PiController pi(piOptions(0.5, 1.0, plant.ts_));
    const ClosedLoopRun run = runClosedLoop(plant, pi, stepTo(1.0, 1e4));
    QCOMPARE(run.loop.end, LoopEnd::Failed);
    QCOMPARE(run.loop.message, std::string("the duration 10000 s at 1e-06 s a sample asks for "
                                           "10000000000 samples; a run holds at most 10000000"));
    QCOMPARE(run.y.size(), Eigen::Index(0));
    // A long run below it runs.
    const ClosedLoopRun longest = runClosedLoop(plant, pi, stepTo(1.0, 1e-6 * 1e5));
    QCOMPARE(longest.loop.end, LoopEnd::Completed);
    QCOMPARE(longest.y.size(), Eigen::Index(100000));
  }
};

QTEST_APPLESS_MAIN(TestPiController)
#include "test_pi_controller.moc"
