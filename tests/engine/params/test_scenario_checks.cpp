// The checks across keys on their own: each rule names the keys it reads.
#include <catch2/catch.hpp>
#include <set>
#include <string>

#include "engine/model/trajectory.hpp"
#include "engine/params/param_key.hpp"
#include "engine/params/scenario_checks.hpp"
#include "engine/trajectory/straight_line.hpp"

using namespace isac;

namespace {

std::set<std::string> ids(const model::ScenarioParams& p) {
  std::set<std::string> out;
  for (const params::Contradiction& c : params::contradictions(p)) out.insert(c.id);
  return out;
}

}  // namespace

TEST_CASE("the defaults contradict nothing", "[scenario_checks]") {
  CHECK(params::contradictions(model::ScenarioParams{}).empty());
}

TEST_CASE("every key a rule names is a scenario key", "[scenario_checks]") {
  model::ScenarioParams p;
  p.uavs = 2;  // lengths
  p.altitude_min = 210;
  p.speed_min = 30;
  p.horizon = 5;
  p.batch_size = 4000;
  p.cluster_centres[0] = {-1, 0};
  const auto found = params::contradictions(p);
  REQUIRE(found.size() >= 6);
  for (const params::Contradiction& c : found)
    for (const std::string& k : c.keys) {
      INFO(c.id << ": " << k);
      CHECK(params::find_scenario_key(k).has_value());
    }
}

TEST_CASE("a huge area does not make start and end coincide", "[scenario_checks][bad_input]") {
  // The "no direction" rule used to scale its tolerance with area_size, so
  // area_size = 1e308 put end "at start" and blamed `end`, which the job
  // file did not give.
  model::ScenarioParams p;
  p.area_size = 1e308;
  CHECK(ids(p).empty());
  p.end = p.start;
  CHECK(ids(p) == std::set<std::string>{"no direction"});
}

TEST_CASE("the climb rule counts every UAV", "[scenario_checks]") {
  // 40 UAVs stack up to 150 + 39 * 1 = 189 m, within altitude_max, but the
  // top one climbs 39 m in its first slot of 1 s at 20 m/s.
  model::ScenarioParams p;
  p.uavs = 40;
  p.separation_min = 1;
  p.users_per_uav.assign(40, 1);
  p.targets_per_uav.assign(40, 1);
  p.cluster_centres.assign(40, {250, 250});
  const auto found = params::contradictions(p);
  REQUIRE(found.size() == 1);
  CHECK(found[0].id == "climb");
  CHECK(std::find(found[0].keys.begin(), found[0].keys.end(), "uavs") != found[0].keys.end());
}

TEST_CASE("the checks and the straight line share the cruise altitude", "[scenario_checks]") {
  model::ScenarioParams p;
  p.separation_min = 7;
  const model::Trajectory t = trajectory::straight_line(p);
  for (int u = 0; u < p.uavs; ++u) {
    CHECK(t.uav[u][1].z == model::cruise_altitude(p, u));
    CHECK(model::cruise_altitude(p, u) == p.altitude_min + 7.0 * u);
  }
  // At the stack's limit the baseline is exactly within altitude_max and accepted.
  p.separation_min = 25;
  CHECK(model::cruise_altitude(p, p.uavs - 1) == p.altitude_max);
  CHECK(ids(p).count("stack") == 0);
  p.separation_min = 25.5;
  CHECK(ids(p).count("stack") == 1);
}
