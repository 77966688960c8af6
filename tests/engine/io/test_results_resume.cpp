// resume() continues a file where it stopped, to the same contents as an
// uninterrupted run, and refuses files made from anything else.
#include <catch2/catch.hpp>

#include <numeric>

#include "engine/io/results_error.hpp"
#include "engine/io/results_file.hpp"
#include "engine/io/results_reader.hpp"
#include "tests/engine/io/results_fixtures.hpp"

using namespace isac;
using namespace isac::io;
using namespace isac::io::test;

namespace {

void write_in_batches(ResultsFile& file, const params::SweepPlan& plan,
                      const std::vector<std::size_t>& jobs, std::size_t batch) {
  for (std::size_t b = 0; b < jobs.size(); b += batch) {
    const std::vector<std::size_t> slice(jobs.begin() + b,
                                         jobs.begin() + std::min(jobs.size(), b + batch));
    file.write(make_records(plan, slice));
  }
}

std::string uninterrupted(const TempDir& dir, const params::SweepPlan& plan) {
  const std::string path = dir.file("whole.h5");
  std::vector<std::size_t> jobs(plan.job_count());
  std::iota(jobs.begin(), jobs.end(), 0);
  ResultsFile file = ResultsFile::create(path, plan, "test", false);
  write_in_batches(file, plan, jobs, 5);
  file.close();
  return path;
}

}  // namespace

TEST_CASE("resume reports the done jobs and completes to an identical file", "[io]") {
  TempDir dir;
  const params::SweepPlan plan = make_plan(4);
  const std::string whole = uninterrupted(dir, plan);

  const std::string path = dir.file("resumed.h5");
  std::vector<std::size_t> first, rest;
  for (std::size_t i = 0; i < plan.job_count(); ++i)
    (i % 3 == 1 || i < 6 ? first : rest).push_back(i);
  {
    ResultsFile file = ResultsFile::create(path, plan, "test", false);
    write_in_batches(file, plan, first, 4);
    file.close();
  }
  ResultsFile file = ResultsFile::resume(path, plan);
  REQUIRE(file.job_count() == plan.job_count());
  REQUIRE(file.done_count() == first.size());
  for (std::size_t i : first) REQUIRE(file.done()[i] == 1);
  for (std::size_t i : rest) REQUIRE(file.done()[i] == 0);
  // Wall times differ between runs; /timing is outside the comparison.
  std::vector<JobRecord> records = make_records(plan, rest);
  for (JobRecord& r : records) r.second.wall_time_s += 100.0;
  file.write(records);
  file.close();

  REQUIRE(require_same_datasets(whole, path) > 20);
  REQUIRE(ResultsReader(path).wall_time() != ResultsReader(whole).wall_time());
}

TEST_CASE("resume refuses a file made from another job file or seed", "[io]") {
  TempDir dir;
  const params::SweepPlan plan = make_plan();
  const std::string path = dir.file("out.h5");
  ResultsFile::create(path, plan, "test", false).close();

  SECTION("different job-file text") {
    const params::SweepPlan other = make_plan(3, "seed = 7\nslots = 5\n");
    REQUIRE_THROWS_WITH(ResultsFile::resume(path, other),
                        Catch::Contains(path) && Catch::Contains("different job file"));
  }
  SECTION("same text, different hash") {
    params::SweepPlan other = plan;
    other.job_file_hash ^= 1;
    REQUIRE_THROWS_AS(ResultsFile::resume(path, other), ResultsFileError);
  }
  SECTION("different seed") {
    params::SweepPlan other = plan;
    other.seed = 8;
    REQUIRE_THROWS_WITH(ResultsFile::resume(path, other), Catch::Contains("seed 7"));
  }
  SECTION("different expansion (realizations)") {
    params::SweepPlan other = plan;
    other.realizations = 2;
    REQUIRE_THROWS_AS(ResultsFile::resume(path, other), ResultsFileError);
  }
  SECTION("different array shapes") {
    params::SweepPlan other = plan;
    other.points[2].params.slots = 9;
    REQUIRE_THROWS_WITH(ResultsFile::resume(path, other), Catch::Contains("shapes"));
  }
  // The plan the file was made from still resumes.
  REQUIRE_NOTHROW(ResultsFile::resume(path, plan));
}
