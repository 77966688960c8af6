#include "engine/io/output_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

namespace isac::io {

namespace fs = std::filesystem;

namespace {

void check_output_path(const std::string& path, const std::string& input) {
  if (path.empty()) throw OutputFileError(path, "is not a file name (the output path is empty)");
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw OutputFileError(path, "is a directory");
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    throw OutputFileError(path,
                          "cannot be created: directory " + parent.string() + " does not exist");
  }
  if (!input.empty() && fs::exists(path, ec) && fs::equivalent(path, input, ec)) {
    throw OutputFileError(path, "is the input file " + input + "; choose another output");
  }
}

// Removes the temporary unless it was renamed into place.
class Temporary {
 public:
  explicit Temporary(const std::string& path) : name_(path + ".XXXXXX") {
    std::vector<char> pattern(name_.begin(), name_.end());
    pattern.push_back('\0');
    const int fd = mkstemp(pattern.data());
    if (fd < 0) {
      throw OutputFileError(path, std::string("cannot be created: ") + std::strerror(errno));
    }
    close(fd);
    name_.assign(pattern.data());
  }
  ~Temporary() {
    if (!kept_) unlink(name_.c_str());
  }
  Temporary(const Temporary&) = delete;
  Temporary& operator=(const Temporary&) = delete;

  const std::string& name() const { return name_; }
  void keep() { kept_ = true; }

 private:
  std::string name_;
  bool kept_ = false;
};

}  // namespace

void write_output_file(const std::string& path, const std::function<void(std::ostream&)>& write,
                       const std::string& input) {
  check_output_path(path, input);
  Temporary temporary(path);
  {
    std::ofstream out(temporary.name(), std::ios::binary | std::ios::trunc);
    write(out);
    out.close();
    if (!out) throw OutputFileError(path, "could not be written completely (is the disk full?)");
  }
  // mkstemp makes the file 0600; an output is as readable as any other.
  const mode_t mask = umask(0);
  umask(mask);
  chmod(temporary.name().c_str(), 0666 & ~mask);
  if (std::rename(temporary.name().c_str(), path.c_str()) != 0) {
    throw OutputFileError(path, std::string("cannot be written: ") + std::strerror(errno));
  }
  temporary.keep();
}

}  // namespace isac::io
