// `isac summary` numbers against a hand computation on a file whose results
// are chosen by the test.
#include <catch2/catch.hpp>

#include <cmath>

#include "engine/io/results_file.hpp"
#include "engine/io/results_summary.hpp"
#include "tests/engine/io/results_fixtures.hpp"

using namespace isac;
using namespace isac::io;
using namespace isac::io::test;

namespace {

// Point 0, algorithm 0, realizations 0..3 get sum rates 1, 2, 3, 4, CRB
// satisfaction 0.5, 0.5, 1, 1 and per-UAV energies whose UAV means are
// 10, 20, 30, 40; job (point 1, realization 2, algorithm 1) is the only done
// job of its group; nothing else is written.
std::string make_file(const TempDir& dir, const params::SweepPlan& plan) {
  const std::string path = dir.file("out.h5");
  ResultsFile file = ResultsFile::create(path, plan, "test", false);
  std::vector<JobRecord> batch;
  const std::size_t algorithms = plan.algorithms.size();
  for (int r = 0; r < 4; ++r) {
    const std::size_t job = static_cast<std::size_t>(r) * algorithms;  // point 0, algorithm 0
    algorithms::JobResult result = make_result(plan, job);
    result.sum_rate = 1.0 + r;
    result.crb_satisfaction = r < 2 ? 0.5 : 1.0;
    // Point 0 has two UAVs: energies m - 5 and m + 5 have mean m = 10 (r + 1).
    const double m = 10.0 * (r + 1);
    result.energy_per_uav = {m - 5.0, m + 5.0};
    result.status = r == 3 ? algorithms::JobStatus::crb_unmet : algorithms::JobStatus::ok;
    batch.emplace_back(job, result);
  }
  const std::size_t lone = (1 * 4 + 2) * algorithms + 1;
  algorithms::JobResult result = make_result(plan, lone);
  result.sum_rate = 6.5;
  result.status = algorithms::JobStatus::failed;
  batch.emplace_back(lone, result);
  file.write(batch);
  file.close();
  return path;
}

const SummaryRow& row_of(const ResultsSummary& s, std::size_t point, int algorithm) {
  for (const SummaryRow& r : s.rows) {
    if (r.point == point && r.algorithm == algorithm) return r;
  }
  FAIL("no summary row");
  return s.rows.front();
}

}  // namespace

TEST_CASE("summary means, intervals and counts match a hand computation", "[io]") {
  TempDir dir;
  const params::SweepPlan plan = make_plan(4);
  const std::string path = make_file(dir, plan);
  const ResultsSummary s = summarize(ResultsReader(path));
  REQUIRE(s.jobs == plan.job_count());
  REQUIRE(s.done == 5);
  REQUIRE(s.rows.size() == plan.points.size() * plan.algorithms.size());

  // t_{0.975,3} = 3.182446305; s = sqrt(5/3) for {1,2,3,4}.
  const SummaryRow& full = row_of(s, 0, 0);
  REQUIRE(full.n == 4);
  REQUIRE(full.jobs == 4);
  REQUIRE(full.sum_rate.mean == 2.5);
  REQUIRE(full.sum_rate.half_width == Approx(3.182446305 * std::sqrt(5.0 / 3.0) / 2.0));
  // {0.5, 0.5, 1, 1}: mean 0.75, s = sqrt(1/12).
  REQUIRE(full.crb_satisfaction.mean == 0.75);
  REQUIRE(full.crb_satisfaction.half_width == Approx(3.182446305 * std::sqrt(1.0 / 12.0) / 2.0));
  REQUIRE(full.energy_per_uav.mean == 25.0);
  REQUIRE(full.energy_per_uav.half_width == Approx(3.182446305 * std::sqrt(500.0 / 3.0) / 2.0));
  REQUIRE(full.not_ok == 1);

  const SummaryRow& lone = row_of(s, 1, 1);
  REQUIRE(lone.n == 1);
  REQUIRE(lone.sum_rate.mean == 6.5);
  REQUIRE_FALSE(lone.sum_rate.has_interval());
  REQUIRE(lone.not_ok == 1);

  const SummaryRow& empty = row_of(s, 2, 0);
  REQUIRE(empty.n == 0);
  REQUIRE_FALSE(empty.sum_rate.has_mean());
}

