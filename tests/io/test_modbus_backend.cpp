// ModbusBackend and makeBackend against two independent servers over TCP and over RTU (on one
// end of a socat pseudo-terminal pair, the backend on the other): Debian's pymodbus
// (tests/io/modbus_peer_server.py) and Debian's libmodbus (tests/io/libmodbus_peer.cpp, issue
// 26, item 4), the same register map and write log, the same cases run against each; and against
// misbehaving loopback servers (silent, garbage, closing).
#include <QProcess>
#include <QTcpServer>
#include <QTcpSocket>
#include <QtTest>
#include <algorithm>
#include <memory>
#include <numeric>

#include "io/backend_uri.h"
#include "io/modbus_backend.h"
#include "test_skip.h"

using namespace airmotor;

namespace {

const char* kPython = "/usr/bin/python3";

RigProfile virtualProfile() {
  Result<RigProfile> p = builtinRigProfile("virtual-modbus");
  if (!p) qFatal("%s", p.message().c_str());
  return *p;
}

/// A port nothing listens on (bound once, then closed).
int closedPort() {
  QTcpServer probe;
  if (!probe.listen(QHostAddress::LocalHost, 0)) qFatal("cannot listen on 127.0.0.1");
  return probe.serverPort();
}

std::string tcpUri(int port) {
  return "modbus-tcp://127.0.0.1:" + std::to_string(port);
}

std::unique_ptr<Backend> backendFor(const std::string& uri, const RigProfile& profile) {
  Result<std::unique_ptr<Backend>> b = makeBackend(uri, profile);
  if (!b) qFatal("%s", b.message().c_str());
  return std::move(b).value();
}

/// Which independent server the peer cases run against.
enum class Peer { Pymodbus, Libmodbus };

}  // namespace

class TestModbusBackend : public QObject {
  Q_OBJECT

 public:
  explicit TestModbusBackend(Peer peer) : kind_(peer) {}

 private:
  const Peer kind_;
  const char* peerName() const { return kind_ == Peer::Pymodbus ? "pymodbus" : "libmodbus"; }
  /// The program and the arguments that start the peer's server (TCP on a free port: {"0"};
  /// RTU: {"--rtu", DEVICE, BAUD}).
  void startPeer(QProcess& process, const QStringList& args) const {
    if (kind_ == Peer::Pymodbus)
      process.start(kPython, QStringList{AIRMOTOR_MODBUS_PEER} + args);
    else
      process.start(AIRMOTOR_LIBMODBUS_PEER, QStringList{"server"} + args);
  }

  QProcess peer_;
  int port_ = 0;
  QByteArray log_;  // the peer's stdout after its port line: "write hr 0 700" ...
  // RTU: socat joins two pseudo-terminals; the pymodbus peer serves unit 1 on the first, the
  // backend opens the second (rtuUri_).
  QProcess socat_, rtuPeer_;
  QByteArray rtuLog_;
  std::string rtuDevice_, rtuUri_;
  QString rtuSkip_;  // why the RTU cases cannot run here (empty: they can)

  /// The peer's write lines received so far (waits up to `ms` for `expected` to show up).
  bool peerLogged(const QByteArray& expected, int ms = 3000) {
    QElapsedTimer clock;
    clock.start();
    while (!log_.contains(expected) && clock.elapsed() < ms) {
      peer_.waitForReadyRead(50);
      log_ += peer_.readAllStandardOutput();
    }
    return log_.contains(expected);
  }

  /// The RTU peer's write lines (as peerLogged).
  bool rtuLogged(const QByteArray& expected, int ms = 3000) {
    QElapsedTimer clock;
    clock.start();
    while (!rtuLog_.contains(expected) && clock.elapsed() < ms) {
      rtuPeer_.waitForReadyRead(50);
      rtuLog_ += rtuPeer_.readAllStandardOutput();
    }
    return rtuLog_.contains(expected);
  }

