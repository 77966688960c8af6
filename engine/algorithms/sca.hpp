#pragma once
// `sca`: block coordinate descent alternating the FP beamforming
// (beamforming::optimize_beams) with trajectory rounds, under run_bcd's
// acceptance rule (docs/model.md §6.7): the first flies each UAV to its
// users (trajectory/detour.hpp), the others take the successive-convex-
// approximation step (trajectory/sca_step.hpp).
#include "engine/algorithms/bcd.hpp"
#include "engine/trajectory/sca_step.hpp"

namespace isac::algorithms {

// FP iterations of the beam step in each BCD round (docs/model.md §6.7): the
// round continues from beams already aimed at the new positions, and the
// descent's later rounds carry the FP on where a round stops it.
inline constexpr int kRoundFpIterations = 15;

// What the trajectory step did in one BCD round.
struct ScaRound {
  double merit_start = 0, merit_end = 0;  // bit/Hz, the step's merit (tracked beams)
  int subproblems = 0, kept = 0;
  bool detour = false;                   // the detour round (no SCA step, no merit)
  std::vector<double> detour_fractions;  // [U] of each UAV's detour there
};

struct ScaBcdTiming {
  BcdTiming bcd;
  trajectory::ScaTiming step;  // the trajectory step's own split
  std::vector<ScaRound> rounds;
  // FP iterations of every beam step: [0] the BFWOT start, [k] round k.
  std::vector<int> fp_iterations;
};

JobResult run_sca(const model::ScenarioParams& p, const scenario::Realization& r,
                  ScaBcdTiming* timing = nullptr);

}  // namespace isac::algorithms
