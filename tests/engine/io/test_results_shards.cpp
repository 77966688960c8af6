// Shard files and their merge at the library level: the cost-balanced split,
// shard files that take only their own jobs' space, and merges that equal
// the one-file result byte for byte (or are refused, one line each).
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <numeric>

#include "engine/catalog/algorithm_catalog.hpp"
#include "engine/io/results_error.hpp"
#include "engine/io/results_file.hpp"
#include "engine/io/results_merge.hpp"
#include "engine/io/results_reader.hpp"
#include "engine/sweep/shard_split.hpp"
#include "tests/engine/io/results_fixtures.hpp"

using namespace isac;
using namespace isac::io;
using namespace isac::io::test;

namespace {

std::string whole_file(const TempDir& dir, const params::SweepPlan& plan) {
  const std::string path = dir.file("whole.h5");
  ResultsFile file = ResultsFile::create(path, plan, "test", false);
  file.write(make_records(plan, range(0, plan.job_count())));
  file.close();
  return path;
}

// Shard `k` of `split`, with the jobs [begin, begin + done) of it written.
std::string shard_file(const TempDir& dir, const params::SweepPlan& plan,
                       const sweep::ShardSplit& split, std::size_t k, std::size_t done,
                       const std::string& name = "", const BuildIdentity& build = this_build()) {
  const std::string path = dir.file(name.empty() ? "shard_" + std::to_string(k) + ".h5" : name);
  FileOrigin origin;
  origin.build = build;
  origin.shard = {static_cast<std::int64_t>(k), static_cast<std::int64_t>(split.costs.size()),
                  split.bounds[k], split.bounds[k + 1]};
  ResultsFile file = ResultsFile::create(path, plan, "test", false, origin);
  const std::size_t begin = split.bounds[k];
  file.write(make_records(plan, range(begin, std::min(begin + done, split.bounds[k + 1]))));
  file.close();
  return path;
}

std::vector<std::string> all_shards(const TempDir& dir, const params::SweepPlan& plan,
                                    const sweep::ShardSplit& split) {
  std::vector<std::string> paths;
  for (std::size_t k = 0; k < split.costs.size(); ++k)
    paths.push_back(shard_file(dir, plan, split, k, split.bounds[k + 1] - split.bounds[k]));
  return paths;
}

std::string merge(const TempDir& dir, const params::SweepPlan& plan,
                  const std::vector<std::string>& shards, const MergeOptions& options = {}) {
  const std::string out = dir.file("merged.h5");
  write_merged(out, check_shards(shards, options), plan, "test", options);
  return out;
}

// The refusal message, checked to be one line starting with "merge: ".
std::string refusal(const std::vector<std::string>& shards, const MergeOptions& options = {}) {
  try {
    check_shards(shards, options);
  } catch (const MergeError& e) {
    const std::string message = e.what();
    CHECK(message.rfind("merge: ", 0) == 0);
    CHECK(message.find('\n') == std::string::npos);
    return message;
  }
  FAIL("the merge was not refused");
  return "";
}

}  // namespace

TEST_CASE("shards are contiguous and cut where the expected cost crosses k/N") {
  const params::SweepPlan plan = make_plan(40);
  // Job costs recomputed here from the registry alone.
  std::vector<double> cost(plan.job_count());
  for (std::size_t i = 0; i < cost.size(); ++i) {
    const params::JobSpec j = plan.job(i);
    cost[i] = catalog::expected_cost(plan.algorithms[static_cast<std::size_t>(j.algorithm)],
                                     plan.points[j.point].params);
  }
  const double total = std::accumulate(cost.begin(), cost.end(), 0.0);
  const double largest = *std::max_element(cost.begin(), cost.end());
  for (int n : {1, 2, 3, 7, 50, static_cast<int>(plan.job_count())}) {
    INFO(n << " shards");
    const sweep::ShardSplit split = sweep::split_shards(plan, n);
    REQUIRE(split.bounds.size() == static_cast<std::size_t>(n) + 1);
    CHECK(split.bounds.front() == 0);
    CHECK(split.bounds.back() == plan.job_count());
    double before = 0;
    for (int k = 0; k < n; ++k) {
      const std::size_t b = split.bounds[k], e = split.bounds[k + 1];
      REQUIRE(b < e);  // no empty shard
      const double mine = std::accumulate(cost.begin() + b, cost.begin() + e, 0.0);
      CHECK(split.costs[k] == Approx(mine).margin(1e-9 * total));
      // Each cut is within one job of its ideal place (when jobs allow it).
      if (n <= 7) CHECK(std::abs(before - total * k / n) <= largest + 1e-12);
      before += mine;
    }
  }
  // The learned algorithms dominate: an equal count would be far worse.
  const sweep::ShardSplit two = sweep::split_shards(plan, 2);
  CHECK(std::abs(two.costs[0] - two.costs[1]) <= largest);
  CHECK_THROWS_AS(sweep::split_shards(plan, 0), std::invalid_argument);
  CHECK_THROWS_AS(sweep::split_shards(plan, static_cast<int>(plan.job_count()) + 1),
                  std::invalid_argument);
  CHECK(sweep::parse_shard_spec("2/5", "--shard").index == 2);
  for (const char* bad : {"5/5", "-1/5", "1", "a/b", "1/0", "1/5x", ""})
    CHECK_THROWS_AS(sweep::parse_shard_spec(bad, "--shard"), std::invalid_argument);
}

