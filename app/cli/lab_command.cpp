// airmotor lab: lab exercises (issue 24). `lab new` makes a student's project and plant from an
// exercise; `lab grade` grades a folder of submitted projects, every check recomputed.
#include <QDate>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>
#include <algorithm>
#include <memory>
#include <sstream>
#include <string>

#include "cli/args.h"
#include "cli/commands.h"
#include "io/atomic_file.h"
#include "io/exercise.h"
#include "io/lab_checks.h"
#include "io/project_lock.h"
#include "io/project_store.h"
#include "io/sim_preset_json.h"
#include "report/report_document.h"

namespace airmotor::cli {
namespace {

// A CSV cell: quoted when it holds a comma, a quote or a line break.
std::string cell(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text)
    quoted += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' || c == '\r' ? ' ' : c);
  return quoted + "\"";
}

std::string numberText(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

int runNew(const std::string& exercisePath, const std::vector<std::string>& rest, std::ostream& out,
           std::ostream& err) {
  const auto usageError = [&err](const std::string& m) {
    err << "airmotor lab new: " << m << '\n';
    return kUsage;
  };
  const auto failure = [&err](const std::string& m) {
    err << "airmotor lab new: " << m << '\n';
    return kFailure;
  };
  Result<Args> parsed = Args::parse(rest, {{"student", "out", "plant"}, {"json"}});
  if (!parsed) return usageError(parsed.message());
  Result<std::string> student = parsed->required("student");
  if (!student) return usageError(student.message());
  Result<std::string> outPath = parsed->required("out");
  if (!outPath) return usageError(outPath.message());
  const QString project = QString::fromStdString(*outPath);
  if (QFileInfo::exists(project))
    return usageError("--out " + *outPath + " exists: give a new file (nothing is overwritten)");
  const std::string plantPath = parsed->value("plant").value_or(
      QFileInfo(project).path().toStdString() + "/" +
      QFileInfo(project).completeBaseName().toStdString() + ".plant.json");

  Result<Exercise> exercise = readExercise(QString::fromStdString(exercisePath));
  if (!exercise) return failure(exercise.message());
  Result<ExerciseStudent> who = deriveStudent(*exercise, *student);
  if (!who) return failure(exercisePath + ": student " + *student + ": " + who.message());
  const SimPreset* plant = &who->plant;
  ProjectContents c;
  c.name = *student + ": " + exercise->title;
  c.documents = exerciseDocuments(*exercise, *who);
  Result<std::unique_ptr<ProjectLock>> lock =
      ProjectLock::take(project, QStringLiteral("make the exercise project"));
  if (!lock) return failure(lock.message());
  if (Status s = saveProject(project, c); !s) return failure(s.message());
  if (Status s = writeSimPreset(QString::fromStdString(plantPath), *plant); !s)
    return failure(s.message());
  if (parsed->flag("json")) {
    out << QJsonDocument(QJsonObject{{"student", QString::fromStdString(*student)},
                                     {"project", project},
                                     {"plant", QString::fromStdString(plantPath)},
                                     {"tasks", double(exercise->tasks.size())},
                                     {"points", exercise->totalPoints()}})
               .toJson(QJsonDocument::Compact)
               .toStdString()
        << '\n';
  } else {
    out << "made " << *outPath << " for student " << *student << " (" << exercise->tasks.size()
        << " tasks, " << exercise->totalPoints()
        << " points); the student's plant: sim:" << plantPath << '\n';
  }
  return kSuccess;
}

// One student's grade as a PDF (--report): the tasks with their points, figures and what they
// were measured on, the total and the flags.
Status writeGradeReport(const QString& path, const Exercise& exercise, const LabGrade& grade,
                        const QString& file) {
  ReportDocument doc({QString::fromStdString(exercise.title),
                      QStringLiteral("Student %1 (%2)")
                          .arg(QString::fromStdString(grade.studentId.empty() ? std::string("?")
                                                                              : grade.studentId),
                               file),
                      QStringLiteral("%1 of %2 points")
                          .arg(ReportDocument::formatNumber(grade.total))
                          .arg(ReportDocument::formatNumber(exercise.totalPoints())),
                      QDate::currentDate()});
  doc.addHeading(QStringLiteral("Tasks"));
  ReportTable t;
  t.caption = QStringLiteral(
      "Every check re-run by airmotor lab grade from the project's data, models and control "
      "settings on the student's own plant.");
  t.header = QStringList{QStringLiteral("Task"), QStringLiteral("Result"), QStringLiteral("Points"),
                         QStringLiteral("Of"), QStringLiteral("Measured against the target")};
  for (std::size_t i = 0; i < exercise.tasks.size(); ++i) {
    const ExerciseTask& task = exercise.tasks[i];
    const TaskCheck* c = i < grade.tasks.size() ? &grade.tasks[i] : nullptr;
    t.rows.push_back({QString::fromStdString(task.title),
                      c && c->passed ? QStringLiteral("pass") : QStringLiteral("FAIL"),
                      ReportCell(c ? c->points : 0.0), ReportCell(task.points),
                      c ? QString::fromStdString(c->detail) : QStringLiteral("not checked")});
  }
  doc.addTable(t);
  doc.addHeading(QStringLiteral("Flags"));
  if (grade.flags.empty()) doc.addParagraph(QStringLiteral("None."));
  for (const std::string& f : grade.flags)
    doc.addParagraph(QString::fromStdString(f));
  return doc.writePdf(path);
}

int runGrade(const std::string& exercisePath, const std::vector<std::string>& rest,
             std::ostream& out, std::ostream& err) {
  const auto usageError = [&err](const std::string& m) {
    err << "airmotor lab grade: " << m << '\n';
    return kUsage;
  };
  const auto failure = [&err](const std::string& m) {
    err << "airmotor lab grade: " << m << '\n';
    return kFailure;
  };
  Result<Args> parsed = Args::parse(rest, {{"projects", "out", "report"}, {"json"}});
  if (!parsed) return usageError(parsed.message());
  Result<std::string> folder = parsed->required("projects");
  if (!folder) return usageError(folder.message());
  Result<std::string> outPath = parsed->required("out");
  if (!outPath) return usageError(outPath.message());
  Result<Exercise> exercise = readExercise(QString::fromStdString(exercisePath));
  if (!exercise) return failure(exercise.message());
  const QDir dir(QString::fromStdString(*folder));
  if (!dir.exists()) return failure(*folder + ": no such folder");
  const QStringList files = dir.entryList({QStringLiteral("*.airmotor")}, QDir::Files, QDir::Name);
  const std::optional<std::string> reports = parsed->value("report");
  if (reports && !QDir().mkpath(QString::fromStdString(*reports)))
    return failure(*reports + ": cannot make the folder");

  std::string csv = "student,file";
  for (const ExerciseTask& t : exercise->tasks)
    csv.append(",").append(cell(t.id));
  csv += ",total,flags\n";
  QJsonArray rows;
  for (const QString& name : files) {
    const QString path = dir.filePath(name);
    Result<ProjectContents> contents = readProject(path);
    LabGrade grade;
    if (!contents) {
      grade.flags.push_back(contents.message());
    } else {
      Result<LabGrade> g = gradeProject(*exercise, *contents);
      if (!g) return failure(path.toStdString() + ": " + g.message());
      grade = std::move(g).value();
    }
    // A project submitted under another student's name.
    const std::string base = QFileInfo(name).completeBaseName().toStdString();
    if (!grade.studentId.empty() && base != grade.studentId)
      grade.flags.push_back("made for student " + grade.studentId + ", submitted as " + base);
    std::string flags;
    for (const std::string& f : grade.flags) {
      if (!flags.empty()) flags.append("; ");
      flags.append(f);
    }
    csv.append(cell(grade.studentId)).append(",").append(cell(name.toStdString()));
    QJsonObject points;
    for (std::size_t i = 0; i < exercise->tasks.size(); ++i) {
      const double p = i < grade.tasks.size() ? grade.tasks[i].points : 0.0;
      csv.append(",").append(numberText(p));
      points.insert(QString::fromStdString(exercise->tasks[i].id), p);
    }
    csv.append(",").append(numberText(grade.total)).append(",").append(cell(flags)).append("\n");
    if (reports) {
      const QString pdf = QDir(QString::fromStdString(*reports))
                              .filePath(QFileInfo(name).completeBaseName() + ".pdf");
      if (Status st = writeGradeReport(pdf, *exercise, grade, name); !st)
        return failure(st.message());
    }
    QJsonArray checks, flagList;
    for (const TaskCheck& t : grade.tasks)
      checks.append(QJsonObject{{"id", QString::fromStdString(t.id)},
                                {"passed", t.passed},
                                {"points", t.points},
                                {"detail", QString::fromStdString(t.detail)}});
    for (const std::string& f : grade.flags)
      flagList.append(QString::fromStdString(f));
    rows.append(QJsonObject{{"student", QString::fromStdString(grade.studentId)},
                            {"file", name},
                            {"points", points},
                            {"checks", checks},
                            {"total", grade.total},
                            {"flags", flagList}});
    if (!parsed->flag("json")) {
      out << name.toStdString() << ": student " << (grade.studentId.empty() ? "?" : grade.studentId)
          << ", " << grade.total << " of " << exercise->totalPoints() << " points\n";
      for (const TaskCheck& t : grade.tasks)
        out << "  " << t.id << ": " << (t.passed ? "pass" : "FAIL") << ", " << t.points
            << " points; " << t.detail << '\n';
      for (const std::string& f : grade.flags)
        out << "  FLAG: " << f << '\n';
    }
  }
  if (Status st = writeFileAtomically(QString::fromStdString(*outPath),
                                      QByteArray(csv.data(), qsizetype(csv.size())));
      !st)
    return failure(st.message());
  if (parsed->flag("json"))
    out << QJsonDocument(QJsonObject{{"projects", rows},
                                     {"out", QString::fromStdString(*outPath)},
                                     {"points", exercise->totalPoints()}})
               .toJson(QJsonDocument::Compact)
               .toStdString()
        << '\n';
  return kSuccess;
}

}  // namespace

std::string labUsage() {
  return R"(usage: airmotor lab new EXERCISE.json --student ID --out PROJECT.airmotor [--plant PLANT.json] [--json]
       airmotor lab grade EXERCISE.json --projects DIR --out grades.csv [--report DIR] [--json]

Lab exercises (docs/formats.md "Exercise files", docs/user-guide.md "For teachers").
new    makes the project of student ID: the exercise as the student sees it (without its
       secret), the student's ID, and the student's own plant, drawn from the exercise's secret
       and the ID (the same ID always gets the same plant, another ID another one); the plant is
       also written as a simulator preset (default: PROJECT.plant.json beside the project) for
       `airmotor acquire --plant sim:PLANT.json`.
grade  grades every *.airmotor in DIR: each task's check re-run from the project's data, models
       and control settings on the student's plant (stored results are never used), the hidden
       test record made anew; a data set that does not replay on the student's plant (another
       student's, or edited) and a project submitted under another student's name are flagged.
       Writes grades.csv: student, file, the points of every task, total, flags; with --report
       DIR also a PDF per project (DIR/FILE.pdf: each task's result, points and figures, flags).
Exit 0 when done, 1 when the exercise cannot be read or a file cannot be written, 2 for a usage
error.
)";
}

int runLab(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err) {
  if (arguments.empty() || arguments[0] == "--help") {
    out << labUsage();
    return arguments.empty() ? kUsage : kSuccess;
  }
  const std::string sub = arguments[0];
  if (sub != "new" && sub != "grade") {
    err << "airmotor lab: expected new or grade, got '" << sub << "'\n";
    return kUsage;
  }
  if (arguments.size() < 2 || arguments[1].rfind("--", 0) == 0) {
    if (arguments.size() >= 2 && arguments[1] == "--help") {
      out << labUsage();
      return kSuccess;
    }
    err << "airmotor lab " << sub << ": the exercise file comes first (airmotor lab " << sub
        << " EXERCISE.json ...)\n";
    return kUsage;
  }
  const std::vector<std::string> rest(arguments.begin() + 2, arguments.end());
  return sub == "new" ? runNew(arguments[1], rest, out, err)
                      : runGrade(arguments[1], rest, out, err);
}

}  // namespace airmotor::cli
