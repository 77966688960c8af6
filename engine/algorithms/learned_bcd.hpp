#pragma once
// `proposed` (BCD with the FP beamforming step and a DDPG trajectory step)
// and `a2c` (the same descent with an A2C trajectory learner): run_bcd with
// beamforming::optimize_beams as the beam step, started in every round from
// the current beams tracked to the candidate (trajectory::BeamTracker), and
// the UAV environment as the learner's task.
#include "engine/algorithms/bcd.hpp"
#include "engine/trajectory/trajectory_learner.hpp"

namespace isac::algorithms {

enum class TrajectoryLearner { ddpg, a2c };

struct LearnedBcdTiming {
  BcdTiming bcd;
  trajectory::LearnerTiming learner;  // DDPG only: updates vs environment steps
};

// The agent of round k is seeded with agent_seed(r, algorithm, k).
JobResult run_learned_bcd(const model::ScenarioParams& p, const scenario::Realization& r,
                          TrajectoryLearner learner, LearnedBcdTiming* timing = nullptr);

JobResult run_proposed(const model::ScenarioParams& p, const scenario::Realization& r);
JobResult run_a2c(const model::ScenarioParams& p, const scenario::Realization& r);

}  // namespace isac::algorithms
