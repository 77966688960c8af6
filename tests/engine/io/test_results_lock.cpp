// One writer per results file: the lock covers creation, --force and resume,
// is released when its holder ends (even by SIGKILL), and never blocks a
// later run.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <functional>

#include "engine/io/output_lock.hpp"
#include "engine/io/results_error.hpp"
#include "engine/io/results_file.hpp"
#include "engine/io/results_reader.hpp"
#include "tests/engine/io/results_fixtures.hpp"

using namespace isac;
using namespace isac::io;
using namespace isac::io::test;

namespace fs = std::filesystem;

TEST_CASE("a second writer on the same path is refused while the first writes", "[io]") {
  TempDir dir;
  const params::SweepPlan plan = make_plan();
  const std::string path = dir.file("out.h5");
  ResultsFile first = ResultsFile::create(path, plan, "test", false);
  first.write(make_records(plan, {0, 1, 2}));

  const auto refused = [&](const std::function<void()>& open) {
    try {
      open();
    } catch (const ResultsFileError& e) {
      CHECK_THAT(e.what(), Catch::StartsWith(path) && Catch::Contains("another isac run"));
      return true;
    }
    return false;
  };
  CHECK(refused([&] { ResultsFile::create(path, plan, "test", true); }));
  CHECK(refused([&] { ResultsFile::resume(path, plan); }));
  CHECK(refused([&] { ResultsFile::resume_or_create(path, plan, "test"); }));
  CHECK(refused([&] { ResultsFile::create(path, plan, "test", false); }));

  // The first writer's results are all there and it goes on writing.
  first.write(make_records(plan, {3}));
  first.close();
  first = ResultsFile::resume(path, plan);  // closing released the lock
  REQUIRE(first.done_count() == 4);
}

TEST_CASE("the lock is released when its holder closes or is destroyed", "[io]") {
  TempDir dir;
  const params::SweepPlan plan = make_plan();
  const std::string path = dir.file("out.h5");
  { ResultsFile::create(path, plan, "test", false).close(); }
  REQUIRE_FALSE(fs::exists(OutputLock::lock_path(path)));
  ResultsFile again = ResultsFile::resume(path, plan);
  REQUIRE(fs::exists(OutputLock::lock_path(path)));
}

TEST_CASE("a lock left by a writer killed with SIGKILL does not block", "[io]") {
  TempDir dir;
  const params::SweepPlan plan = make_plan();
  const std::string path = dir.file("out.h5");
  int ready[2];
  REQUIRE(pipe(ready) == 0);
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    close(ready[0]);
    try {
      ResultsFile file = ResultsFile::create(path, plan, "test", false);
      file.write(make_records(plan, {0}));
      const char tick = 1;
      if (write(ready[1], &tick, 1) != 1) _exit(4);
      pause();
    } catch (...) {
      _exit(3);
    }
    _exit(0);
  }
  close(ready[1]);
  char tick = 0;
  REQUIRE(read(ready[0], &tick, 1) == 1);
  close(ready[0]);
  // While the child lives it holds the lock...
  REQUIRE_THROWS_AS(ResultsFile::resume(path, plan), ResultsFileError);
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  REQUIRE(WIFSIGNALED(status));
  // ...and its death released it; the lock file it left is harmless.
  REQUIRE(fs::exists(OutputLock::lock_path(path)));
  ResultsFile file = ResultsFile::resume(path, plan);
  REQUIRE(file.done_count() == 1);
}

TEST_CASE("resume_or_create starts a missing file and resumes an existing one", "[io]") {
  TempDir dir;
  const params::SweepPlan plan = make_plan();
  const std::string path = dir.file("out.h5");
  {
    ResultsFile file = ResultsFile::resume_or_create(path, plan, "test");
    REQUIRE(file.done_count() == 0);
    file.write(make_records(plan, {5}));
  }
  ResultsFile file = ResultsFile::resume_or_create(path, plan, "test");
  REQUIRE(file.done_count() == 1);
  REQUIRE(file.done()[5] == 1);
}
