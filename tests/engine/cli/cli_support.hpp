#pragma once
// The `isac` binary as a user runs it: a command line through the shell with
// both streams captured, a scratch directory, and a bit-for-bit comparison of
// two results files.
#include <filesystem>
#include <string>

namespace isac::cli::test {

struct Output {
  int code = -1;  // -1 when the process did not exit normally (a signal)
  std::string err;
  std::string out;
};

// Runs `PREFIX isac ARGS` (shell syntax) with stdin from /dev/null; the
// prefix sets up the shell first (e.g. "ulimit -f 64;").
Output run_isac(const std::string& args, const std::string& prefix = "");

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

// Every result dataset of two files, bit for bit (timing excluded).
void require_same_results(const std::string& a, const std::string& b);

// The file's bytes ("" if it does not exist).
std::string file_bytes(const std::string& path);

}  // namespace isac::cli::test
