// `isac run` stopped at any moment from its first instruction — kill -9, or
// SIGINT / SIGTERM / SIGHUP — and rerun with --resume ends with the datasets
// of an uninterrupted run; two runs on one output never both write it.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "tests/engine/cli/cli_support.hpp"

namespace fs = std::filesystem;
using namespace isac::cli::test;

namespace {

// About a second of work on 2 cores: long enough for kills to land in every
// phase (reading the job file, creating the file, the first and later
// batches), short enough to repeat.
const char* kJob =
    "realizations = 1500\nseed = 11\nslots = 20\nhorizon = 20\nend = [300, 250, 150]\n";

// Starts `isac ARGS` and returns once the process runs the isac binary
// (after exec), or already isac-results, which isac executes for `run` and
// `merge`, so that a signal sent next reaches isac and not the forked test
// process.
pid_t start_isac(const std::vector<std::string>& arguments) {
  std::vector<const char*> args = {ISAC_BINARY};
  for (const std::string& a : arguments) args.push_back(a.c_str());
  args.push_back(nullptr);
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    if (freopen("/dev/null", "w", stderr) == nullptr) _exit(126);
    execv(ISAC_BINARY, const_cast<char* const*>(args.data()));
    _exit(127);
  }
  const std::string exe = "/proc/" + std::to_string(pid) + "/exe";
  const fs::path binary = fs::canonical(ISAC_BINARY);
  const fs::path results_program = binary.parent_path() / "isac-results";
  for (int i = 0; i < 20000; ++i) {
    std::error_code ec;
    const fs::path running = fs::read_symlink(exe, ec);
    if (running == binary || running == results_program) break;
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
  return pid;
}

// `isac run JOB -o OUT --quiet --threads 2 [--force]`.
pid_t start_run(const std::string& job, const std::string& out, bool force = false) {
  std::vector<std::string> args = {"run", job, "-o", out, "--quiet", "--threads", "2"};
  if (force) args.push_back("--force");
  return start_isac(args);
}

// Whether isac's main has taken over the stop signals (blocked or caught,
// /proc/PID/status), or the process has ended: signals sent before that
// reach the dynamic loader, which no program can handle.
bool signals_taken(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  const unsigned long long bit = 1ull << (SIGINT - 1);
  bool taken = false;
  while (std::getline(status, line)) {
    if (line.rfind("State:", 0) == 0 && line.find('Z') != std::string::npos) return true;
    if (line.rfind("SigBlk:", 0) == 0 || line.rfind("SigCgt:", 0) == 0) {
      taken = taken || (std::stoull(line.substr(7), nullptr, 16) & bit) != 0;
    }
  }
  return taken || !status.is_open();
}

pid_t start_with_signals_taken(const std::vector<std::string>& args) {
  const pid_t pid = start_isac(args);
  for (int i = 0; i < 20000 && !signals_taken(pid); ++i)
    std::this_thread::sleep_for(std::chrono::microseconds(50));
  return pid;
}

int wait_status(pid_t pid) {
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  return status;
}

std::string full_run(const TempDir& d, const std::string& job) {
  const std::string full = d.file("full.h5");
  REQUIRE(run_isac("run " + job + " -o " + full + " --quiet").code == 0);
  return full;
}

}  // namespace

TEST_CASE("kill -9 at any moment, then --resume, gives the uninterrupted datasets") {
  TempDir d;
  const std::string job = d.file("job.toml", kJob);
  const std::string full = full_run(d, job);
  for (const int delay_ms : {0, 5, 15, 30, 50, 80, 120, 160, 200, 300, 500}) {
    const std::string cut = d.file("cut_" + std::to_string(delay_ms) + ".h5");
    const pid_t pid = start_run(job, cut);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    kill(pid, SIGKILL);
    wait_status(pid);
    INFO("killed " << delay_ms << " ms after exec; file "
                   << (fs::exists(cut) ? "exists" : "does not exist yet"));
    const Output resumed = run_isac("run " + job + " -o " + cut + " --resume --quiet");
    INFO(resumed.err);
    REQUIRE(resumed.code == 0);
    require_same_results(full, cut);
  }
}

TEST_CASE("SIGINT, SIGTERM and SIGHUP from the first instant stop the run resumably") {
  TempDir d;
  const std::string job = d.file("job.toml", kJob);
  const std::string full = full_run(d, job);
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
    for (const int delay_ms : {0, 20, 100}) {
      const std::string cut =
          d.file("sig_" + std::to_string(sig) + "_" + std::to_string(delay_ms) + ".h5");
      const pid_t pid =
          start_with_signals_taken({"run", job, "-o", cut, "--quiet", "--threads", "2"});
      std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
      kill(pid, sig);
      const int status = wait_status(pid);
      INFO("signal " << sig << " after " << delay_ms << " ms");
      REQUIRE(WIFEXITED(status));  // never killed by the signal
      CHECK((WEXITSTATUS(status) == 130 || WEXITSTATUS(status) == 0));
      REQUIRE(fs::exists(cut));
      REQUIRE(run_isac("run " + job + " -o " + cut + " --resume --quiet").code == 0);
      require_same_results(full, cut);
    }
  }
}

