// airmotor salvage: whatever a damaged project still holds, into a new project (issue 17,
// item 2: nothing the file still holds is lost).
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>
#include <memory>
#include <string>

#include "cli/args.h"
#include "cli/commands.h"
#include "io/project_lock.h"
#include "io/project_store.h"

namespace airmotor::cli {

std::string salvageUsage() {
  return R"(usage: airmotor salvage --project DAMAGED.airmotor --out NEW.airmotor [--json]

Reads whatever a damaged project still holds -- one that fails SQLite's integrity check, whose
tables stop part way, or whose data sets fail their checksums -- and saves it as a new project.
DAMAGED.airmotor is only read. Every data set, control run, model, document and window state
that reads is kept; what does not is listed, naming the table or the record.
  --project FILE   the damaged project
  --out FILE       the new project (must not exist)
  --json           one JSON object: project, out, data_sets, control_runs, models, documents,
                   problems (the list of what was lost)
Exit 0 when the new project was written (even with nothing in it but its name), 1 when the file
is not a project at all or the new one cannot be written.
)";
}

int runSalvage(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err) {
  const OptionSpec spec{{"project", "out"}, {"json", "help"}};
  const auto usageError = [&err](const std::string& message) {
    err << "airmotor salvage: " << message << '\n';
    return kUsage;
  };
  const auto failure = [&err](const std::string& message) {
    err << "airmotor salvage: " << message << '\n';
    return kFailure;
  };
  Result<Args> parsed = Args::parse(arguments, spec);
  if (!parsed) return usageError(parsed.message());
  const Args& args = *parsed;
  if (args.flag("help")) {
    out << salvageUsage();
    return kSuccess;
  }
  Result<std::string> from = args.required("project");
  if (!from) return usageError(from.message());
  Result<std::string> to = args.required("out");
  if (!to) return usageError(to.message());
  const QString source = QString::fromStdString(*from), target = QString::fromStdString(*to);
  if (QFileInfo(source).absoluteFilePath() == QFileInfo(target).absoluteFilePath())
    return usageError("--out must be a new file, not the damaged project");
  if (QFileInfo::exists(target))
    return usageError("--out " + *to + " exists: give a new file (nothing is overwritten)");

  Result<ProjectContents> contents = salvageProject(source);
  if (!contents) return failure(contents.message());
  const std::vector<std::string> problems = contents->problems;
  // The new project under its own lock, as any writer of a project.
  Result<std::unique_ptr<ProjectLock>> lock =
      ProjectLock::take(target, QStringLiteral("save the salvaged project into it"));
  if (!lock) return failure(lock.message());
  if (Status st = saveProject(target, *contents); !st) return failure(st.message());

  if (args.flag("json")) {
    QJsonArray lost;
    for (const std::string& p : problems)
      lost.append(QString::fromStdString(p));
    const QJsonObject result{{"project", source},
                             {"out", target},
                             {"data_sets", double(contents->dataSets.size())},
                             {"control_runs", double(contents->controlRuns.size())},
                             {"models", double(contents->models.size())},
                             {"documents", double(contents->documents.size())},
                             {"problems", lost}};
    out << QJsonDocument(result).toJson(QJsonDocument::Compact).toStdString() << '\n';
  } else {
    out << "salvaged " << contents->dataSets.size() << " data set(s), "
        << contents->controlRuns.size() << " control run(s), " << contents->models.size()
        << " model(s) and " << contents->documents.size() << " document(s) from " << *from
        << " into " << *to << '\n';
    for (const std::string& p : problems)
      out << "  not recovered: " << p << '\n';
  }
  return kSuccess;
}

}  // namespace airmotor::cli
