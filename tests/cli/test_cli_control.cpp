// `airmotor control` (DESIGN.md section 6; issue 7): the study's scenario on an ANFIS model of
// a simulator record -- a 33 % limit, with and without anti-windup -- the JSON keys, the
// output columns, the metrics recomputed from the file, the limits in every row, auto-tuning on
// the simulator and the usage and run-time errors.
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTextStream>
#include <QtTest>
#include <cmath>
#include <vector>

#include "cli/cli_runner.h"
#include "common/random.h"
#include "io/csv.h"
#include "io/model_json.h"
#include "model/arx.h"
#include "plant/actuator.h"

using namespace airmotor;
using airmotor::test::Run;
using airmotor::test::runCli;

namespace {

struct Rows {
  QStringList header;
  std::vector<std::vector<double>> values;  // one per column
};

Rows readRows(const QString& path) {
  Rows rows;
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return rows;
  QTextStream in(&f);
  while (!in.atEnd()) {
    const QString line = in.readLine();
    if (line.startsWith('#')) continue;
    if (rows.header.isEmpty()) {
      rows.header = line.split(',');
      rows.values.resize(static_cast<std::size_t>(rows.header.size()));
      continue;
    }
    const QStringList cells = line.split(',');
    for (int i = 0; i < cells.size() && i < rows.header.size(); ++i)
      rows.values[static_cast<std::size_t>(i)].push_back(cells[i].toDouble());
  }
  return rows;
}

}  // namespace

