#include "engine/algorithms/learned_bcd.hpp"

#include "engine/algorithms/agent_seed.hpp"
#include "engine/trajectory/beam_tracker.hpp"

namespace isac::algorithms {

TrajectoryStep learned_trajectory_step(const model::ScenarioParams& p,
                                       const scenario::Realization& r, TrajectoryLearner learner) {
  return learned_trajectory_step(p, r, learner, trajectory::learner_settings(p));
}

TrajectoryStep learned_trajectory_step(const model::ScenarioParams& p,
                                       const scenario::Realization& r, TrajectoryLearner learner,
                                       const trajectory::LearnerSettings& settings) {
  return [&p, &r, learner, settings](const RoundOutcome& last) {
    const char* name = learner == TrajectoryLearner::ddpg ? "proposed" : "a2c";
    // The reward scores each slot with beams re-adapted to the positions
    // flown (docs/model.md §6.4): the current beams, held fixed, would be
    // mis-aimed anywhere else.
    trajectory::UavEnvSettings reward;
    reward.fixed_beams_at_positions = true;
    trajectory::UavEnvironment env(p, r.nodes, r.slots, {}, reward);
    const std::uint64_t seed = agent_seed(r, name, last.round);
    Candidate out;
    if (learner == TrajectoryLearner::a2c) {
      out.trajectory = trajectory::learn_trajectory_a2c(env, seed, settings).trajectory;
    } else {
      // Each round trains fresh agents that start around the current
      // trajectory (their demonstration), so round k refines round k-1's flight.
      trajectory::LearnerTiming time;
      out.trajectory =
          trajectory::learn_trajectory_ddpg(env, seed, &last.trajectory, settings, &time)
              .trajectory;
      out.phases = {{"updates", time.update_s}, {"environment", time.env_s}};
    }
    out.beam_start = trajectory::BeamTracker(p, r.nodes, r.slots, last.trajectory, last.beams)
                         .beams_at(out.trajectory);
    return out;
  };
}

JobResult run_learned_bcd(const model::ScenarioParams& p, const scenario::Realization& r,
                          TrajectoryLearner learner, BcdTrace* trace) {
  return run_bcd(p, r, BcdRules::from(p), bcd_beam_step(p, r),
                 learned_trajectory_step(p, r, learner), trace);
}

JobResult run_proposed(const model::ScenarioParams& p, const scenario::Realization& r) {
  return run_learned_bcd(p, r, TrajectoryLearner::ddpg);
}

JobResult run_a2c(const model::ScenarioParams& p, const scenario::Realization& r) {
  return run_learned_bcd(p, r, TrajectoryLearner::a2c);
}

}  // namespace isac::algorithms
