#pragma once
// Running the `isac` binary from the CLI tests: capture its exit code and
// streams, kill it mid-run, compare the results files it writes.
#include <filesystem>
#include <string>
#include <vector>

namespace isac::cli::test {

struct Output {
  int code = -1;
  std::string err;
  std::string out;
};

// Runs `isac ARGS` through the shell, capturing both streams.
Output run_isac(const std::string& args);

// Starts `isac ARGS...`, waits until `watched` exists plus `delay_ms`, then
// sends SIGKILL. Returns true if the kill landed (false: it finished first).
bool run_isac_and_kill(const std::vector<std::string>& args, const std::string& watched,
                       int delay_ms);

// A fresh directory under the system temp dir, removed with its contents.
struct TempDir {
  std::filesystem::path path;
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  // The path of `name` in the directory, written with `text` if not empty.
  std::string file(const std::string& name, const std::string& text = "") const;
};

std::size_t lines(const std::string& s);

// Every result dataset of two files, bit for bit (timing and provenance excluded).
void require_same_results(const std::string& a, const std::string& b);

}  // namespace isac::cli::test
