// MATLAB 7.3 files (HDF5) read in a child process (mat_detail.h, issue 17). libhdf5 trusts the
// file's structure: a damaged file crashes it (H5HG_read on a flipped heap address) or sends it
// round a loop for ever, and no check short of a second HDF5 implementation rules that out
// beforehand. So the file is converted to version 5 by a forked child under a processor-time
// and a memory limit, and the workbench reads the copy; whatever the child does to itself, the
// caller gets a message.
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <QFile>
#include <QFileInfo>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>

#include "common/numbers.h"
#include "io/mat_detail.h"

namespace airmotor::mat_detail {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;  // ASan's shadow memory is beyond any address-space limit
#else
constexpr bool kSanitized = false;
#endif

// Exit codes of the child besides 0 (converted).
constexpr int kCannotOpen = 3;
constexpr int kCannotCreate = 4;
constexpr int kMatioFailed = 5;

// The child's matio errors, for the pipe to the parent.
char childMessage[512];

void keepChildError(int level, char* message) {
  if ((level & (MATIO_LOG_LEVEL_ERROR | MATIO_LOG_LEVEL_CRITICAL)) && message && !childMessage[0])
    std::snprintf(childMessage, sizeof childMessage, "%s", message);
}

// The process's address space now, bytes (0 when it cannot be told).
std::uint64_t addressSpace() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  unsigned long long pages = 0;
  const int read = std::fscanf(f, "%llu", &pages);
  std::fclose(f);
  return read == 1 ? pages * std::uint64_t(sysconf(_SC_PAGESIZE)) : 0;
}

// The child: converts `in` to a version 5 file `out`, variable by variable, and exits. Only
// matio and plain system calls from here: the parent's other threads do not exist in it.
[[noreturn]] void convertInChild(const char* in, const char* out, int pipe, double cpuSeconds,
                                 std::uint64_t memoryLimit) {
  const int devNull = open("/dev/null", O_WRONLY);
  if (devNull >= 0) {
    dup2(devNull, STDOUT_FILENO);
    dup2(devNull, STDERR_FILENO);
  }
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  signal(SIGPROF, SIG_DFL);
  const rlimit noCore{0, 0};
  setrlimit(RLIMIT_CORE, &noCore);
  if (memoryLimit > 0) {
    const rlimit memory{memoryLimit, memoryLimit};
    setrlimit(RLIMIT_AS, &memory);
  }
  itimerval timer{};
  timer.it_value.tv_sec = static_cast<time_t>(cpuSeconds);
  timer.it_value.tv_usec =
      static_cast<suseconds_t>((cpuSeconds - double(timer.it_value.tv_sec)) * 1e6);
  setitimer(ITIMER_PROF, &timer, nullptr);

  childMessage[0] = '\0';
  Mat_LogInitFunc("airmotor", &keepChildError);
  mat_t* source = Mat_Open(in, MAT_ACC_RDONLY);
  if (!source || Mat_GetVersion(source) != MAT_FT_MAT73) _exit(kCannotOpen);
  mat_t* copy = Mat_CreateVer(out, nullptr, MAT_FT_MAT5);
  if (!copy) _exit(kCannotCreate);
  while (matvar_t* var = Mat_VarReadNext(source)) {
    // A variable version 5 cannot hold (a function handle, say) is left out, as if absent.
    if (Mat_VarWrite(copy, var, MAT_COMPRESSION_NONE) != 0) childMessage[0] = '\0';
    Mat_VarFree(var);
  }
  Mat_Close(copy);
  Mat_Close(source);
  if (childMessage[0]) {
    const ssize_t written = write(pipe, childMessage, std::strlen(childMessage));
    (void)written;
    _exit(kMatioFailed);
  }
  _exit(0);
}

}  // namespace

Status convertV73(const QString& path, const std::string& file, const QString& out) {
  const QByteArray in = QFile::encodeName(path);
  const QByteArray to = QFile::encodeName(out);
  const auto size = static_cast<double>(QFileInfo(path).size());
  // A quarter of a second of processor time and 1 s per 2 MB of file: a small file reads in
  // 20 ms, libhdf5 reads and inflates at well over 100 MB/s, so a compressed file up to 50
  // times its size in data reads within it, while a damaged one that loops is ended well within
  // a second. Memory: 512 MB and 32 times the file's size beyond what the process has.
  const double cpuSeconds = 0.25 + size / 2e6;
  const std::uint64_t base = kSanitized ? 0 : addressSpace();
  const std::uint64_t memoryLimit =
      base == 0 ? 0 : base + (std::uint64_t(512) << 20) + 32 * static_cast<std::uint64_t>(size);
  int pipes[2];
  if (pipe(pipes) != 0) return Error{cat({file, ": cannot read a MATLAB 7.3 file: no pipe"})};
  const pid_t child = fork();
  if (child < 0) {
    close(pipes[0]);
    close(pipes[1]);
    return Error{cat({file, ": cannot read a MATLAB 7.3 file: cannot start its reader"})};
  }
  if (child == 0) {
    close(pipes[0]);
    convertInChild(in.constData(), to.constData(), pipes[1], cpuSeconds, memoryLimit);
  }
  close(pipes[1]);
  // A child that waits on something for ever (a lock another thread held at the fork) is ended
  // too, long after its processor time would have been.
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(10.0 + 10.0 * cpuSeconds);
  int status = 0;
  bool killed = false;
  for (;;) {
    const pid_t done = waitpid(child, &status, WNOHANG);
    if (done == child) break;
    if (done < 0 && errno != EINTR) {  // reaped by someone else: its outcome is unknown
      close(pipes[0]);
      return Error{cat({file, ": MATLAB 7.3 (HDF5) file: its reader was lost"})};
    }
    if (std::chrono::steady_clock::now() > deadline) {
      kill(child, SIGKILL);
      waitpid(child, &status, 0);
      killed = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  char message[sizeof childMessage] = {};
  const ssize_t got = read(pipes[0], message, sizeof message - 1);
  close(pipes[0]);
  const std::string said =
      got > 0 ? oneLine(std::string_view(message, std::size_t(got))) : std::string();

  const std::string what = cat({file, ": MATLAB 7.3 (HDF5) file: "});
  if (WIFEXITED(status)) {
    switch (WEXITSTATUS(status)) {
      case 0:
        return {};
      case kCannotOpen:
        return Error{cat({what, "the HDF5 library cannot open it; the file is damaged"})};
      case kCannotCreate:
        return Error{cat({what, "cannot write its version 5 copy ", out.toStdString()})};
      case kMatioFailed:
        return Error{cat({what, "its variables cannot be read (", said, "); the file is damaged"})};
      default:
        break;
    }
    return Error{cat({what, "its reader failed (exit code ", std::to_string(WEXITSTATUS(status)),
                      "); the file is damaged"})};
  }
  const int sig = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  if (killed)
    return Error{cat({what, "reading it did not end within ",
                      roundedNumber(10.0 + 10.0 * cpuSeconds, 3), " s; the file is damaged"})};
  if (sig == SIGPROF || sig == SIGXCPU)
    return Error{cat({what, "reading it took more than ", roundedNumber(cpuSeconds, 3),
                      " s of processor time (its HDF5 structure loops); the file is damaged"})};
  return Error{cat({what, "the HDF5 library crashed reading it (signal ", std::to_string(sig), ", ",
                    strsignal(sig), "); the file is damaged"})};
}

}  // namespace airmotor::mat_detail