  /// Starts socat and the RTU peer; empty when both run, else why not.
  QString startRtuPeer() {
    socat_.start("socat", {"-d", "-d", "pty,raw,echo=0", "pty,raw,echo=0"});
    if (!socat_.waitForStarted(10000)) return "socat is not installed";
    // socat -d -d names both terminals on stderr: "... N PTY is /dev/pts/7".
    QByteArray err;
    QElapsedTimer clock;
    clock.start();
    while (err.count("PTY is ") < 2 && clock.elapsed() < 10000) {
      socat_.waitForReadyRead(100);
      err += socat_.readAllStandardError();
    }
    QList<QByteArray> ptys;
    for (const QByteArray& line : err.split('\n'))
      if (const qsizetype at = line.indexOf("PTY is "); at >= 0)
        ptys.push_back(line.mid(at + 7).trimmed());
    if (ptys.size() != 2) return "socat did not name two terminals: " + QString(err);
    rtuDevice_ = ptys[1].toStdString();
    rtuUri_ = "modbus-rtu://" + rtuDevice_ + "?baud=19200&unit=1";
    startPeer(rtuPeer_, {"--rtu", QString(ptys[0]), "19200"});
    if (!rtuPeer_.waitForStarted(10000))
      return QStringLiteral("cannot start the %1 RTU peer").arg(peerName());
    QByteArray line;
    clock.restart();
    while (!line.contains('\n') && clock.elapsed() < 20000) {
      rtuPeer_.waitForReadyRead(100);
      line += rtuPeer_.readAllStandardOutput();
    }
    if (!line.startsWith("rtu "))
      return QStringLiteral("the %1 RTU peer did not start: ").arg(peerName()) +
             QString(line + rtuPeer_.readAllStandardError());
    rtuLog_ = line.mid(line.indexOf('\n') + 1);
    return {};
  }

 private slots:
  void initTestCase() {
    qInfo("the peer: %s", peerName());
    if (kind_ == Peer::Pymodbus) {
      QProcess probe;
      probe.start(kPython, {"-c", "import pymodbus.server.async_io"});
      if (!probe.waitForFinished(30000) || probe.exitCode() != 0)
        AIRMOTOR_SKIP(
            "python3-pymodbus (with python3-serial-asyncio) is not installed for /usr/bin/python3");
    } else if (QByteArray(AIRMOTOR_LIBMODBUS_PEER).isEmpty()) {
      AIRMOTOR_SKIP("libmodbus-dev is not installed (scripts/setup.sh installs it)");
    }
    startPeer(peer_, {"0"});
    QVERIFY2(peer_.waitForStarted(10000), peerName());
    QByteArray line;
    QElapsedTimer clock;
    clock.start();
    while (!line.contains('\n') && clock.elapsed() < 20000) {
      peer_.waitForReadyRead(100);
      line += peer_.readAllStandardOutput();
    }
    QVERIFY2(line.startsWith("port "), (line + peer_.readAllStandardError()).constData());
    const qsizetype end = line.indexOf('\n');
    port_ = line.mid(5, end - 5).trimmed().toInt();
    log_ = line.mid(end + 1);
    QVERIFY(port_ > 0);
    rtuSkip_ = startRtuPeer();
  }

  void cleanupTestCase() {
    for (QProcess* p : {&peer_, &rtuPeer_, &socat_})
      if (p->state() != QProcess::NotRunning) {
        p->kill();
        p->waitForFinished(5000);
      }
  }

  void readsTheSpeedScaledByTheProfile() {
    auto b = backendFor(tcpUri(port_) + "?unit=1", virtualProfile());
    QVERIFY2(b->open().ok(), b->open().message().c_str());
    QVERIFY(b->isOpen());
    Result<double> y = b->read();
    QVERIFY2(y.ok(), y.ok() ? "" : y.message().c_str());
    // Input register 0 holds 2048; the profile maps 0..4096 -> 0..750 rev/min.
    QCOMPARE(*y, 375.0);
    const BackendStats s = b->stats();
    QCOMPARE(s.reads, std::int64_t(1));
    QVERIFY(s.lastLatency > 0.0 && s.lastLatency < 0.2);
    QCOMPARE(s.timeouts, std::int64_t(0));
  }

