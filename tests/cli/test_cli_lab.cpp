// Lab exercises (issue 24): `airmotor lab new` and `airmotor lab grade` on the shipped study
// exercise. The reference solutions are made here with the workbench's own functions (an
// acquisition by `airmotor acquire`, a model by fitModel, a PI run by runClosedLoop on the
// student's plant); the grader re-runs every check and must agree, flag copies and edits, and
// ignore stored numbers.
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "cli/cli_runner.h"
#include "control/closed_loop.h"
#include "io/csv.h"
#include "io/exercise.h"
#include "io/lab_checks.h"
#include "io/model_json.h"
#include "io/project_store.h"
#include "io/sim_preset_json.h"
#include "plant/air_motor.h"
#include "train/fit.h"

using namespace airmotor;
using airmotor::test::Run;
using airmotor::test::runCli;

namespace {

const QString kExercise = QStringLiteral(AIRMOTOR_SOURCE_DIR "/resources/exercises/study.json");

QByteArray readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

bool write(const QString& path, const QByteArray& text) {
  QFile f(path);
  return f.open(QIODevice::WriteOnly) && f.write(text) == text.size();
}

// A PI run on `plant` as the Control dock keeps one in a project (docs/formats.md's metadata).
ProjectSeries piRun(const SimPreset& plant, double kp, double ki, double seconds,
                    InputRange limit = {-716.0, -650.0}, double setpoint = 150.0,
                    const std::string& name = "run 1") {
  AirMotor motor = AirMotor::create(plant.motor, plant.ts, "sim:" + plant.name).value();
  motor.reset(1);
  PiController controller(loopPiOptions(motor, kp, ki, limit, AntiWindup::Clamp));
  ClosedLoopOptions o;
  o.duration = seconds;
  o.setpoint = [setpoint](double) { return setpoint; };
  const ClosedLoopRun run = runClosedLoop(motor, controller, o);
  TimeSeries s =
      TimeSeries::create(
          plant.ts,
          {{"r", "rev/min", run.r}, {"u", "counts", run.u}, {"u_unsat", "counts", run.uUnsat}},
          {{"y", "rev/min", run.y}})
          .value();
  for (const auto& [key, value] :
       {std::pair{"kp", std::to_string(kp)}, std::pair{"ki", std::to_string(ki)},
        std::pair{"setpoint", std::to_string(setpoint)}, std::pair{"tt", std::string("0")},
        std::pair{"anti_windup", std::string("clamp")},
        std::pair{"limit_min", std::to_string(limit.min)},
        std::pair{"limit_max", std::to_string(limit.max)},
        // What the grader must not trust: a stored verdict.
        std::pair{"metrics", std::string(R"({"overshoot_percent": 0, "settling_time": 0.1})")}})
    s = s.withMetadata(key, value);
  return {name, s, true};
}

// The model an `identify` task wants: fitted on the project's first data set.
ProjectModel modelOf(const TimeSeries& data, int hidden, double share) {
  FitOptions o;
  o.model = ModelKind::Mlp;
  o.structure = {2, 2, 1, 1};
  o.hidden = {hidden};
  o.seed = 3;
  const Eigen::Index n = Eigen::Index(double(data.size()) * share);
  const TimeSeries part = TimeSeries::create(data.ts(), {{"u", "counts", data.u().head(n)}},
                                             {{"y", "rev/min", data.y().head(n)}})
                              .value();
  FitResult fit = fitModel(part, nullptr, o).value();
  return {"mlp", modelToJson(*fit.model, &fit.summary), {}};
}

}  // namespace

class TestCliLab : public QObject {
  Q_OBJECT

