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

// The beam step of the learned BCD: the BFWOT start from the fixed beams,
// every round's FP from the current beams tracked to the round's candidate
// (docs/model.md §6.4). The trajectory step calls track() with the
// candidate it returns; run_bcd then calls this step on it.
class TrackedBeamStep {
 public:
  TrackedBeamStep(const model::ScenarioParams& p, const scenario::Realization& r) : p_(p), r_(r) {}
  void track(const model::Trajectory& current, const std::vector<model::SlotBeams>& beams,
             const model::Trajectory& candidate);
  beamforming::BeamformingResult operator()(const model::Trajectory& path,
                                            const std::vector<model::SlotChannels>& channels);

 private:
  const model::ScenarioParams& p_;
  const scenario::Realization& r_;
  std::vector<model::SlotBeams> start_;  // empty: start from the fixed beams
};

// The agent of round k is seeded with agent_seed(r, algorithm, k).
JobResult run_learned_bcd(const model::ScenarioParams& p, const scenario::Realization& r,
                          TrajectoryLearner learner, LearnedBcdTiming* timing = nullptr);

JobResult run_proposed(const model::ScenarioParams& p, const scenario::Realization& r);
JobResult run_a2c(const model::ScenarioParams& p, const scenario::Realization& r);

}  // namespace isac::algorithms
