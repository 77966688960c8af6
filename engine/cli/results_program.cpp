#include "engine/cli/results_program.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>

namespace isac::cli {

namespace {

constexpr const char* kResultsProgram = "isac-results";

}  // namespace

int exec_results_program(char** argv) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  std::string path = kResultsProgram;
  std::string reason;
  if (ec) {
    reason = "cannot find the running isac (/proc/self/exe: " + ec.message() + ")";
  } else {
    path = (self.parent_path() / kResultsProgram).string();
    execv(path.c_str(), argv);
    reason = std::strerror(errno);
  }
  std::cerr << "isac: internal error: cannot run " << path << ": " << reason << "\n";
  return 1;
}

}  // namespace isac::cli
