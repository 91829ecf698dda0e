#pragma once
// Runs the airmotor command line for the CLI tests.

#include <QByteArray>
#include <QProcess>
#include <QStringList>

namespace airmotor::test {

struct Run {
  int exitCode = -1;
  QByteArray out;
  QByteArray err;
};

/// Runs `airmotor ARGS` (the binary this build made) and waits up to two minutes.
inline Run runCli(const QStringList& args) {
  QProcess p;
  p.start(QStringLiteral(AIRMOTOR_CLI), args);
  if (!p.waitForFinished(120000)) return {};
  return {p.exitCode(), p.readAllStandardOutput(), p.readAllStandardError()};
}

}  // namespace airmotor::test
