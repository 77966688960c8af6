#pragma once
// An exclusive lock on a results file path, held by every writer from before
// the file is created (or replaced with --force, or resumed) until it is
// closed, so that two runs on one output cannot both write it. The lock is
// flock(2) on "<path>.isac-lock": the kernel releases it when its holder dies,
// even by kill -9, so a stale lock file never blocks a later run.
#include <string>

namespace isac::io {

class OutputLock {
 public:
  OutputLock() = default;
  // Takes the lock without waiting; throws ResultsFileError naming `path`
  // when another process holds it or the lock file cannot be made.
  static OutputLock acquire(const std::string& path);

  OutputLock(OutputLock&& other) noexcept;
  OutputLock& operator=(OutputLock&& other) noexcept;
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  ~OutputLock();

  bool held() const { return fd_ >= 0; }
  static std::string lock_path(const std::string& path) { return path + ".isac-lock"; }

 private:
  OutputLock(int fd, std::string lock_path) : fd_(fd), lock_path_(std::move(lock_path)) {}
  void release() noexcept;

  int fd_ = -1;
  std::string lock_path_;
};

}  // namespace isac::io
