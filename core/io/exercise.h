#pragma once
// Lab exercises (issue 24; docs/formats.md "Exercise files"): what a teacher writes, and the
// student's own plant derived from the exercise's secret and the student's ID.

#include <QByteArray>
#include <QString>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "common/result.h"
#include "plant/air_motor.h"
#include "signal/excitation_spec.h"

namespace airmotor {

/// One task of an exercise and what its check asks for. Only the fields of its kind are read.
struct ExerciseTask {
  enum class Kind { Record, Identify, Validate, Control, Answer, Compare };
  std::string id;  ///< unique within the exercise: "record", "pi", ...
  Kind kind = Kind::Record;
  std::string title;
  double points = 1.0;
  // record: a data set of at least minSeconds of this kind of excitation, every u within
  // [uMin, uMax] and covering at least three quarters of that range.
  double minSeconds = 0.0;
  SignalKind signal = SignalKind::Prbs;
  double uMin = 0.0, uMax = 0.0;
  // identify: a model whose free-run fit % on the hidden test record is at least minFitPercent;
  // with `model` set, only a model of that type ("arx", "narx-mlp", ...) and, when given, those
  // lags counts (a first-order fit: "arx", ny 1, nu 1).
  double minFitPercent = 0.0;
  std::string model;
  int ny = -1, nu = -1;
  // answer: a number the student reads off their plant and types in, within tolerancePercent of
  // the plant's true value. quantity "breakaway": the least |u| (counts, towards `at`) that turns
  // the motor (its steady speed above `threshold`, rev/min), found by a staircase of `step`
  // counts from 0; "steady_speed": the steady speed at u = `at`.
  std::string quantity;
  double at = 0.0;
  double step = 10.0;
  double threshold = 5.0;
  double tolerancePercent = 10.0;
  // validate: at least minPassed of the five correlation tests pass (5 unless the exercise says).
  int minPassed = 5;
  // control: a PI run on the plant (re-run from its stored settings) to `setpoint` with overshoot
  // <= maxOvershootPercent, settling time <= maxSettlingSeconds, within the exercise's limits,
  // and no stretch of saturation longer than maxSaturatedSeconds.
  double setpoint = 0.0;
  double maxOvershootPercent = 0.0;
  double maxSettlingSeconds = 0.0;
  double maxSaturatedSeconds = 0.0;
  double settlingBandPercent = 2.0;  ///< the settling band, % of the step (StepMetricsOptions)
  // compare: a control run to `setpoint` with its limit within [compareMin, compareMax] (the
  // exercise's limit unless the task gives one: a model is a test bed only over the inputs it
  // was trained on) re-run on the plant and on a model of the project (the model as the plant,
  // the plant's actuator): the closed-loop fit % of the model's response against the plant's at
  // least minFitPercent (the best pair counts).
  double compareMin = 0.0, compareMax = 0.0;
};

std::string_view exerciseTaskKindName(ExerciseTask::Kind kind);

/// An exercise file: {"format": "airmotor-exercise", "version": 1, "title", "text" (Markdown for
/// the student), "teacher_note" (optional), "secret", "plant": {"preset": "low"|"medium"|"high",
/// "vary": {"PARAMETER": [LOW, HIGH], ...}}, "ts", "limit": [MIN, MAX], "test": {"signal",
/// "min", "max", "seconds", "clock" (samples per PRBS bit, default 1)} (the hidden test record's
/// excitation), "tasks": [...]}.
struct Exercise {
  std::string title;
  std::string text;
  std::string teacherNote;
  std::string secret;
  std::string preset = "low";
  /// Per parameter key (plant/air_motor_fields.h's, "friction.coulombTorque"): its range.
  std::map<std::string, std::pair<double, double>> vary;
  double ts = 0.055;
  double limitMin = 0.0, limitMax = 0.0;  ///< the actuator limit of every control task, counts
  ExcitationSpec test;                    ///< the hidden test record's excitation (its seed unused)
  double testSeconds = 60.0;
  std::vector<ExerciseTask> tasks;
  double totalPoints() const;
};

/// Parses an exercise; every problem names `fileName` and the field ("tasks[2].points: must be a
/// positive number"), a JSON syntax error its line. `withSecret` false reads the student's view
/// (exerciseToStudentJson), which has none.
Result<Exercise> exerciseFromJson(const QByteArray& json, const std::string& fileName,
                                  bool withSecret = true);
Result<Exercise> readExercise(const QString& path);
/// The exercise as the student's project keeps it: everything but the secret.
QByteArray exerciseToStudentJson(const Exercise& exercise);

/// A 64-bit number from the exercise's secret and the student's ID (FNV-1a, then SplitMix64's
/// finaliser): the same for the same pair, unrelated for another ID. `purpose` keeps the plant's
/// draw and the hidden record's noise apart.
std::uint64_t studentSeed(const Exercise& exercise, const std::string& studentId,
                          std::string_view purpose);

/// The seed of the student's hidden test record (studentSeed(..., "test"), 53 bits: exact in a
/// project's JSON).
std::uint64_t studentTestSeed(const Exercise& exercise, const std::string& studentId);

/// The student's plant: the exercise's preset with every "vary" parameter drawn uniformly within
/// its range (in key order) from studentSeed(..., "plant"). Named "exercise-ID". Fails when the
/// drawn parameters are refused by the simulator (the message names the parameter).
Result<SimPreset> studentPlant(const Exercise& exercise, const std::string& studentId);

}  // namespace airmotor
