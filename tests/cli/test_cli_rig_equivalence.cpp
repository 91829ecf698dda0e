// End to end (issue 8): the same experiment run on `--plant sim` and on the virtual rig
// (airmotor-rig) over Modbus TCP and over Firmata gives the same result within noise.
//
// What the rig is: `airmotor-rig --seed 3` runs the built-in simulator (preset low, like
// `--plant sim`) in real time, stepped in fine steps of about 1 ms (app/rig/firmata_rig.cpp),
// while the CLI paces its own samples at ts = 55 ms on its own clock. So a rig run is the
// simulator with another noise realisation (its random stream starts when the rig starts, not
// when the CLI connects: the noise of a rig run cannot be lined up with a sim run's seed), read
// a few ms late (the host's lateness, the request's latency, the rig's 2 ms tick). Over Firmata
// the speed is additionally the latest analog report, which the board sends every sampling
// interval on its own clock: FirmataBackend asks for min(ts, 10 ms), so a report is up to 10 ms
// old (before, with an interval of ts, up to 55 ms: a best-fitting delay of about 33 ms).
//
// So the comparison is against an ensemble of sim runs with the same input and other noise
// seeds: its mean is the noise-free response, and each run's leave-one-out RMS distance to the
// mean of the others measures what "within noise" means for one run. Tolerances are in the
// checks below, each with its reasoning; the measured figures are printed (qInfo).
//
// Wall time: every rig run is 5.5 s, and the four (acquire and control, Modbus and Firmata)
// run at once against two rigs (again, up to three times in all, when a closed loop ran more
// than a sample late); the sim runs are unpaced (milliseconds each).
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <vector>

#include "cli/cli_runner.h"
#include "control/closed_loop.h"
#include "control/pi_controller.h"
#include "control/step_metrics.h"
#include "io/csv.h"
#include "io/plant_spec.h"
#include "io/rig_profile.h"
#include "rig_process.h"

using namespace airmotor;
using airmotor::test::Run;
using airmotor::test::runCli;

namespace {

constexpr double kTs = 0.055;
constexpr const char* kTsText = "0.055";
constexpr const char* kDuration = "5.5";  // 100 samples
constexpr int kReportMs = 10;             // the Firmata sampling interval, min(ts, 10 ms)
constexpr int kFirstSeed = 3;             // the rig's (tests/rig_process.h)
constexpr int kSeeds = 8;                 // sim runs 3..10
/// The rig's timer tick (rig/firmata_rig.cpp, rig/rig_server.cpp): on time, a command written
/// reaches the simulator at most this late, and the speed read is at most this old.
constexpr double kRigTick = 0.002;
/// How often the rig runs are made before a closed loop that was more than a sample late fails
/// the control checks.
constexpr int kRigAttempts = 3;
/// A PI step of the low region (on the simulator it settles within 5 % in about 2.4 s).
const QStringList kControl = {"--kp", "-1.2",    "--ki",   "-2.2",          "--setpoint",
                              "250",  "--limit", "-900:0", "--anti-windup", "clamp"};
constexpr double kSetpoint = 250.0;

QString unoProfile() {
  return QStringLiteral(AIRMOTOR_SOURCE_DIR "/resources/rigs/arduino-uno.json");
}

struct Record {
  Eigen::VectorXd r, y, u, uUnsat;
};

Record readRecord(const QString& path, bool control) {
  CsvReadOptions o;
  if (control) o.inputColumns = {"r", "u", "u_unsat"};
  Result<TimeSeries> d = readCsv(path, o);
  if (!d) qFatal("%s", d.message().c_str());
  Record rec;
  rec.y = d->y();
  if (control) {
    rec.r = d->inputs()[0].values;
    rec.u = d->inputs()[1].values;
    rec.uUnsat = d->inputs()[2].values;
  } else {
    rec.u = d->u();
  }
  return rec;
}

double rms(const Eigen::VectorXd& v) {
  return std::sqrt(v.squaredNorm() / double(v.size()));
}

/// An ensemble of runs of one experiment that differ only in their noise seed.
struct Ensemble {
  std::vector<Record> runs;

