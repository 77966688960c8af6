#pragma once
// What the trajectory steps' tests check a flight against: the small
// clustered scenario with a budget that binds, (8d)-(8h) and the energy
// budget, the straight line's FP beams, and the steps and hovers of a path.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "engine/algorithms/solution_metrics.hpp"
#include "engine/beamforming/beamforming.hpp"
#include "engine/model/energy.hpp"
#include "engine/model/geometry.hpp"
#include "engine/scenario/realization.hpp"
#include "tests/engine/algorithms/small_scenario.hpp"

namespace isac::test {

inline model::ScenarioParams small_params() {
  model::ScenarioParams p = small_clustered_params();
  p.energy_budget = 12 * 880.0;
  p.algorithm.bf_comm_step = model::CommStep::closed_form;
  p.algorithm.bcd_max_iterations = 3;
  return p;
}

inline void check_flight(const model::ScenarioParams& p, const model::Trajectory& t) {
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
inline std::vector<model::SlotBeams> line_beams(const model::ScenarioParams& p,
                                                const scenario::Realization& real,
                                                const model::Trajectory& line) {
  const auto channels = algorithms::trajectory_channels(p, real, line);
  return beamforming::optimize_beams(p, real.nodes, line, channels).beams;
}

// Horizontal length of UAV u's step into slot n.
inline double horizontal_step(const model::Trajectory& t, int u, int n) {
  const model::Vec3 &a = t.uav[u][n - 1], &b = t.uav[u][n];
  return std::hypot(b.x - a.x, b.y - a.y);
}

// The slots n >= first (below N) in which UAV u of `hover` stands still.
inline std::vector<int> hover_slots(const model::Trajectory& hover, int u, int first) {
  std::vector<int> out;
  for (int n = first; n < hover.slots(); ++n)
    if (!(horizontal_step(hover, u, n) > 0)) out.push_back(n);
  return out;
}

}  // namespace isac::test
