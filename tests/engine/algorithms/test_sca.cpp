// The sca trajectory step and algorithm (docs/model.md §6.7): every kept
// iterate meets (8d)-(8h) exactly, the step never lowers its merit, and the
// descent's history never decreases.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "engine/algorithms/registry.hpp"
#include "engine/algorithms/sca.hpp"
#include "engine/algorithms/solution_metrics.hpp"
#include "engine/beamforming/beamforming.hpp"
#include "engine/model/energy.hpp"
#include "engine/model/geometry.hpp"
#include "engine/model/sensing.hpp"
#include "engine/trajectory/detour.hpp"
#include "engine/trajectory/straight_line.hpp"
#include "small_scenario.hpp"

using namespace isac;

namespace {

model::ScenarioParams small_params() {
  model::ScenarioParams p = test::small_clustered_params();
  p.energy_budget = 12 * 880.0;
  p.algorithm.bf_comm_step = model::CommStep::closed_form;
  p.algorithm.bcd_max_iterations = 3;
  return p;
}

void check_flight(const model::ScenarioParams& p, const model::Trajectory& t) {
  const model::TrajectoryViolations v = model::trajectory_violations(t, p);
  CHECK(v.speed <= 0);
  CHECK(v.altitude <= 0);
  CHECK(v.separation <= 0);
  CHECK(v.endpoints <= 0);
  CHECK(v.heading <= 0);
  for (const model::Path& path : t.uav)
    CHECK(model::path_flight_energy(path, p.slot_duration(), p.energy) +
              p.slots * p.slot_duration() * p.p_max <=
          p.energy_budget);
}

// The straight line and its FP beams, the start of the first round's step.
std::vector<model::SlotBeams> line_beams(const model::ScenarioParams& p,
                                         const scenario::Realization& real,
                                         const model::Trajectory& line) {
  const auto channels = algorithms::trajectory_channels(p, real, line);
  return beamforming::optimize_beams(p, real.nodes, line, channels).beams;
}

// Horizontal length of UAV u's step into slot n.
double horizontal_step(const model::Trajectory& t, int u, int n) {
  const model::Vec3 &a = t.uav[u][n - 1], &b = t.uav[u][n];
  return std::hypot(b.x - a.x, b.y - a.y);
}

// The slots n >= first (below N) in which UAV u of `hover` stands still.
std::vector<int> hover_slots(const model::Trajectory& hover, int u, int first) {
  std::vector<int> out;
  for (int n = first; n < hover.slots(); ++n)
    if (!(horizontal_step(hover, u, n) > 0)) out.push_back(n);
  return out;
}

}  // namespace

TEST_CASE("the sca step keeps (8d)-(8h) exactly and raises its merit") {
  for (double heading : {3.14159265358979323846, 0.3}) {
    model::ScenarioParams p = small_params();
    p.heading_change_max = heading;
    for (int r = 0; r < 2; ++r) {
      const scenario::Realization real = scenario::make_realization(p, 31, r);
      const model::Trajectory line = trajectory::straight_line(p);
      const std::vector<model::SlotBeams> beams = line_beams(p, real, line);
      const trajectory::ScaStepResult step =
          trajectory::sca_step(p, real.nodes, real.slots, line, beams, trajectory::sca_settings(p));
      INFO("realization " << r << ", heading bound " << heading);
      CHECK(step.kept > 0);
      CHECK(step.merit_end > step.merit_start);
      check_flight(p, step.trajectory);
      REQUIRE(step.beams.size() == static_cast<std::size_t>(p.slots));
    }
  }
}

TEST_CASE("sca improves on its BFWOT start with a feasible solution") {
  const model::ScenarioParams p = small_params();
  const scenario::Realization real = scenario::make_realization(p, 32, 0);
  const algorithms::JobResult res = algorithms::run_algorithm("sca", p, real);
  REQUIRE(res.history.size() >= 2);
  for (std::size_t k = 1; k < res.history.size(); ++k) CHECK(res.history[k] >= res.history[k - 1]);
  CHECK(res.sum_rate > res.history.front());
  CHECK(res.status == algorithms::JobStatus::ok);
  CHECK(res.trajectory.size() == static_cast<std::size_t>(3 * (p.slots + 1) * 3));
  // Deterministic: the same job twice gives the same numbers.
  const algorithms::JobResult again = algorithms::run_algorithm("sca", p, real);
  CHECK(again.sum_rate == res.sum_rate);
  CHECK(again.history == res.history);
}

TEST_CASE("sca caps the FP of its SCA rounds, not the BFWOT start's or the detour round's") {
  model::ScenarioParams p = small_params();
  p.algorithm.bcd_tolerance = 0;  // every round that gains runs
  const scenario::Realization real = scenario::make_realization(p, 32, 0);
  algorithms::BcdTrace trace;
  std::vector<algorithms::ScaRound> log;
  const algorithms::JobResult res = algorithms::run_sca(p, real, &trace, &log);
  REQUIRE(trace.rounds.size() == res.history.size());
  // The start is the BFWOT job's own beamforming.
  const model::Trajectory line = trajectory::straight_line(p);
  const beamforming::BeamformingResult bfwot = beamforming::optimize_beams(
      p, real.nodes, line, algorithms::trajectory_channels(p, real, line));
  const int round_cap = trajectory::sca_settings(p).round_fp_iterations;
  CHECK(trace.rounds[0].fp_iterations == bfwot.fp_iterations);
  CHECK(res.history.front() == Approx(bfwot.history.back()).epsilon(1e-12));
  CHECK(bfwot.fp_iterations > round_cap);
  // Round 1 is the detour, whose FP starts from the fixed beams and runs in
  // full; the SCA rounds after it are capped.
  REQUIRE(log.size() + 1 == trace.rounds.size());
  REQUIRE(log.size() >= 2);
  CHECK(log[0].detour);
  CHECK(trace.rounds[1].fp_iterations <= p.algorithm.bf_max_iterations);
  for (std::size_t k = 2; k < trace.rounds.size(); ++k) {
    CHECK_FALSE(log[k - 1].detour);
    CHECK(trace.rounds[k].fp_iterations <= round_cap);
  }
  CHECK(trace.phase_seconds("merit") > 0);
  // A job's own smaller cap applies to the rounds too.
  p.algorithm.bf_max_iterations = 4;
  algorithms::BcdTrace tight;
  algorithms::run_sca(p, real, &tight);
  for (const algorithms::RoundTrace& t : tight.rounds) CHECK(t.fp_iterations <= 4);
}

TEST_CASE("trajectory_violations measures the heading change between moving slots") {
  model::ScenarioParams p;
  p.slots = 3;
  p.horizon = 3;
  p.start = {0, 0, 150};
  p.end = {20, 10, 150};
  p.uavs = 1;
  model::Trajectory t;
  // East, then north (a 90 degree turn), then a hover (no heading), then east.
  t.uav = {{{0, 0, 150}, {10, 0, 150}, {10, 10, 150}, {20, 10, 150}}};
  p.heading_change_max = 3.14159265358979323846;
  CHECK(model::trajectory_violations(t, p).heading == 0);
  p.heading_change_max = 1.0;
  CHECK(model::trajectory_violations(t, p).heading == Approx(3.14159265358979323846 / 2 - 1.0));
  t.uav = {{{0, 0, 150}, {10, 0, 150}, {10, 0, 150}, {20, 10, 150}}};
  CHECK(model::trajectory_violations(t, p).heading == 0);
}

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