class TestCliControl : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    data_ = dir_.filePath("low.csv");
    model_ = dir_.filePath("anfis.json");
    // The study's test bed: a PRBS record of the low-speed region, an ANFIS model of it.
    Run r = airmotor::test::acquireStudyRecord(data_, "110", "2");
    QVERIFY2(r.exitCode == 0, r.err.constData());
    // Trained as the study trains it: on the whole estimation half, the study's ridge (no
    // hold-out: the held-out training of issue 18 gives another model, issue 19's subject).
    r = runCli({"train", "--data", data_, "--model", "anfis", "--epochs", "100", "--holdout", "0",
                "--ridge", "1e-9", "--matlab-steps", "--out", model_});
    QVERIFY2(r.exitCode == 0, r.err.constData());
  }

  // Issue 19, closed-loop validation: the same PI on a model and on a second plant. A plant
  // against itself fits 100 %; an ARX identified exactly from a known difference equation runs
  // the loop as that equation does, to 1e-9.
  void compareRunsTheSameLoopOnTwoPlants() {
    // y(k) = 1.5 y(k-1) - 0.7 y(k-2) + 0.4 u(k-1) + 0.2 u(k-2): poles 0.75 +- 0.37i.
    const Eigen::Index n = 600;
    Random random(3);
    Eigen::VectorXd u(n), y = Eigen::VectorXd::Zero(n);
    for (Eigen::Index k = 0; k < n; ++k)
      u[k] = k % 9 == 0 || k == 0 ? random.uniform(-1, 1) : u[k - 1];
    u[5] = -1.0;
    u[50] = 1.0;  // the range is exactly [-1, 1]: both models' actuator range
    for (Eigen::Index k = 2; k < n; ++k)
      y[k] = 1.5 * y[k - 1] - 0.7 * y[k - 2] + 0.4 * u[k - 1] + 0.2 * u[k - 2];
    const QString data = dir_.filePath("linear.csv");
    QVERIFY(writeCsv(data, TimeSeries::create(0.1, {{"u", "V", u}}, {{"y", "V", y}}).value()).ok());
    const QString identified = dir_.filePath("identified.json");
    Run r = runCli({"train", "--data", data, "--model", "arx", "--ny", "2", "--nu", "2", "--split",
                    "0.9", "--out", identified});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    // The true equation as a model file, on an identity scaling over the same ranges.
    Normalisation scaling;
    scaling.inputs = {MinMaxScaling::fit(u.head(540), -1, 1)};
    scaling.outputs = {MinMaxScaling::fit(y.head(540), -1, 1)};
    const double gu = scaling.inputs[0].gain(), gy = scaling.outputs[0].gain();
    // In normalised units: z = g (x - xMin) - 1, so the constant collects the offsets.
    const double oy = -1.0 - gy * scaling.outputs[0].xMin, ou = -1.0 - gu * scaling.inputs[0].xMin;
    Eigen::VectorXd c(5);
    c << 1.5, -0.7, 0.4 * gy / gu, 0.2 * gy / gu, 0.0;
    c(4) = oy * (1.0 - 1.5 + 0.7) - (0.4 + 0.2) * gy / gu * ou;
    const QString truth = dir_.filePath("truth.json");
    const ArxModel exact = ArxModel::fromParts({2, 2, 1, 1}, scaling, c).value();
    ModelData meta;
    meta.ts = 0.1;
    meta.inputUnit = meta.outputUnit = "V";
    QVERIFY(writeModelJson(truth, exact, TrainingSummary{}, &meta).ok());
    const QString out = dir_.filePath("cmp.csv");
    r = runCli({"control", "--plant", identified, "--compare", truth, "--kp", "0.3", "--ki", "0.5",
                "--setpoint", "1.0", "--limit", "-1:1", "--duration", "20", "--json", "--out",
                out});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject json = QJsonDocument::fromJson(r.out).object();
    QVERIFY2(json["closed_loop_fit_percent"].toDouble() > 100.0 - 1e-6, r.out.constData());
    QCOMPARE(json["compare"].toObject()["out"].toString(), dir_.filePath("cmp.compare.csv"));
    const Rows a = readRows(out), b = readRows(dir_.filePath("cmp.compare.csv"));
    QCOMPARE(a.values[2].size(), std::size_t(200));
    QCOMPARE(b.values[2].size(), a.values[2].size());
    double worst = 0.0;
    for (std::size_t k = 0; k < a.values[2].size(); ++k)
      worst = std::max(worst, std::abs(a.values[2][k] - b.values[2][k]));
    QVERIFY2(worst <= 1e-9, qPrintable(QString("largest difference %1").arg(worst)));
    // The simulator against itself: 100 % exactly.
    r = runCli({"control", "--plant", "sim:low", "--compare", "sim:low", "--kp", "-0.5", "--ki",
                "-3", "--setpoint", "150", "--limit", "-900:0", "--duration", "5", "--json",
                "--out", dir_.filePath("self.csv")});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QCOMPARE(QJsonDocument::fromJson(r.out).object()["closed_loop_fit_percent"].toDouble(), 100.0);
    // Coverage is a model's: null on the simulator; on the model a share in [0, 1].
    QVERIFY(QJsonDocument::fromJson(r.out).object()["outside_training_share"].isNull());
    const double share = json["outside_training_share"].toDouble(-1.0);
    QVERIFY2(share >= 0.0 && share <= 1.0, qPrintable(QString::number(share)));
    r = runCli({"control", "--plant", "sim:low", "--compare", "sim:nowhere", "--kp", "-0.5", "--ki",
                "-3", "--setpoint", "150", "--duration", "5", "--out", dir_.filePath("x.csv")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("--compare"), r.err.constData());
  }

  // Issue 17: the gains in the file's head read back as the same numbers (they were written with
  // six decimals: -1.23e-7 became -0.000000).
  void theHeadKeepsTheGainsExactly() {
    const QString out = dir_.filePath("tiny.csv");
    Run r = runCli({"control", "--plant", "sim:low", "--kp", "-1.23e-7", "--ki", "-0.1",
                    "--setpoint", "100", "--limit", "-900:0", "--duration", "1", "--out", out});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QFile f(out);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray head = f.readAll();
    QVERIFY2(head.contains("# kp=-1.23e-07\n"), head.left(400).constData());
    QVERIFY2(head.contains("# ki=-0.10000000000000001\n") || head.contains("# ki=-0.1\n"),
             head.left(400).constData());
  }

  // The study's 33 % limit was of the travel its model was trained on: -850 .. -650 counts from
  // rest at -650, i.e. -716 .. -650. Since issue 19 a model plant has the actuator of the plant
  // its data came from (the D/A's -2048 .. 2047 counts at rest 0), where 33 % is -676 .. 675,
  // inside the motor's dead band; so the scenario is given here in counts.
  void studyScenario() {
    double overshoot[2] = {0, 0};
    int i = 0;
    for (const char* mode : {"none", "clamp"}) {
      const QString out = dir_.filePath(QString("pi_%1.csv").arg(mode));
      Run r = runCli({"control", "--plant", model_, "--kp", "-0.5", "--ki", "-3", "--setpoint",
                      "200", "--limit", "-716:-650", "--anti-windup", mode, "--duration", "20",
                      "--json", "--out", out});
      QVERIFY2(r.exitCode == 0, r.err.constData());
      const QJsonObject o = QJsonDocument::fromJson(r.out).object();
      for (const char* key :
           {"overshoot_percent", "rise_time", "settling_time", "peak_time", "steady_state_error",
            "iae", "ise", "itae", "max_abs_u", "time_saturated", "kp", "ki"})
        QVERIFY2(o[key].isDouble(), key);
      QCOMPARE(o["kp"].toDouble(), -0.5);
      QCOMPARE(o["ki"].toDouble(), -3.0);
      QCOMPARE(o["u_min"].toDouble(), -716.0);
      QCOMPARE(o["u_max"].toDouble(), -650.0);
      QVERIFY(!QFile::exists(out + ".partial"));

      const Rows rows = readRows(out);
      QCOMPARE(rows.header, QStringList({"t", "r", "y", "u", "u_unsat"}));
      const std::vector<double>&r_ = rows.values[1], &y = rows.values[2], &u = rows.values[3],
            &v = rows.values[4];
      QCOMPARE(int(y.size()), 364);  // round(20 / 0.055)
      double peak = y[0], iae = 0.0, maxAbsU = 0.0;
      int saturated = 0;
      for (std::size_t k = 0; k < y.size(); ++k) {
        QVERIFY(u[k] >= o["u_min"].toDouble() - 1e-9 && u[k] <= o["u_max"].toDouble() + 1e-9);
        QCOMPARE(r_[k], 200.0);
        peak = std::max(peak, y[k]);
        iae += std::abs(r_[k] - y[k]) * 0.055;
        maxAbsU = std::max(maxAbsU, std::abs(u[k]));
        if (std::abs(u[k] - v[k]) > 1e-6) ++saturated;
      }
      // The metrics recomputed from the file (written with 17 digits).
      const double recomputed = std::max(0.0, (peak - 200.0) / (200.0 - y[0])) * 100.0;
      QVERIFY2(std::abs(o["overshoot_percent"].toDouble() - recomputed) < 1e-6,
               qPrintable(QString::number(recomputed)));
      QVERIFY(std::abs(o["iae"].toDouble() - iae) < 1e-6 * iae);
      QVERIFY(std::abs(o["max_abs_u"].toDouble() - maxAbsU) < 1e-9);
      QVERIFY(std::abs(o["time_saturated"].toDouble() - saturated * 0.055) < 0.056);
      QVERIFY(saturated > 0);  // the limit was reached: the scenario shows windup or its cure
      QVERIFY(std::abs(o["steady_state_error"].toDouble()) < 2.0);
      overshoot[i++] = o["overshoot_percent"].toDouble();
    }
    // The study: 44 % without anti-windup, 11 % with it; docs/user-guide.md quotes 44 % and 8 %
    // for these commands.
    QVERIFY2(std::abs(overshoot[0] - 44.0) < 1.0, qPrintable(QString::number(overshoot[0])));
    QVERIFY2(overshoot[1] < 0.5 * overshoot[0], qPrintable(QString::number(overshoot[1])));
    QVERIFY2(std::abs(overshoot[1] - 8.0) < 1.0, qPrintable(QString::number(overshoot[1])));
  }

  // Issue 19, one actuator: a record acquired from sim:low carries the simulator's actuator, a
  // model trained on it keeps it, and "33%" resolves to the same counts on the simulator and on
  // the model -- also in the files they write. A model file without an actuator (older files)
  // keeps the input range it was trained on; a malformed one is refused, naming the field.
  void theSameLimitOnTheSimulatorAndOnAModelOfIt() {
    Result<TimeSeries> record = readCsv(data_);
    QVERIFY(record.ok());
    QVERIFY(actuatorOf(*record) == (Actuator{-2048.0, 2047.0, 0.0}));
    QFile file(model_);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QJsonObject model = QJsonDocument::fromJson(file.readAll()).object();
    file.close();
    const QJsonObject actuator = model["data"].toObject()["actuator"].toObject();
    QCOMPARE(actuator["min"].toDouble(), -2048.0);
    QCOMPARE(actuator["max"].toDouble(), 2047.0);
    QCOMPARE(actuator["rest"].toDouble(), 0.0);

    const auto limits = [this](const QString& plant, const QString& name) {
      const QString out = dir_.filePath(name);
      const Run r = runCli({"control", "--plant", plant, "--kp", "-0.5", "--ki", "-3", "--setpoint",
                            "200", "--limit", "33%", "--duration", "2", "--json", "--out", out});
      if (r.exitCode != 0) qWarning("%s", r.err.constData());
      const QJsonObject o = QJsonDocument::fromJson(r.out).object();
      return std::pair{o["u_min"].toDouble(NAN), o["u_max"].toDouble(NAN)};
    };
    const auto onSim = limits("sim:low", "limit_sim.csv");
    const auto onModel = limits(model_, "limit_model.csv");
    // 33 % of the travel from rest 0 to either end of -2048 .. 2047.
    QCOMPARE(onSim.first, 0.0 - 0.33 * 2048.0);
    QCOMPARE(onSim.second, 0.33 * 2047.0);
    QCOMPARE(onModel.first, onSim.first);
    QCOMPARE(onModel.second, onSim.second);
    // control's file carries the plant's actuator too: a model plant's is the simulator's.
    CsvReadOptions columns;
    columns.inputColumns = {"r"};
    columns.outputColumns = {"y", "u", "u_unsat"};
    Result<TimeSeries> run = readCsv(dir_.filePath("limit_model.csv"), columns);
    QVERIFY2(run.ok(), run.ok() ? "" : run.message().c_str());
    QVERIFY(actuatorOf(*run) == (Actuator{-2048.0, 2047.0, 0.0}));

    // Without data.actuator: the training input range, -850 .. -650 at rest at -650.
    const auto write = [this](const QString& name, const QJsonObject& o) {
      QFile f(dir_.filePath(name));
      if (!f.open(QIODevice::WriteOnly)) qFatal("cannot write %s", qPrintable(name));
      f.write(QJsonDocument(o).toJson());
      return dir_.filePath(name);
    };
    QJsonObject data = model["data"].toObject();
    data.remove("actuator");
    QJsonObject old = model;
    old["data"] = data;
    const auto onOld = limits(write("no_actuator.json", old), "limit_old.csv");
    QCOMPARE(onOld.first, -650.0 - 0.33 * 200.0);
    QCOMPARE(onOld.second, -650.0);

    // A malformed actuator: refused before anything runs, naming the file and the field.
    data["actuator"] = QJsonObject{{"min", -2048}, {"max", 2047}, {"rest", 3000}};
    QJsonObject bad = model;
    bad["data"] = data;
    const QString badFile = write("bad_actuator.json", bad);
    const QString out = dir_.filePath("bad.csv");
    const Run r = runCli({"control", "--plant", badFile, "--kp", "-0.5", "--ki", "-3", "--setpoint",
                          "200", "--duration", "2", "--out", out});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("bad_actuator.json") && r.err.contains("data.actuator.rest"),
             r.err.constData());
    QVERIFY(!QFile::exists(out));
  }

  void autoTuneOnTheSimulator() {
    const QString out = dir_.filePath("tuned.csv");
    Run r = runCli({"control", "--plant", "sim:low", "--auto-tune", "simc", "--setpoint", "150",
                    "--limit", "-900:0", "--anti-windup", "clamp", "--duration", "15", "--json",
                    "--out", out});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject o = QJsonDocument::fromJson(r.out).object();
    QVERIFY(o["kp"].toDouble() < 0.0 && o["ki"].toDouble() < 0.0);  // speed rises as u falls
    QVERIFY(o["tuning"].toString().startsWith("SIMC"));
    QVERIFY2(std::abs(o["steady_state_error"].toDouble()) < 10.0,
             qPrintable(QString::number(o["steady_state_error"].toDouble())));
  }

  // Issue 25: a schedule tuned per region, run over a staircase across the regions. Its target
  // (tests/bench/README.md): the steps' ITAE (each from its start) at least 30 % below the best
  // single PI tuned on the low region (the ITAE tuner's, the low point's gains) over the same
  // staircase, no step overshooting by more than 15 %, on seeds 1-5.
  void aScheduleAcrossTheRegions() {
    const QString stairs = "staircase:190,450,610/8";
    for (int seed = 1; seed <= 5; ++seed) {
      const QString file = dir_.filePath(QString("schedule%1.json").arg(seed));
      Run r = runCli({"tune-schedule", "--plant", "sim", "--regions", "low,medium,high",
                      "--limit=-2047:0", "--method", "itae", "--seed", QString::number(seed),
                      "--json", "--out", file});
      QVERIFY2(r.exitCode == 0, r.err.constData());
      const QJsonArray points = QJsonDocument::fromJson(r.out).object()["points"].toArray();
      QCOMPARE(points.size(), 3);
      QCOMPARE(points[0].toObject()["at"].toDouble(), 190.0);  // the middle of 0-380 rev/min
      QCOMPARE(points[0].toObject()["up_to"].toDouble(), 380.0);
      QCOMPARE(points[1].toObject()["at"].toDouble(), 450.0);
      QCOMPARE(points[1].toObject()["up_to"].toDouble(), 520.0);
      for (const QJsonValue& p : points)
        QVERIFY(p.toObject()["kp"].toDouble() < 0.0 && p.toObject()["ki"].toDouble() < 0.0);
      const QString out = dir_.filePath(QString("scheduled%1.csv").arg(seed));
      r = runCli({"control", "--plant", "sim", "--schedule", file, "--profile", stairs,
                  "--limit=-2047:0", "--anti-windup", "clamp", "--seed", QString::number(seed),
                  "--json", "--out", out});
      QVERIFY2(r.exitCode == 0, r.err.constData());
      const QJsonObject scheduled = QJsonDocument::fromJson(r.out).object();
      QCOMPARE(scheduled["samples"].toDouble(), std::round(24.0 / 0.055));  // the staircase's 24 s
      QCOMPARE(scheduled["schedule"].toObject()["switches"].toInt(), 2);
      QCOMPARE(scheduled["schedule"].toObject()["regions"].toArray().size(), 3);
      const QJsonArray steps = scheduled["steps"].toArray();
      QCOMPARE(steps.size(), 3);
      // The region column: on the setpoint, it changes where r does, and u stays in the limits.
      const Rows rows = readRows(out);
      QCOMPARE(rows.header, (QStringList{"t", "r", "y", "u", "u_unsat", "region"}));
      const std::vector<double>&rr = rows.values[1], &u = rows.values[3], &region = rows.values[5];
      for (std::size_t k = 0; k < region.size(); ++k) {
        QCOMPARE(region[k], rr[k] < 380.0 ? 0.0 : (rr[k] < 520.0 ? 1.0 : 2.0));
        QVERIFY(u[k] >= -2047.0 && u[k] <= 0.0);
      }
      const QJsonObject low = points[0].toObject();
      r = runCli({"control", "--plant", "sim", "--kp",
                  QString::number(low["kp"].toDouble(), 'g', 17), "--ki",
                  QString::number(low["ki"].toDouble(), 'g', 17), "--profile", stairs,
                  "--limit=-2047:0", "--anti-windup", "clamp", "--seed", QString::number(seed),
                  "--json", "--out", dir_.filePath("single.csv")});
      QVERIFY2(r.exitCode == 0, r.err.constData());
      const QJsonObject single = QJsonDocument::fromJson(r.out).object();
      const double ratio = scheduled["itae_steps"].toDouble() / single["itae_steps"].toDouble();
      double worst = 0.0;
      for (const QJsonValue& step : steps)
        worst = std::max(worst, step.toObject()["overshoot_percent"].toDouble());
      qInfo("seed %d: scheduled ITAE %.1f, single %.1f (ratio %.3f), worst overshoot %.1f %%", seed,
            scheduled["itae_steps"].toDouble(), single["itae_steps"].toDouble(), ratio, worst);
      QVERIFY2(ratio <= 0.7, qPrintable(QString::number(ratio)));
      QVERIFY2(worst <= 15.0, qPrintable(QString::number(worst)));
    }
  }

  // Issue 25: the relay test on the simulator gives Ku, Pu, the FOPDT and a PI by each rule;
  // its record keeps u within the limits. Ku's spread over seeds 1-5 is printed.
  void relayAutoTuneOnTheSimulator() {
    std::vector<double> ku;
    for (int seed = 1; seed <= 5; ++seed) {
      const QString record = dir_.filePath("relay.csv");
      Run r = runCli({"control",
                      "--plant",
                      "sim",
                      "--auto-tune",
                      "relay",
                      "--rule",
                      seed % 2 ? "zn" : "simc",
                      "--setpoint",
                      "300",
                      "--limit=-2047:0",
                      "--anti-windup",
                      "clamp",
                      "--duration",
                      "10",
                      "--seed",
                      QString::number(seed),
                      "--relay-out",
                      record,
                      "--json",
                      "--out",
                      dir_.filePath("relay-pi.csv")});
      QVERIFY2(r.exitCode == 0, r.err.constData());
      const QJsonObject o = QJsonDocument::fromJson(r.out).object();
      const QJsonObject relay = o["relay"].toObject();
      QVERIFY(relay["ultimate_gain"].toDouble() > 0.0);
      QVERIFY(relay["ultimate_period"].toDouble() > 0.0);
      QVERIFY(relay["process_gain"].toDouble() < 0.0);  // speed rises as the count falls
      QCOMPARE(relay["cycles"].toInt(), 4);
      QVERIFY2(relay["simulated_seconds"].toDouble() < 120.0,
               qPrintable(QString::number(relay["simulated_seconds"].toDouble())));
      QVERIFY(o["kp"].toDouble() < 0.0 && o["ki"].toDouble() < 0.0);
      QVERIFY2(std::abs(o["steady_state_error"].toDouble()) < 10.0,
               qPrintable(QString::number(o["steady_state_error"].toDouble())));
      const Rows rows = readRows(record);
      QCOMPARE(rows.header, (QStringList{"t", "r", "u", "y"}));
      const double bias = relay["bias"].toDouble(), d = relay["amplitude"].toDouble();
      for (const double u : rows.values[2])
        QVERIFY(u >= -2047.0 && u <= 0.0);
      // The relay's two levels are u0 +- d, the last bias being the last period's centre.
      const double last = rows.values[2].back();
      QVERIFY2(std::abs(std::abs(last - bias) - d) < 1e-6 * d + 1e-9,
               qPrintable(QString("%1 %2 %3").arg(last).arg(bias).arg(d)));
      ku.push_back(relay["ultimate_gain"].toDouble());
    }
    const auto [lo, hi] = std::minmax_element(ku.begin(), ku.end());
    qInfo("relay at 300 rev/min, seeds 1-5: Ku %.3f .. %.3f", *lo, *hi);
    QVERIFY(*hi / *lo < 1.5);
  }

  // Issue 25: +300 rev/min to -300 through zero, seeds 1-5: one change of the bridge's side,
  // after the stop time at rest; the dead band's compensation shortens the time stuck near zero.
  void aReversalThroughZero() {
    double least[2] = {1e9, 1e9}, most[2] = {0.0, 0.0};
    for (int seed = 1; seed <= 5; ++seed) {
      double stuck[2] = {0.0, 0.0};
      for (const int deadBand : {0, 650}) {
        const QString out = dir_.filePath(QString("reverse%1.csv").arg(deadBand));
        Run r = runCli({"control",
                        "--plant",
                        "sim",
                        "--reversing",
                        "--dead-band",
                        QString::number(deadBand),
                        "--kp",
                        "-0.5",
                        "--ki",
                        "-3",
                        "--profile",
                        "steps:0=300,8=-300",
                        "--duration",
                        "16",
                        "--limit",
                        "1000",
                        "--anti-windup",
                        "clamp",
                        "--seed",
                        QString::number(seed),
                        "--json",
                        "--out",
                        out});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        const QJsonObject reversal = o["reversal"].toObject();
        QCOMPARE(reversal["side_changes"].toInt(), 1);
        QCOMPARE(reversal["direct_side_changes"].toInt(), 0);
        const int c = deadBand ? 1 : 0;
        stuck[c] = reversal["stuck_seconds"].toDouble();
        least[c] = std::min(least[c], stuck[c]);
        most[c] = std::max(most[c], stuck[c]);
        QCOMPARE(o["steps"].toArray().size(), 2);
        const Rows rows = readRows(out);
        const std::vector<double>&y = rows.values[2], &u = rows.values[3];
        // Signed speed: +300 before the reversal, -300 at the end.
        QVERIFY2(std::abs(y[140] - 300.0) < 15.0, qPrintable(QString::number(y[140])));
        QVERIFY2(std::abs(y.back() + 300.0) < 15.0, qPrintable(QString::number(y.back())));
        // Never from one side to the other without 0.25 s (5 samples of 0.055 s) at rest.
        int atRest = 0, side = 0;
        for (std::size_t k = 0; k < u.size(); ++k) {
          QVERIFY(std::abs(u[k]) <= 1000.0);
          if (u[k] == 0.0) {
            ++atRest;
            continue;
          }
          const int now = u[k] > 0.0 ? 1 : -1;
          if (side != 0 && now != side) QVERIFY2(atRest >= 5, qPrintable(QString::number(atRest)));
          if (deadBand) QVERIFY(std::abs(u[k]) >= 650.0);  // the compensation
          side = now;
          atRest = 0;
        }
      }
      QVERIFY2(stuck[1] < stuck[0], qPrintable(QString("seed %1").arg(seed)));
      QVERIFY(stuck[1] >= 0.25);  // the stop time at least
    }
    qInfo(
        "stuck near zero, seeds 1-5: %.3f-%.3f s without the dead band's compensation, "
        "%.3f-%.3f s with 650 counts",
        least[0], most[0], least[1], most[1]);
  }

  // Relay tuning of each region within 60 s of plant time (tests/bench/README.md), one static
  // map shared by the three; the gains follow Tyreus-Luyben from each region's Ku and Pu.
  void relayTuningOfEachRegion() {
    const QString file = dir_.filePath("relay-schedule.json");
    double longest = 0.0;
    for (int seed = 1; seed <= 5; ++seed) {
      Run r = runCli({"tune-schedule", "--plant", "sim", "--regions", "low,medium,high",
                      "--limit=-2047:0", "--method", "relay", "--seed", QString::number(seed),
                      "--json", "--out", file});
      QVERIFY2(r.exitCode == 0, r.err.constData());
      const QJsonArray points = QJsonDocument::fromJson(r.out).object()["points"].toArray();
      QCOMPARE(points.size(), 3);
      for (const QJsonValue& v : points) {
        const QJsonObject p = v.toObject();
        qInfo("seed %d, %s: Ku %.3f, Pu %.3f s, %.1f s of plant time (+ the shared %.1f s map)",
              seed, qPrintable(p["name"].toString()), p["ultimate_gain"].toDouble(),
              p["ultimate_period"].toDouble(), p["simulated_seconds"].toDouble(),
              p["map_seconds"].toDouble());
        // The region's test and the whole static map it needed: what tuning one region costs.
        const double alone = p["simulated_seconds"].toDouble() + p["map_seconds"].toDouble();
        longest = std::max(longest, alone);
        QVERIFY2(alone < 60.0, qPrintable(QString::number(alone)));
        const double ku = p["ultimate_gain"].toDouble(), pu = p["ultimate_period"].toDouble();
        QVERIFY(std::abs(p["kp"].toDouble() + ku / 3.2) < 1e-9 * ku);  // TL, negative K
        QVERIFY(std::abs(p["ki"].toDouble() + ku / 3.2 / (2.2 * pu)) < 1e-9 * ku / pu);
      }
      QCOMPARE(points[0].toObject()["map_seconds"].toDouble(), 22.5);
    }
    qInfo("the longest region tuned alone: %.1f s of plant time", longest);
  }

  void aBadScheduleFileIsNamed() {
    const QString file = dir_.filePath("bad-schedule.json");
    const auto write = [&](const QByteArray& text) {
      QFile f(file);
      QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
      f.write(text);
    };
    const QStringList args{"control",
                           "--plant",
                           "sim",
                           "--schedule",
                           file,
                           "--setpoint",
                           "200",
                           "--duration",
                           "1",
                           "--out",
                           dir_.filePath("never.csv")};
    write(
        R"({"format": "airmotor-gain-schedule", "version": 1, "points": [{"at": 1, "kp": "x"}]})");
    Run r = runCli(args);
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains((file + ": points[0].kp: must be a number").toUtf8()),
             r.err.constData());
    write(R"({"format": "airmotor-gain-schedule", "version": 1, "points": [{"at": 2, "kp": -1,
              "ki": -1}, {"at": 1, "kp": -1, "ki": -1}]})");
    r = runCli(args);
    QVERIFY2(r.exitCode == 1 && r.err.contains("points[1].at"), r.err.constData());
    write("{\n  \"format\": \"airmotor-gain-schedule\",\n  oops\n}");
    r = runCli(args);
    QVERIFY2(r.exitCode == 1 && r.err.contains((file + ":3:").toUtf8()), r.err.constData());
    write(R"({"format": "airmotor-model"})");
    r = runCli(args);
    QVERIFY2(r.exitCode == 1 && r.err.contains("not a gain schedule"), r.err.constData());
    r = runCli(args + QStringList{"--kp", "-1", "--ki", "-1"});
    QVERIFY2(r.exitCode == 2 && r.err.contains("--schedule"), r.err.constData());
    r = runCli({"control", "--plant", "sim", "--kp", "-1", "--ki", "-1", "--profile",
                "staircase:1,2", "--out", dir_.filePath("never.csv")});
    QVERIFY2(r.exitCode == 2 && r.err.contains("'staircase:1,2'"), r.err.constData());
    r = runCli(
        {"tune-schedule", "--plant", "sim,sim", "--regions", "low,medium,high", "--out", file});
    QVERIFY2(r.exitCode == 2 && r.err.contains("2 plants for 3 regions"), r.err.constData());
    r = runCli({"tune-schedule", "--plant", "sim", "--regions", "low,fast", "--out", file});
    QVERIFY2(r.exitCode == 2 && r.err.contains("'fast'") && r.err.contains("--at"),
             r.err.constData());
  }

  void usageErrors_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("names");
    const QStringList base{"control", "--plant", "sim", "--duration", "5", "--out", "/dev/null"};
    QTest::newRow("no setpoint") << (base + QStringList{"--kp", "-1", "--ki", "-1"})
                                 << "--setpoint";
    QTest::newRow("no gains") << (base + QStringList{"--setpoint", "100"}) << "--kp";
    QTest::newRow("both") << (base + QStringList{"--setpoint", "100", "--kp", "-1", "--ki", "-1",
                                                 "--auto-tune", "simc"})
                          << "--auto-tune";
    QTest::newRow("kp alone") << (base + QStringList{"--setpoint", "100", "--kp", "-1"}) << "--ki";
    QTest::newRow("signs") << (base + QStringList{"--setpoint", "100", "--kp", "-1", "--ki", "1"})
                           << "same sign";
    QTest::newRow("limit") << (base + QStringList{"--setpoint", "100", "--kp", "-1", "--ki", "-1",
                                                  "--limit", "150%"})
                           << "--limit";
    QTest::newRow("anti-windup") << (base + QStringList{"--setpoint", "100", "--kp", "-1", "--ki",
                                                        "-1", "--anti-windup", "yes"})
                                 << "--anti-windup";
    QTest::newRow("tuner") << (base + QStringList{"--setpoint", "100", "--auto-tune", "zn"})
                           << "--auto-tune";
    // Tuning would run real experiments on a rig, unpaced: refused before connecting.
    QTest::newRow("tuning on hardware")
        << QStringList{"control",     "--plant",    "modbus-tcp://127.0.0.1:1",
                       "--auto-tune", "simc",       "--setpoint",
                       "1",           "--duration", "1",
                       "--out",       "/dev/null"}
        << "--auto-tune";
  }
  void usageErrors() {
    QFETCH(QStringList, args);
    QFETCH(QString, names);
    const Run r = runCli(args);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(names.toUtf8()), r.err.constData());
    QCOMPARE(r.err.count('\n'), 1);
  }

  void modelWithoutSampleTime() {
    // A model file without its "data" block (older files) needs --ts.
    QFile in(model_);
    QVERIFY(in.open(QIODevice::ReadOnly));
    QJsonObject o = QJsonDocument::fromJson(in.readAll()).object();
    o.remove("data");
    const QString bare = dir_.filePath("bare.json");
    QFile f(bare);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(QJsonDocument(o).toJson());
    f.close();
    const QString out = dir_.filePath("bare.csv");
    const QStringList args{"control",    "--plant", bare,         "--kp", "-0.5",  "--ki", "-3",
                           "--setpoint", "200",     "--duration", "2",    "--out", out};
    Run r = runCli(args);
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("--ts"), r.err.constData());
    QVERIFY(!QFile::exists(out));
    r = runCli(args + QStringList{"--ts", "0.055"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
  }

  void unwritableOutputFails() {
    const Run r = runCli({"control", "--plant", "sim", "--kp", "-1", "--ki", "-1", "--setpoint",
                          "100", "--duration", "1", "--out", dir_.filePath("no/such/dir/x.csv")});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains("no/such/dir"), r.err.constData());
  }

 private:
  QTemporaryDir dir_;
  QString data_, model_;
};

QTEST_GUILESS_MAIN(TestCliControl)
#include "test_cli_control.moc"
