#include "io/lab_checks.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <sstream>

#include "control/closed_loop.h"
#include "io/mimo_json.h"
#include "io/model_json.h"
#include "io/sim_preset_json.h"
#include "plant/air_motor.h"
#include "plant/model_plant.h"
#include "plant/sample_loop.h"
#include "plant/static_map.h"
#include "signal/split.h"
#include "validate/metrics.h"
#include "validate/validation.h"

namespace airmotor {
namespace {

Result<std::unique_ptr<AirMotor>> motorOf(const SimPreset& preset, double ts, std::uint64_t seed) {
  Result<AirMotor> motor = AirMotor::create(preset.motor, preset.ts, "sim:" + preset.name);
  if (!motor) return motor.error();
  auto plant = std::make_unique<AirMotor>(std::move(motor).value());
  plant->reset(seed);
  if (Status s = plant->setTs(ts); !s) return Error{s.message()};
  return plant;
}

// u played into the plant from rest, as `airmotor acquire` records it: y(k) measured before u(k).
Result<TimeSeries> simulateOn(const SimPreset& preset, double ts, const Eigen::VectorXd& u,
                              std::uint64_t seed) {
  Result<std::unique_ptr<AirMotor>> plant = motorOf(preset, ts, seed);
  if (!plant) return plant.error();
  Eigen::VectorXd y(u.size()), applied(u.size());
  SampleLoopOptions o;
  o.samples = u.size();
  o.sink = [&](const LoopSample& s) {
    y[s.k] = s.y;
    applied[s.k] = s.u;
    return Status{};
  };
  const SampleLoopSummary run = runSampleLoop(**plant, playSignal(u), o);
  if (run.end != LoopEnd::Completed) return Error{run.message};
  return loopRecord(ts, (*plant)->input(), (*plant)->output(), applied, y);
}

double number(const std::map<std::string, std::string>& m, const char* key) {
  const auto it = m.find(key);
  if (it == m.end()) return std::nan("");
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  return end && *end == '\0' ? v : std::nan("");
}

std::string figure(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

// The project's models of one output, named.
std::vector<std::pair<std::string, std::unique_ptr<Model>>> models(const ProjectContents& c) {
  std::vector<std::pair<std::string, std::unique_ptr<Model>>> list;
  for (const ProjectModel& m : c.models) {
    if (isMimoModelJson(m.json)) continue;
    Result<std::unique_ptr<Model>> model = modelFromJson(m.json, m.name);
    if (model) list.emplace_back(m.name, std::move(model).value());
  }
  return list;
}

TaskCheck checkRecord(const ExerciseTask& task, const ProjectContents& c) {
  TaskCheck check;
  check.target = task.minSeconds;
  check.measured = 0.0;
  const double span = task.uMax - task.uMin;
  std::string best = "no data set";
  for (const ProjectSeries& s : c.dataSets) {
    if (!s.complete || s.data.inputs().empty() || s.data.size() == 0) continue;
    const auto signal = s.data.metadata().find("signal");
    if (signal == s.data.metadata().end() ||
        signal->second != std::string(signalKindName(task.signal)))
      continue;
    const Eigen::VectorXd& u = s.data.u();
    const double lo = u.minCoeff(), hi = u.maxCoeff();
    const bool inRange = lo >= task.uMin - 1e-9 * std::abs(span) &&
                         hi <= task.uMax + 1e-9 * std::abs(span) && hi - lo >= 0.75 * span;
    if (!inRange) continue;
    const double seconds = double(s.data.size()) * s.data.ts();
    if (seconds > check.measured) {
      check.measured = seconds;
      best = "'" + s.name + "'";
    }
  }
  check.passed = check.measured >= task.minSeconds;
  check.detail = best + ": " + figure(check.measured) + " s of " +
                 std::string(signalKindName(task.signal)) + " between " + figure(task.uMin) +
                 " and " + figure(task.uMax) + " (at least " + figure(task.minSeconds) + " s)";
  return check;
}

TaskCheck checkIdentify(const ExerciseTask& task, const ProjectContents& c,
                        const TimeSeries& hidden) {
  TaskCheck check;
  check.target = task.minFitPercent;
  std::string best = "no model";
  for (const auto& [name, model] : models(c)) {
    if (model->structure().inputs != 1) continue;
    // A structure the task asks for (a first-order ARX, ...): other models do not count.
    if ((!task.model.empty() && model->type() != task.model) ||
        (task.ny >= 0 && model->structure().ny != task.ny) ||
        (task.nu >= 0 && model->structure().nu != task.nu))
      continue;
    const Eigen::VectorXd free = model->simulate(hidden);
    Result<ErrorMetrics> m =
        errorMetrics(hidden.y(), free, hidden.ts(), {model->structure().maxLag(), -1});
    if (!m || !std::isfinite(m->fitPercent)) continue;
    if (!std::isfinite(check.measured) || m->fitPercent > check.measured) {
      check.measured = m->fitPercent;
      best = "'" + name + "'";
    }
  }
  check.passed = std::isfinite(check.measured) && check.measured >= task.minFitPercent;
  if (!task.model.empty())
    best += " (of the " + task.model +
            (task.ny >= 0 ? " ny " + std::to_string(task.ny) : std::string()) +
            (task.nu >= 0 ? " nu " + std::to_string(task.nu) : std::string()) + " models)";
  check.detail = best + ": free-run fit " +
                 (std::isfinite(check.measured) ? figure(check.measured) + " %" : "-") +
                 " on the hidden test record (at least " + figure(task.minFitPercent) + " %)";
  return check;
}

TaskCheck checkValidate(const ExerciseTask& task, const ProjectContents& c,
                        const TimeSeries& hidden) {
  TaskCheck check;
  check.target = task.minPassed;
  check.measured = 0;
  std::string best = "no model";
  Result<DataSplit> halves = splitByFraction(hidden, 0.5);
  if (!halves) {
    check.detail = "the hidden test record cannot be split";
    return check;
  }
  for (const auto& [name, model] : models(c)) {
    if (model->structure().inputs != 1) continue;
    Result<ModelValidation> v = validateModel(*model, halves->estimation, halves->test);
    if (!v || !v->test.osa.ok()) continue;
    int passed = 0;
    std::string failing;
    for (const CorrelationTest& t : v->test.osa.tests.tests) {
      const bool ok = t.pass && t.notApplicable.empty();
      passed += ok;
      if (!ok)
        failing +=
            std::string(failing.empty() ? "" : ", ") + std::string(correlationKindName(t.kind));
    }
    if (passed > check.measured) {
      check.measured = passed;
      best = "'" + name + "'" + (failing.empty() ? std::string() : " (" + failing + " fail)");
    }
  }
  check.passed = check.measured >= task.minPassed;
  check.detail = best + ": " + figure(check.measured) +
                 " of the five correlation tests of its one-step residuals pass on the test half "
                 "of the hidden record (at least " +
                 std::to_string(task.minPassed) + ")";
  return check;
}

// The longest stretch of samples where the limit stage changed u, s.
double longestSaturation(const Eigen::VectorXd& u, const Eigen::VectorXd& unsat, double ts) {
  Eigen::Index run = 0, longest = 0;
  for (Eigen::Index k = 0; k < u.size(); ++k) {
    run = std::abs(u[k] - unsat[k]) > 1e-9 * (1.0 + std::abs(unsat[k])) ? run + 1 : 0;
    longest = std::max(longest, run);
  }
  return double(longest) * ts;
}

// A control run's stored settings (docs/formats.md: the Control dock's metadata), to re-run.
struct StoredRun {
  double kp = 0.0, ki = 0.0, setpoint = 0.0, tt = 0.0;
  InputRange limit;
  AntiWindup antiWindup = AntiWindup::None;
  double ts = 0.0, seconds = 0.0;
};

// The run's settings when it is a run to `setpoint`; nullopt for another or a damaged one.
std::optional<StoredRun> storedRun(const ProjectSeries& s, double setpoint) {
  const auto& m = s.data.metadata();
  StoredRun run;
  run.kp = number(m, "kp");
  run.ki = number(m, "ki");
  run.setpoint = number(m, "setpoint");
  run.limit = {number(m, "limit_min"), number(m, "limit_max")};
  run.tt = std::isfinite(number(m, "tt")) ? number(m, "tt") : 0.0;
  const std::optional<AntiWindup> aw =
      parseAntiWindup(m.count("anti_windup") ? m.at("anti_windup") : "none");
  if (!std::isfinite(run.kp) || !std::isfinite(run.ki) || !aw ||
      std::abs(run.setpoint - setpoint) > 1e-9 || !std::isfinite(run.limit.min) ||
      !std::isfinite(run.limit.max))
    return std::nullopt;
  run.antiWindup = *aw;
  run.ts = s.data.ts();
  run.seconds = double(s.data.size()) * run.ts;
  return run;
}

// The stored run's PI re-run from rest on `plant` (reset with seed 1).
ClosedLoopRun rerun(const StoredRun& run, Plant& plant, double settlingBand = 0.02) {
  PiController controller(loopPiOptions(plant, run.kp, run.ki, run.limit, run.antiWindup, run.tt));
  ClosedLoopOptions o;
  o.duration = run.seconds;
  o.setpoint = [r = run.setpoint](double) { return r; };
  o.metrics.settlingBand = settlingBand;
  return runClosedLoop(plant, controller, o);
}

TaskCheck checkControl(const Exercise& e, const ExerciseTask& task, const SimPreset& plant,
                       const ProjectContents& c) {
  TaskCheck check;
  check.target = task.maxSettlingSeconds;
  std::string best = "no control run to " + figure(task.setpoint);
  for (const ProjectSeries& s : c.controlRuns) {
    const std::optional<StoredRun> stored = storedRun(s, task.setpoint);
    if (!stored) continue;
    const double lo = stored->limit.min, hi = stored->limit.max, ts = stored->ts;
    const double kp = stored->kp, ki = stored->ki;
    // The limit must lie within the exercise's (a wider one is another exercise).
    if (!(lo >= e.limitMin - 1e-9 && hi <= e.limitMax + 1e-9)) {
      best = "'" + s.name + "': its limit " + figure(lo) + ".." + figure(hi) +
             " is wider than the exercise's " + figure(e.limitMin) + ".." + figure(e.limitMax);
      continue;
    }
    Result<std::unique_ptr<AirMotor>> motor = motorOf(plant, ts, 1);
    if (!motor) continue;
    const ClosedLoopRun run = rerun(*stored, **motor, task.settlingBandPercent / 100.0);
    if (run.loop.end != LoopEnd::Completed) continue;
    const double saturated = longestSaturation(run.u, run.uUnsat, ts);
    const StepMetrics& x = run.metrics;
    const bool ok = x.overshootPercent <= task.maxOvershootPercent &&
                    std::isfinite(x.settlingTime) && x.settlingTime <= task.maxSettlingSeconds &&
                    saturated <= task.maxSaturatedSeconds;
    const double settling = std::isfinite(x.settlingTime) ? x.settlingTime : 1e300;
    if (!check.passed && (ok || !std::isfinite(check.measured) || settling < check.measured)) {
      check.passed = ok;
      check.measured = std::isfinite(x.settlingTime) ? x.settlingTime : std::nan("");
      best = "'" + s.name + "' (Kp " + figure(kp) + ", Ki " + figure(ki) +
             ") re-run on the plant: overshoot " + figure(x.overshootPercent) + " % (at most " +
             figure(task.maxOvershootPercent) + "), settling " +
             (std::isfinite(x.settlingTime) ? figure(x.settlingTime) + " s" : "never") +
             " (at most " + figure(task.maxSettlingSeconds) + " s), saturated " +
             figure(saturated) + " s at a stretch (at most " + figure(task.maxSaturatedSeconds) +
             " s)";
    }
  }
  check.detail = best;
  return check;
}

// The closed-loop fit of a model against the plant, each under a stored control run's PI
// (the model as the plant with the plant's actuator), the best pair.
TaskCheck checkCompare(const ExerciseTask& task, const SimPreset& plant, const ProjectContents& c) {
  TaskCheck check;
  check.target = task.minFitPercent;
  std::string best = "no control run to " + figure(task.setpoint) + " and model";
  for (const ProjectSeries& s : c.controlRuns) {
    const std::optional<StoredRun> stored = storedRun(s, task.setpoint);
    if (!stored || !(stored->limit.min >= task.compareMin - 1e-9 &&
                     stored->limit.max <= task.compareMax + 1e-9))
      continue;
    const double ts = stored->ts, kp = stored->kp, ki = stored->ki;
    Result<std::unique_ptr<AirMotor>> motor = motorOf(plant, ts, 1);
    if (!motor) continue;
    const ClosedLoopRun real = rerun(*stored, **motor);
    if (real.loop.end != LoopEnd::Completed) continue;
    for (const auto& [name, model] : models(c)) {
      if (model->structure().inputs != 1) continue;
      ModelPlantOptions options;
      options.ts = ts;
      options.input = (*motor)->input();
      options.restInput = (*motor)->safeInput();
      Result<ModelPlant> asPlant = ModelPlant::create(model->clone(), options);
      if (!asPlant) continue;
      asPlant->reset(1);
      const ClosedLoopRun simulated = rerun(*stored, *asPlant);
      const Eigen::Index n = std::min(real.y.size(), simulated.y.size());
      if (simulated.loop.end != LoopEnd::Completed || n < 2) continue;
      Result<ErrorMetrics> fit = errorMetrics(real.y.head(n), simulated.y.head(n), ts);
      if (!fit || !std::isfinite(fit->fitPercent)) continue;
      if (!std::isfinite(check.measured) || fit->fitPercent > check.measured) {
        check.measured = fit->fitPercent;
        best =
            "'" + name + "' under '" + s.name + "' (Kp " + figure(kp) + ", Ki " + figure(ki) + ")";
      }
    }
  }
  check.passed = std::isfinite(check.measured) && check.measured >= task.minFitPercent;
  check.detail = best + ": closed-loop fit " +
                 (std::isfinite(check.measured) ? figure(check.measured) + " %" : "-") +
                 " of the model's response against your motor's (at least " +
                 figure(task.minFitPercent) + " %)";
  return check;
}

// The student's answer to task `id` (document "exercise-answers"), NaN when none.
double answerOf(const ProjectContents& c, const std::string& id) {
  for (const ProjectDocument& d : c.documents)
    if (d.kind == kAnswersDocument) {
      const QJsonValue v =
          QJsonDocument::fromJson(d.json).object().value(QString::fromStdString(id));
      if (v.isDouble()) return v.toDouble();
    }
  return std::nan("");
}

TaskCheck checkAnswer(const Exercise& e, const ExerciseTask& task, const SimPreset& plant,
                      const ProjectContents& c) {
  TaskCheck check;
  check.measured = answerOf(c, task.id);
  Result<double> truth = answerTruth(e, task, plant);
  if (!truth) {
    check.detail = truth.message();
    return check;
  }
  check.target = *truth;
  const double tolerance = task.tolerancePercent / 100.0 * std::abs(*truth);
  check.passed = std::isfinite(check.measured) && std::abs(check.measured - *truth) <= tolerance;
  check.detail = (std::isfinite(check.measured) ? "your answer " + figure(check.measured)
                                                : std::string("no answer yet")) +
                 (check.passed ? " is within " : " should be within ") +
                 figure(task.tolerancePercent) + " % of your motor's " +
                 (task.quantity == "breakaway" ? "breakaway command" : "steady speed") +
                 (check.passed ? " (" + figure(*truth) + ")" : std::string());
  return check;
}

}  // namespace

Result<double> answerTruth(const Exercise& exercise, const ExerciseTask& task,
                           const SimPreset& plant) {
  const double ts = exercise.ts;
  if (task.quantity == "steady_speed") {
    const Eigen::Index n = std::lround(8.0 / ts);
    Result<TimeSeries> run = simulateOn(plant, ts, Eigen::VectorXd::Constant(n, task.at), 1);
    if (!run) return run.error();
    const Eigen::Index tail = std::lround(2.0 / ts);
    return run->y().tail(tail).mean();
  }
  // The breakaway: a staircase from 0 towards `at`, each level held as the static map tool holds
  // it; the first whose steady speed passes the threshold.
  Result<std::unique_ptr<AirMotor>> motor = motorOf(plant, ts, 1);
  if (!motor) return motor.error();
  StaticMapOptions o;
  o.from = 0.0;
  o.to = task.at;
  o.levels = int(std::floor(std::abs(task.at) / task.step + 1e-9)) + 1;
  o.settle = 2.0;
  o.average = 0.5;
  o.downToo = false;
  Result<std::vector<StaticMapPoint>> map = sweepStaticMap(**motor, o);
  if (!map) return map.error();
  for (const StaticMapPoint& p : *map)
    if (std::abs(p.y) > task.threshold) return std::abs(p.u);
  return Error{"the motor does not turn up to " + figure(task.at) + " counts"};
}

Result<TimeSeries> hiddenTestRecord(const Exercise& exercise, const SimPreset& plant,
                                    std::uint64_t testSeed) {
  ExcitationSpec spec = exercise.test;
  spec.ts = exercise.ts;
  spec.samples = std::max<Eigen::Index>(2, std::lround(exercise.testSeconds / exercise.ts));
  spec.seed = testSeed;
  Result<TimeSeries> u = generateExcitation(spec);
  if (!u) return u.error();
  return simulateOn(plant, exercise.ts, u->u(), testSeed);
}

Result<ExerciseStudent> deriveStudent(const Exercise& exercise, const std::string& id) {
  Result<SimPreset> plant = studentPlant(exercise, id);
  if (!plant) return plant.error();
  return ExerciseStudent{id, studentTestSeed(exercise, id), std::move(plant).value()};
}

std::vector<ProjectDocument> exerciseDocuments(const Exercise& exercise,
                                               const ExerciseStudent& student) {
  const QJsonObject who{{"id", QString::fromStdString(student.id)},
                        {"test_seed", double(student.testSeed)}};
  return {{kExerciseDocument, "exercise", exerciseToStudentJson(exercise)},
          {kStudentDocument, "student", QJsonDocument(who).toJson(QJsonDocument::Compact)},
          {"plant", "plant", simPresetToJson(student.plant)}};
}

Result<ExerciseStudent> projectStudent(const ProjectContents& contents) {
  const ProjectDocument* who = nullptr;
  const ProjectDocument* plant = nullptr;
  for (const ProjectDocument& d : contents.documents) {
    if (d.kind == kStudentDocument) who = &d;
    if (d.kind == "plant") plant = &d;
  }
  if (!who || !plant) return Error{"not an exercise project (no student or plant document)"};
  const QJsonObject o = QJsonDocument::fromJson(who->json).object();
  ExerciseStudent s;
  s.id = o.value("id").toString().toStdString();
  const double seed = o.value("test_seed").toDouble(-1.0);
  if (s.id.empty()) return Error{"the student document names no student ('id')"};
  if (!(seed >= 0.0) || seed != std::floor(seed) || seed > 9007199254740992.0)
    return Error{"the student document's 'test_seed' is not a whole number"};
  s.testSeed = std::uint64_t(seed);
  Result<SimPreset> preset = simPresetFromJson(plant->json, "the project's plant document");
  if (!preset) return preset.error();
  s.plant = std::move(preset).value();
  return s;
}

bool replaysOn(const SimPreset& plant, const TimeSeries& data) {
  const double seed = number(data.metadata(), "seed");
  if (!std::isfinite(seed) || seed < 0 || data.inputs().empty() || data.outputs().empty())
    return false;
  Result<TimeSeries> again = simulateOn(plant, data.ts(), data.u(), std::uint64_t(seed));
  if (!again || again->size() != data.size()) return false;
  const double range = std::max(1.0, data.y().maxCoeff() - data.y().minCoeff());
  return (again->y() - data.y()).cwiseAbs().maxCoeff() <= 1e-9 * range &&
         (again->u() - data.u()).cwiseAbs().maxCoeff() == 0.0;
}

std::string projectStudentId(const ProjectContents& contents) {
  for (const ProjectDocument& d : contents.documents)
    if (d.kind == kStudentDocument)
      return QJsonDocument::fromJson(d.json).object().value("id").toString().toStdString();
  return {};
}

TaskCheck checkTask(const Exercise& exercise, const ExerciseTask& task, const SimPreset& plant,
                    const ProjectContents& contents, const TimeSeries& hidden) {
  TaskCheck check;
  switch (task.kind) {
    case ExerciseTask::Kind::Record:
      check = checkRecord(task, contents);
      break;
    case ExerciseTask::Kind::Identify:
      check = checkIdentify(task, contents, hidden);
      break;
    case ExerciseTask::Kind::Validate:
      check = checkValidate(task, contents, hidden);
      break;
    case ExerciseTask::Kind::Control:
      check = checkControl(exercise, task, plant, contents);
      break;
    case ExerciseTask::Kind::Answer:
      check = checkAnswer(exercise, task, plant, contents);
      break;
    case ExerciseTask::Kind::Compare:
      check = checkCompare(task, plant, contents);
      break;
  }
  check.id = task.id;
  check.points = check.passed ? task.points : 0.0;
  return check;
}

Result<LabGrade> gradeProject(const Exercise& exercise, const ProjectContents& contents) {
  LabGrade grade;
  grade.studentId = projectStudentId(contents);
  if (grade.studentId.empty()) {
    grade.flags.push_back("the project names no student (not made by airmotor lab new)");
    return grade;
  }
  // Derived from the secret, never taken from the project; what the project says is compared.
  Result<ExerciseStudent> student = deriveStudent(exercise, grade.studentId);
  if (!student) return student.error();
  Result<ExerciseStudent> stored = projectStudent(contents);
  if (!stored || stored->testSeed != student->testSeed ||
      simPresetToJson(stored->plant) != simPresetToJson(student->plant))
    grade.flags.push_back("the project's plant or test seed is not student " + grade.studentId +
                          "'s (edited, or made for another exercise)");
  Result<TimeSeries> hidden = hiddenTestRecord(exercise, student->plant, student->testSeed);
  if (!hidden) return hidden.error();
  for (const ProjectSeries& s : contents.dataSets)
    if (!replaysOn(student->plant, s.data))
      grade.flags.push_back("data set '" + s.name + "' does not come from student " +
                            grade.studentId + "'s plant (another's, or edited)");
  for (const ExerciseTask& task : exercise.tasks) {
    grade.tasks.push_back(checkTask(exercise, task, student->plant, contents, *hidden));
    grade.total += grade.tasks.back().points;
  }
  return grade;
}

}  // namespace airmotor
