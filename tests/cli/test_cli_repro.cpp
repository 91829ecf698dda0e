// Issue 17, item 3: every malformed file of ../shared/repro (tests/repro_cases.h) run through
// the command its README names is refused -- exit code 1, one line naming the file and the
// field -- in well under a second of processor time and without a large allocation: the
// command runs under a 1 GB address-space limit and its peak resident memory (its children's
// included) must stay below 100 MB. Under the sanitizers, whose shadow memory and slowness
// make both bounds meaningless, only the exit code and the message are checked.
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>
#include <chrono>
#include <iterator>
#include <set>
#include <thread>
#include <vector>

#include "cli_runner.h"
#include "repro_cases.h"

using namespace airmotor::test;

namespace {

constexpr long kMaxRssKb = 100 * 1024;             // 100 MB
constexpr rlim_t kAddressSpace = rlim_t(1) << 30;  // 1 GB
constexpr double kMaxCpuSeconds = 1.0;             // "refused within a second"
constexpr std::chrono::seconds kWallLimit{30};     // a hang, whatever the machine's load

struct Outcome {
  int exitCode = -1;  ///< -1 when it did not exit (a signal, or killed at kWallLimit)
  int signal = 0;
  bool killed = false;
  double cpuSeconds = 0.0;  ///< user + system, its children included
  long maxRssKb = 0;        ///< peak resident set, its children included
  QByteArray err;
};

// Runs `airmotor ARGS` in a child of its own, stdout and stderr into files of `dir`, and waits
// for it with wait4() for its resource usage.
Outcome runLimited(const QStringList& args, const QString& dir) {
  std::vector<QByteArray> storage{QByteArray(AIRMOTOR_CLI)};
  for (const QString& a : args)
    storage.push_back(QFile::encodeName(a));
  std::vector<char*> argv;
  for (QByteArray& a : storage)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  const QByteArray outPath = QFile::encodeName(dir + "/stdout.txt");
  const QByteArray errPath = QFile::encodeName(dir + "/stderr.txt");

  const pid_t pid = fork();
  if (pid == 0) {
    const int out = open(outPath.constData(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = open(errPath.constData(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out < 0 || err < 0) _exit(126);
    dup2(out, STDOUT_FILENO);
    dup2(err, STDERR_FILENO);
    if (!kSanitized) {
      const rlimit limit{kAddressSpace, kAddressSpace};
      setrlimit(RLIMIT_AS, &limit);
    }
    execv(argv[0], argv.data());
    _exit(127);
  }
  Outcome o;
  if (pid < 0) return o;
  const auto deadline = std::chrono::steady_clock::now() + kWallLimit;
  int status = 0;
  rusage usage{};
  while (wait4(pid, &status, WNOHANG, &usage) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      wait4(pid, &status, 0, &usage);
      o.killed = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  if (WIFEXITED(status)) o.exitCode = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) o.signal = WTERMSIG(status);
  o.cpuSeconds = double(usage.ru_utime.tv_sec) + 1e-6 * double(usage.ru_utime.tv_usec) +
                 double(usage.ru_stime.tv_sec) + 1e-6 * double(usage.ru_stime.tv_usec);
  o.maxRssKb = usage.ru_maxrss;
  QFile err(dir + "/stderr.txt");
  if (err.open(QIODevice::ReadOnly)) o.err = err.readAll();
  return o;
}

}  // namespace

class TestCliRepro : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(work_.isValid());
    record_ = work_.filePath("record.csv");
    model_ = work_.filePath("arx.json");
    const Run acquired = acquireStudyRecord(record_, "30");
    QVERIFY2(acquired.exitCode == 0, acquired.err.constData());
    const Run trained = runCli({"train", "--data", record_, "--model", "arx", "--out", model_});
    QVERIFY2(trained.exitCode == 0, trained.err.constData());
  }

  // Every file of the folder has its row: a new reproducer cannot go untested.
  void everyFileHasARow() {
    const QStringList files =
        QDir(QStringLiteral(AIRMOTOR_SHARED_REPRO))
            .entryList({"*.json", "*.fis", "*.mat", "*.airmotor"}, QDir::Files);
    QVERIFY(!files.isEmpty());
    std::set<QString> rows;
    for (const ReproCase& c : kReproCases)
      rows.insert(QString::fromLatin1(c.file));
    QCOMPARE(QStringList(rows.begin(), rows.end()), files);
  }

  void refusedQuicklyAndSmall_data() {
    QTest::addColumn<int>("row");
    for (int i = 0; i < int(std::size(kReproCases)); ++i)
      QTest::newRow(kReproCases[i].file) << i;
  }
  void refusedQuicklyAndSmall() {
    QFETCH(int, row);
    const ReproCase& c = kReproCases[row];
    QTemporaryDir dir;
    QString file = reproFile(c.file);
    const QString out = dir.filePath("out");
    const QStringList loop = {"--kp", "-1",         "--ki", "-2",    "--setpoint",
                              "200",  "--duration", "10",   "--out", out + ".csv"};
    QStringList args;
    switch (c.run) {
      case ReproRun::Validate:
        args = {"validate", "--model", file, "--data", record_};
        break;
      case ReproRun::ValidateData:
        args = {"validate", "--model", model_, "--data", file};
        break;
      case ReproRun::Control:
        args = QStringList{"control", "--plant", file} + loop;
        break;
      case ReproRun::ControlFis:
        args = QStringList{"control", "--plant", file, "--ts", "0.055"} + loop;
        break;
      case ReproRun::ControlSim:
        args = QStringList{"control", "--plant", "sim:" + file} + loop;
        break;
      case ReproRun::ExportC:
        args = {"export", "--model", file, "--c", out + ".h"};
        break;
      case ReproRun::ExportMat:
        args = {"export", "--data", file, "--mat", out + ".mat"};
        break;
      case ReproRun::AcquireSim:
        args = {"acquire", "--plant",    "sim:" + file, "--signal", "prbs",      "--ts",
                "0.055",   "--duration", "10",          "--out",    out + ".csv"};
        break;
      case ReproRun::AcquireRig:
        // Port 1: nothing listens; the profile must be refused before any connection.
        args = {"acquire", "--backend", "modbus-tcp://127.0.0.1:1",
                "--rig",   file,        "--signal",
                "prbs",    "--min",     "-850",
                "--max",   "-650",      "--duration",
                "5",       "--out",     out + ".csv"};
        break;
      case ReproRun::AcquireProject: {
        // Appended to, so a writable copy (in the test's temporary folder, not the repository).
        const QString copy = dir.filePath(QString::fromLatin1(c.file));
        QVERIFY(QFile::copy(file, copy));
        QVERIFY(QFile::setPermissions(copy, QFile::ReadOwner | QFile::WriteOwner));
        file = copy;
        args = {"acquire", "--plant",    "sim:low", "--signal", "prbs", "--ts",
                "0.055",   "--duration", "1",       "--out",    file};
        break;
      }
    }
    const Outcome o = runLimited(args, dir.path());
    const QString err = QString::fromUtf8(o.err);
    qInfo("exit %d, %.3f s processor, %ld kB resident: %s", o.exitCode, o.cpuSeconds, o.maxRssKb,
          qPrintable(err.trimmed()));
    QVERIFY2(!o.killed, qPrintable("still running after 30 s: " + args.join(' ')));
    QVERIFY2(o.signal == 0, qPrintable(QStringLiteral("signal %1: %2").arg(o.signal).arg(err)));
    QVERIFY2(o.exitCode == c.exitCode, qPrintable(QStringLiteral("exit code %1, expected %2: %3")
                                                      .arg(o.exitCode)
                                                      .arg(c.exitCode)
                                                      .arg(err)));
    if (c.exitCode != 0) {
      QCOMPARE(err.count('\n'), 1);  // one line
      QVERIFY2(err.contains(file), qPrintable(err));
      QVERIFY2(err.contains(QString::fromLatin1(c.field)), qPrintable(err));
    }
    if (!kSanitized) {
      QVERIFY2(o.cpuSeconds < kMaxCpuSeconds,
               qPrintable(QStringLiteral("%1 s of processor time").arg(o.cpuSeconds)));
      QVERIFY2(o.maxRssKb < kMaxRssKb,
               qPrintable(QStringLiteral("%1 kB resident").arg(o.maxRssKb)));
    }
  }

 private:
  QTemporaryDir work_;
  QString record_, model_;
};

QTEST_GUILESS_MAIN(TestCliRepro)
#include "test_cli_repro.moc"
