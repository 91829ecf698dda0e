#pragma once
// Writing a whole file atomically: a temporary file beside it, then a rename, so that a reader
// (or a crash) sees the old file or the new one, never half of one.

#include <QByteArray>
#include <QSaveFile>
#include <QString>

#include "common/result.h"

namespace airmotor {

/// Writes `bytes` to `path` through QSaveFile. Fails with "PATH: cannot be written: WHY".
inline Status writeFileAtomically(const QString& path, const QByteArray& bytes) {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit())
    return Error{path.toStdString() + ": cannot be written: " + file.errorString().toStdString()};
  return {};
}

}  // namespace airmotor
