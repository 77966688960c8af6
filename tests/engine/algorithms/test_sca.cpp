// The sca trajectory step and algorithm (docs/model.md §6.7): every kept
// iterate meets (8d)-(8h) exactly, the step never lowers its merit, and the
// descent's history never decreases.
#include <catch2/catch.hpp>
#include <cmath>

#include "engine/algorithms/registry.hpp"
#include "engine/algorithms/sca.hpp"
#include "engine/algorithms/solution_metrics.hpp"
#include "engine/beamforming/beamforming.hpp"
#include "engine/model/energy.hpp"
#include "engine/trajectory/straight_line.hpp"

using namespace isac;

namespace {

model::ScenarioParams small_params() {
  model::ScenarioParams p;
  p.slots = 12;
  p.horizon = 12;
  p.end = {120, 250, 150};
  p.cluster_centres = {{40, 150}, {60, 350}, {90, 150}};
  p.users_per_uav = {2, 2, 2};
  p.targets_per_uav = {1, 1, 1};
  p.energy_budget = 12 * 880.0;
  p.crb_threshold = 5e-6;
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

TEST_CASE("sca caps each round's FP, not the BFWOT start's") {
  model::ScenarioParams p = small_params();
  p.algorithm.bcd_tolerance = 0;  // every round that gains runs
  const scenario::Realization real = scenario::make_realization(p, 32, 0);
  algorithms::ScaBcdTiming timing;
  const algorithms::JobResult res = algorithms::run_sca(p, real, &timing);
  REQUIRE(timing.fp_iterations.size() == res.history.size());
  // The start is the BFWOT job's own beamforming.
  const model::Trajectory line = trajectory::straight_line(p);
  const beamforming::BeamformingResult bfwot = beamforming::optimize_beams(
      p, real.nodes, line, algorithms::trajectory_channels(p, real, line));
  CHECK(timing.fp_iterations[0] == bfwot.fp_iterations);
  CHECK(res.history.front() == Approx(bfwot.history.back()).epsilon(1e-12));
  CHECK(bfwot.fp_iterations > algorithms::kRoundFpIterations);
  for (std::size_t k = 1; k < timing.fp_iterations.size(); ++k)
    CHECK(timing.fp_iterations[k] <= algorithms::kRoundFpIterations);
  // A job's own smaller cap applies to the rounds too.
  p.algorithm.bf_max_iterations = 4;
  algorithms::ScaBcdTiming tight;
  algorithms::run_sca(p, real, &tight);
  for (int n : tight.fp_iterations) CHECK(n <= 4);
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

TEST_CASE("the sca step's detour start meets (8d)-(8h) and heads for the users") {
  for (double heading : {3.14159265358979323846, 0.3}) {
    model::ScenarioParams p = small_params();
    p.heading_change_max = heading;
    for (int r = 0; r < 2; ++r) {
      const scenario::Realization real = scenario::make_realization(p, 33, r);
      const model::Trajectory line = trajectory::straight_line(p);
      const std::vector<model::SlotBeams> beams = line_beams(p, real, line);
      trajectory::ScaSettings settings = trajectory::sca_settings(p);
      settings.detour_start = true;
      settings.iterations = 0;  // the start itself
      const trajectory::ScaStepResult start =
          trajectory::sca_step(p, real.nodes, real.slots, line, beams, settings);
      INFO("realization " << r << ", heading bound " << heading);
      check_flight(p, start.trajectory);
      if (heading > 3) REQUIRE(start.detour_fraction > 0);
      if (start.detour_fraction > 0) {
        // Every UAV is closer to its users' centroid at mid-flight than on the line.
        for (int u = 0; u < p.uavs; ++u) {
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
          const model::Vec3& o = start.trajectory.uav[u][p.slots / 2];
          const model::Vec3& l = line.uav[u][p.slots / 2];
          CHECK(std::hypot(o.x - cx, o.y - cy) < std::hypot(l.x - cx, l.y - cy));
        }
        CHECK(start.merit_end == start.merit_detour);
      }
      settings.iterations = trajectory::sca_settings(p).iterations;
      const trajectory::ScaStepResult step =
          trajectory::sca_step(p, real.nodes, real.slots, line, beams, settings);
      check_flight(p, step.trajectory);
      CHECK(step.detour_fraction == start.detour_fraction);
      CHECK(step.merit_end >= step.merit_detour);
    }
  }
}
