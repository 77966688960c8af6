// 10k random action sequences through the UAV environment (label "slow"):
// every trajectory satisfies (8e)-(8g), starts at o_0 and ends exactly at o_f.
#include <catch2/catch.hpp>

#include "engine/model/trajectory.hpp"
#include "engine/trajectory/learned/uav_env_projection.hpp"
#include "rl/nn/rng.hpp"

TEST_CASE("10k random action sequences all give feasible trajectories ending exactly on o_f") {
  const isac::model::ScenarioParams p;
  isac::rl::Rng r(11);
  double worst_speed = 0, worst_alt = 0;
  int misses = 0;
  for (int seq = 0; seq < 10000; ++seq) {
    isac::model::Trajectory t;
    t.uav.assign(p.uavs, {p.start});
    const bool extreme = seq % 2 == 0;
    for (int n = 1; n <= p.slots; ++n)
      for (int u = 0; u < p.uavs; ++u) {
        float a[3];
        for (float& x : a)
          x = extreme ? (r.uniform() < 0.5 ? -1.0f : 1.0f) : float(r.uniform(-1, 1));
        const auto& from = t.uav[u].back();
        t.uav[u].push_back(isac::trajectory::project_waypoint(
            from, isac::trajectory::action_to_waypoint(from, a, p), p.slots - n, p));
      }
    const auto v = isac::model::trajectory_violations(t, p);
    worst_speed = std::max(worst_speed, v.speed);
    worst_alt = std::max(worst_alt, v.altitude);
    for (const auto& path : t.uav)
      misses +=
          !(path.back().x == p.end.x && path.back().y == p.end.y && path.back().z == p.end.z) ||
          !(path.front().x == p.start.x && path.front().y == p.start.y);
  }
  CHECK(worst_speed <= 0.0);
  CHECK(worst_alt <= 0.0);
  CHECK(misses == 0);
}
