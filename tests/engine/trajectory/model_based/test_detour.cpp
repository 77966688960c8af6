// The detour round of sca (docs/model.md §6.7): a first flight off the
// straight line towards the users that meets (8d)-(8h), keeps the CRBs
// reachable, and under a heading bound dwells circling within it.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "engine/model/sensing.hpp"
#include "engine/trajectory/model_based/detour.hpp"
#include "engine/trajectory/straight_line.hpp"
#include "tests/engine/trajectory/flight_checks.hpp"

using namespace isac;
using namespace isac::test;

TEST_CASE("the detour round meets (8d)-(8h), heads for the users and keeps the CRBs reachable") {
  for (double heading : {3.14159265358979323846, 0.3}) {
    model::ScenarioParams p = small_params();
    p.heading_change_max = heading;
    const model::LinkConstants k = model::link_constants(p);
    for (int r = 0; r < 2; ++r) {
      const scenario::Realization real = scenario::make_realization(p, 33, r);
      const model::Trajectory line = trajectory::straight_line(p);
      const trajectory::DetourStart start = trajectory::detour_start(p, real.nodes, real.slots);
      INFO("realization " << r << ", heading bound " << heading);
      REQUIRE(start.fractions.size() == static_cast<std::size_t>(p.uavs));
      if (heading > 3) REQUIRE_FALSE(start.trajectory.uav.empty());
      if (start.trajectory.uav.empty()) continue;
      check_flight(p, start.trajectory);
      for (int u = 0; u < p.uavs; ++u) {
        CHECK(start.fractions[u] >= 0);
        CHECK(start.fractions[u] <= 1);
        if (start.fractions[u] == 0) continue;
        // It comes closer to its users' centroid than the line does.
        double cx = 0, cy = 0;
        int count = 0;
        for (std::size_t v = 0; v < real.nodes.users.size(); ++v)
          if (real.nodes.user_uav[v] == u) {
            cx += real.nodes.users[v].x;
            cy += real.nodes.users[v].y;
            ++count;
          }
        cx /= count;
        cy /= count;
        double detour_gap = 1e300, line_gap = 1e300;
        for (int n = 0; n <= p.slots; ++n) {
          const model::Vec3 &o = start.trajectory.uav[u][n], &l = line.uav[u][n];
          detour_gap = std::min(detour_gap, std::hypot(o.x - cx, o.y - cy));
          line_gap = std::min(line_gap, std::hypot(l.x - cx, l.y - cy));
        }
        CHECK(detour_gap < line_gap);
      }
      // Wherever a UAV's CRBs could be met within P_max on the line, they
      // still can on the detour.
      const auto least = [&](const model::Vec3& o, int s, int u) {
        double power = 0;
        for (std::size_t t = 0; t < real.nodes.targets.size(); ++t)
          if (real.nodes.target_uav[t] == u)
            power += model::least_sensing_power(
                model::target_sensing(model::link_geometry(o, real.nodes.targets[t]),
                                      real.slots[s].nlos_echo[t], k.rcs, k.kappa, k.los),
                k.noise_power, p.crb_threshold);
        return power;
      };
      for (int s = 0; s < p.slots; ++s)
        for (int u = 0; u < p.uavs; ++u)
          if (least(line.uav[u][s + 1], s, u) <= p.p_max)
            CHECK(least(start.trajectory.uav[u][s + 1], s, u) <= p.p_max);
    }
  }
}

TEST_CASE(
    "the detour dwells back and forth at the least-power speed, which costs less than a hover") {
  const model::ScenarioParams p;  // the defaults: 50 slots leave time to dwell
  const scenario::Realization real = scenario::make_realization(p, 33, 0);
  const double step = p.slot_duration() * model::least_power_speed(p.energy, p.speed_max_3d);
  const std::vector<double> full(p.uavs, 1.0);
  const model::Trajectory zigzag =
      trajectory::detour(p, real.nodes, full, 2.0, step, std::numbers::pi);
  const model::Trajectory hover =
      trajectory::detour(p, real.nodes, full, 2.0, 0.0, std::numbers::pi);
  for (int u = 0; u < p.uavs; ++u) {
    const std::vector<int> dwell = hover_slots(hover, u, 1);
    // Where the hover stays, the zig-zag moves by the least-power step.
    for (int n : dwell) CHECK(horizontal_step(zigzag, u, n) <= step + 1e-9);
    INFO("UAV " << u);
    CHECK(!dwell.empty());
    CHECK(model::path_flight_energy(zigzag.uav[u], p.slot_duration(), p.energy) <
          model::path_flight_energy(hover.uav[u], p.slot_duration(), p.energy));
  }
}

TEST_CASE("under a heading bound the detour dwells circling, every turn within the bound") {
  model::ScenarioParams p;
  p.heading_change_max = 1.0;
  const scenario::Realization real = scenario::make_realization(p, 33, 0);
  const double step = p.slot_duration() * model::least_power_speed(p.energy, p.speed_max_3d);
  const std::vector<double> full(p.uavs, 1.0);
  const model::Trajectory circling = trajectory::detour(p, real.nodes, full, 2.0, step, 0.5);
  const model::Trajectory hover =
      trajectory::detour(p, real.nodes, full, 2.0, 0.0, std::numbers::pi);
  // Every heading change, the dwell's entry and exit included, within 0.5
  // rad (a little over it allows for the exit's alignment), so the 1 rad
  // bound holds with room.
  model::ScenarioParams tight = p;
  tight.heading_change_max = 0.5 + 1e-3;
  CHECK(model::trajectory_violations(circling, tight).heading == 0);
  for (int u = 0; u < p.uavs; ++u) {
    INFO("UAV " << u);
    const std::vector<int> dwell = hover_slots(hover, u, 2);
    for (int n : dwell) CHECK(horizontal_step(circling, u, n) == Approx(step).epsilon(1e-9));
    CHECK(!dwell.empty());
    CHECK(model::path_flight_energy(circling.uav[u], p.slot_duration(), p.energy) <
          model::path_flight_energy(hover.uav[u], p.slot_duration(), p.energy));
  }
  // The detour round under the bound: a feasible flight off the line.
  const trajectory::DetourStart start = trajectory::detour_start(p, real.nodes, real.slots);
  REQUIRE_FALSE(start.trajectory.uav.empty());
  check_flight(p, start.trajectory);
}
