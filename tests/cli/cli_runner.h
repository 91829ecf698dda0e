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

/// A PRBS record of the simulated motor's low-speed region (the study's levels, a bit every 5
/// samples of 0.055 s) written by `airmotor acquire` to `out`.
inline Run acquireStudyRecord(const QString& out, const QString& seconds,
                              const QString& seed = "1") {
  return runCli({"acquire", "--plant", "sim:low", "--signal", "prbs", "--clock", "5", "--ts",
                 "0.055", "--duration", seconds, "--seed", seed, "--out", out});
}

}  // namespace airmotor::test