 private slots:
  // The same ID always gets the same plant, another ID another one; the exercise's secret stays
  // out of the student's project.
  void plantsAreDeterministicAndDifferByStudent() {
    QTemporaryDir dir;
    for (const char* name : {"a", "a2", "b"}) {
      const QString id = QString(name).left(1) == "b" ? "b" : "a";
      Run r = runCli({"lab", "new", kExercise, "--student", id, "--out",
                      dir.filePath(QString(name) + ".airmotor"), "--json"});
      QVERIFY2(r.exitCode == 0, r.err.constData());
    }
    QCOMPARE(readAll(dir.filePath("a.plant.json")), readAll(dir.filePath("a2.plant.json")));
    QVERIFY(readAll(dir.filePath("a.plant.json")) != readAll(dir.filePath("b.plant.json")));
    const Exercise e = readExercise(kExercise).value();
    const SimPreset a = studentPlant(e, "a").value(), b = studentPlant(e, "b").value();
    for (const auto& [key, range] : e.vary) {
      (void)range;
      QVERIFY2(readAll(dir.filePath("a.plant.json")).contains(key.c_str()), key.c_str());
    }
    QVERIFY(a.motor.motor.inertia != b.motor.motor.inertia);
    QVERIFY(a.motor.motor.inertia >= 0.026 && a.motor.motor.inertia <= 0.034);
    ProjectContents c = readProject(dir.filePath("a.airmotor")).value();
    QCOMPARE(projectStudentId(c), std::string("a"));
    // The project keeps the student's plant and test seed, as the grader derives them.
    const ExerciseStudent kept = projectStudent(c).value(), derived = deriveStudent(e, "a").value();
    QCOMPARE(kept.testSeed, derived.testSeed);
    QCOMPARE(simPresetToJson(kept.plant), simPresetToJson(derived.plant));
    QVERIFY(deriveStudent(e, "b")->testSeed != derived.testSeed);
    for (const ProjectDocument& d : c.documents)
      QVERIFY(!d.json.contains(e.secret.c_str()));
    Run again =
        runCli({"lab", "new", kExercise, "--student", "a", "--out", dir.filePath("a.airmotor")});
    QCOMPARE(again.exitCode, 2);  // nothing is overwritten
  }

  // The compare task: the closed-loop fit of the student's model against the student's motor,
  // each under the project's PI run re-run, equals `airmotor control --compare`'s for the same
  // model file and plant (an independent path: the CLI's own loop). Two MLPs of one record (random
  // steps over -900..-650), one network each (--restarts 1), seeds 2 and 3: one is a test bed in
  // closed loop (passes 60 %), the other is not (the same record, another start: the test-bed
  // problem over seeds).
  void theCompareTaskFitsTheModelAgainstThePlantInClosedLoop() {
    QTemporaryDir dir;
    Exercise e = readExercise(kExercise).value();
    ExerciseTask compare;
    compare.id = "compare";
    compare.kind = ExerciseTask::Kind::Compare;
    compare.title = "compare";
    compare.setpoint = 190.0;
    compare.minFitPercent = 60.0;
    compare.compareMin = -900.0;
    compare.compareMax = 0.0;
    const ExerciseStudent s = deriveStudent(e, "c").value();
    const QString plantFile = dir.filePath("c.plant.json");
    QVERIFY(writeSimPreset(plantFile, s.plant).ok());
    const QString record = dir.filePath("c.csv");
    Run r = runCli({"acquire", "--plant", "sim:" + plantFile, "--signal", "aprbs", "--min", "-900",
                    "--max", "-650", "--ts", "0.055", "--duration", "120", "--seed", "7", "--out",
                    record});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    ProjectContents c;
    c.controlRuns.push_back(piRun(s.plant, -1.0, -1.0, 10.0, {-900.0, 0.0}, 190.0));
    const TimeSeries data = readCsv(record).value();
    for (const auto& [seed, passes] : {std::pair{"2", true}, std::pair{"3", false}}) {
      const QString model = dir.filePath(QString("mlp%1.json").arg(seed));
      Run t = runCli({"train", "--data", record, "--model", "mlp", "--ny", "2", "--nu", "2",
                      "--hidden", "10", "--restarts", "1", "--seed", seed, "--out", model});
      QVERIFY2(t.exitCode == 0, t.err.constData());
      c.models = {ProjectModel{"mlp", readAll(model), {}}};
      const TaskCheck check = checkTask(e, compare, s.plant, c, data);
      QVERIFY2(check.passed == passes, check.detail.c_str());
      r = runCli({"control",
                  "--plant",
                  model,
                  "--compare",
                  "sim:" + plantFile,
                  "--kp",
                  "-1",
                  "--ki",
                  "-1",
                  "--setpoint",
                  "190",
                  "--limit",
                  "-900:0",
                  "--anti-windup",
                  "clamp",
                  "--duration",
                  "10",
                  "--json",
                  "--out",
                  dir.filePath("pi.csv")});
      QVERIFY2(r.exitCode == 0, r.err.constData());
      const double cli =
          QJsonDocument::fromJson(r.out).object()["closed_loop_fit_percent"].toDouble();
      QVERIFY2(std::abs(cli - check.measured) < 1e-6,
               qPrintable(QString("cli %1, check %2").arg(cli).arg(check.measured)));
    }
  }

