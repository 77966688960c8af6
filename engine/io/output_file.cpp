#include "engine/io/output_file.hpp"

#include <sys/stat.h>
#include <unistd.h>
#include <ext/stdio_filebuf.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <ostream>
#include <utility>
#include <vector>

namespace isac::io {

namespace fs = std::filesystem;

namespace {

void check_output_path(const std::string& path, const std::vector<std::string>& inputs) {
  if (path.empty()) throw OutputFileError(path, "is not a file name (the output path is empty)");
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw OutputFileError(path, "is a directory");
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    throw OutputFileError(path,
                          "cannot be created: directory " + parent.string() + " does not exist");
  }
  for (const std::string& input : inputs)
    if (!input.empty() && fs::exists(path, ec) && fs::equivalent(path, input, ec))
      throw OutputFileError(path, "is the input file " + input + "; choose another output");
}

// Removes the temporary unless it was renamed into place. It is written
// through the descriptor mkstemp made (O_EXCL), never reopened by name: a
// symbolic link put in its place meanwhile is not followed.
class Temporary {
 public:
  explicit Temporary(const std::string& path) : name_(path + ".XXXXXX") {
    std::vector<char> pattern(name_.begin(), name_.end());
    pattern.push_back('\0');
    fd_ = mkstemp(pattern.data());
    if (fd_ < 0) {
      throw OutputFileError(path, std::string("cannot be created: ") + std::strerror(errno));
    }
    name_.assign(pattern.data());
    // mkstemp makes the file 0600; an output is as readable as any other.
    const mode_t mask = umask(0);
    umask(mask);
    fchmod(fd_, 0666 & ~mask);
  }
  ~Temporary() {
    if (fd_ >= 0) close(fd_);
    if (!kept_) unlink(name_.c_str());
  }
  Temporary(const Temporary&) = delete;
  Temporary& operator=(const Temporary&) = delete;

  const std::string& name() const { return name_; }
  // The descriptor, handed over to whoever closes it.
  int release() { return std::exchange(fd_, -1); }
  void keep() { kept_ = true; }

 private:
  std::string name_;
  int fd_ = -1;
  bool kept_ = false;
};

}  // namespace

void write_output_file(const std::string& path, const std::function<void(std::ostream&)>& write,
                       const std::string& input) {
  write_output_file(path, write, std::vector<std::string>{input});
}

void write_output_file(const std::string& path, const std::function<void(std::ostream&)>& write,
                       const std::vector<std::string>& inputs) {
  check_output_path(path, inputs);
  Temporary temporary(path);
  {
    __gnu_cxx::stdio_filebuf<char> buffer(temporary.release(), std::ios::out | std::ios::binary);
    std::ostream out(&buffer);
    write(out);
    out.flush();
    const bool closed = buffer.close() != nullptr;
    if (!out || !closed)
      throw OutputFileError(path, "could not be written completely (is the disk full?)");
  }
  if (std::rename(temporary.name().c_str(), path.c_str()) != 0) {
    throw OutputFileError(path, std::string("cannot be written: ") + std::strerror(errno));
  }
  temporary.keep();
}

}  // namespace isac::io
