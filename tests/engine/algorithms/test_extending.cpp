// The worked example of docs/extending.md, compiled and run: a trajectory
// step that bends every UAV's flight towards its own users, plugged into
// the descent through the round protocol. The doc quotes this file.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "engine/algorithms/bcd.hpp"
#include "engine/algorithms/registry.hpp"
#include "engine/trajectory/beam_tracker.hpp"
#include "engine/trajectory/flight_feasibility.hpp"
#include "small_scenario.hpp"

using namespace isac;

namespace {

// --- docs/extending.md, step 1: the trajectory step ---------------------
// Round k bends each UAV's current flight towards its users' centroid by
// k x `pull` metres at mid-flight (a half sine over the slots, so o[0] and
// o[N] stay put), projects it onto the flight constraints and starts the
// round's FP from the current beams carried to the new positions.
algorithms::TrajectoryStep bend_towards_users(const model::ScenarioParams& p,
                                              const scenario::Realization& r, double pull) {
  return [&p, &r, pull](const algorithms::RoundOutcome& last) {
    algorithms::Candidate out;
    if (last.round > 1 && !last.last_accepted) return out;  // a rejected bend ends it
    model::Trajectory t = last.trajectory;
    for (int u = 0; u < t.uavs(); ++u) {
      double cx = 0, cy = 0;
      int users = 0;
      for (std::size_t v = 0; v < r.nodes.users.size(); ++v)
        if (r.nodes.user_uav[v] == u) {
          cx += r.nodes.users[v].x;
          cy += r.nodes.users[v].y;
          ++users;
        }
      if (users == 0) continue;
      cx /= users;
      cy /= users;
      for (int n = 1; n < t.slots(); ++n) {
        model::Vec3& o = t.uav[u][n];
        const double dx = cx - o.x, dy = cy - o.y, d = std::hypot(dx, dy);
        const double step = std::min(d, pull * std::sin(std::numbers::pi * n / t.slots()));
        if (d > 0) {
          o.x += step * dx / d;
          o.y += step * dy / d;
        }
      }
    }
    if (!trajectory::project_flight(t, p, 50) || !trajectory::meets_flight_constraints(p, t))
      return out;  // nothing feasible to offer: the descent ends
    out.beam_start =
        trajectory::BeamTracker(p, r.nodes, r.slots, last.trajectory, last.beams).beams_at(t);
    out.trajectory = std::move(t);
    return out;
  };
}

// --- step 2: the algorithm, a configuration of the descent ---------------
algorithms::JobResult run_bend(const model::ScenarioParams& p, const scenario::Realization& r) {
  return algorithms::run_bcd(p, r, algorithms::BcdRules::from(p), algorithms::bcd_beam_step(p, r),
                             bend_towards_users(p, r, 15.0));
}

// --- the example's scenario: small enough for the fast suite -------------
model::ScenarioParams small_params() {
  model::ScenarioParams p = test::small_clustered_params();
  p.algorithm.bcd_max_iterations = 4;
  return p;
}

}  // namespace

TEST_CASE("docs/extending.md: a new trajectory step through the round protocol") {
  const model::ScenarioParams p = small_params();
  const scenario::Realization r = scenario::make_realization(p, 11, 0);
  algorithms::BcdTrace trace;
  const algorithms::JobResult out =
      algorithms::run_bcd(p, r, algorithms::BcdRules::from(p), algorithms::bcd_beam_step(p, r),
                          bend_towards_users(p, r, 15.0), &trace);
  const algorithms::JobResult bfwot = algorithms::run_algorithm("bfwot", p, r);
  // The descent starts from BFWOT, never loses, and the bend pays here.
  CHECK(out.history.front() == Approx(bfwot.sum_rate).epsilon(1e-12));
  for (std::size_t k = 1; k < out.history.size(); ++k) CHECK(out.history[k] >= out.history[k - 1]);
  CHECK(out.sum_rate > bfwot.sum_rate);
  CHECK(out.status == algorithms::JobStatus::ok);
  REQUIRE(trace.rounds.size() >= 2);
  CHECK(trace.rounds[1].accepted);
  // The step's flights meet (8e)-(8h).
  const model::TrajectoryViolations v = model::trajectory_violations(
      [&] {
        model::Trajectory t;
        t.uav.assign(p.uavs, {});
        for (int u = 0; u < p.uavs; ++u)
          for (int n = 0; n <= p.slots; ++n) {
            const std::size_t i = 3 * (static_cast<std::size_t>(u) * (p.slots + 1) + n);
            t.uav[u].push_back({out.trajectory[i], out.trajectory[i + 1], out.trajectory[i + 2]});
          }
        return t;
      }(),
      p);
  CHECK(v.speed <= 1e-6);
  CHECK(v.altitude <= 1e-6);
  CHECK(v.separation <= 1e-6);
  CHECK(v.endpoints <= 1e-6);
  // run_bend is the same descent.
  CHECK(run_bend(p, r).sum_rate == out.sum_rate);
}