  void requestLatencyOnLoopback() {
    auto b = backendFor(tcpUri(port_), virtualProfile());
    QVERIFY(b->open().ok());
    std::vector<double> latency;
    for (int i = 0; i < 200; ++i) {
      QVERIFY(b->read().ok());
      latency.push_back(b->stats().lastLatency);
    }
    std::sort(latency.begin(), latency.end());
    const double mean = std::accumulate(latency.begin(), latency.end(), 0.0) / latency.size();
    qInfo(
        "%s read latency over 200 requests: mean %.3f ms, p50 %.3f ms, p99 %.3f ms, "
        "max %.3f ms",
        peerName(), mean * 1e3, latency[100] * 1e3, latency[197] * 1e3, latency.back() * 1e3);
    QVERIFY(latency.back() < 0.2);
  }

  void writesTheSignedCommandAndReadsItBack() {
    auto b = backendFor(tcpUri(port_), virtualProfile());
    QVERIFY(b->open().ok());
    QVERIFY(peerLogged("write hr 0 0\n"));  // open() made the rig safe
    // A second view of the same server reads holding register 0 as a signed speed.
    RigProfile echo = virtualProfile();
    echo.modbus.speed = {ModbusRegister::Table::Holding, 0, true};
    echo.outputScaling = {{-32768.0, 32767.0}, {-32768.0, 32767.0}, {-32768.0, 32767.0}};
    auto reader = backendFor(tcpUri(port_), echo);
    QVERIFY(reader->open().ok());
    for (double u : {-700.0, 1500.0, -2048.0, 2047.0}) {
      Status st = b->write(u);
      QVERIFY2(st.ok(), st.message().c_str());
      Result<double> back = reader->read();
      QVERIFY2(back.ok(), back.ok() ? "" : back.message().c_str());
      QCOMPARE(*back, u);
    }
    QVERIFY(peerLogged("write hr 0 64836\n"));  // -700 as 16-bit two's complement
    QVERIFY(b->safe().ok());
    QCOMPARE(*reader->read(), 0.0);
    // A signed command register needs no bridge coils.
    QVERIFY(!log_.contains("write co"));
    QCOMPARE(b->stats().writes, std::int64_t(1 + 4 + 1));
  }

  void anUnsignedCommandDrivesTheBridgeCoils() {
    RigProfile p = virtualProfile();
    p.modbus.command = {ModbusRegister::Table::Holding, 1, false};
    p.modbus.valves.address = 4;
    auto b = backendFor(tcpUri(port_), p);
    QVERIFY(b->open().ok());
    QVERIFY(peerLogged("write co 4 0 0 0 0\n"));  // safe: the bridge stops
    QVERIFY(b->write(-700).ok());
    QVERIFY(peerLogged("write hr 1 700\n"));
    QVERIFY(peerLogged("write co 4 0 1 1 0\n"));  // reverse
    QVERIFY(b->write(300).ok());
    QVERIFY(peerLogged("write hr 1 300\n"));
    QVERIFY(peerLogged("write co 4 1 0 0 1\n"));  // forward
    QVERIFY(b->safe().ok());
    QVERIFY(peerLogged("write hr 1 0\n"));
  }

  void aRawValueOutsideTheProfileIsAnError() {
    RigProfile p = virtualProfile();
    p.modbus.speed.address = 1;  // holds 5000
    auto b = backendFor(tcpUri(port_), p);
    QVERIFY(b->open().ok());
    Result<double> y = b->read();
    QVERIFY(!y.ok());
    QCOMPARE(y.message(), tcpUri(port_) +
                              ": raw value 5000 of input register 1 is outside the rig "
                              "profile's range 0..4096");
    QCOMPARE(b->stats().outOfRange, std::int64_t(1));
    // The top of the range is still valid: 4096 -> 750 rev/min.
    p.modbus.speed.address = 3;
    auto top = backendFor(tcpUri(port_), p);
    QVERIFY(top->open().ok());
    QCOMPARE(*top->read(), 750.0);
  }

  void anExceptionReplyIsNamed() {
    RigProfile p = virtualProfile();
    p.modbus.speed.address = 100;
    auto b = backendFor(tcpUri(port_), p);
    QVERIFY(b->open().ok());
    Result<double> y = b->read();
    QVERIFY(!y.ok());
    QCOMPARE(y.message(), tcpUri(port_) +
                              ": the server answered with exception 2 (illegal data address) "
                              "for input register 100");
    QCOMPARE(b->stats().timeouts, std::int64_t(0));
    // The connection survives an exception.
    QVERIFY(b->isOpen());
  }

