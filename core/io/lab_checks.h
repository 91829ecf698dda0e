#pragma once
// The checks of a lab exercise (issue 24) on a student's project: every figure recomputed from
// the project's data, models and settings on the student's own plant, never read from stored
// results.

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "common/result.h"
#include "io/exercise.h"
#include "io/project_store.h"
#include "signal/time_series.h"

namespace airmotor {

/// One task's check: passed, the points it earns, the figure measured against the target.
struct TaskCheck {
  std::string id;
  bool passed = false;
  double points = 0.0;
  double measured = std::numeric_limits<double>::quiet_NaN();
  double target = std::numeric_limits<double>::quiet_NaN();
  std::string detail;  ///< one sentence: what was measured, on what, against what
};

/// A project graded: the student it was made for, each task, the total and what is suspicious.
struct LabGrade {
  std::string studentId;
  std::vector<TaskCheck> tasks;
  double total = 0.0;
  /// One sentence each: a data set that does not replay on this student's plant (another
  /// student's plant, or edited), a project without a student ID.
  std::vector<std::string> flags;
};

/// The project documents an exercise project holds (kind, name): the exercise as the student
/// sees it, and {"id": ID}.
inline constexpr const char* kExerciseDocument = "exercise";
inline constexpr const char* kStudentDocument = "student";
/// The student's answers to the answer tasks: {"TASK_ID": number, ...}.
inline constexpr const char* kAnswersDocument = "exercise-answers";

/// The true value an answer task asks for on `plant` (ExerciseTask::quantity): what the
/// student's answer is checked against.
Result<double> answerTruth(const Exercise& exercise, const ExerciseTask& task,
                           const SimPreset& plant);

/// What an exercise project says of its student (documents "student" and "plant"): the ID, the
/// seed of the hidden test record and the plant, as `airmotor lab new` or File > Open exercise
/// wrote them. The grader derives them again from the secret and flags a difference.
struct ExerciseStudent {
  std::string id;
  std::uint64_t testSeed = 0;
  SimPreset plant;
};
/// The student of an exercise project; fails naming what is missing or malformed.
Result<ExerciseStudent> projectStudent(const ProjectContents& contents);
/// The documents that make a project an exercise project for `student`: the exercise as the
/// student sees it, the student (ID and test seed) and the plant.
std::vector<ProjectDocument> exerciseDocuments(const Exercise& exercise,
                                               const ExerciseStudent& student);
/// The student of `exercise` with ID `id`, derived from the secret.
Result<ExerciseStudent> deriveStudent(const Exercise& exercise, const std::string& id);

/// The hidden test record of the student's plant: the exercise's test excitation seeded with
/// `testSeed`, through `plant`, its noise seeded the same. Never stored.
Result<TimeSeries> hiddenTestRecord(const Exercise& exercise, const SimPreset& plant,
                                    std::uint64_t testSeed);

/// Whether data set `data` replays on `plant`: its recorded u, from the seed in its metadata,
/// gives its recorded y to 1e-9 of y's range. False for a record without a seed.
bool replaysOn(const SimPreset& plant, const TimeSeries& data);

/// Checks `task` of `exercise` on the project `contents` of the student whose plant is `plant`.
/// `hidden` is hiddenTestRecord()'s (made once per project).
TaskCheck checkTask(const Exercise& exercise, const ExerciseTask& task, const SimPreset& plant,
                    const ProjectContents& contents, const TimeSeries& hidden);

/// The student ID an exercise project was made for (its student document), "" when none.
std::string projectStudentId(const ProjectContents& contents);

/// Every task checked, the flags raised. Fails only when the student's plant cannot be made.
Result<LabGrade> gradeProject(const Exercise& exercise, const ProjectContents& contents);

}  // namespace airmotor
