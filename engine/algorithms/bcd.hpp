#pragma once
// Block coordinate descent over beams and trajectory (docs/model.md §6.4, the
// `proposed` and `a2c` algorithms). The two blocks are passed in, so the
// same loop serves both learners and the tests can drive it with steps of
// known effect.
//
// Start: the BFWOT solution (straight line, beams of the beam step on it).
// Round k = 1..bcd_max_iterations: the trajectory step with the current
// beams gives a candidate trajectory, the beam step optimizes the beams on
// it, and the engine scores the pair (score_solution). The candidate
// replaces the current solution only if its objective is not lower and it
// is no less feasible (status no worse; with unmet CRBs, no smaller fraction
// of (slot, target) pairs meeting them). An accepted round whose relative
// gain is below bcd_tolerance ends the descent, and so does a rejected round
// beyond the step's patience, except for the rounds start patience forgives
// (below). history[0] is the start's objective and history[k] the
// objective kept after round k: never decreasing, at most
// bcd_max_iterations + 1 entries. learned_trajectory and learned_sum_rate
// are the candidate with the highest objective over all rounds, whether the
// descent kept it or not.
#include <functional>
#include <vector>

#include "engine/algorithms/job_result.hpp"
#include "engine/beamforming/beamforming.hpp"
#include "engine/scenario/realization.hpp"

namespace isac::algorithms {

// Beams for a trajectory whose slot channels are given.
using BeamStep = std::function<beamforming::BeamformingResult(
    const model::Trajectory&, const std::vector<model::SlotChannels>&)>;
// A candidate trajectory for the current solution's beams in round `round`
// (1-based), starting from the current trajectory; an empty one (no UAVs)
// ends the descent.
using TrajectoryStep = std::function<model::Trajectory(
    const model::Trajectory& current, const std::vector<model::SlotBeams>& beams, int round)>;

// Where the time of one descent went (seconds); the trajectory step's own
// split is the caller's to record.
struct BcdTiming {
  double beamforming_s = 0;
  double trajectory_s = 0;
  double scoring_s = 0;  // channels and score_solution
};

int bcd_history_capacity(const model::ScenarioParams& p);

// `patience` rejected rounds in a row are tolerated before the descent ends:
// worth it for a trajectory step that draws a new candidate from the same
// solution (a learner seeded per round), not for a deterministic one. Until
// a round gains at least bcd_tolerance, the first `start_patience` rounds
// that do not (rejected, or accepted with a smaller gain) never end the
// descent: a learner's first step from the straight line finds a flight off
// it or stays, by the luck of its seeds, while a round without gain after
// rounds that gained says the flight has settled.
JobResult run_bcd(const model::ScenarioParams& p, const scenario::Realization& r,
                  const BeamStep& beam_step, const TrajectoryStep& trajectory_step,
                  BcdTiming* timing = nullptr, int patience = 0, int start_patience = 0);

}  // namespace isac::algorithms
