#pragma once
// The emulated Arduino Uno with the genuine StandardFirmata (issue 26) as a test fixture: the
// CLI's tests and the docks' run the backend against it. Needs AIRMOTOR_FIRMWARE_DIR (where
// scripts/firmware.sh installed it) defined by the test's CMake target.

#include <QByteArray>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QString>
#include <QTcpSocket>
#include <QtTest>

namespace airmotor::test {

/// The emulated Arduino Uno of issue 26 (tests/firmware/uno.mjs, installed with the genuine
/// StandardFirmata image into build/firmware by scripts/firmware.sh) on a pseudo-terminal made
/// by socat, and its control port for the analog inputs and the pins.
struct EmulatedUno {
  QProcess socat;
  QString device;
  quint16 controlPort = 0;

  /// Empty when the Uno runs (its device and control port there), else why not.
  QString start(const QString& dir) {
    const QString firmware = QStringLiteral(AIRMOTOR_FIRMWARE_DIR);
    const QString node = QStandardPaths::findExecutable(QStringLiteral("node"));
    const QString socatExe = QStandardPaths::findExecutable(QStringLiteral("socat"));
    if (node.isEmpty() || socatExe.isEmpty()) return QStringLiteral("node or socat is not on PATH");
    if (!QFileInfo::exists(firmware + "/StandardFirmata.cpp.hex") ||
        !QFileInfo::exists(firmware + "/node_modules/avr8js"))
      return QStringLiteral("no emulated Uno in build/firmware (scripts/firmware.sh installs it)");
    device = dir + "/uno";
    const QString portFile = dir + "/uno.port";
    socat.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    socat.start(socatExe, {"PTY,link=" + device + ",raw,echo=0",
                           "EXEC:" + node + " " + firmware + "/uno.mjs --hex " + firmware +
                               "/StandardFirmata.cpp.hex --port-file " + portFile});
    QElapsedTimer waited;
    waited.start();
    while (!(QFileInfo::exists(device) && QFileInfo::exists(portFile)) && waited.elapsed() < 20000)
      QTest::qWait(50);
    QFile port(portFile);
    if (!port.open(QIODevice::ReadOnly)) return QStringLiteral("the emulated Uno did not start");
    controlPort = quint16(port.readAll().toUInt());
    return {};
  }
  ~EmulatedUno() {
    socat.terminate();
    if (!socat.waitForFinished(3000)) socat.kill();
    socat.waitForFinished(3000);
  }
  /// One request on the control port (loopback), its answer.
  QJsonObject ask(const QJsonObject& request) const {
    QTcpSocket s;
    s.connectToHost(QStringLiteral("127.0.0.1"), controlPort);
    if (!s.waitForConnected(5000)) return {};
    s.write(QJsonDocument(request).toJson(QJsonDocument::Compact) + '\n');
    QByteArray line;
    while (!line.endsWith('\n') && s.waitForReadyRead(5000))
      line += s.readAll();
    return QJsonDocument::fromJson(line).object();
  }
  /// The pins once the bridge is stopped (D2-D5 and D9 low, D9's PWM off), or the last answer
  /// after `ms`. The safe value has left the host when a run ends; the firmware still has to
  /// read it from its USART (1.6 ms at 57600 baud on a physical Uno), which the emulator does
  /// paced to wall time and late when the machine is busy.
  QJsonObject pinsOnceStopped(int ms = 3000) const {
    QElapsedTimer waited;
    waited.start();
    for (;;) {
      const QJsonObject pins = ask({{"pins", true}});
      if (stopped(pins) || waited.elapsed() >= ms) return pins;
      QTest::qWait(20);
    }
  }
  static bool stopped(const QJsonObject& pins) {
    const QJsonArray level = pins["digital"].toArray();
    if (level.size() <= 9) return false;
    for (const int pin : {2, 3, 4, 5, 9})
      if (level[pin].toInt() != 0) return false;
    const QJsonValue duty = pins["pwm"].toObject()["9"];
    return duty.isNull() || duty.isUndefined() || duty.toDouble() == 0.0;
  }
};

}  // namespace airmotor::test
