#pragma once
// Beamforming for a fixed trajectory (docs/model.md §6.5, paper Algorithms 1-2):
// fractional programming for the communication beams, a CRB-constrained
// sensing step, energy (8d) handled exactly, rank-one beams at the end.
//
// This is the one entry point the algorithms use (bfwot, proposed, a2c).
#include <vector>

#include "engine/model/params.hpp"
#include "engine/model/slot.hpp"
#include "engine/model/trajectory.hpp"

namespace isac::beamforming {

// Where the time of one optimize_beams call went (seconds, one thread).
struct BeamformingTiming {
  double conic_s = 0;        // inside the conic solver (setup + solve)
  double closed_form_s = 0;  // closed-form steps (sensing, multipliers, extraction)
  double total_s = 0;        // the whole call; the rest is bookkeeping
};

struct BeamformingResult {
  std::vector<model::SlotBeams> beams;  // [N], rank-one g_v and I_k, each slot's (8b)-(8c) met
                                        // where feasible, best effort where not
  // Objective (sum over slots and users of tau log2(1 + SINR), bit/Hz) of the
  // start and after every FP iteration: never decreasing.
  std::vector<double> history;
  double rank_ratio = 0;     // largest lambda2/lambda1 of the extracted covariances
  int infeasible_pairs = 0;  // (slot, UAV) pairs whose CRBs cannot all be met within P_max
  int conic_solves = 0;
  long conic_iterations = 0;  // summed over every conic solve
  int fp_iterations = 0;      // FP iterations run (history.size() - 1)
  BeamformingTiming timing;
};

// channels[n] are the channels of slot n from the trajectory's position
// o[n+1] (algorithms::trajectory_channels). `start` (optional, [N]) is a
// feasible point to start from; without it the fixed beams of docs/model.md §6.3
// (model::fixed_beams) are the start. Uses p.algorithm.bf_* settings.
BeamformingResult optimize_beams(const model::ScenarioParams& p, const model::GroundNodes& nodes,
                                 const model::Trajectory& trajectory,
                                 const std::vector<model::SlotChannels>& channels,
                                 const std::vector<model::SlotBeams>* start = nullptr);

}  // namespace isac::beamforming
