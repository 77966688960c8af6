// Writing then reading a results file gives back the plan and every result.
#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "engine/io/results_file.hpp"
#include "engine/io/results_reader.hpp"
#include "tests/engine/io/results_fixtures.hpp"

using namespace isac;
using namespace isac::io;
using namespace isac::io::test;

namespace {

std::vector<std::size_t> all_jobs(const params::SweepPlan& plan) {
  std::vector<std::size_t> v(plan.job_count());
  std::iota(v.begin(), v.end(), 0);
  return v;
}

}  // namespace

TEST_CASE("a written file reads back the manifest of its plan", "[io]") {
  TempDir dir;
  const params::SweepPlan plan = make_plan();
  const std::string path = dir.file("out.h5");
  ResultsFile::create(path, plan, "isac 9.8.7", false).close();

  const ResultsReader reader(path);
  const ResultsManifest& m = reader.manifest();
  REQUIRE(m.engine_version == "isac 9.8.7");
  REQUIRE(m.job_file_path == plan.job_file_path);
  REQUIRE(m.job_file_text == plan.job_file_text);
  REQUIRE(m.job_file_hash == plan.job_file_hash);
  REQUIRE(m.seed == 7);
  REQUIRE(m.realizations == 3);
  REQUIRE(m.algorithms == plan.algorithms);
  REQUIRE(m.point_count() == 3);
  REQUIRE(m.point_json[1] == plan.points[1].json);
  REQUIRE(m.swept.size() == 2);
  REQUIRE(m.swept[0].key == "uavs");
  REQUIRE(m.swept[0].numeric);
  REQUIRE(m.swept[0].numbers == std::vector<double>{2, 3, 1});
  REQUIRE(m.swept[1].key == "targets_per_uav");
  REQUIRE_FALSE(m.swept[1].numeric);
  REQUIRE(m.swept[1].texts == std::vector<std::string>{"[1, 2]", "[2, 1, 1]", "[3]"});
  REQUIRE(reader.job_count() == plan.job_count());
  for (std::size_t i = 0; i < plan.job_count(); ++i) {
    const params::JobSpec j = plan.job(i);
    REQUIRE(m.job_point[i] == static_cast<std::int64_t>(j.point));
    REQUIRE(m.job_realization[i] == j.realization);
    REQUIRE(m.job_algorithm[i] == j.algorithm);
  }
  const auto done = reader.done();
  REQUIRE(std::all_of(done.begin(), done.end(), [](std::uint8_t d) { return d == 0; }));
}

TEST_CASE("every job's scalars and arrays read back exactly", "[io]") {
  TempDir dir;
  const params::SweepPlan plan = make_plan();
  const std::string path = dir.file("out.h5");
  {
    ResultsFile file = ResultsFile::create(path, plan, "test", false);
    file.write(make_records(plan, all_jobs(plan)));
    REQUIRE(file.done_count() == plan.job_count());
    file.close();
  }
  const ResultsReader reader(path);
  for (std::size_t i = 0; i < plan.job_count(); ++i) {
    INFO("job " << i);
    require_same_result(reader.job(i), make_result(plan, i));
  }
  const std::vector<double> rates = reader.scalar("sum_rate");
  REQUIRE(rates[5] == make_result(plan, 5).sum_rate);

  // Shapes follow the job's point: point 1 has U = 3, N = 5, K = 4.
  const std::size_t job = plan.job_count() / 3 + 1;
  REQUIRE(plan.job(job).point == 1);
  REQUIRE(reader.array("trajectory", job).shape == std::vector<std::int64_t>{3, 6, 3});
  REQUIRE(reader.array("slot_crbs", job).shape == std::vector<std::int64_t>{5, 4});
  REQUIRE(reader.array("energy_per_uav", job).shape == std::vector<std::int64_t>{3});
  REQUIRE(reader.array("history", job).values.size() == make_result(plan, job).history.size());
  REQUIRE_THROWS_AS(reader.array("nonsense", 0), std::invalid_argument);
  REQUIRE_THROWS_AS(reader.job(plan.job_count()), std::invalid_argument);
}