  // Modbus RTU: the same register map through a serial line (19200 baud, 8N1).
  void rtuReadsTheSpeedScaledByTheProfile() {
    if (!rtuSkip_.isEmpty()) AIRMOTOR_SKIP(rtuSkip_);
    {
      auto b = backendFor(rtuUri_, virtualProfile());
      Status st = b->open();
      QVERIFY2(st.ok(), st.message().c_str());
      Result<double> y = b->read();
      QVERIFY2(y.ok(), y.ok() ? "" : y.message().c_str());
      QCOMPARE(*y, 375.0);  // input register 0 holds 2048 of 0..4096 -> 0..750 rev/min
      QCOMPARE(b->stats().reads, std::int64_t(1));
      QCOMPARE(b->stats().timeouts, std::int64_t(0));
      qInfo("RTU read latency at 19200 baud: %.1f ms", b->stats().lastLatency * 1e3);
    }
    RigProfile p = virtualProfile();
    p.modbus.speed.address = 1;  // holds 5000
    {
      auto b = backendFor(rtuUri_, p);
      QVERIFY(b->open().ok());
      Result<double> y = b->read();
      QVERIFY(!y.ok());
      QCOMPARE(y.message(), rtuUri_ +
                                ": raw value 5000 of input register 1 is outside the rig "
                                "profile's range 0..4096");
    }
    p.modbus.speed.address = 3;  // 4096: the top of the range
    auto top = backendFor(rtuUri_, p);
    QVERIFY(top->open().ok());
    QCOMPARE(*top->read(), 750.0);
  }

  void rtuWritesTheCommandsExactRegisterValues() {
    if (!rtuSkip_.isEmpty()) AIRMOTOR_SKIP(rtuSkip_);
    {
      auto b = backendFor(rtuUri_, virtualProfile());
      QVERIFY(b->open().ok());
      QVERIFY(rtuLogged("write hr 0 0\n"));  // open() made the rig safe
      for (double u : {-700.0, 1500.0, -2048.0, 2047.0})
        QVERIFY(b->write(u).ok());
      // Signed 16-bit two's complement, in order.
      QVERIFY(rtuLogged("write hr 0 64836\nwrite hr 0 1500\nwrite hr 0 63488\nwrite hr 0 2047\n"));
      QVERIFY(b->safe().ok());
      QVERIFY(rtuLogged("write hr 0 2047\nwrite hr 0 0\n"));
      QVERIFY(!rtuLog_.contains("write co"));  // a signed register needs no bridge coils
    }
    RigProfile p = virtualProfile();
    p.modbus.command = {ModbusRegister::Table::Holding, 1, false};
    p.modbus.valves.address = 4;
    auto b = backendFor(rtuUri_, p);
    QVERIFY(b->open().ok());
    QVERIFY(rtuLogged("write co 4 0 0 0 0\n"));
    QVERIFY(b->write(-700).ok());
    QVERIFY(rtuLogged("write hr 1 700\n"));
    QVERIFY(rtuLogged("write co 4 0 1 1 0\n"));  // reverse
    QVERIFY(b->write(300).ok());
    QVERIFY(rtuLogged("write hr 1 300\n"));
    QVERIFY(rtuLogged("write co 4 1 0 0 1\n"));  // forward
  }

  void rtuAnExceptionReplyIsNamed() {
    if (!rtuSkip_.isEmpty()) AIRMOTOR_SKIP(rtuSkip_);
    RigProfile p = virtualProfile();
    p.modbus.speed.address = 100;
    auto b = backendFor(rtuUri_, p);
    QVERIFY(b->open().ok());
    Result<double> y = b->read();
    QVERIFY(!y.ok());
    QCOMPARE(y.message(), rtuUri_ +
                              ": the server answered with exception 2 (illegal data address) "
                              "for input register 100");
  }