  // Bad exercise files are refused with the file and the field named.
  void badExerciseFilesNameTheField_data() {
    QTest::addColumn<QString>("from");
    QTest::addColumn<QString>("to");
    QTest::addColumn<QString>("field");
    QTest::newRow("points") << "\"points\": 4"
                            << "\"points\": -4"
                            << "tasks[1].points: must be a positive number";
    QTest::newRow("kind") << "\"kind\": \"validate\""
                          << "\"kind\": \"guess\""
                          << "tasks[2].kind: must be record";
    QTest::newRow("parameter") << "\"motor.inertia\""
                               << "\"motor.inertiaa\""
                               << "plant.vary.motor.inertiaa: no such simulator parameter";
    QTest::newRow("range") << "[0.026, 0.034]"
                           << "[0.034, 0.026]"
                           << "plant.vary.motor.inertia: must be [LOW, HIGH]";
    QTest::newRow("preset") << "\"preset\": \"low\""
                            << "\"preset\": \"fast\""
                            << "plant.preset: must be low, medium or high";
    QTest::newRow("format") << "airmotor-exercise"
                            << "airmotor-rig"
                            << "format: must be \"airmotor-exercise\"";
    QTest::newRow("syntax") << "\"tasks\": ["
                            << "\"tasks\" ["
                            << "study.json:";
  }
  void badExerciseFilesNameTheField() {
    QFETCH(QString, from);
    QFETCH(QString, to);
    QFETCH(QString, field);
    QTemporaryDir dir;
    QByteArray text = readAll(kExercise);
    QVERIFY(text.contains(from.toUtf8()));
    text.replace(text.indexOf(from.toUtf8()), from.toUtf8().size(), to.toUtf8());
    const QString path = dir.filePath("study.json");
    QVERIFY(write(path, text));
    Run r = runCli({"lab", "new", path, "--student", "x", "--out", dir.filePath("x.airmotor")});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(r.err.contains(path.toUtf8() + ": ") || r.err.contains(path.toUtf8() + ":"),
             r.err.constData());
    QVERIFY2(r.err.contains(field.toUtf8()), r.err.constData());
    QVERIFY(!QFile::exists(dir.filePath("x.airmotor")));
  }

