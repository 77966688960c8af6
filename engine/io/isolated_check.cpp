#include "engine/io/isolated_check.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <new>
#include <stdexcept>
#include <system_error>

#include "engine/io/results_error.hpp"
#include "engine/io/unique_fd.hpp"

namespace isac::io {

namespace {

// The child's verdict, the first byte it writes; a message may follow.
constexpr char kPassed = 'P';
constexpr char kRefused = 'R';      // std::invalid_argument: the message follows
constexpr char kOutOfMemory = 'M';  // std::bad_alloc under the address-space limit
constexpr char kFailed = 'E';       // another exception: the message follows

// A verdict is one line; anything longer than this was not written by a check.
constexpr std::size_t kMostVerdictBytes = 64 << 10;

constexpr std::uint64_t kMiB = 1 << 20;

// What the process maps now (text, heap, thread stacks, a sanitizer's
// shadow): the child starts with all of it, so its limit is counted on top.
std::uint64_t mapped_bytes() {
  std::FILE* statm = std::fopen("/proc/self/statm", "r");
  if (!statm) return 0;
  unsigned long long pages = 0;
  if (std::fscanf(statm, "%llu", &pages) != 1) pages = 0;
  std::fclose(statm);
  return pages * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
}

void lower_limit(int resource, rlim_t soft, rlim_t hard) {
  rlimit current{};
  if (getrlimit(resource, &current) != 0) return;
  // An unprivileged process may only lower its hard limit.
  const rlimit wanted{std::min(soft, current.rlim_max), std::min(hard, current.rlim_max)};
  setrlimit(resource, &wanted);
}

void write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
}

// Runs in the child and never returns: _exit, not exit, so that nothing of
// the parent's (HDF5's open files, stdio buffers, atexit handlers, a leak
// checker) runs a second time here.
[[noreturn]] void run_child(int verdict_fd, std::uint64_t address_space,
                            const IsolationLimits& limits, const std::function<void()>& check) {
  // A handler the parent installed for a crash (a sanitizer's, which reports
  // and exits) would hide the signal that is the verdict.
  for (const int crash : {SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT}) ::signal(crash, SIG_DFL);
  prctl(PR_SET_DUMPABLE, 0);  // no core, even where core_pattern is a pipe
  lower_limit(RLIMIT_CORE, 0, 0);
  lower_limit(RLIMIT_CPU, limits.cpu_seconds, limits.cpu_seconds + 1);
  if (address_space > 0) lower_limit(RLIMIT_AS, address_space, address_space);
  // libhdf5 and the C library print their own reports of a damaged file
  // (glibc's "corrupted size" before it aborts): the verdict is the one line.
  const int null = ::open("/dev/null", O_RDWR | O_CLOEXEC);
  if (null >= 0) {
    for (int fd = 0; fd <= 2; ++fd) dup2(null, fd);
  }
  // Written inside each handler: what() dies with the exception.
  const auto report = [verdict_fd](char verdict, const char* message) {
    write_all(verdict_fd, &verdict, 1);
    write_all(verdict_fd, message, std::strlen(message));
  };
  try {
    check();
    report(kPassed, "");
  } catch (const std::bad_alloc&) {
    report(kOutOfMemory, "");
  } catch (const std::invalid_argument& e) {
    report(kRefused, e.what());
  } catch (const std::exception& e) {
    report(kFailed, e.what());
  } catch (...) {
    report(kFailed, "an exception that is not a std::exception");
  }
  _exit(0);
}

// Everything the child wrote until it closed the pipe, or until the wall-time
// limit, when the child is killed and `timed_out` set.
std::string read_verdict(int fd, pid_t child, unsigned wall_seconds, bool& timed_out) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point deadline = Clock::now() + std::chrono::seconds(wall_seconds);
  std::string bytes;
  char buffer[4096];
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    pollfd p{fd, POLLIN, 0};
    const int ready = left > 0 ? ::poll(&p, 1, static_cast<int>(left)) : 0;
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) {
      timed_out = true;
      ::kill(child, SIGKILL);
      return bytes;
    }
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return bytes;
    if (bytes.size() < kMostVerdictBytes) bytes.append(buffer, static_cast<std::size_t>(n));
  }
}