  Eigen::VectorXd meanY(int leaveOut = -1) const {
    Eigen::VectorXd m = Eigen::VectorXd::Zero(runs.front().y.size());
    int n = 0;
    for (int i = 0; i < int(runs.size()); ++i)
      if (i != leaveOut) {
        m += runs[std::size_t(i)].y;
        ++n;
      }
    return m / double(n);
  }
  /// The mean over the runs of one run's RMS distance to the mean of the others: how far one
  /// run lies from the noise-free response (the ensemble mean).
  double noise() const {
    double sum = 0.0;
    for (int i = 0; i < int(runs.size()); ++i)
      sum += rms(runs[std::size_t(i)].y - meanY(i));
    return sum / double(runs.size());
  }
  double largestNoise() const {
    double worst = 0.0;
    for (int i = 0; i < int(runs.size()); ++i)
      worst = std::max(worst, rms(runs[std::size_t(i)].y - meanY(i)));
    return worst;
  }
};

/// y(t - delay) from the samples y(k), linearly between samples (delay >= 0, in samples).
Eigen::VectorXd delayed(const Eigen::VectorXd& y, double samples) {
  Eigen::VectorXd out(y.size());
  for (Eigen::Index k = 0; k < y.size(); ++k) {
    const double at = double(k) - samples;
    const auto lo = Eigen::Index(std::floor(at));
    const double f = at - double(lo);
    const auto sample = [&y](Eigen::Index i) {
      return y(std::clamp<Eigen::Index>(i, 0, y.size() - 1));
    };
    out(k) = (1.0 - f) * sample(lo) + f * sample(lo + 1);
  }
  return out;
}

/// The delay (s, on a 1 ms grid in 0..2 ts) that brings `reference` closest to `y`, and the RMS
/// distance there (over samples 2.., where the delayed reference is defined).
std::pair<double, double> bestDelay(const Eigen::VectorXd& y, const Eigen::VectorXd& reference) {
  std::pair<double, double> best{0.0, INFINITY};
  const Eigen::Index n = y.size() - 2;
  for (int ms = 0; ms <= int(std::lround(2 * kTs * 1000)); ++ms) {
    const double d = rms(y.tail(n) - delayed(reference, ms / (kTs * 1000)).tail(n));
    if (d < best.second) best = {ms / 1000.0, d};
  }
  return best;
}

StepMetrics metricsOf(const Record& r) {
  StepMetricsOptions o;
  // A 5 % band (12.5 rev/min at this step): the default 2 % (5 rev/min) is within a few noise
  // standard deviations, so the last excursion out of it is a matter of the noise draw and the
  // settling time jumps by seconds between two seeds.
  o.settlingBand = 0.05;
  return stepMetrics(r.r, r.y, r.u, r.uUnsat, kTs, 0, o);
}

/// The simulator as a host sees it through a link, for the closed-loop tolerances: stepped in
/// 1 ms steps as the rig steps it; the command reaches it `lagMs` late; the reading at a sample
/// is the speed `ageMs` before it (0..ts: a Firmata report's age, or a Modbus read's); and with
/// a profile, the command goes through its PWM (rounded, as FirmataBackend::pwmFor) and the
/// speed through its A/D (rounded to a code).
class LinkSim : public Plant {
 public:
  LinkSim(std::uint64_t seed, int lagMs, int ageMs, const RigProfile* quantise)
      : lagMs_(lagMs), ageMs_(ageMs), quantise_(quantise) {
    Result<std::unique_ptr<Plant>> p = openPlant("sim:low", seed);
    if (!p) qFatal("%s", p.message().c_str());
    fine_ = std::move(p).value();
    if (!fine_->setTs(kTs / kFine)) qFatal("fine steps");
    LinkSim::reset(seed);
  }
  std::string name() const override { return "link sim"; }
  double ts() const override { return kTs; }
  Status setTs(double) override { return Error{"fixed"}; }
  SignalInfo input() const override { return fine_->input(); }
  SignalInfo output() const override { return fine_->output(); }
  double safeInput() const override { return fine_->safeInput(); }
  void reset(std::uint64_t seed) override {
    fine_->reset(seed);
    held_ = 0.0;
    y_ = read(fine_->measure());
  }
  double measure() const override { return y_; }
  double step(double u) override {
    const double next = command(u);
    double reading = fine_->measure();  // the speed at the start of the interval
    for (int i = 0; i < kFine; ++i) {
      fine_->step(i < lagMs_ ? held_ : next);
      if (i + 1 == kFine - ageMs_) reading = fine_->measure();
    }
    held_ = next;
    y_ = read(reading);
    return y_;
  }

