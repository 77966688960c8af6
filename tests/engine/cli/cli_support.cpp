#include "tests/engine/cli/cli_support.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <thread>

#include "engine/io/results_layout.hpp"
#include "engine/io/results_reader.hpp"

namespace fs = std::filesystem;

namespace isac::cli::test {

Output run_isac(const std::string& args, const std::string& prefix) {
  const fs::path dir = fs::temp_directory_path();
  const std::string out_file = (dir / ("isac_cli_out_" + std::to_string(getpid()))).string();
  const std::string err_file = (dir / ("isac_cli_err_" + std::to_string(getpid()))).string();
  const std::string cmd = prefix + " " + std::string(ISAC_BINARY) + " " + args + " >" + out_file +
                          " 2>" + err_file + " </dev/null";
  const int status = std::system(cmd.c_str());
  Output o;
  // The shell reports a child killed by signal N as exit status 128 + N.
  o.code = WIFEXITED(status) && WEXITSTATUS(status) < 128 ? WEXITSTATUS(status) : -1;
  o.err = file_bytes(err_file);
  o.out = file_bytes(out_file);
  fs::remove(out_file);
  fs::remove(err_file);
  return o;
}

bool run_isac_and_kill(const std::vector<std::string>& args, const std::string& watched,
                       int delay_ms) {
  std::vector<char*> argv{const_cast<char*>(ISAC_BINARY)};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    execv(ISAC_BINARY, argv.data());
    _exit(127);
  }
  for (int i = 0; i < 2000 && !fs::exists(watched); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  return WIFSIGNALED(status);
}

TempDir::TempDir() {
  std::string pattern = (fs::temp_directory_path() / "isac_cli_XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  path = pattern;
}

TempDir::~TempDir() {
  std::error_code ignored;
  fs::remove_all(path, ignored);
}

std::string TempDir::file(const std::string& name, const std::string& text) const {
  const fs::path p = path / name;
  if (!text.empty()) std::ofstream(p) << text;
  return p.string();
}

std::size_t lines(const std::string& s) {
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void require_same_results(const std::string& a, const std::string& b) {
  const io::ResultsReader ra(a), rb(b);
  REQUIRE(ra.job_count() == rb.job_count());
  CHECK(ra.done() == rb.done());
  for (const auto& f : io::layout::scalar_fields()) {
    const auto x = ra.scalar(f.name), y = rb.scalar(f.name);
    REQUIRE(x.size() == y.size());
    INFO(f.name);
    CHECK(std::memcmp(x.data(), y.data(), x.size() * sizeof(double)) == 0);
  }
  CHECK(ra.status() == rb.status());
  CHECK(ra.history_length() == rb.history_length());
  for (const auto& f : io::layout::array_fields()) {
    const auto x = ra.array_all(f.name), y = rb.array_all(f.name);
    INFO(f.name);
    REQUIRE(x.values.size() == y.values.size());
    CHECK(x.offsets == y.offsets);
    CHECK(std::memcmp(x.values.data(), y.values.data(), x.values.size() * sizeof(double)) == 0);
  }
}

}  // namespace isac::cli::test
