#pragma once

#include <QByteArray>
#include <QString>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/result.h"
#include "signal/time_series.h"

namespace airmotor {

/// The project file (`.airmotor`, DESIGN.md section 5): one SQLite database (Qt SQL, QSQLITE,
/// WAL) holding a project's data sets, control runs, models, documents (validation results,
/// controller settings, the rig profile: JSON) and GUI state (dock layout). docs/formats.md
/// gives the schema.
///
/// Two ways in:
/// - readProject / saveProject move a whole project in one step. A save writes a new database
///   next to the file and renames it over the old one, so the file on disk is always either
///   the old project or the new one.
/// - ProjectRecorder (project_recorder.h) appends an acquisition's samples to a project as they
///   arrive, in small transactions; a record that never finished stays in the file with
///   `complete = false`, to be recovered.

/// The schema version this build writes; files of a newer version are refused. Version 1 is
/// the first; version 2 (issue 17) adds a CRC-32 to every chunk of samples written since, and
/// opening a version 1 file to write to it migrates it (project_db.cpp). Each later version
/// adds the migration from the one before it and its test.
inline constexpr int kProjectSchemaVersion = 2;

/// A series of samples: a data set (an acquisition or an imported record) or a control run.
struct ProjectSeries {
  std::string name;
  TimeSeries data;
  /// False for a record whose acquisition never finished (a crash, a kill, a lost device):
  /// its samples are those written before the interruption.
  bool complete = true;
};

/// A model: its model JSON (io/model_json.h, training summary included) and optionally its
/// training history (JSON, one entry per epoch).
struct ProjectModel {
  std::string name;
  QByteArray json;
  QByteArray history;
};

/// A JSON document of some kind ("validation", "controller", "rig-profile", ...), unique by
/// kind and name.
struct ProjectDocument {
  std::string kind;
  std::string name;
  QByteArray json;
};

/// Everything a project holds. Order is kept: each list reads back in the order it was saved.
struct ProjectContents {
  /// What readProject() left out, one sentence each naming the file and the record: a data set
  /// or control run whose samples do not add up or fail their checksum (issue 17). The rest of
  /// the project reads as if the record were not there. Never saved.
  std::vector<std::string> problems;
  std::string name;
  std::vector<ProjectSeries> dataSets;
  std::vector<ProjectSeries> controlRuns;
  std::vector<ProjectModel> models;
  std::vector<ProjectDocument> documents;
  /// Opaque GUI state by key (QMainWindow::saveState, the current data set's name, ...).
  std::map<std::string, QByteArray> state;
};

/// Reads a whole project. Fails, naming the file, when it is missing, not an SQLite database,
/// not a workbench project, of a newer schema than kProjectSchemaVersion, or damaged (SQLite's
/// integrity check fails). A data set or control run that cannot be read -- its channels are
/// not a list, its chunks do not add up, a chunk fails its CRC-32 -- is left out and said in
/// `problems`, naming the record and the field; nothing is allocated for a chunk beyond what
/// it holds. Never changes the file.
Result<ProjectContents> readProject(const QString& path);
/// Whatever can still be read of a damaged project (issue 17, item 2: nothing is lost that the
/// file still holds): as readProject, but a file that fails SQLite's integrity check is read
/// anyway, and a table that cannot be read, or whose rows stop part way, is said in `problems`
/// (naming the file and the table) with the rows before kept. The integrity check's report is
/// the first problem. Fails only for a file that is not a project of this build (missing, not
/// SQLite, no meta table, a newer schema). Never changes the file; save the result elsewhere.
Result<ProjectContents> salvageProject(const QString& path);

/// Writes `contents` to `path`: into a new file beside it, then renamed over `path` (atomic on
/// one file system). On failure `path` is untouched and the temporary file removed. Fails when
/// names repeat within a list.
Status saveProject(const QString& path, const ProjectContents& contents);

/// The names of the data sets in `path` whose recording did not finish.
Result<std::vector<std::string>> interruptedRecords(const QString& path);

/// Marks an interrupted record complete (keeping the samples it has), or deletes it.
Status keepInterruptedRecord(const QString& path, const std::string& name);
Status discardInterruptedRecord(const QString& path, const std::string& name);

}  // namespace airmotor