 private:
  static constexpr int kFine = 55;  // 1 ms steps per sample

  double command(double u) const {
    if (quantise_ == nullptr) return u;
    const LinearScaling& s = quantise_->inputScaling;
    const double pwm =
        std::clamp(std::round(s.unitsToRaw(std::abs(u))), 0.0, double(quantise_->firmata.pwmMax));
    return std::copysign(s.rawToUnits(pwm), u);
  }
  double read(double y) const {
    if (quantise_ == nullptr) return y;
    const LinearScaling& s = quantise_->outputScaling;
    return s.rawToUnits(std::clamp(std::round(s.unitsToRaw(y)), std::min(s.raw[0], s.raw[1]),
                                   std::max(s.raw[0], s.raw[1])));
  }

  std::unique_ptr<Plant> fine_;
  int lagMs_, ageMs_;
  const RigProfile* quantise_;
  double held_ = 0.0, y_ = 0.0;
};

/// The PI step of kControl on `plant`, as `airmotor control` runs it.
Record controlRun(Plant& plant, std::uint64_t seed) {
  plant.reset(seed);
  PiController controller(
      loopPiOptions(plant, -1.2, -2.2, InputRange{-900.0, 0.0}, AntiWindup::Clamp));
  ClosedLoopOptions o;
  o.duration = 5.5;
  o.setpoint = [](double) { return kSetpoint; };
  const ClosedLoopRun run = runClosedLoop(plant, controller, o);
  return {run.r, run.y, run.u, run.uUnsat};
}

using Metric = double (*)(const StepMetrics&);
struct NamedMetric {
  const char* name;
  Metric get;
  /// The metric's own resolution for a speed resolution `lsb` (rev/min): a settling time is a
  /// whole number of samples; the others move by about an A/D step.
  double (*resolution)(double lsb);
};
const NamedMetric kMetrics[] = {
    {"overshoot %", [](const StepMetrics& m) { return m.overshootPercent; },
     [](double lsb) { return 100 * lsb / kSetpoint; }},
    {"settling time (5 %) s", [](const StepMetrics& m) { return m.settlingTime; },
     [](double) { return kTs; }},
    {"steady-state error rev/min", [](const StepMetrics& m) { return m.steadyStateError; },
     [](double lsb) { return lsb; }},
    {"IAE", [](const StepMetrics& m) { return m.iae; }, [](double lsb) { return lsb * 5.5; }},
};

double standardDeviation(const std::vector<double>& v) {
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
  double sum = 0.0;
  for (double x : v)
    sum += (x - mean) * (x - mean);
  return std::sqrt(sum / double(v.size() - 1));
}

QJsonObject jsonOf(const QByteArray& out) {
  return QJsonDocument::fromJson(out).object();
}

/// How late a rig run's samples may be (s), from the run's own measured timing: the host's
/// worst lateness or jitter and its longest request (the CLI's --json), and how late the rig's
/// simulator steps were at most (its exit line), at least its tick.
double timingAllowance(const QJsonObject& json, double rigLateMs) {
  const double late = std::max(json["max_latency"].toDouble(), json["jitter_max"].toDouble());
  return late + json["backend"].toObject()["max_request_latency"].toDouble() +
         std::max(kRigTick, rigLateMs / 1e3);
}

}  // namespace