TEST_CASE("two runs started together on one new output: one writes it, one is refused") {
  TempDir d;
  const std::string job = d.file("job.toml", kJob);
  const std::string full = full_run(d, job);
  for (int trial = 0; trial < 4; ++trial) {
    const std::string out = d.file("both_" + std::to_string(trial) + ".h5");
    const pid_t a = start_run(job, out);
    const pid_t b = start_run(job, out);
    const int sa = wait_status(a), sb = wait_status(b);
    REQUIRE(WIFEXITED(sa));
    REQUIRE(WIFEXITED(sb));
    const int low = std::min(WEXITSTATUS(sa), WEXITSTATUS(sb));
    const int high = std::max(WEXITSTATUS(sa), WEXITSTATUS(sb));
    INFO("trial " << trial);
    CHECK(low == 0);
    CHECK(high == 2);
    require_same_results(full, out);
  }
}

TEST_CASE(
    "a --force run while another run writes the file is refused and the first run's results stay") {
  TempDir d;
  const std::string job = d.file("job.toml", kJob);
  const std::string full = full_run(d, job);
  const std::string out = d.file("out.h5");
  const pid_t first = start_run(job, out);
  for (int i = 0; i < 2000 && !fs::exists(out); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  const Output forced = run_isac("run " + job + " -o " + out + " --force --quiet");
  const int status = wait_status(first);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  if (forced.code != 0) {  // 0 only if the first run had already finished
    CHECK(forced.code == 2);
    CHECK(forced.err.find("another isac run") != std::string::npos);
  }
  require_same_results(full, out);
}

TEST_CASE("SIGINT, SIGTERM and SIGHUP stop a merge with no output, lock or temporary left") {
  TempDir d;
  const std::string job = d.file("job.toml", kJob);
  const std::string full = full_run(d, job);
  const std::string a = d.file("a.h5"), b = d.file("b.h5");
  REQUIRE(run_isac("run " + job + " -o " + a + " --shard 0/2 --quiet").code == 0);
  REQUIRE(run_isac("run " + job + " -o " + b + " --shard 1/2 --quiet").code == 0);
  // With --force over an older file, which an interrupted merge leaves as it was.
  const std::string old = d.file("old.h5");
  REQUIRE(run_isac("run " + job + " -o " + old + " --shard 0/2 --quiet").code == 0);
  std::string old_bytes = file_bytes(old);
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
    for (const int delay_ms : {0, 10, 50}) {
      for (const bool force : {false, true}) {
        const std::string out =
            force ? old
                  : d.file("m_" + std::to_string(sig) + "_" + std::to_string(delay_ms) + ".h5");
        std::vector<std::string> args = {"merge", out, a, b, "--quiet"};
        if (force) args.push_back("--force");
        const pid_t pid = start_with_signals_taken(args);
        std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
        kill(pid, sig);
        const int status = wait_status(pid);
        INFO("signal " << sig << " after " << delay_ms << " ms, force " << force);
        REQUIRE(WIFEXITED(status));  // never killed by the signal
        const int code = WEXITSTATUS(status);
        // A signal pending from the first instant stops it before any row.
        if (delay_ms == 0) CHECK(code == 130);
        CHECK_FALSE(fs::exists(out + ".isac-lock"));
        CHECK_FALSE(fs::exists(out + ".isac-tmp"));
        if (code == 130) {
          if (force) {
            CHECK(file_bytes(old) == old_bytes);
          } else {
            CHECK_FALSE(fs::exists(out));
          }
        } else {
          REQUIRE(code == 0);
          require_same_results(full, out);
          if (!force) continue;
          REQUIRE(run_isac("run " + job + " -o " + old + " --shard 0/2 --quiet --force").code == 0);
          old_bytes = file_bytes(old);
        }
      }
    }
  }
}

TEST_CASE("a file completed by --resume after kill -9 is not reported unfinished") {
  TempDir d;
  const std::string job = d.file("job.toml", kJob);
  const std::string out = d.file("out.h5");
  const bool killed =
      run_isac_and_kill({"run", job, "-o", out, "--quiet", "--threads", "2"}, out, 150);
  REQUIRE(fs::exists(out));
  const Output partial = run_isac("summary " + out);
  REQUIRE(partial.code == 0);
  if (killed) CHECK(partial.out.find("(unfinished)") != std::string::npos);
  REQUIRE(run_isac("run " + job + " -o " + out + " --resume --quiet").code == 0);

  const Output table = run_isac("summary " + out);
  REQUIRE(table.code == 0);
  const std::string first_line = table.out.substr(0, table.out.find('\n'));
  INFO(first_line);
  CHECK(first_line.find("(unfinished)") == std::string::npos);
  if (killed) CHECK(first_line.find("(1 run interrupted)") != std::string::npos);

  const Output json = run_isac("summary " + out + " --json");
  REQUIRE(json.code == 0);
  const nlohmann::json j = nlohmann::json::parse(json.out);
  const nlohmann::json& p = j.at("provenance");
  CHECK(p.at("recorded") == true);
  CHECK(p.at("job_file_hash").get<std::string>().size() == 16);
  CHECK(p.at("shard") ==
        nlohmann::json({{"index", 0}, {"count", 1}, {"begin", 0}, {"end", j.at("jobs")}}));
  CHECK(p.at("build").at("version").is_string());
  REQUIRE(p.at("runs").size() == 2);
  CHECK(p.at("runs")[0].at("end").is_null() == killed);
  CHECK(p.at("runs")[1].at("end").is_string());
}
