#include "engine/algorithms/twobf.hpp"

#include "engine/algorithms/agent_seed.hpp"
#include "engine/algorithms/fixed.hpp"
#include "engine/algorithms/solution_metrics.hpp"
#include "engine/trajectory/learned/trajectory_learner.hpp"
#include "engine/trajectory/straight_line.hpp"

namespace isac::algorithms {

JobResult run_twobf(const model::ScenarioParams& p, const scenario::Realization& r) {
  trajectory::UavEnvSettings env_settings;
  env_settings.fixed_beams_at_positions = true;
  trajectory::UavEnvironment env(p, r.nodes, r.slots, {}, env_settings);
  // Exploration starts around the BFWOT line, as in the first BCD round.
  const model::Trajectory line = trajectory::straight_line(p);
  const model::Trajectory path =
      trajectory::learn_trajectory_ddpg(env, agent_seed(r, "twobf", 0), &line,
                                        trajectory::learner_settings(p))
          .trajectory;
  const std::vector<model::SlotChannels> channels = trajectory_channels(p, r, path);
  JobResult out = score_solution(p, r, path, channels, fixed_slot_beams(p, r, channels));
  out.history = {out.sum_rate};
  return out;
}

}  // namespace isac::algorithms
