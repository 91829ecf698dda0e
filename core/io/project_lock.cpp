#include "io/project_lock.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QLockFile>
#include <utility>

namespace airmotor {

QString ProjectLock::lockPath(const QString& projectPath) {
  return QFileInfo(projectPath).absoluteFilePath() + QStringLiteral(".lock");
}

ProjectLock::ProjectLock(QString path, std::unique_ptr<QLockFile> file)
    : path_(std::move(path)), file_(std::move(file)) {}

ProjectLock::~ProjectLock() {
  if (file_) file_->unlock();
}

Result<std::unique_ptr<ProjectLock>> ProjectLock::take(const QString& projectPath,
                                                       const QString& doing) {
  auto file = std::make_unique<QLockFile>(lockPath(projectPath));
  file->setStaleLockTime(0);  // stale only when its process is gone, however long it holds it
  if (file->tryLock(0)) {
    return std::unique_ptr<ProjectLock>(new ProjectLock(projectPath, std::move(file)));
  }
  const QString name = QFileInfo(projectPath).fileName();
  if (file->error() != QLockFile::LockFailedError) return std::unique_ptr<ProjectLock>();
  qint64 pid = 0;
  QString host, program;
  if (!file->getLockInfo(&pid, &host, &program))
    return Error{QStringLiteral("%1 is in use by another program (its lock %2): cannot %3")
                     .arg(name, lockPath(projectPath), doing)
                     .toStdString()};
  if (pid == QCoreApplication::applicationPid()) return std::unique_ptr<ProjectLock>();
  const QString who = program == QLatin1String("workbench") ? QStringLiteral("the workbench")
                      : program.isEmpty()                   ? QStringLiteral("another program")
                                                            : program;
  return Error{QStringLiteral("%1 is in use by %2 (process %3 on %4): cannot %5 until it has "
                              "finished with it")
                   .arg(name, who)
                   .arg(pid)
                   .arg(host.isEmpty() ? QStringLiteral("this machine") : host, doing)
                   .toStdString()};
}

}  // namespace airmotor
