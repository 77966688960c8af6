#pragma once
// Block coordinate descent over beams and trajectory (docs/model.md §6.4):
// the one loop behind `proposed`, `a2c` and `sca`. The two blocks are passed
// in, so the same loop serves every trajectory step and the tests can drive
// it with steps of known effect.
//
// Start: the BFWOT solution (straight line, beams of the beam step on it).
// Round k = 1..rules.max_rounds: the trajectory step sees the outcome of the
// last round and returns a candidate (a trajectory, the FP start and budget
// for its beams), the beam step optimizes the beams on it, and the engine
// scores the pair (score_solution). The candidate replaces the current
// solution only if its objective is not lower and it is no less feasible
// (status no worse; with unmet CRBs, no smaller fraction of (slot, target)
// pairs meeting them). When the descent stops is BcdRules' to say (below);
// a trajectory step that has nothing more to offer returns an empty
// candidate. history[0] is the start's objective and history[k] the
// objective kept after round k: never decreasing, at most max_rounds + 1
// entries. learned_trajectory and learned_sum_rate are the candidate with
// the highest objective over all rounds, whether the descent kept it or not.
#include <functional>
#include <string>
#include <vector>

#include "engine/beamforming/beamforming.hpp"
#include "engine/catalog/job_result.hpp"
#include "engine/scenario/realization.hpp"

namespace isac::algorithms {

// When the descent stops (docs/model.md §6.4).
struct BcdRules {
  int max_rounds = 8;       // bcd_max_iterations
  double tolerance = 1e-3;  // a kept round gaining less (relative) ends the descent; 0: only none
  // Rejected rounds in a row that are tolerated before the descent ends:
  // worth it for a trajectory step that draws a new candidate from the same
  // solution (a learner seeded per round), not for a deterministic one.
  int patience = 0;
  // Until a round gains at least `tolerance`, the first `start_patience`
  // rounds that do not (rejected, or kept with a smaller gain) never end the
  // descent: a learner's first step from the straight line finds a flight
  // off it or stays, by the luck of its seeds, while a round without gain
  // after rounds that gained says the flight has settled.
  int start_patience = 0;

  // The job-file keys bcd_max_iterations, bcd_tolerance, bcd_patience and
  // bcd_start_patience of p.
  static BcdRules from(const model::ScenarioParams& p);
  // Throws std::invalid_argument naming the first field out of range.
  void validate() const;
};

// What the trajectory step of round `round` starts from: the solution kept
// so far and how the last round went.
struct RoundOutcome {
  int round;                                   // the coming round, 1-based
  const model::Trajectory& trajectory;         // the kept solution's
  const std::vector<model::SlotBeams>& beams;  // its beams [N]
  bool last_accepted;  // the last round's candidate was kept (false in round 1)
  double last_gain;    // its relative gain (0 when rejected and in round 1)
};

// A named share of a round's trajectory step (seconds), for the trace.
struct StepPhase {
  std::string name;
  double seconds = 0;
};

// What a trajectory step proposes. An empty trajectory (no UAVs) ends the
// descent.
struct Candidate {
  model::Trajectory trajectory;
  // The round's FP starts here ([N], feasible, at the candidate's
  // positions); empty: from the fixed beams of docs/model.md §6.3.
  std::vector<model::SlotBeams> beam_start;
  int fp_iterations = 0;          // the FP's cap in this round; 0: the job's bf_max_iterations
  std::vector<StepPhase> phases;  // the step's own split of its time
};

// Beams for a trajectory whose slot channels are given, from `start` (empty:
// the fixed beams) with at most `fp_iterations` FP iterations (0: the job's
// cap). bcd_beam_step() is the FP of docs/model.md §6.5.
using BeamStep = std::function<beamforming::BeamformingResult(
    const model::Trajectory&, const std::vector<model::SlotChannels>&,
    const std::vector<model::SlotBeams>& start, int fp_iterations)>;
using TrajectoryStep = std::function<Candidate(const RoundOutcome&)>;

BeamStep bcd_beam_step(const model::ScenarioParams& p, const scenario::Realization& r);

// One round of a descent (round 0: the BFWOT start, no trajectory step).
struct RoundTrace {
  bool accepted = true;   // the candidate was kept (the start always is)
  double objective = 0;   // the candidate's sum rate (bit/Hz), kept or not
  double gain = 0;        // relative gain of the kept objective in this round
  int fp_iterations = 0;  // FP iterations of the round's beam step
  double trajectory_s = 0, beamforming_s = 0, scoring_s = 0;  // scoring: channels too
  std::vector<StepPhase> phases;                              // the trajectory step's own split
};

// Every round of one descent, in order.
struct BcdTrace {
  std::vector<RoundTrace> rounds;
  double seconds(double RoundTrace::*phase) const;
  double phase_seconds(const std::string& name) const;  // summed over the rounds
};

JobResult run_bcd(const model::ScenarioParams& p, const scenario::Realization& r,
                  const BcdRules& rules, const BeamStep& beam_step,
                  const TrajectoryStep& trajectory_step, BcdTrace* trace = nullptr);

}  // namespace isac::algorithms
