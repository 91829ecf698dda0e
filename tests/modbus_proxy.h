#pragma once
// A logging Modbus TCP proxy for the safe-stop tests (issue 17), on loopback: it sits between a
// client (the CLI, the workbench) and the virtual rig, forwards every frame, and logs every
// write request the device received, so that a test reads what the device was last told,
// whatever the client believes it sent. Faults are injected on request: the client's connection
// dropped with the device still alive, a device that stops answering (requests still reach it,
// replies are swallowed), and an exception reply in place of the next command write.
//
// It runs on a thread of its own with its own event loop, so that the test's thread may block
// in QProcess::waitFor... while the proxy keeps forwarding.

#include <QByteArray>
#include <QElapsedTimer>
#include <QHostAddress>
#include <QList>
#include <QObject>
#include <QPointer>
#include <QTcpServer>
#include <QTcpSocket>
#include <QThread>
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

namespace airmotor::test {

class ModbusProxy {
 public:
  /// One write request as the device received it: a holding register (function 6 or 16) or a
  /// coil (5 or 15) write, `values` from `address` on.
  struct Write {
    qint64 atMs = 0;  ///< since start()
    int connection = 0;
    bool coils = false;
    int address = 0;
    std::vector<int> values;
  };

  ~ModbusProxy() { stop(); }

  /// Listens on a free loopback port and forwards to 127.0.0.1:`devicePort`; empty when that
  /// worked, else why not.
  QString start(int devicePort) {
    devicePort_ = devicePort;
    clock_.start();
    thread_ = std::make_unique<QThread>();
    thread_->start();
    context_ = new QObject;
    context_->moveToThread(thread_.get());
    QString why;
    QMetaObject::invokeMethod(
        context_,
        [this, &why] {
          server_ = new QTcpServer(context_);
          if (!server_->listen(QHostAddress::LocalHost, 0)) {
            why = server_->errorString();
            return;
          }
          port_ = server_->serverPort();
          QObject::connect(server_, &QTcpServer::newConnection, context_, [this] { accept(); });
        },
        Qt::BlockingQueuedConnection);
    return why;
  }
  void stop() {
    if (!thread_) return;
    QMetaObject::invokeMethod(
        context_, [this] { delete context_; }, Qt::BlockingQueuedConnection);
    thread_->quit();
    thread_->wait();
    thread_.reset();
  }

  int port() const { return port_; }
  QString uri() const { return QStringLiteral("modbus-tcp://127.0.0.1:%1").arg(port_); }
  qint64 elapsedMs() const { return clock_.elapsed(); }

  /// Drops every client connection now (an abort: RST), and its connection to the device; the
  /// proxy keeps listening, so a client that connects again reaches the device.
  void dropClients() {
    QMetaObject::invokeMethod(
        context_,
        [this] {
          for (Pair& p : pairs_) {
            if (p.client) p.client->abort();
            if (p.device) p.device->abort();
          }
        },
        Qt::BlockingQueuedConnection);
  }
  /// From now on the device's replies are swallowed (its requests still reach it).
  void stallReplies() { stalled_ = true; }
  /// The next write of the holding register `address` does not reach the device: the client gets
  /// exception 4 (server device failure) instead.
  void failNextWriteOf(int address) {
    std::lock_guard lock(mutex_);
    failAddress_ = address;
  }

  int connections() const {
    std::lock_guard lock(mutex_);
    return connections_;
  }
  std::vector<Write> writes() const {
    std::lock_guard lock(mutex_);
    return writes_;
  }
  /// The last value the device received for holding register `address`, and when.
  std::optional<Write> lastRegisterWrite(int address) const {
    std::lock_guard lock(mutex_);
    for (auto it = writes_.rbegin(); it != writes_.rend(); ++it)
      if (!it->coils && it->address == address && !it->values.empty()) return *it;
    return std::nullopt;
  }

 private:
  struct Pair {
    QPointer<QTcpSocket> client;
    QPointer<QTcpSocket> device;
    QByteArray fromClient;  ///< bytes not yet a whole frame
    QByteArray pending;     ///< whole frames waiting for the device connection
    int id = 0;
  };

