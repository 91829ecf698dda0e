#pragma once
// An independent Modbus RTU server for the hardware tests: socat joining two pseudo-terminals
// and Debian's pymodbus (tests/io/modbus_peer_server.py --rtu) on the first.

#include <QElapsedTimer>
#include <QProcess>
#include <QString>
#include <QStringList>

namespace airmotor::test {

/// socat joining two pseudo-terminals, and the pymodbus RTU server on the first (unit 1, fixed
/// registers: input register 0 = 2048, logs every write); uri names the second. Both processes
/// are killed when it goes out of scope.
struct RtuPeer {
  QProcess socat, peer;
  QString uri;
  ~RtuPeer() {
    for (QProcess* p : {&peer, &socat})
      if (p->state() != QProcess::NotRunning) {
        p->kill();
        p->waitForFinished(5000);
      }
  }
  /// Empty when it runs; else why not: socat or pymodbus missing, which scripts/setup.sh installs.
  QString start() {
    QProcess probe;
    probe.start("/usr/bin/python3", {"-c", "import pymodbus.server.async_io, serial_asyncio"});
    if (!probe.waitForFinished(30000) || probe.exitCode() != 0)
      return "python3-pymodbus with python3-serial-asyncio is not installed for /usr/bin/python3";
    socat.start("socat", {"-d", "-d", "pty,raw,echo=0", "pty,raw,echo=0"});
    if (!socat.waitForStarted(10000)) return "socat is not installed";
    QByteArray err;
    QElapsedTimer clock;
    clock.start();
    while (err.count("PTY is ") < 2 && clock.elapsed() < 10000) {
      socat.waitForReadyRead(100);
      err += socat.readAllStandardError();
    }
    QStringList ptys;
    for (const QByteArray& line : err.split('\n'))
      if (const qsizetype at = line.indexOf("PTY is "); at >= 0)
        ptys << QString(line.mid(at + 7).trimmed());
    if (ptys.size() != 2) return "socat did not name two terminals: " + QString(err);
    peer.start("/usr/bin/python3",
               {QStringLiteral(AIRMOTOR_SOURCE_DIR "/tests/io/modbus_peer_server.py"), "--rtu",
                ptys[0], "19200"});
    if (!peer.waitForStarted(10000)) return "cannot start the pymodbus RTU server";
    QByteArray line;
    clock.restart();
    while (!line.contains('\n') && clock.elapsed() < 20000) {
      peer.waitForReadyRead(100);
      line += peer.readAllStandardOutput();
    }
    if (!line.startsWith("rtu ")) return "the RTU server did not start: " + QString(line);
    device = ptys[1];
    uri = "modbus-rtu://" + ptys[1] + "?baud=19200&unit=1";
    return {};
  }
  /// The host's end of the line (/dev/pts/N).
  QString device;

  /// The server's log of writes so far, read for up to `ms` or until `done(log)` holds.
  template <class Done>
  QByteArray log(int ms, Done done) {
    QElapsedTimer clock;
    clock.start();
    while (!done(log_) && clock.elapsed() < ms) {
      peer.waitForReadyRead(50);
      log_ += peer.readAllStandardOutput();
    }
    log_ += peer.readAllStandardOutput();
    return log_;
  }

 private:
  QByteArray log_;
};

}  // namespace airmotor::test