TEST_CASE("out-of-order and scattered writes land in their own rows", "[io]") {
  TempDir dir;
  const params::SweepPlan plan = make_plan(4);
  const std::size_t n = plan.job_count();
  const std::string path = dir.file("out.h5");
  std::vector<std::size_t> written;
  {
    ResultsFile file = ResultsFile::create(path, plan, "test", false);
    // Reverse order within a batch, then every third job, then a gap-filled block.
    std::vector<std::size_t> first = {9, 8, 7, 3, 2, 22};
    std::vector<std::size_t> second;
    for (std::size_t i = 11; i < n; i += 3) second.push_back(i);
    file.write(make_records(plan, first));
    file.write(make_records(plan, second));
    written = first;
    written.insert(written.end(), second.begin(), second.end());
    file.close();
  }
  const ResultsReader reader(path);
  const auto done = reader.done();
  const auto rates = reader.scalar("sum_rate");
  for (std::size_t i = 0; i < n; ++i) {
    INFO("job " << i);
    const bool was_written = std::find(written.begin(), written.end(), i) != written.end();
    REQUIRE(done[i] == (was_written ? 1 : 0));
    if (was_written) {
      require_same_result(reader.job(i), make_result(plan, i));
    } else {
      REQUIRE(rates[i] == 0.0);  // never written: still the fill value
    }
  }
}

TEST_CASE("a bad batch is refused whole, before anything is written", "[io]") {
  TempDir dir;
  const params::SweepPlan plan = make_plan();
  const std::string path = dir.file("out.h5");
  ResultsFile file = ResultsFile::create(path, plan, "test", false);
  std::vector<JobRecord> batch = make_records(plan, {0, 1, 2});

  SECTION("array of the wrong shape") {
    batch[1].second.trajectory.pop_back();
  }
  SECTION("history longer than its capacity") {
    batch[2].second.history.resize(static_cast<std::size_t>(plan.shapes(2).history_capacity) + 1,
                                   1.0);
  }
  SECTION("a NaN scalar") {
    batch[1].second.worst_crb_margin = std::nan("");
  }
  SECTION("a NaN in an array") {
    batch[2].second.slot_crbs[0] = std::nan("");
  }
  SECTION("a NaN in the violations") {
    batch[0].second.violations.speed = std::nan("");
  }
  SECTION("an unknown status") {
    batch[0].second.status = static_cast<algorithms::JobStatus>(9);
  }
  SECTION("an index out of range") {
    batch[2].first = plan.job_count();
  }
  SECTION("the same job twice") {
    batch[2].first = 0;
  }

  REQUIRE_THROWS_AS(file.write(batch), std::logic_error);
  REQUIRE(file.done_count() == 0);
  file.close();
  const auto done = ResultsReader(path).done();
  REQUIRE(std::count(done.begin(), done.end(), std::uint8_t{1}) == 0);
}

TEST_CASE("a job written twice is a bug upstream", "[io]") {
  TempDir dir;
  const params::SweepPlan plan = make_plan();
  ResultsFile file = ResultsFile::create(dir.file("out.h5"), plan, "test", false);
  file.write(make_records(plan, {4}));
  REQUIRE_THROWS_AS(file.write(make_records(plan, {5, 4})), std::logic_error);
  REQUIRE(file.done_count() == 1);
}

TEST_CASE("a plan without jobs makes a valid, empty file", "[io]") {
  TempDir dir;
  params::SweepPlan plan = make_plan();
  plan.points.clear();
  const std::string path = dir.file("empty.h5");
  ResultsFile file = ResultsFile::create(path, plan, "test", false);
  file.write({});
  file.close();
  const ResultsReader reader(path);
  REQUIRE(reader.job_count() == 0);
  REQUIRE(reader.done().empty());
  REQUIRE(reader.array_all("trajectory").offsets == std::vector<std::int64_t>{0});
}

TEST_CASE("a failed job may come without arrays", "[io]") {
  TempDir dir;
  const params::SweepPlan plan = make_plan();
  const std::string path = dir.file("out.h5");
  {
    ResultsFile file = ResultsFile::create(path, plan, "test", false);
    algorithms::JobResult failed;
    failed.status = algorithms::JobStatus::failed;
    std::vector<JobRecord> batch = {{3, failed}};
    file.write(batch);
    // The same empty arrays are a shape error for any other status.
    batch = {{4, algorithms::JobResult{}}};
    REQUIRE_THROWS_AS(file.write(batch), std::logic_error);
  }
  const ResultsReader reader(path);
  REQUIRE(reader.done()[3] == 1);
  REQUIRE(reader.status()[3] == algorithms::JobStatus::failed);
  const JobArray traj = reader.array("trajectory", 3);
  REQUIRE(traj.values.size() == static_cast<std::size_t>(2 * 5 * 3));
  REQUIRE(std::all_of(traj.values.begin(), traj.values.end(), [](double v) { return v == 0; }));
  REQUIRE(reader.array("history", 3).values.empty());
}
