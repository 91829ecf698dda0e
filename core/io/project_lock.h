#pragma once
// An advisory lock on a project file (issue 17, item 2): the workbench holds it while a
// project is open, `airmotor acquire --out PROJECT.airmotor` while it records into one, so that
// neither renames a save over the other's records or appends behind its back.

#include <QString>
#include <memory>

#include "common/result.h"

class QLockFile;

namespace airmotor {

/// PROJECT.airmotor.lock beside the project (QLockFile: the holder's process id, host and
/// program). Released by the destructor; a lock whose process has died is taken over.
class ProjectLock {
 public:
  /// Takes the lock of `projectPath`; fails naming the program, process id and host that hold
  /// it ("lab.airmotor is in use by the workbench (process 4242 on lab-pc): cannot record into
  /// it until ..."). `doing` says what the caller wanted. A null lock (and no failure) where no
  /// lock file can be made (a read-only folder: nothing can write the project there either) or
  /// where this process holds it already (two windows of one process: they share it).
  static Result<std::unique_ptr<ProjectLock>> take(const QString& projectPath,
                                                   const QString& doing);
  ~ProjectLock();
  ProjectLock(const ProjectLock&) = delete;
  ProjectLock& operator=(const ProjectLock&) = delete;

  const QString& projectPath() const { return path_; }
  /// The lock file's path for a project.
  static QString lockPath(const QString& projectPath);

 private:
  ProjectLock(QString path, std::unique_ptr<QLockFile> file);
  QString path_;
  std::unique_ptr<QLockFile> file_;
};

}  // namespace airmotor
