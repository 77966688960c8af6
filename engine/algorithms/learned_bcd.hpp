#pragma once
// `proposed` (BCD with the FP beamforming step and a DDPG trajectory step)
// and `a2c` (the same descent with an A2C trajectory learner): run_bcd with
// the FP of docs/model.md §6.5 as the beam step, started in every round from
// the current beams tracked to the candidate (trajectory::BeamTracker), and
// the UAV environment as the learner's task.
#include "engine/algorithms/bcd.hpp"
#include "engine/trajectory/learned/trajectory_learner.hpp"

namespace isac::algorithms {

enum class TrajectoryLearner { ddpg, a2c };

// The trajectory step of the learned BCD: fresh agents of the learner flown
// on the realization, the agent of round k seeded with
// agent_seed(r, algorithm, k); the candidate's FP starts from the current
// beams tracked to its flight (docs/model.md §6.4). DDPG's rounds name the
// phases "updates" and "environment".
// The learner's settings are trajectory::learner_settings(p) unless given.
TrajectoryStep learned_trajectory_step(const model::ScenarioParams& p,
                                       const scenario::Realization& r, TrajectoryLearner learner);
TrajectoryStep learned_trajectory_step(const model::ScenarioParams& p,
                                       const scenario::Realization& r, TrajectoryLearner learner,
                                       const trajectory::LearnerSettings& settings);

JobResult run_learned_bcd(const model::ScenarioParams& p, const scenario::Realization& r,
                          TrajectoryLearner learner, BcdTrace* trace = nullptr);

JobResult run_proposed(const model::ScenarioParams& p, const scenario::Realization& r);
JobResult run_a2c(const model::ScenarioParams& p, const scenario::Realization& r);

}  // namespace isac::algorithms
