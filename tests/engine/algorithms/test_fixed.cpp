#include <catch2/catch.hpp>
#include <cmath>

#include "engine/algorithms/registry.hpp"
#include "engine/model/trajectory.hpp"
#include "engine/trajectory/straight_line.hpp"

using namespace isac;

TEST_CASE("the straight-line trajectory meets (8e)-(8h) with the defaults") {
  const model::ScenarioParams p;
  const model::Trajectory t = trajectory::straight_line(p);
  REQUIRE(t.uavs() == 3);
  REQUIRE(t.slots() == 50);
  const model::TrajectoryViolations v = model::trajectory_violations(t, p);
  CHECK(v.speed == 0);
  CHECK(v.altitude == 0);
  CHECK(v.separation <= 1e-12);
  CHECK(v.endpoints == 0);
  CHECK(t.uav[2][25].z == Approx(160));
  CHECK(t.uav[1][25].x == Approx(250));
}

TEST_CASE("trajectory violations are measured in metres") {
  model::ScenarioParams p;
  model::Trajectory t = trajectory::straight_line(p);
  t.uav[0][10].z = 210;
  t.uav[1][20] = t.uav[0][20];
  const model::TrajectoryViolations v = model::trajectory_violations(t, p);
  CHECK(v.altitude == Approx(10));
  CHECK(v.separation == Approx(5));
  CHECK(v.speed > 0);
}

TEST_CASE("fixed: feasible defaults give a complete, consistent result") {
  const model::ScenarioParams p;
  for (int r = 0; r < 5; ++r) {
    const scenario::Realization real = scenario::make_realization(p, 11, r);
    const algorithms::JobResult res = algorithms::run_algorithm("fixed", p, real);
    CHECK(res.trajectory.size() == 3u * 51 * 3);
    CHECK(res.slot_rates.size() == 50u);
    CHECK(res.slot_crbs.size() == 50u * 9);
    CHECK(res.energy_per_uav.size() == 3u);
    CHECK(res.history.size() == 1u);
    CHECK(res.sum_rate > 0);
    double s = 0;
    for (double x : res.slot_rates) s += x;
    CHECK(res.sum_rate == Approx(s));
    CHECK(res.mean_spectral_efficiency == Approx(res.sum_rate / 50.0));
    CHECK(res.violations.power <= 1e-9);
    // Straight flight at 10 m/s costs ~42.68 kJ, plus 50 J of transmission,
    // plus C2 = 11.5 J per metre climbed to and descended from u * 5 m.
    for (int u = 0; u < 3; ++u)
      CHECK(res.energy_per_uav[u] == Approx(42680 + 50 + 11.5 * 2 * 5 * u).margin(10));
    for (double c : res.slot_crbs) CHECK(std::isfinite(c));
    if (res.status == algorithms::JobStatus::ok) CHECK(res.crb_satisfaction == 1.0);
    CHECK(res.status != algorithms::JobStatus::violated);
  }
}

TEST_CASE("fixed: an unreachable CRB threshold is flagged, not a crash") {
  model::ScenarioParams p;
  p.crb_threshold = 1e-10;
  const scenario::Realization real = scenario::make_realization(p, 1, 0);
  const algorithms::JobResult res = algorithms::run_algorithm("fixed", p, real);
  CHECK(res.status == algorithms::JobStatus::crb_unmet);
  CHECK(res.crb_satisfaction < 1.0);
  CHECK(res.worst_crb_margin < 0);
  CHECK(std::isfinite(res.sum_rate));
}

TEST_CASE("unknown algorithm names are bad input") {
  const model::ScenarioParams p;
  const scenario::Realization real = scenario::make_realization(p, 1, 0);
  CHECK_THROWS_AS(algorithms::run_algorithm("nope", p, real), std::invalid_argument);
}
