// `isac export --csv`: quoting, round-trip numbers, one row per done job.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <limits>
#include <sstream>

#include "engine/io/results_csv.hpp"
#include "engine/io/results_file.hpp"
#include "tests/engine/io/results_fixtures.hpp"

using namespace isac;
using namespace isac::io;
using namespace isac::io::test;

namespace {

// Splits one RFC 4180 line (no embedded newlines in our data).
std::vector<std::string> parse_csv_line(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

}  // namespace

TEST_CASE("CSV fields are quoted only when they must be", "[io]") {
  REQUIRE(csv_field("fixed") == "fixed");
  REQUIRE(csv_field("[1, 2]") == "\"[1, 2]\"");
  REQUIRE(csv_field("say \"hi\"") == "\"say \"\"hi\"\"\"");
  REQUIRE(csv_field("two\nlines") == "\"two\nlines\"");
  REQUIRE(csv_field(" padded") == "\" padded\"");
  REQUIRE(csv_field("") == "");
}

TEST_CASE("CSV numbers parse back to the same double", "[io]") {
  for (double v : {0.1, 1.0 / 3.0, 1e-300, -2.5e17, 123456789.123456789,
                   std::numeric_limits<double>::min(), std::numeric_limits<double>::max()}) {
    REQUIRE(std::strtod(csv_number(v).c_str(), nullptr) == v);
  }
}

TEST_CASE("export writes a header and one row per done job", "[io]") {
  TempDir dir;
  const params::SweepPlan plan = make_plan();
  const std::string path = dir.file("out.h5");
  const std::vector<std::size_t> jobs = {0, 7, 8};
  {
    ResultsFile file = ResultsFile::create(path, plan, "test", false);
    file.write(make_records(plan, jobs));
  }
  std::ostringstream out;
  REQUIRE(write_results_csv(ResultsReader(path), out) == jobs.size());

  std::istringstream in(out.str());
  std::string line;
  std::getline(in, line);
  REQUIRE(line ==
          "job,algorithm,realization,uavs,targets_per_uav,sum_rate,mean_spectral_efficiency,"
          "crb_satisfaction,worst_crb_margin,status,violation_power,violation_energy,"
          "violation_speed,violation_altitude,violation_separation,violation_endpoints,rank_ratio,"
          "infeasible_pairs,learned_sum_rate");
  for (std::size_t job : jobs) {
    REQUIRE(std::getline(in, line));
    const std::vector<std::string> f = parse_csv_line(line);
    REQUIRE(f.size() == 19);
    const params::JobSpec spec = plan.job(job);
    const algorithms::JobResult r = make_result(plan, job);
    REQUIRE(f[0] == std::to_string(job));
    REQUIRE(f[1] == plan.algorithms[static_cast<std::size_t>(spec.algorithm)]);
    REQUIRE(f[2] == std::to_string(spec.realization));
    REQUIRE(std::strtod(f[3].c_str(), nullptr) == plan.points[spec.point].params.uavs);
    REQUIRE(f[4] == plan.points[spec.point].swept_values[1]);
    REQUIRE(std::strtod(f[5].c_str(), nullptr) == r.sum_rate);
    REQUIRE(std::strtod(f[18].c_str(), nullptr) == r.learned_sum_rate);
    REQUIRE(std::strtod(f[8].c_str(), nullptr) == r.worst_crb_margin);
    REQUIRE(f[9] == algorithms::to_string(r.status));
    REQUIRE(std::strtod(f[12].c_str(), nullptr) == r.violations.speed);
    REQUIRE(std::strtod(f[15].c_str(), nullptr) == r.violations.endpoints);
    REQUIRE(std::strtod(f[17].c_str(), nullptr) == r.infeasible_pairs);
  }
  REQUIRE_FALSE(std::getline(in, line));
}