  // A unit nobody on the line answers (the peer serves unit 1 only): every request times out.
  void rtuAnUnansweredUnitTimesOut() {
    if (!rtuSkip_.isEmpty()) AIRMOTOR_SKIP(rtuSkip_);
    RigProfile p = virtualProfile();
    p.modbus.timeoutMs = 100;
    p.modbus.retries = 1;
    const std::string uri = "modbus-rtu://" + rtuDevice_ + "?baud=19200&unit=2";
    {
      auto b = backendFor(uri, p);
      QElapsedTimer clock;
      clock.start();
      Status st = b->open();  // the port opens; the safe write is not answered
      const qint64 took = clock.elapsed();
      QVERIFY(!st.ok());
      QCOMPARE(st.message(), uri + ": no reply within 100 ms (2 attempts)");
      QCOMPARE(b->stats().timeouts, std::int64_t(2));
      QCOMPARE(b->stats().retries, std::int64_t(1));
      QVERIFY2(took >= 190, qPrintable(QString::number(took)));  // no upper bound: a loaded CI
    }
    // The line is fine for unit 1 afterwards.
    auto ok = backendFor(rtuUri_, virtualProfile());
    QVERIFY(ok->open().ok());
    QCOMPARE(*ok->read(), 375.0);
  }
};

// The backend against servers that misbehave, and the URIs: no peer needed.
class TestModbusBackendFaults : public QObject {
  Q_OBJECT

 private slots:
  void aClosedPortIsRefused() {
    const int port = closedPort();
    auto b = backendFor(tcpUri(port), virtualProfile());
    Status st = b->open();
    QVERIFY(!st.ok());
    QCOMPARE(st.message(), tcpUri(port) + ": connection refused");
    QVERIFY(!b->isOpen());
    QVERIFY(!b->read().ok());
  }

  void aSilentServerTimesOutAfterTheRetries() {
    QTcpServer silent;  // accepts, never answers
    QVERIFY(silent.listen(QHostAddress::LocalHost, 0));
    RigProfile p = virtualProfile();
    p.modbus.timeoutMs = 50;
    p.modbus.retries = 2;
    auto b = backendFor(tcpUri(silent.serverPort()), p);
    QElapsedTimer clock;
    clock.start();
    Status st = b->open();  // connects, then the safe write times out
    const qint64 took = clock.elapsed();
    QVERIFY(!st.ok());
    QCOMPARE(st.message(), tcpUri(silent.serverPort()) + ": no reply within 50 ms (3 attempts)");
    QCOMPARE(b->stats().timeouts, std::int64_t(3));
    QCOMPARE(b->stats().retries, std::int64_t(2));
    QVERIFY2(took >= 140 && took < 1000, qPrintable(QString::number(took)));
  }

  void aMalformedReplyIsCounted() {
    // Answers writes with their echo, reads of one register with two registers.
    QTcpServer garbage;
    QVERIFY(garbage.listen(QHostAddress::LocalHost, 0));
    std::vector<QTcpSocket*> sockets;
    connect(&garbage, &QTcpServer::newConnection, this, [&] {
      QTcpSocket* s = garbage.nextPendingConnection();
      connect(s, &QTcpSocket::readyRead, s, [s] {
        const QByteArray request = s->readAll();
        if (request.size() < 8) return;
        const char function = request[7];
        QByteArray reply = request.left(4);                          // transaction and protocol id
        const QByteArray pdu = function == 0x06 ? request.mid(7, 5)  // write echo
                                                : QByteArray("\x04\x04\x00\x01\x00\x02", 6);
        reply.append(char(0)).append(char(pdu.size() + 1)).append(request[6]).append(pdu);
        s->write(reply);
      });
    });
    auto b = backendFor(tcpUri(garbage.serverPort()), virtualProfile());
    Status st = b->open();
    QVERIFY2(st.ok(), st.message().c_str());
    Result<double> y = b->read();
    QVERIFY(!y.ok());
    QVERIFY2(y.message().rfind(tcpUri(garbage.serverPort()) + ": ", 0) == 0, y.message().c_str());
    QVERIFY2(b->stats().malformed + b->stats().timeouts >= 1, y.message().c_str());
    qInfo("malformed reply: %s", y.message().c_str());
  }

