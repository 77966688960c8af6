// A writer that dies without closing (SIGKILL in the middle of writing, or
// _exit) leaves a file that resume() opens and completes to the same contents
// as a run that was never interrupted.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>
#include <csignal>
#include <filesystem>
#include <functional>
#include <numeric>

#include "engine/io/results_file.hpp"
#include "engine/io/results_reader.hpp"
#include "tests/engine/io/results_fixtures.hpp"

using namespace isac;
using namespace isac::io;
using namespace isac::io::test;

namespace {

bool fs_exists(const std::string& path) {
  std::error_code ignored;
  return std::filesystem::exists(path, ignored);
}

struct Child {
  pid_t pid = -1;
  int progress = -1;  // read end: one byte per batch the child finished
};

// Runs `body` in a child process that never returns into Catch.
Child spawn(const std::function<void(int progress)>& body) {
  int fds[2];
  REQUIRE(pipe(fds) == 0);
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    close(fds[0]);
    try {
      body(fds[1]);
    } catch (...) {
      _exit(3);
    }
    _exit(0);  // no destructors: the file is never closed
  }
  close(fds[1]);
  return {pid, fds[0]};
}

int wait_for(const Child& child) {
  int status = 0;
  REQUIRE(waitpid(child.pid, &status, 0) == child.pid);
  close(child.progress);
  return status;
}

void write_batches(const std::string& path, const params::SweepPlan& plan, std::size_t first,
                   std::size_t batch, std::size_t batches, int progress) {
  ResultsFile file = ResultsFile::resume(path, plan);
  for (std::size_t b = 0; b < batches; ++b) {
    const std::size_t begin = first + b * batch;
    if (begin >= plan.job_count()) break;
    file.write(make_records(plan, range(begin, std::min(plan.job_count(), begin + batch))));
    const char tick = 1;
    if (write(progress, &tick, 1) != 1) _exit(4);
  }
}

std::string uninterrupted(const TempDir& dir, const params::SweepPlan& plan) {
  const std::string path = dir.file("whole.h5");
  ResultsFile file = ResultsFile::create(path, plan, "test", false);
  file.write(make_records(plan, range(0, plan.job_count())));
  file.close();
  return path;
}

// Resumes a crashed file: every row marked done must hold its job's data;
// writing the rest must then give the uninterrupted file.
std::size_t check_and_complete(const std::string& path, const std::string& whole,
                               const params::SweepPlan& plan) {
  std::vector<std::size_t> missing;
  std::size_t done = 0;
  {
    ResultsFile file = ResultsFile::resume(path, plan);
    done = file.done_count();
    for (std::size_t i = 0; i < plan.job_count(); ++i) {
      if (file.done()[i] == 0) missing.push_back(i);
    }
  }
  {
    const ResultsReader reader(path);
    const auto flags = reader.done();
    for (std::size_t i = 0; i < plan.job_count(); ++i) {
      if (flags[i] != 0) require_same_result(reader.job(i), make_result(plan, i));
    }
  }
  ResultsFile file = ResultsFile::resume(path, plan);
  file.write(make_records(plan, missing));
  file.close();
  require_same_datasets(whole, path);
  return done;
}

}  // namespace

TEST_CASE("a writer killed with SIGKILL mid-way leaves a resumable file", "[io]") {
  TempDir dir;
  const params::SweepPlan plan = make_plan(150);  // 900 jobs
  const std::string whole = uninterrupted(dir, plan);
  // The delay moves the kill around inside the next batch (rows written,
  // flushed, flags set) rather than always landing at the same step.
  const int delay_us = GENERATE(0, 30, 100, 300, 1000);
  const std::string path = dir.file("killed_" + std::to_string(delay_us) + ".h5");
  {
    ResultsFile file = ResultsFile::create(path, plan, "test", false);
    file.write(make_records(plan, range(0, 10)));
  }
  const Child child =
      spawn([&](int progress) { write_batches(path, plan, 10, 3, plan.job_count(), progress); });
  // Let it finish some batches, then kill it while it keeps writing.
  char tick = 0;
  for (int seen = 0; seen < 20; ++seen) REQUIRE(read(child.progress, &tick, 1) == 1);
  usleep(static_cast<useconds_t>(delay_us));
  kill(child.pid, SIGKILL);
  const int status = wait_for(child);
  REQUIRE((WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) == 0)));

  const std::size_t done = check_and_complete(path, whole, plan);
  INFO("killed after " << delay_us << " us with " << done << " jobs done");
  REQUIRE(done >= 10 + 20 * 3);
}

TEST_CASE("a writer that exits without closing leaves a resumable file", "[io]") {
  TempDir dir;
  const params::SweepPlan plan = make_plan(5);
  const std::string whole = uninterrupted(dir, plan);
  const std::string path = dir.file("exited.h5");
  ResultsFile::create(path, plan, "test", false).close();
  const Child child = spawn([&](int progress) { write_batches(path, plan, 4, 7, 2, progress); });
  const int status = wait_for(child);
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);
  REQUIRE(check_and_complete(path, whole, plan) == 14);
}

TEST_CASE("a writer killed at any moment from its start resumes to the uninterrupted file",
          "[io]") {
  // Kills land before the lock, while the temporary file is built, around the
  // rename, and in the first batches; resume_or_create (what `isac run
  // --resume` calls) then starts over or continues, and the end is the same.
  TempDir dir;
  const params::SweepPlan plan = make_plan(400);  // 2400 jobs
  const std::string whole = uninterrupted(dir, plan);
  const int delay_us = GENERATE(0, 200, 1000, 3000, 10000, 30000, 100000, 200000);
  const std::string path = dir.file("early_" + std::to_string(delay_us) + ".h5");
  const Child child = spawn([&](int) {
    ResultsFile file = ResultsFile::create(path, plan, "test", false);
    for (std::size_t begin = 0; begin < plan.job_count(); begin += 50) {
      file.write(make_records(plan, range(begin, std::min(plan.job_count(), begin + 50))));
    }
  });
  usleep(static_cast<useconds_t>(delay_us));
  kill(child.pid, SIGKILL);
  wait_for(child);
  INFO("killed after " << delay_us << " us; file " << (fs_exists(path) ? "exists" : "missing"));
  {
    ResultsFile file = ResultsFile::resume_or_create(path, plan, "test");
    std::vector<std::size_t> missing;
    for (std::size_t i = 0; i < plan.job_count(); ++i) {
      if (file.done()[i] == 0) missing.push_back(i);
    }
    file.write(make_records(plan, missing));
    file.close();
  }
  require_same_datasets(whole, path);
  REQUIRE_FALSE(fs_exists(ResultsFile::temporary_path(path)));
}
