#include "engine/io/output_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "engine/io/results_error.hpp"

namespace isac::io {

namespace {

// The pid a holder wrote into the lock file, for the message ("" if unknown).
std::string holder_of(int fd) {
  char text[32] = {};
  const ssize_t n = pread(fd, text, sizeof text - 1, 0);
  if (n <= 0) return "";
  std::string pid(text, static_cast<std::size_t>(n));
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid.find_first_not_of("0123456789") == std::string::npos ? pid : "";
}

// Whether `fd` still is the file named `path`: a holder that finished
// unlinks the lock file, and a lock taken on the unlinked inode guards
// nothing, so the caller then retries on the new file.
bool still_named(int fd, const std::string& path) {
  struct stat held {};
  struct stat named {};
  if (fstat(fd, &held) != 0 || stat(path.c_str(), &named) != 0) return false;
  return held.st_dev == named.st_dev && held.st_ino == named.st_ino;
}

}  // namespace

OutputLock OutputLock::acquire(const std::string& path) {
  const std::string name = lock_path(path);
  for (int attempt = 0; attempt < 100; ++attempt) {
    // Never through a symbolic link: the pid written below would truncate
    // whatever file it points to. O_NONBLOCK keeps a FIFO from hanging us.
    const int fd = open(name.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK, 0644);
    if (fd < 0 && errno == ELOOP) {
      throw ResultsFileError(path, "cannot be locked: " + name +
                                       " is a symbolic link; remove it (isac never follows one)");
    }
    if (fd < 0) {
      throw ResultsFileError(path, "cannot be locked: " + name + ": " + std::strerror(errno));
    }
    struct stat info {};
    if (fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
      close(fd);
      throw ResultsFileError(path, "cannot be locked: " + name + " is not a regular file");
    }
    if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      const std::string pid = holder_of(fd);
      close(fd);
      if (error == EWOULDBLOCK) {
        throw ResultsFileError(path, "is being written by another isac run" +
                                         (pid.empty() ? std::string() : " (pid " + pid + ")") +
                                         "; wait for it to finish or stop it first");
      }
      throw ResultsFileError(path, "cannot be locked: " + name + ": " + std::strerror(error));
    }
    if (!still_named(fd, name)) {
      close(fd);
      continue;
    }
    const std::string pid = std::to_string(getpid()) + "\n";
    if (ftruncate(fd, 0) != 0 || pwrite(fd, pid.data(), pid.size(), 0) < 0) {
      // The pid is only for messages; the lock holds without it.
    }
    return OutputLock(fd, name);
  }
  throw ResultsFileError(path, "cannot be locked: " + name + " keeps being replaced");
}

OutputLock::OutputLock(OutputLock&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)), lock_path_(std::move(other.lock_path_)) {}

OutputLock& OutputLock::operator=(OutputLock&& other) noexcept {
  if (this != &other) {
    release();
    fd_ = std::exchange(other.fd_, -1);
    lock_path_ = std::move(other.lock_path_);
  }
  return *this;
}

OutputLock::~OutputLock() {
  release();
}

void OutputLock::release() noexcept {
  if (fd_ < 0) return;
  // Unlinked while still held, so a waiting process that opened the old
  // inode notices (still_named) and retries instead of sharing it.
  unlink(lock_path_.c_str());
  close(std::exchange(fd_, -1));
}

}  // namespace isac::io