class TestCliRigEquivalence : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;
  QString input_;
  Ensemble simAcquire_, simControl_;
  Record mbAcquire_, fmAcquire_, mbControl_, fmControl_;
  QJsonObject mbAcquireJson_, fmAcquireJson_, mbControlJson_, fmControlJson_;
  // How late each rig run's simulator steps were at most, ms (the rigs' exit lines).
  double mbAcquireRigLate_ = 0, fmAcquireRigLate_ = 0, mbControlRigLate_ = 0, fmControlRigLate_ = 0;
  int rigAttempts_ = 0;   ///< the rig runs made, kRigAttempts at most
  double unoGain_ = 0.0;  ///< d(speed)/d(command) at the PRBS's upper level, rev/min per count
  RigProfile uno_, virtualModbus_;
  struct LinkRuns {
    std::vector<StepMetrics> direct, through;
  };
  std::vector<LinkRuns> linkRuns_[2];  ///< the link model's runs: [0] Modbus, [1] Firmata (Uno)

  QString path(const QString& name) const { return dir_.filePath(name); }
  /// The experiments, without the plant or backend and the output file.
  QStringList acquireArgs() const {
    return {"acquire", "--input", input_, "--ts", kTsText, "--duration", kDuration, "--json"};
  }
  static QStringList controlArgs() {
    return QStringList{"control"} + kControl + QStringList{"--duration", kDuration, "--json"};
  }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    Result<RigProfile> unoRead = readRigProfile(unoProfile());
    QVERIFY2(unoRead.ok(), unoRead.ok() ? "" : unoRead.message().c_str());
    uno_ = *unoRead;
    Result<RigProfile> modbus = builtinRigProfile("virtual-modbus");
    QVERIFY(modbus.ok());
    virtualModbus_ = *modbus;
    // The input, once: the study's PRBS of the low region.
    input_ = path("prbs.csv");
    Run excite = runCli({"excite", "--signal", "prbs", "--samples", "100", "--ts", kTsText, "--min",
                         "-850", "--max", "-650", "--seed", "3", "--out", input_});
    QVERIFY2(excite.exitCode == 0, excite.err.constData());

    // The rig runs first (5.5 s of wall time each attempt). A closed loop more than a sample
    // late is another loop, which the link model below does not cover: such an attempt is run
    // again, and when none of kRigAttempts kept real time the control checks fail (issue 20,
    // item 6: a late machine must not pass by skipping them).
    for (int attempt = 1; attempt <= kRigAttempts; ++attempt) {
      runOnRigs();
      if (QTest::currentTestFailed()) return;
      const double late = std::max(timingAllowance(mbControlJson_, mbControlRigLate_),
                                   timingAllowance(fmControlJson_, fmControlRigLate_));
      rigAttempts_ = attempt;
      if (late <= kTs) break;
      qWarning("rig attempt %d of %d was up to %.1f ms late in closed loop (more than ts)", attempt,
               kRigAttempts, late * 1e3);
    }
    const QStringList acquire = acquireArgs(), control = controlArgs();

    // The same experiments on --plant sim, seeds 3..10 (the first is the rig's seed).
    for (int seed = kFirstSeed; seed < kFirstSeed + kSeeds; ++seed) {
      const QString s = QString::number(seed);
      const QString a = path("sim-acquire-" + s + ".csv"), c = path("sim-control-" + s + ".csv");
      Run ra = runCli(acquire + QStringList{"--plant", "sim", "--seed", s, "--out", a});
      QVERIFY2(ra.exitCode == 0, ra.err.constData());
      Run rc = runCli(control + QStringList{"--plant", "sim", "--seed", s, "--out", c});
      QVERIFY2(rc.exitCode == 0, rc.err.constData());
      simAcquire_.runs.push_back(readRecord(a, false));
      simControl_.runs.push_back(readRecord(c, true));
    }

    // The speed's sensitivity to the command at the PRBS's upper level |u| = 850 counts, from
    // two constant-input sim runs one PWM step apart (steady state after 10 s).
    const double pwmStep = uno_.inputScaling.rawToUnits(1.0) - uno_.inputScaling.rawToUnits(0.0);
    double speed[2];
    for (int i = 0; i < 2; ++i) {
      const QString file = path(QStringLiteral("const-%1.csv").arg(i));
      QFile f(file);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write("t,u\n");
      for (int k = 0; k < 200; ++k)
        f.write(QByteArray::number(k * kTs) + "," + QByteArray::number(-850.0 - i * pwmStep) +
                "\n");
      f.close();
      const QString out = path(QStringLiteral("const-out-%1.csv").arg(i));
      Run r = runCli({"acquire", "--plant", "sim", "--input", file, "--ts", kTsText, "--duration",
                      "11", "--out", out});
      QVERIFY2(r.exitCode == 0, r.err.constData());
      speed[i] = readRecord(out, false).y.tail(40).mean();
    }
    unoGain_ = std::abs(speed[1] - speed[0]) / pwmStep;
    qInfo(
        "sim: noise of one run %.3f rev/min (largest %.3f), %.3f in closed loop; %.3f rev/min "
        "per count at |u| = 850",
        simAcquire_.noise(), simAcquire_.largestNoise(), simControl_.noise(), unoGain_);
  }

  // PRBS acquisition over Modbus TCP: the rig's y lies as close to the sim ensemble's mean as a
  // sim run does, allowing for the run's measured lateness.
  void acquireOverModbusMatchesTheSimulator() {
    QCOMPARE(mbAcquire_.u, simAcquire_.runs.front().u);  // the same input, sample for sample
    const Eigen::VectorXd mean = simAcquire_.meanY();
    const double d = rms(mbAcquire_.y - mean);
    // Tolerance: 1.5 x the noise of one sim run (the runs' own spread: the largest of the eight
    // leave-one-out distances has been up to 1.3 x their mean), and in quadrature the error of
    // reading the response `late` s late, which moves y by late/ts of a sample's change.
    const double late = timingAllowance(mbAcquireJson_, mbAcquireRigLate_);
    const double change = rms(mean.tail(mean.size() - 1) - mean.head(mean.size() - 1));
    const double tol = std::hypot(1.5 * simAcquire_.noise(), late / kTs * change);
    qInfo(
        "Modbus acquire: RMS(y_rig - mean y_sim) = %.3f rev/min (std of y %.1f), tolerance "
        "%.3f (timing allowance %.1f ms); a sample late would be %.2f",
        d, std::sqrt((mean.array() - mean.mean()).square().mean()), tol, late * 1e3, change);
    // The check tells a response one sample late only while that stays well outside it; on a
    // run that was that late it is weaker (still checked), and says so.
    if (tol > change / 2)
      qWarning("the run was up to %.1f ms late: this check cannot tell a sample's delay",
               late * 1e3);
    QVERIFY2(d <= tol, qPrintable(QStringLiteral("%1 > %2").arg(d).arg(tol)));
    const auto [delay, atDelay] = bestDelay(mbAcquire_.y, mean);
    qInfo("Modbus acquire: best-fitting delay %.0f ms (RMS %.3f)", delay * 1e3, atDelay);
  }

  // PRBS acquisition over Firmata with the Uno's profile: the same, after the report's age.
  void acquireOverFirmataMatchesTheSimulator() {
    QCOMPARE(fmAcquire_.u, simAcquire_.runs.front().u);
    const Eigen::VectorXd mean = simAcquire_.meanY();
    const auto [delay, d] = bestDelay(fmAcquire_.y, mean);
    const double late = timingAllowance(fmAcquireJson_, fmAcquireRigLate_);
    const double change = rms(mean.tail(mean.size() - 1) - mean.head(mean.size() - 1));
    // The quantisation the Uno adds, at most: half a PWM step of the command (8.03 counts) times
    // the speed's sensitivity to the command, plus half a 10-bit A/D step of the speed.
    const double pwmStep = uno_.inputScaling.rawToUnits(1.0) - uno_.inputScaling.rawToUnits(0.0);
    const double adcStep = uno_.outputScaling.rawToUnits(1.0) - uno_.outputScaling.rawToUnits(0.0);
    const double quantisation = unoGain_ * pwmStep / 2 + adcStep / 2;
    const double tol = std::hypot(1.5 * simAcquire_.noise(), late / kTs * change) + quantisation;
    qInfo(
        "Firmata (Uno) acquire: RMS %.3f rev/min after a delay of %.0f ms (%.3f without), "
        "tolerance %.3f (quantisation %.3f: PWM step %.2f counts, A/D step %.3f rev/min; "
        "timing allowance %.1f ms)",
        d, delay * 1e3, rms(fmAcquire_.y - mean), tol, quantisation, pwmStep, adcStep, late * 1e3);
    // The report is at most one sampling interval (10 ms) old, plus the run's lateness and the
    // 1 ms grid of the delay search.
    QVERIFY2(delay <= kReportMs * 1e-3 + late + 1e-3, qPrintable(QString::number(delay)));
    if (tol - quantisation > change / 2)
      qWarning("the run was up to %.1f ms late: this check is weaker (see the Modbus case)",
               late * 1e3);
    QVERIFY2(d <= tol, qPrintable(QStringLiteral("%1 > %2").arg(d).arg(tol)));
  }

  // The PI step over Modbus and over Firmata (Uno): each step metric of the rig's run lies
  // within noise of the sim runs' mean, plus what the link itself changes.
  //
  // Tolerance per metric: 4 standard deviations of the eight sim runs (the noise; over Firmata
  // those of the eight link-model runs, when larger: the Uno's PWM steps make the loop dither
  // between two levels, and the steady-state error and settling with it) and the
  // metric's resolution (a sample for a settling time, an A/D step for the others) either side,
  // widened by the change of the metric's mean that the link makes in the LinkSim model above, for
  // the same eight seeds with and without the link (paired, so that the noise cancels): over
  // Modbus, the command late and the reading old by the run's timing allowance; over Firmata,
  // in addition the Uno's PWM and A/D quantisation and a report age anywhere in 0..10 ms (the
  // sampling interval) + the allowance (its phase is the board's, unknown). The settling band
  // is 5 % (metricsOf).
  void controlOverModbusMatchesTheSimulator_data() { controlData(); }
  void controlOverModbusMatchesTheSimulator() {
    checkControl(mbControl_, timingAllowance(mbControlJson_, mbControlRigLate_), nullptr);
  }
  void controlOverFirmataMatchesTheSimulator_data() { controlData(); }
  void controlOverFirmataMatchesTheSimulator() {
    checkControl(fmControl_, timingAllowance(fmControlJson_, fmControlRigLate_), &uno_);
  }

 private:
  void controlData() {
    QTest::addColumn<int>("metric");
    for (int i = 0; i < int(std::size(kMetrics)); ++i)
      QTest::newRow(kMetrics[i].name) << i;
  }

  /// The four rig runs, all at once: acquire and control over Modbus TCP and over Firmata with
  /// the Arduino Uno's profile (10-bit A/D, 8-bit PWM), on two rigs (one simulator per endpoint
  /// and run). Their records, --json and the rigs' lateness go to the members; a failure is
  /// the current test's (QVERIFY).
  void runOnRigs() {
    airmotor::test::RigProcess acquireRig, controlRig;
    const QStringList endpoints = {"--modbus-tcp", "127.0.0.1:0", "--firmata-pty", "--rig",
                                   unoProfile()};
    for (auto* rig : {&acquireRig, &controlRig}) {
      const QString why = rig->start(QStringLiteral(AIRMOTOR_RIG), endpoints);
      QVERIFY2(why.isEmpty(), qPrintable(why));
    }
    const QStringList acquire = acquireArgs(), control = controlArgs();
    const QStringList uno = {"--rig", unoProfile()};
    const QStringList args[4] = {acquire + QStringList{"--backend", acquireRig.modbusUri},
                                 acquire + QStringList{"--backend", acquireRig.firmataUri} + uno,
                                 control + QStringList{"--plant", controlRig.modbusUri},
                                 control + QStringList{"--plant", controlRig.firmataUri} + uno};
    const QString outs[4] = {path("mb-acquire.csv"), path("fm-acquire.csv"), path("mb-control.csv"),
                             path("fm-control.csv")};
    QProcess jobs[4];
    for (int i = 0; i < 4; ++i)
      jobs[i].start(QStringLiteral(AIRMOTOR_CLI), args[i] + QStringList{"--out", outs[i]});
    for (QProcess& p : jobs) {
      QVERIFY(p.waitForFinished(60000));
      QVERIFY2(p.exitCode() == 0, p.readAllStandardError().constData());
    }
    using airmotor::test::RigProcess;
    const QByteArray acquireRigEnd = acquireRig.stop(), controlRigEnd = controlRig.stop();
    qInfo("rigs: %s%s", acquireRigEnd.constData(), controlRigEnd.constData());
    mbAcquireRigLate_ = RigProcess::maxLatenessMs(acquireRigEnd, "modbus-tcp");
    fmAcquireRigLate_ = RigProcess::maxLatenessMs(acquireRigEnd, "firmata");
    mbControlRigLate_ = RigProcess::maxLatenessMs(controlRigEnd, "modbus-tcp");
    fmControlRigLate_ = RigProcess::maxLatenessMs(controlRigEnd, "firmata");
    for (double late : {mbAcquireRigLate_, fmAcquireRigLate_, mbControlRigLate_, fmControlRigLate_})
      QVERIFY2(late >= 0.0, (acquireRigEnd + controlRigEnd).constData());
    mbAcquireJson_ = jsonOf(jobs[0].readAllStandardOutput());
    fmAcquireJson_ = jsonOf(jobs[1].readAllStandardOutput());
    mbControlJson_ = jsonOf(jobs[2].readAllStandardOutput());
    fmControlJson_ = jsonOf(jobs[3].readAllStandardOutput());
    mbAcquire_ = readRecord(outs[0], false);
    fmAcquire_ = readRecord(outs[1], false);
    mbControl_ = readRecord(outs[2], true);
    fmControl_ = readRecord(outs[3], true);
  }

  /// `late`: the run's timing allowance, s.
  void checkControl(const Record& rigRun, double late, const RigProfile* uno) {
    QFETCH(int, metric);
    const NamedMetric& m = kMetrics[metric];
    // Beyond a sample late the loop is another loop, and the link model ends (lags and ages of
    // at most ts).
    if (late > kTs)
      QFAIL(qPrintable(QStringLiteral("the machine did not keep real time in %1 rig attempt(s): "
                                      "the closed loop was up to %2 ms late, more than a sample "
                                      "(%3 ms), which the link model does not cover; run the "
                                      "test on a less loaded machine")
                           .arg(rigAttempts_)
                           .arg(late * 1e3)
                           .arg(kTs * 1e3)));
    std::vector<double> sim;
    for (const Record& r : simControl_.runs)
      sim.push_back(m.get(metricsOf(r)));
    const double mean = std::accumulate(sim.begin(), sim.end(), 0.0) / double(sim.size());
    const double sd = standardDeviation(sim);
    // What the link changes, in the model: per age, the metrics of the eight seeds with and
    // without the link (computed once per link, for all metrics).
    std::vector<LinkRuns>& link = linkRuns_[uno != nullptr ? 1 : 0];
    if (link.empty()) {
      const int lateMs = std::min(int(std::ceil(late * 1e3)), 55);
      std::vector<int> ages{lateMs};
      if (uno != nullptr)
        ages = {lateMs, std::min(lateMs + kReportMs / 2, 55), std::min(lateMs + kReportMs, 55)};
      for (int age : ages) {
        LinkRuns runs;
        for (int seed = kFirstSeed; seed < kFirstSeed + kSeeds; ++seed) {
          LinkSim direct(std::uint64_t(seed), 0, 0, nullptr);
          LinkSim through(std::uint64_t(seed), lateMs, age, uno);
          runs.direct.push_back(metricsOf(controlRun(direct, std::uint64_t(seed))));
          runs.through.push_back(metricsOf(controlRun(through, std::uint64_t(seed))));
        }
        link.push_back(std::move(runs));
      }
    }
    double lowest = 0.0, highest = 0.0;  // the link's effect on the metric's mean, over the ages
    double spread = sd;  // and through the Uno the noise of one run there (the PWM steps dither)
    for (const LinkRuns& runs : link) {
      std::vector<double> through;
      double shift = 0.0;
      for (std::size_t i = 0; i < runs.direct.size(); ++i) {
        shift += m.get(runs.through[i]) - m.get(runs.direct[i]);
        through.push_back(m.get(runs.through[i]));
      }
      lowest = std::min(lowest, shift / double(runs.direct.size()));
      highest = std::max(highest, shift / double(runs.direct.size()));
      if (uno != nullptr) spread = std::max(spread, standardDeviation(through));
    }
    const RigProfile& profile = uno != nullptr ? *uno : virtualModbus_;
    // A prediction interval for one new run from the sd of the eight sim runs: Student's t with
    // 7 degrees of freedom at 1e-4 two-sided (7.885) times sqrt(1 + 1/n). (4 sd from eight runs
    // failed a correct rig under load: an sd estimated from eight runs is itself uncertain.)
    const double n = double(sim.size());
    const double margin =
        7.885 * std::sqrt(1.0 + 1.0 / n) * spread +
        m.resolution(profile.outputScaling.rawToUnits(1.0) - profile.outputScaling.rawToUnits(0.0));
    const double lo = mean + lowest - margin, hi = mean + highest + margin;
    const double rig = m.get(metricsOf(rigRun));
    qInfo(
        "%s control, %s: rig %.3f, sim %.3f (sd %.3f), the link moves the mean by %.3f .. "
        "%.3f: accepted %.3f .. %.3f",
        uno ? "Firmata (Uno)" : "Modbus", m.name, rig, mean, sd, lowest, highest, lo, hi);
    QVERIFY2(std::isfinite(rig), "the rig's run never settled");
    QVERIFY2(rig >= lo && rig <= hi,
             qPrintable(QStringLiteral("%1 outside %2 .. %3").arg(rig).arg(lo).arg(hi)));
  }
};

QTEST_GUILESS_MAIN(TestCliRigEquivalence)
#include "test_cli_rig_equivalence.moc"