  void aLostConnectionEndsTheRequest() {
    QTcpServer server;
    QVERIFY(server.listen(QHostAddress::LocalHost, 0));
    connect(&server, &QTcpServer::newConnection, this, [&server] {
      QTcpSocket* s = server.nextPendingConnection();
      connect(s, &QTcpSocket::readyRead, s, [s] {
        const QByteArray request = s->readAll();
        if (request.size() >= 12 && request[7] == 0x06) {
          s->write(request);  // the write's echo: the safe write in open() succeeds
        } else {
          s->abort();  // and the first read loses the connection
        }
      });
    });
    auto b = backendFor(tcpUri(server.serverPort()), virtualProfile());
    QVERIFY(b->open().ok());
    Result<double> y = b->read();
    QVERIFY(!y.ok());
    QCOMPARE(y.message(),
             tcpUri(server.serverPort()) + ": the connection was closed (input register 0)");
  }

  void parsesUris() {
    const RigProfile p = virtualProfile();
    Result<std::unique_ptr<Backend>> tcp = makeBackend("modbus-tcp://127.0.0.1:1502?unit=7", p);
    QVERIFY(tcp.ok());
    const auto* m = dynamic_cast<const ModbusBackend*>(tcp->get());
    QVERIFY(m != nullptr);
    QCOMPARE(m->endpoint().port, 1502);
    QCOMPARE(m->endpoint().unit, 7);
    QCOMPARE((*tcp)->uri(), std::string("modbus-tcp://127.0.0.1:1502?unit=7"));
    Result<std::unique_ptr<Backend>> def = makeBackend("modbus-tcp://localhost", p);
    QVERIFY(def.ok());
    QCOMPARE(dynamic_cast<const ModbusBackend*>(def->get())->endpoint().port, 502);
    QCOMPARE(dynamic_cast<const ModbusBackend*>(def->get())->endpoint().unit, p.modbus.unit);
    Result<std::unique_ptr<Backend>> rtu =
        makeBackend("modbus-rtu:///dev/ttyUSB0?baud=19200&unit=3", p);
    QVERIFY(rtu.ok());
    const auto* r = dynamic_cast<const ModbusBackend*>(rtu->get());
    QCOMPARE(r->endpoint().transport, ModbusEndpoint::Transport::Rtu);
    QCOMPARE(r->endpoint().device, std::string("/dev/ttyUSB0"));
    QCOMPARE(r->endpoint().baud, 19200);
    QCOMPARE(r->endpoint().unit, 3);

    // A Firmata URI needs a Firmata profile; with one, the backend is made (not opened).
    Result<std::unique_ptr<Backend>> firmata = makeBackend("firmata:///dev/ttyACM0", p);
    QVERIFY(!firmata.ok());
    QVERIFY2(firmata.message().find("Firmata") != std::string::npos, firmata.message().c_str());
    Result<RigProfile> uno = builtinRigProfile("arduino-uno");
    QVERIFY(uno.ok());
    firmata = makeBackend("firmata:///dev/ttyACM0?baud=115200", *uno);
    QVERIFY2(firmata.ok(), firmata.ok() ? "" : firmata.message().c_str());
    QCOMPARE((*firmata)->uri(), std::string("firmata:///dev/ttyACM0?baud=115200"));
    QVERIFY(!makeBackend("firmata:///dev/ttyACM0?speed=1", *uno).ok());
    QVERIFY(!makeBackend("firmata://host/dev/ttyACM0", *uno).ok());
    for (const char* bad :
         {"modbus-tcp://127.0.0.1:1502?unit=x", "modbus-tcp://127.0.0.1:1502?baud=9600",
          "modbus-tcp://:1502", "modbus-rtu://host/dev/ttyUSB0", "serial:///dev/x",
          "modbus-rtu:///dev/ttyUSB0?baud=0"}) {
      Result<std::unique_ptr<Backend>> b = makeBackend(bad, p);
      QVERIFY2(!b.ok(), bad);
      QVERIFY2(b.message().rfind(bad, 0) == 0, b.message().c_str());
    }
    QCOMPARE(defaultRigProfile("modbus-rtu:///dev/ttyUSB0")->name, std::string("virtual-modbus"));
  }
};

// Every peer case against each independent server, then the faults.
int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  int failed = 0;
  for (Peer peer : {Peer::Pymodbus, Peer::Libmodbus}) {
    TestModbusBackend test(peer);
    failed += QTest::qExec(&test, argc, argv);
  }
  TestModbusBackendFaults faults;
  failed += QTest::qExec(&faults, argc, argv);
  return failed == 0 ? 0 : 1;
}
#include "test_modbus_backend.moc"