TEST_CASE("a shard file takes space for its own jobs only, and reads as a results file") {
  TempDir dir;
  const params::SweepPlan plan = make_plan(1000);  // 3000 x the algorithms jobs
  const std::string whole = whole_file(dir, plan);
  const sweep::ShardSplit split = sweep::split_shards(plan, 10);
  const std::string shard = shard_file(dir, plan, split, 4, plan.job_count());
  const auto whole_size = std::filesystem::file_size(whole);
  const auto shard_size = std::filesystem::file_size(shard);
  INFO("whole " << whole_size << " B, shard 4/10 " << shard_size << " B");
  // Every shard keeps the full job and index tables (about 170 bytes per
  // job), which in this small-array fixture are a third of a whole file.
  CHECK(shard_size < whole_size / 2);

  const ResultsReader reader(shard);
  const Provenance p = read_provenance(reader.hdf5_id(), reader.job_count(), shard);
  CHECK(p.shard.index == 4);
  CHECK(p.shard.count == 10);
  CHECK(p.shard.begin == split.bounds[4]);
  CHECK(p.shard.end == split.bounds[5]);
  const std::vector<std::uint8_t> done = reader.done();
  for (std::size_t i = 0; i < done.size(); ++i) {
    const bool mine = i >= split.bounds[4] && i < split.bounds[5];
    REQUIRE(done[i] == (mine ? 1 : 0));
  }
  require_same_result(reader.job(split.bounds[4]), make_result(plan, split.bounds[4]));
  CHECK(reader.job(0).sum_rate == 0.0);  // another shard's row: never written, reads as zero
}

TEST_CASE("merged shards equal the one-file run byte for byte") {
  TempDir dir;
  const params::SweepPlan plan = make_plan(30);
  const std::string whole = whole_file(dir, plan);
  const int n = GENERATE(1, 3, 8);
  const sweep::ShardSplit split = sweep::split_shards(plan, n);
  std::vector<std::string> shards = all_shards(dir, plan, split);
  std::reverse(shards.begin(), shards.end());  // any order on the command line
  const std::string merged = merge(dir, plan, shards);
  CHECK(require_same_datasets(whole, merged) > 20);
}

TEST_CASE("merge refusals name the shards and the jobs") {
  TempDir dir;
  const params::SweepPlan plan = make_plan(30);
  const sweep::ShardSplit split = sweep::split_shards(plan, 3);
  const std::vector<std::string> shards = all_shards(dir, plan, split);

  SECTION("different job files") {
    const params::SweepPlan other = make_plan(30, "seed = 8\n");
    const std::string foreign = shard_file(dir, other, split, 1, 1000, "foreign.h5");
    const std::string m = refusal({shards[0], foreign, shards[2]});
    CHECK(m.find("different job files") != std::string::npos);
    CHECK(m.find("foreign.h5") != std::string::npos);
  }
  SECTION("different builds") {
    BuildIdentity other = this_build();
    other.compiler = "Clang 99";
    const std::string mixed = shard_file(dir, plan, split, 1, 1000, "mixed.h5", other);
    const std::string m = refusal({shards[0], mixed, shards[2]});
    CHECK(m.find("Clang 99") != std::string::npos);
    CHECK(m.find("--allow-mixed-builds") != std::string::npos);
    MergeOptions allow;
    allow.allow_mixed_builds = true;
    const std::string merged = merge(dir, plan, {shards[0], mixed, shards[2]}, allow);
    CHECK(require_same_datasets(whole_file(dir, plan), merged) > 20);
  }
  SECTION("overlap") {
    const std::string m = refusal({shards[0], shards[1], shards[1], shards[2]});
    CHECK(m.find("overlap") != std::string::npos);
    CHECK(m.find("shard 1/3") != std::string::npos);
  }
  SECTION("missing and unfinished jobs, and --partial") {
    const std::size_t b1 = split.bounds[1], e1 = split.bounds[2];
    std::string m = refusal({shards[0], shards[2]});
    CHECK(m.find(std::to_string(e1 - b1) + " of " + std::to_string(plan.job_count()) +
                 " jobs are missing") != std::string::npos);
    CHECK(m.find(std::to_string(b1) + "-" + std::to_string(e1 - 1) + " (in no shard given)") !=
          std::string::npos);
    CHECK(m.find("--partial") != std::string::npos);

    const std::string unfinished = shard_file(dir, plan, split, 1, 5, "unfinished.h5");
    m = refusal({shards[0], unfinished, shards[2]});
    CHECK(m.find(std::to_string(b1 + 5) + "-" + std::to_string(e1 - 1) + " (not done in " +
                 unfinished + ")") != std::string::npos);

    MergeOptions partial;
    partial.partial = true;
    const std::string merged = merge(dir, plan, {shards[0], unfinished, shards[2]}, partial);
    std::vector<std::size_t> missing;
    {
      ResultsFile file = ResultsFile::resume(merged, plan);
      CHECK(file.done_count() == plan.job_count() - (e1 - b1 - 5));
      for (std::size_t i = 0; i < plan.job_count(); ++i)
        if (file.done()[i] == 0) missing.push_back(i);
      file.write(make_records(plan, missing));
      file.close();
    }
    CHECK(missing == range(b1 + 5, e1));
    CHECK(require_same_datasets(whole_file(dir, plan), merged) > 20);
  }
  SECTION("no shards, or a file that is not a results file") {
    CHECK_THROWS_AS(check_shards({}, {}), MergeError);
    CHECK_THROWS_AS(check_shards({dir.file("nope.h5")}, {}), ResultsFileError);
  }
}