  // A folder of three projects: a good solution (full points), a poor one (short record, small
  // model, an aggressive PI) and a copy of the good one submitted under another name; then the
  // good one's stored numbers tampered with (the grade stays) and a sample edited (flagged).
  void gradesAGoodAPoorAndACopiedProject() {
    QTemporaryDir dir;
    const QString lab = dir.filePath("submitted");
    QVERIFY(QDir().mkpath(lab));
    const Exercise e = readExercise(kExercise).value();
    const auto make = [&](const QString& id, const QString& seconds, int hidden, double kp,
                          double ki) {
      const QString project = lab + "/" + id + ".airmotor";
      Run r = runCli({"lab", "new", kExercise, "--student", id, "--out", project, "--plant",
                      dir.filePath(id + ".plant.json")});
      QVERIFY2(r.exitCode == 0, r.err.constData());
      r = runCli({"acquire", "--plant", "sim:" + dir.filePath(id + ".plant.json"), "--signal",
                  "prbs", "--min", "-850", "--max", "-650", "--clock", "5", "--ts", "0.055",
                  "--duration", seconds, "--seed", "7", "--out", project});
      QVERIFY2(r.exitCode == 0, r.err.constData());
      ProjectContents c = readProject(project).value();
      QCOMPARE(c.dataSets.size(), std::size_t(1));
      c.models.push_back(modelOf(c.dataSets.front().data, hidden, hidden > 2 ? 1.0 : 0.2));
      c.controlRuns.push_back(piRun(studentPlant(e, id.toStdString()).value(), kp, ki, 10.0));
      QVERIFY(saveProject(project, c).ok());
    };
    make("good", "70", 10, -1.0, -1.0);
    make("poor", "30", 1, -0.5, -3.0);
    QVERIFY(QFile::copy(lab + "/good.airmotor", lab + "/copied.airmotor"));

    const QString grades = dir.filePath("grades.csv");
    const QString reports = dir.filePath("reports");
    Run r = runCli({"lab", "grade", kExercise, "--projects", lab, "--out", grades, "--report",
                    reports, "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    for (const char* name : {"good.pdf", "poor.pdf", "copied.pdf"})
      QVERIFY2(readAll(reports + "/" + name).startsWith("%PDF-"), name);
    const QJsonArray rows = QJsonDocument::fromJson(r.out).object()["projects"].toArray();
    QCOMPARE(rows.size(), 3);  // copied, good, poor (by name)
    const auto row = [&rows](const char* file) {
      for (const QJsonValue& v : rows)
        if (v["file"].toString() == QLatin1String(file)) return v.toObject();
      return QJsonObject();
    };
    const QJsonObject good = row("good.airmotor"), poor = row("poor.airmotor"),
                      copied = row("copied.airmotor");
    QVERIFY2(good["total"].toDouble() == 12.0, QJsonDocument(good).toJson().constData());
    QVERIFY(good["flags"].toArray().isEmpty());
    QCOMPARE(poor["points"]["record"].toDouble(), 0.0);   // 30 s of the 60 asked for
    QCOMPARE(poor["points"]["control"].toDouble(), 0.0);  // Kp -0.5, Ki -3: no settling in 8 s
    QVERIFY(poor["total"].toDouble() < 6.0);
    QVERIFY(poor["flags"].toArray().isEmpty());
    QCOMPARE(copied["student"].toString(), QStringLiteral("good"));
    QVERIFY2(copied["flags"].toArray().first().toString().contains("submitted as copied"),
             QJsonDocument(copied).toJson().constData());
    const QString csv = QString::fromUtf8(readAll(grades));
    QVERIFY2(csv.startsWith("student,file,record,identify,validate,control,total,flags\n"),
             qPrintable(csv));
    QVERIFY2(csv.contains("good,good.airmotor,2,4,2,4,12,\n"), qPrintable(csv));

    // The good project's data moved into another student's own project: not from that plant.
    ProjectContents other = readProject(lab + "/poor.airmotor").value();
    other.dataSets = readProject(lab + "/good.airmotor").value().dataSets;
    QVERIFY(saveProject(lab + "/poor.airmotor", other).ok());
    // Stored numbers edited: the model's training summary, the run's metrics. A sample edited.
    ProjectContents tampered = readProject(lab + "/good.airmotor").value();
    tampered.models.front().json.replace("\"epochs\"", "\"epochs_\"");
    QVERIFY(saveProject(lab + "/good.airmotor", tampered).ok());
    r = runCli({"lab", "grade", kExercise, "--projects", lab, "--out", grades, "--json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonArray again = QJsonDocument::fromJson(r.out).object()["projects"].toArray();
    for (const QJsonValue& v : again) {
      if (v["file"].toString() == QLatin1String("good.airmotor")) {
        QCOMPARE(v["total"].toDouble(), 12.0);
        QVERIFY(v["flags"].toArray().isEmpty());
      }
      if (v["file"].toString() == QLatin1String("poor.airmotor"))
        QVERIFY2(v["flags"].toArray().first().toString().contains(
                     "does not come from student poor's plant"),
                 QJsonDocument(v.toObject()).toJson().constData());
    }
    Eigen::VectorXd y = tampered.dataSets.front().data.y();
    y[100] += 0.5;
    tampered.dataSets.front().data =
        TimeSeries::create(tampered.dataSets.front().data.ts(),
                           tampered.dataSets.front().data.inputs(), {{"y", "rev/min", y}})
            .value()
            .withMetadata("seed", "7")
            .withMetadata("signal", "prbs");
    QVERIFY(saveProject(lab + "/good.airmotor", tampered).ok());
    r = runCli({"lab", "grade", kExercise, "--projects", lab, "--out", grades, "--json"});
    for (const QJsonValue& v : QJsonDocument::fromJson(r.out).object()["projects"].toArray())
      if (v["file"].toString() == QLatin1String("good.airmotor"))
        QVERIFY2(!v["flags"].toArray().isEmpty(), QJsonDocument(v.toObject()).toJson().constData());
  }
};

QTEST_GUILESS_MAIN(TestCliLab)
#include "test_cli_lab.moc"
