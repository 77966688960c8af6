// A precision-driven sweep through the binary: each point stops between min
// and max with its target met, the same bits at 1 and 2 threads and after
// kill -9 and --resume at any moment; it refuses to be sharded.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/engine/cli/cli_support.hpp"

namespace fs = std::filesystem;
using namespace isac::cli::test;

namespace {

// About a second on 2 cores, in rounds of 50 realizations: one point stops
// after 600 realizations, the other after 1150 (of at most 1500).
const char* kJob =
    "realizations = { min = 50, max = 1500, ci_rel = 0.003, batch = 50 }\nseed = 11\n"
    "slots = 20\nhorizon = 20\nend = [300, 250, 150]\ncrb_threshold = [1e-6, 5e-6]\n";

nlohmann::json summary_of(const std::string& file) {
  const Output o = run_isac("summary " + file + " --json");
  INFO(o.err);
  REQUIRE(o.code == 0);
  return nlohmann::json::parse(o.out);
}

}  // namespace

TEST_CASE("a precision-driven point stops between min and max with its target met") {
  TempDir d;
  const std::string job = d.file("job.toml", kJob);
  const std::string two = d.file("two.h5"), one = d.file("one.h5");
  const Output run = run_isac("run " + job + " -o " + two + " --threads 2");
  INFO(run.err);
  REQUIRE(run.code == 0);
  CHECK_THAT(run.err, Catch::Contains("every point has settled its realizations"));
  REQUIRE(run_isac("run " + job + " -o " + one + " --threads 1 --quiet").code == 0);
  require_same_results(two, one);

  const nlohmann::json s = summary_of(two);
  CHECK(s.at("precision") ==
        nlohmann::json({{"min", 50}, {"max", 1500}, {"batch", 50}, {"ci_rel", 0.003}}));
  REQUIRE(s.at("rows").size() == 2);
  for (const nlohmann::json& row : s.at("rows")) {
    INFO(row.dump());
    CHECK(row.at("target") == "met");
    const int n = row.at("n");
    CHECK(n > 50);
    CHECK(n < 1500);
    CHECK(n % 50 == 0);
    const double mean = row.at("sum_rate").at("mean"),
                 half = row.at("sum_rate").at("ci95_half_width");
    CHECK(half <= 0.003 * std::abs(mean) * (1 + 1e-12));
  }
  CHECK(s.at("rows")[0].at("n") != s.at("rows")[1].at("n"));

  // Resumed when every point has settled: nothing more runs.
  const Output again = run_isac("run " + job + " -o " + two + " --resume");
  REQUIRE(again.code == 0);
  CHECK_THAT(again.err, Catch::Contains("(0 run now"));
}

TEST_CASE("a precision-driven sweep killed at any moment resumes to the same bits") {
  TempDir d;
  const std::string job = d.file("job.toml", kJob);
  const std::string full = d.file("full.h5");
  REQUIRE(run_isac("run " + job + " -o " + full + " --quiet").code == 0);
  for (const int delay_ms : {0, 40, 150, 400}) {
    const std::string cut = d.file("cut_" + std::to_string(delay_ms) + ".h5");
    run_isac_and_kill({"run", job, "-o", cut, "--quiet", "--threads", "2"}, cut, delay_ms);
    INFO("killed " << delay_ms << " ms after the file appeared");
    const Output resumed = run_isac("run " + job + " -o " + cut + " --resume --quiet");
    INFO(resumed.err);
    REQUIRE(resumed.code == 0);
    require_same_results(full, cut);
  }
}

TEST_CASE("a precision-driven sweep refuses shards with one line") {
  TempDir d;
  const std::string job = d.file("job.toml", kJob);
  const Output run = run_isac("run " + job + " -o " + d.file("s.h5") + " --shard 0/2");
  CHECK(run.code == 2);
  CHECK(lines(run.err) == 1);
  CHECK_THAT(run.err, Catch::Contains("cannot be sharded"));
  CHECK_FALSE(fs::exists(d.file("s.h5")));
  const Output validate = run_isac("validate " + job + " --shards 2");
  CHECK(validate.code == 2);
  CHECK_THAT(validate.err, Catch::Contains("cannot be sharded"));
  const Output plain = run_isac("validate " + job);
  CHECK(plain.code == 0);
  CHECK_THAT(plain.out, Catch::Contains("50 to 1500 realizations"));
}
