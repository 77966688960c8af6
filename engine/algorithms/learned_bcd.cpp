#include "engine/algorithms/learned_bcd.hpp"

#include <functional>

#include "engine/algorithms/agent_seed.hpp"
#include "engine/trajectory/beam_tracker.hpp"

namespace isac::algorithms {

void TrackedBeamStep::track(const model::Trajectory& current,
                            const std::vector<model::SlotBeams>& beams,
                            const model::Trajectory& candidate) {
  start_ = trajectory::BeamTracker(p_, r_.nodes, r_.slots, current, beams).beams_at(candidate);
}

beamforming::BeamformingResult TrackedBeamStep::operator()(
    const model::Trajectory& path, const std::vector<model::SlotChannels>& channels) {
  beamforming::BeamformingResult bf =
      beamforming::optimize_beams(p_, r_.nodes, path, channels, start_.empty() ? nullptr : &start_);
  start_.clear();
  return bf;
}

JobResult run_learned_bcd(const model::ScenarioParams& p, const scenario::Realization& r,
                          TrajectoryLearner learner, LearnedBcdTiming* timing) {
  const char* name = learner == TrajectoryLearner::ddpg ? "proposed" : "a2c";
  const trajectory::LearnerSettings settings = trajectory::learner_settings(p);
  trajectory::LearnerTiming learner_time;
  TrackedBeamStep tracked(p, r);
  const BeamStep beam_step = std::ref(tracked);
  const TrajectoryStep trajectory_step =
      [&](const model::Trajectory& current, const std::vector<model::SlotBeams>& beams, int round) {
        // The reward scores each slot with beams re-adapted to the positions
        // flown (docs/model.md §6.4): the current
        // beams, held fixed, would be mis-aimed anywhere else.
        trajectory::UavEnvSettings reward;
        reward.fixed_beams_at_positions = true;
        trajectory::UavEnvironment env(p, r.nodes, r.slots, {}, reward);
        const std::uint64_t seed = agent_seed(r, name, round);
        model::Trajectory flight;
        if (learner == TrajectoryLearner::a2c) {
          flight = trajectory::learn_trajectory_a2c(env, seed, settings).trajectory;
        } else {
          // Each round trains fresh agents that start around the current
          // trajectory (their demonstration), so round k refines round k-1's flight.
          flight = trajectory::learn_trajectory_ddpg(env, seed, &current, settings, &learner_time)
                       .trajectory;
        }
        tracked.track(current, beams, flight);
        return flight;
      };
  JobResult out = run_bcd(p, r, beam_step, trajectory_step, timing ? &timing->bcd : nullptr,
                          p.algorithm.bcd_patience, p.algorithm.bcd_start_patience);
  if (timing) {
    timing->learner.update_s += learner_time.update_s;
    timing->learner.env_s += learner_time.env_s;
  }
  return out;
}

JobResult run_proposed(const model::ScenarioParams& p, const scenario::Realization& r) {
  return run_learned_bcd(p, r, TrajectoryLearner::ddpg);
}

JobResult run_a2c(const model::ScenarioParams& p, const scenario::Realization& r) {
  return run_learned_bcd(p, r, TrajectoryLearner::a2c);
}

}  // namespace isac::algorithms
