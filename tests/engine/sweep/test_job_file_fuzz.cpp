// Truncated and garbled variants of valid job files: each must give a plan or
// a JobFileError whose every line is `FILE:...: key: message`, never another
// exception, a crash, or a non-finite number.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "engine/sweep/job_file.hpp"

using namespace isac;

namespace {

const std::vector<std::string> kKnown{"fixed", "bfwot", "twobf", "proposed", "a2c"};

std::string read_fixture(const std::string& name) {
  std::ifstream in(std::string(ISAC_SOURCE_DIR) + "/tests/engine/sweep/jobs/" + name,
                   std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool finite_params(const model::ScenarioParams& p) {
  const double values[] = {p.area_size,      p.horizon,       p.speed_min,    p.speed_max,
                           p.heading_max,    p.altitude_min,  p.altitude_max, p.speed_max_3d,
                           p.separation_min, p.alpha0,        p.noise_power,  p.p_max,
                           p.los_c,          p.los_d,         p.kappa,        p.rcs,
                           p.crb_threshold,  p.energy_budget, p.energy.c0,    p.energy.c1,
                           p.start.z,        p.end.x,         p.user_radius,  p.target_radius};
  for (const double v : values)
    if (!std::isfinite(v)) return false;
  return p.alpha0 > 0 && p.noise_power > 0 && p.p_max > 0 && p.rcs > 0;
}

struct Outcome {
  int plans = 0;
  int errors = 0;
};

void check_variant(const std::string& text, Outcome& outcome) {
  try {
    const params::SweepPlan plan = sweep::parse_job_file(text, "fuzz.toml", kKnown);
    ++outcome.plans;
    REQUIRE(!plan.points.empty());
    REQUIRE(plan.job_count() <= sweep::kMaxJobs);
    for (const params::ParameterPoint& point : plan.points) {
      REQUIRE(finite_params(point.params));
      REQUIRE(point.json.find("nan") == std::string::npos);
      REQUIRE(point.json.find("inf") == std::string::npos);
      REQUIRE(point.swept_values.size() == plan.swept_keys.size());
    }
  } catch (const sweep::JobFileError& e) {
    ++outcome.errors;
    REQUIRE(!e.problems().empty());
    for (const std::string& line : e.problems()) {
      INFO(line);
      REQUIRE(line.rfind("fuzz.toml:", 0) == 0);
      REQUIRE(line.find(": ", 10) != std::string::npos);
      REQUIRE(line.find('\n') == std::string::npos);
    }
  } catch (const std::exception& e) {
    INFO("variant:\n" << text);
    FAIL("unexpected exception: " << e.what());
  }
}

}  // namespace

TEST_CASE("truncated, garbled and spliced job files give a plan or a JobFileError",
          "[job_file][fuzz]") {
  const std::string fixture = GENERATE(as<std::string>{}, "full.toml", "sweep_order.toml",
                                       "quick.toml", "bad_contradictions.toml");
  const std::string valid = read_fixture(fixture);
  REQUIRE(!valid.empty());
  Outcome outcome;
  for (std::size_t n = 0; n <= valid.size(); ++n) check_variant(valid.substr(0, n), outcome);
  for (std::size_t n = 0; n < valid.size(); ++n)
    check_variant(valid.substr(0, n) + valid.substr(n + 1), outcome);

  // Characters that change TOML structure, plus arbitrary bytes.
  const std::string nasty = "[]{}=\"'#,.\n\t \\-+e_0123456789xinfa";
  std::mt19937 rng(20261213);
  std::uniform_int_distribution<std::size_t> position(0, valid.size() - 1);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<std::size_t> pick(0, nasty.size() - 1);
  for (int trial = 0; trial < 1500; ++trial) {
    std::string garbled = valid;
    const int edits = 1 + trial % 3;
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = position(rng);
      garbled[at] = trial % 4 == 0 ? static_cast<char>(byte(rng)) : nasty[pick(rng)];
    }
    check_variant(garbled, outcome);
  }
  // Lines of one file moved into another: duplicate keys, shapes out of place.
  const std::string other = read_fixture("sweep_order.toml");
  for (std::size_t cut = 0; cut < valid.size(); cut += 7)
    check_variant(valid.substr(0, cut) + other.substr(cut % other.size()), outcome);

  INFO(fixture << ": " << outcome.plans << " plans, " << outcome.errors << " errors");
  CHECK(outcome.errors > 0);
  CHECK(outcome.plans > 0);
}
