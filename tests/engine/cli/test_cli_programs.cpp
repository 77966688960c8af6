// The two programs of the command line (engine/CMakeLists.txt): `isac` runs
// the commands that open no results file without HDF5 in the process, and
// hands every other command line to `isac-results` beside it, from any
// working directory, with the same answers.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "tests/engine/cli/cli_support.hpp"

namespace fs = std::filesystem;
using namespace isac::cli::test;

namespace {

const std::string kTiny = std::string(ISAC_DATA_DIR) + "/sdpa/tiny.dat-s";

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The state letter of /proc/PID/stat ('S': asleep, here in the read of stdin).
char process_state(pid_t pid) {
  const std::string stat = text_of("/proc/" + std::to_string(pid) + "/stat");
  const std::size_t paren = stat.rfind(')');
  return paren == std::string::npos || paren + 2 >= stat.size() ? '?' : stat[paren + 2];
}

}  // namespace

TEST_CASE("isac sdp solves with no HDF5 (nor what HDF5 pulls in) mapped in the process") {
  // `isac sdp /dev/stdin` waits in its read of the problem; its mappings are
  // then complete, as everything it loads is loaded before main.
  int in[2];
  int out[2];
  REQUIRE(pipe(in) == 0);
  REQUIRE(pipe(out) == 0);
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    dup2(in[0], STDIN_FILENO);
    dup2(out[1], STDOUT_FILENO);
    close(in[1]);
    close(out[0]);
    execl(ISAC_BINARY, ISAC_BINARY, "sdp", "/dev/stdin", static_cast<char*>(nullptr));
    _exit(127);
  }
  close(in[0]);
  close(out[1]);
  const fs::path binary = fs::canonical(ISAC_BINARY);
  const std::string proc = "/proc/" + std::to_string(pid);
  for (int i = 0; i < 20000; ++i) {
    std::error_code ec;
    if (fs::read_symlink(proc + "/exe", ec) == binary && process_state(pid) == 'S') break;
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
  const std::string maps = text_of(proc + "/maps");
  const std::string problem = text_of(kTiny);
  REQUIRE(write(in[1], problem.data(), problem.size()) == static_cast<ssize_t>(problem.size()));
  close(in[1]);
  std::string printed;
  char buffer[4096];
  for (ssize_t n; (n = read(out[0], buffer, sizeof buffer)) > 0;) printed.append(buffer, n);
  close(out[0]);
  int status = 0;
  waitpid(pid, &status, 0);

  INFO(maps);
  CHECK_FALSE(maps.empty());
  CHECK(maps.find("libhdf5") == std::string::npos);
  CHECK(maps.find("libcurl") == std::string::npos);
  CHECK(maps.find("isac-results") == std::string::npos);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  CHECK(printed.find("/dev/stdin: solved") == 0);
}

TEST_CASE("isac sdp on a file: the tiny problem's optimum, from any working directory") {
  const Output o = run_isac("sdp " + kTiny + " --json", "cd / &&");
  REQUIRE(o.code == 0);
  CHECK(o.out.find("\"status\":\"solved\"") != std::string::npos);
  const std::size_t at = o.out.find("\"objective\":");
  REQUIRE(at != std::string::npos);
  CHECK(std::stod(o.out.substr(at + 12)) == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("isac hands results-file commands and the full help to isac-results beside it") {
  TempDir d;
  // From another working directory, through a symbolic link to isac.
  const std::string link = d.file("isac-link");
  fs::create_symlink(fs::canonical(ISAC_BINARY), link);
  const std::string job =
      d.file("job.toml", "realizations = 2\nseed = 3\nalgorithms = [\"fixed\"]\n");
  const std::string h5 = (d.path / "out.h5").string();
  const std::string in_dir = "cd " + d.path.string() + " && ";
  CHECK(std::system((in_dir + link + " run job.toml -o out.h5 --quiet").c_str()) == 0);
  CHECK(fs::exists(h5));
  const Output summary = run_isac("summary " + h5, "cd / &&");
  CHECK(summary.code == 0);
  CHECK(summary.out.find("fixed") != std::string::npos);

  const Output help = run_isac("--help");
  REQUIRE(help.code == 0);
  for (const char* command :
       {"eval", "rl", "sdp", "bf", "run", "summary", "export", "merge", "validate"})
    CHECK(help.out.find(std::string("  ") + command + " ") != std::string::npos);
  CHECK(help.out.find("eval") < help.out.find("rl "));
  CHECK(help.out.find("merge") < help.out.find("validate"));
}

TEST_CASE("without isac-results beside it, isac says so in one line and exits 1") {
  TempDir d;
  const std::string copy = (d.path / "isac").string();
  fs::copy_file(fs::canonical(ISAC_BINARY), copy);
  fs::permissions(copy, fs::perms::owner_all);
  const std::string err = (d.path / "err").string();
  const int status = std::system((copy + " summary x.h5 2>" + err).c_str());
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 1);
  const std::string message = text_of(err);
  CHECK(message.find("isac: internal error: cannot run ") == 0);
  CHECK(message.find("isac-results") != std::string::npos);
  CHECK(lines(message) == 1);
  // Its own commands need nothing beside it.
  const int sdp = std::system((copy + " sdp " + kTiny + " >/dev/null").c_str());
  CHECK(WIFEXITED(sdp));
  CHECK(WEXITSTATUS(sdp) == 0);
}