  void accept() {
    while (QTcpSocket* client = server_->nextPendingConnection()) {
      auto* device = new QTcpSocket(context_);
      int id = 0;
      {
        std::lock_guard lock(mutex_);
        id = ++connections_;
      }
      pairs_.push_back(Pair{client, device, {}, {}, id});
      const std::size_t index = pairs_.size() - 1;
      QObject::connect(device, &QTcpSocket::connected, context_, [this, index] {
        Pair& p = pairs_[index];
        if (p.device && !p.pending.isEmpty()) p.device->write(p.pending);
        p.pending.clear();
      });
      QObject::connect(device, &QTcpSocket::readyRead, context_, [this, index] {
        Pair& p = pairs_[index];
        const QByteArray reply = p.device->readAll();
        if (!stalled_ && p.client) p.client->write(reply);
      });
      QObject::connect(client, &QTcpSocket::readyRead, context_,
                       [this, index] { takeFromClient(index); });
      QObject::connect(client, &QTcpSocket::disconnected, context_, [this, index] {
        if (pairs_[index].device) pairs_[index].device->disconnectFromHost();
      });
      QObject::connect(device, &QTcpSocket::disconnected, context_, [this, index] {
        if (pairs_[index].client) pairs_[index].client->disconnectFromHost();
      });
      device->connectToHost(QHostAddress::LocalHost, quint16(devicePort_));
    }
  }

  static int word(const QByteArray& b, int at) {
    return (int(static_cast<unsigned char>(b[at])) << 8) |
           int(static_cast<unsigned char>(b[at + 1]));
  }

  // Whole MBAP frames from the client: logged (writes), then forwarded, or answered here.
  void takeFromClient(std::size_t index) {
    Pair& p = pairs_[index];
    p.fromClient += p.client->readAll();
    while (p.fromClient.size() >= 8) {
      const int length = word(p.fromClient, 4);  // unit id + PDU
      if (p.fromClient.size() < 6 + length) break;
      const QByteArray frame = p.fromClient.left(6 + length);
      p.fromClient.remove(0, 6 + length);
      const QByteArray pdu = frame.mid(7);
      if (answeredHere(p, frame, pdu)) continue;
      log(p.id, pdu);
      if (p.device && p.device->state() == QAbstractSocket::ConnectedState)
        p.device->write(frame);
      else
        p.pending += frame;
    }
  }

  bool answeredHere(Pair& p, const QByteArray& frame, const QByteArray& pdu) {
    const int fc = pdu.isEmpty() ? 0 : int(static_cast<unsigned char>(pdu[0]));
    if ((fc != 6 && fc != 16) || pdu.size() < 5) return false;
    {
      std::lock_guard lock(mutex_);
      if (!failAddress_ || *failAddress_ != word(pdu, 1)) return false;
      failAddress_.reset();
    }
    QByteArray reply = frame.left(4);  // transaction and protocol ids
    reply.append(char(0)).append(char(3)).append(frame[6]);
    reply.append(char(0x80 | fc)).append(char(4));
    if (p.client) p.client->write(reply);
    return true;
  }

  void log(int connection, const QByteArray& pdu) {
    if (pdu.size() < 5) return;
    const int fc = int(static_cast<unsigned char>(pdu[0]));
    Write w;
    w.atMs = clock_.elapsed();
    w.connection = connection;
    w.address = word(pdu, 1);
    if (fc == 6) {
      w.values.push_back(int(qint16(word(pdu, 3))));  // signed: the rig's command register
    } else if (fc == 16 && pdu.size() >= 6) {
      const int count = word(pdu, 3);
      for (int i = 0; i < count && 6 + 2 * i + 1 < pdu.size(); ++i)
        w.values.push_back(int(qint16(word(pdu, 6 + 2 * i))));
    } else if (fc == 5) {
      w.coils = true;
      w.values.push_back(word(pdu, 3) == 0xFF00 ? 1 : 0);
    } else if (fc == 15 && pdu.size() >= 6) {
      w.coils = true;
      const int count = word(pdu, 3);
      for (int i = 0; i < count && 6 + i / 8 < pdu.size(); ++i)
        w.values.push_back((int(static_cast<unsigned char>(pdu[6 + i / 8])) >> (i % 8)) & 1);
    } else {
      return;
    }
    std::lock_guard lock(mutex_);
    writes_.push_back(std::move(w));
  }

  int devicePort_ = 0;
  int port_ = 0;
  QElapsedTimer clock_;
  std::unique_ptr<QThread> thread_;
  QObject* context_ = nullptr;    // lives in thread_; owns the server and the sockets
  QTcpServer* server_ = nullptr;  // proxy thread only
  std::vector<Pair> pairs_;       // proxy thread only
  std::atomic<bool> stalled_{false};
  mutable std::mutex mutex_;
  int connections_ = 0;             // guarded by mutex_
  std::vector<Write> writes_;       // guarded by mutex_
  std::optional<int> failAddress_;  // guarded by mutex_
};

}  // namespace airmotor::test