struct ChildEnd {
  int status = 0;
  double cpu_seconds = 0;
  bool reaped = false;  // false where SIGCHLD is ignored and the kernel reaped it
};

ChildEnd wait_for(pid_t child) {
  ChildEnd end;
  rusage usage{};
  pid_t got;
  while ((got = ::wait4(child, &end.status, 0, &usage)) < 0 && errno == EINTR) {
  }
  end.reaped = got == child;
  end.cpu_seconds = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                    1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  return end;
}

[[noreturn]] void throw_damage(const std::string& path, const std::string& problem) {
  throw ResultsFileError(path, "is damaged: " + problem);
}

}  // namespace

IsolationLimits limits_for_file(std::uint64_t file_bytes) {
  IsolationLimits limits;
  // Reading the metadata and the validated per-job columns of a file takes
  // a fraction of its size (docs/performance.md); a damaged size asks for
  // terabytes.
  limits.memory_bytes = 1024 * kMiB + 2 * file_bytes;
  const auto gib = static_cast<unsigned>(file_bytes >> 30);
  limits.cpu_seconds = 60 + 60 * gib;
  limits.wall_seconds = 2 * limits.cpu_seconds;
  return limits;
}

void run_isolated(const std::string& path, const IsolationLimits& limits,
                  const std::function<void()>& check) {
  int ends[2];
  if (::pipe2(ends, O_CLOEXEC) != 0) {
    throw std::system_error(errno, std::generic_category(), path + ": cannot check it: pipe");
  }
  UniqueFd read_end(ends[0]);
  UniqueFd write_end(ends[1]);
  const std::uint64_t mapped = mapped_bytes();
  const std::uint64_t address_space = mapped > 0 ? mapped + limits.memory_bytes : 0;
  std::fflush(nullptr);  // nothing buffered is lost, and nothing is written twice
  const pid_t child = ::fork();
  if (child < 0) {
    throw std::system_error(errno, std::generic_category(), path + ": cannot check it: fork");
  }
  if (child == 0) {
    read_end.reset();
    run_child(write_end.get(), address_space, limits, check);
  }
  write_end.reset();  // so that the child's exit is an end-of-file here
  bool timed_out = false;
  const std::string verdict = read_verdict(read_end.get(), child, limits.wall_seconds, timed_out);
  const ChildEnd end = wait_for(child);
  if (timed_out) {
    throw_damage(path,
                 "reading it did not finish in " + std::to_string(limits.wall_seconds) + " s");
  }
  if (end.reaped && WIFSIGNALED(end.status)) {
    const int signal = WTERMSIG(end.status);
    if (signal == SIGXCPU || (signal == SIGKILL && end.cpu_seconds >= limits.cpu_seconds)) {
      throw_damage(path,
                   "reading it took over " + std::to_string(limits.cpu_seconds) + " s of CPU");
    }
    throw_damage(path, std::string("reading it killed the check (signal ") +
                           std::to_string(signal) + ", " + strsignal(signal) + ")");
  }
  if (verdict.empty()) {
    const int code = end.reaped && WIFEXITED(end.status) ? WEXITSTATUS(end.status) : -1;
    throw_damage(path,
                 "reading it ended without a verdict (exit status " + std::to_string(code) + ")");
  }
  const std::string message = verdict.substr(1);
  switch (verdict[0]) {
    case kPassed:
      return;
    case kRefused:
      // The reader's refusals name the file: keep their type, so that
      // callers (the Python module) tell a results file's refusal apart.
      if (message.rfind(path + ": ", 0) == 0)
        throw ResultsFileError(path, message.substr(path.size() + 2));
      throw std::invalid_argument(message);
    case kOutOfMemory:
      throw_damage(path, "reading it needs over " + std::to_string(limits.memory_bytes / kMiB) +
                             " MiB of memory");
    default:
      throw std::runtime_error(message);
  }
}

}  // namespace isac::io