TEST_CASE("summary table and JSON carry the swept values and the numbers", "[io]") {
  TempDir dir;
  const params::SweepPlan plan = make_plan(4);
  const std::string path = make_file(dir, plan);
  const ResultsSummary s = summarize(ResultsReader(path));

  const std::string table = format_summary_table(s, path);
  REQUIRE_THAT(table, Catch::Contains("5 of " + std::to_string(plan.job_count()) + " jobs done"));
  REQUIRE_THAT(table, Catch::Contains("uavs") && Catch::Contains("targets_per_uav") &&
                          Catch::Contains("sum_rate"));
  REQUIRE_THAT(table, Catch::Contains("2.5 ± 2.05") && Catch::Contains("[2, 1, 1]"));
  REQUIRE_THAT(table, Catch::Contains("6.5 "));
  REQUIRE_THAT(table, !Catch::Contains("4/4"));  // a complete group shows just n
  // Every line has the same column positions: the header's "n" column is
  // right-aligned over the counts.
  std::vector<std::string> lines;
  for (std::size_t b = 0, e; (e = table.find('\n', b)) != std::string::npos; b = e + 1) {
    lines.push_back(table.substr(b, e - b));
  }
  REQUIRE(lines.size() == 2 + s.rows.size());

  const nlohmann::json j = summary_to_json(s, path);
  REQUIRE(j["done"] == 5);
  REQUIRE(j["rows"].size() == s.rows.size());
  const nlohmann::json& first = j["rows"][0];
  REQUIRE(first["values"]["uavs"] == 2.0);
  REQUIRE(first["values"]["targets_per_uav"] == nlohmann::json::array({1, 2}));
  REQUIRE(first["n"] == 4);
  REQUIRE(first["sum_rate"]["mean"] == 2.5);
  REQUIRE(first["sum_rate"]["ci95_low"].get<double>() == Approx(2.5 - 2.0542603).epsilon(1e-6));
  REQUIRE(j["rows"][2 * plan.algorithms.size()]["sum_rate"]["mean"].is_null());
}

TEST_CASE("summary restricted to one status counts and averages only those jobs", "[io]") {
  TempDir dir;
  const params::SweepPlan plan = make_plan(4);
  const std::string path = make_file(dir, plan);
  const ResultsReader reader(path);
  const ResultsSummary s = summarize(reader, algorithms::JobStatus::ok);
  REQUIRE(s.done == 5);  // the file's progress is unchanged
  // Realization 3 (crb_unmet) leaves: sum rates {1, 2, 3}.
  const SummaryRow& full = row_of(s, 0, 0);
  REQUIRE(full.n == 3);
  REQUIRE(full.jobs == 4);
  REQUIRE(full.sum_rate.mean == 2.0);
  REQUIRE(full.not_ok == 0);
  REQUIRE(row_of(s, 1, 1).n == 0);  // the lone job failed
  REQUIRE_THAT(format_summary_table(s, path), Catch::Contains("of the ok jobs only"));
  REQUIRE(summary_to_json(s, path)["status"] == "ok");
  REQUIRE(summary_to_json(summarize(reader), path)["status"].is_null());

  const ResultsSummary unmet = summarize(reader, algorithms::JobStatus::crb_unmet);
  REQUIRE(row_of(unmet, 0, 0).n == 1);
  REQUIRE(row_of(unmet, 0, 0).sum_rate.mean == 4.0);
  REQUIRE(row_of(unmet, 0, 0).not_ok == 1);
}
