#pragma once
// What the CLI tests of the virtual rig share, whichever endpoint (Modbus TCP, Firmata) they use.

#include <QByteArray>
#include <QFile>
#include <QProcess>
#include <QStringList>
#include <QTemporaryDir>
#include <QtTest>
#include <functional>

#include "io/csv.h"
#include "rig_process.h"

namespace airmotor::test {

/// `airmotor acquire` of the study's PRBS from the rig at `uri` for `duration` s into `out`.
inline QStringList rigAcquireArgs(const QString& uri, const QString& out, const char* duration) {
  return {"acquire", "--backend",  uri,      "--signal", "prbs",  "--min",
          "-850",    "--max",      "-650",   "--ts",     "0.055", "--duration",
          duration,  "--realtime", "--json", "--out",    out};
}

/// The complete sample rows a CSV record being written holds so far (comments, the header and a
/// row not yet ended left out); 0 while the file does not exist.
inline int samplesWritten(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return 0;
  int rows = 0;
  bool header = true;
  while (!f.atEnd()) {
    const QByteArray line = f.readLine();
    if (!line.endsWith('\n') || line.startsWith('#')) continue;
    if (header) {
      header = false;
      continue;
    }
    ++rows;
  }
  return rows;
}

/// Loses the device (`lose`: the rig killed, the port gone) once a 20 s acquisition from `uri`
/// (`acquire` with `extra` options too) has written 20 samples (about 1.1 s in): the CLI must exit
/// 1 with a message that names the URI and the file, and the file must hold exactly the samples the
/// message reports.
inline void checkALostDeviceKeepsEverySample(const QString& uri, const std::function<void()>& lose,
                                             const QStringList& extra = {}) {
  QTemporaryDir dir;
  const QString out = dir.filePath("killed.csv");
  QProcess cli;
  cli.start(QStringLiteral(AIRMOTOR_CLI), rigAcquireArgs(uri, out, "20") + extra);
  QVERIFY(cli.waitForStarted(10000));
  // Wait on state, not on the clock (issue 20, item 6): samples on disk, then the loss.
  QTRY_VERIFY_WITH_TIMEOUT(samplesWritten(out) >= 20 || cli.state() == QProcess::NotRunning, 30000);
  QVERIFY2(cli.state() != QProcess::NotRunning, cli.readAllStandardError().constData());
  lose();
  QVERIFY(cli.waitForFinished(20000));
  QCOMPARE(cli.exitCode(), 1);
  const QByteArray err = cli.readAllStandardError();
  QVERIFY2(err.contains(uri.toUtf8() + ": "), err.constData());
  QVERIFY2(err.contains(out.toUtf8()), err.constData());
  // "... after N samples; they are in FILE": the file holds exactly those N.
  const qsizetype at = err.indexOf(" after ");
  QVERIFY2(at > 0, err.constData());
  const int reported = err.mid(at + 7).split(' ').front().toInt();
  // At least what was on disk at the loss, and before the 20 s end.
  QVERIFY2(reported >= 20 && reported < 364, err.constData());
  Result<TimeSeries> d = readCsv(out);
  QVERIFY2(d.ok(), d.ok() ? "" : d.message().c_str());
  QCOMPARE(d->size(), Eigen::Index(reported));
  QVERIFY(d->y().allFinite());
}

/// checkALostDeviceKeepsEverySample with `rig` killed.
inline void checkAKilledRigKeepsEverySample(RigProcess& rig, const QString& uri) {
  checkALostDeviceKeepsEverySample(uri, [&rig] { rig.kill(); });
}

}  // namespace airmotor::test
