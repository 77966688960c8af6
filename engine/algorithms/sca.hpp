#pragma once
// `sca`: block coordinate descent alternating the FP beamforming with
// trajectory rounds, under run_bcd's acceptance rule (docs/model.md §6.7):
// the first flies each UAV to its users (trajectory/model_based/detour.hpp), the others
// take the successive-convex-approximation step (trajectory/model_based/sca_step.hpp).
#include "engine/algorithms/bcd.hpp"
#include "engine/trajectory/model_based/sca_step.hpp"

namespace isac::algorithms {

// What the trajectory step did in one BCD round.
struct ScaRound {
  double merit_start = 0, merit_end = 0;  // bit/Hz, the step's merit (tracked beams)
  int subproblems = 0, kept = 0;
  bool detour = false;                   // the detour round (no SCA step, no merit)
  std::vector<double> detour_fractions;  // [U] of each UAV's detour there
};

// sca's trajectory step; `log` (optional) receives one ScaRound per round
// that returned a candidate. Its rounds name the phases "merit" (merit,
// gradients, candidates' checks, the detour's construction) and
// "projection".
TrajectoryStep sca_trajectory_step(const model::ScenarioParams& p, const scenario::Realization& r,
                                   std::vector<ScaRound>* log = nullptr);

// sca's stopping rule: patience 1, so that a rejected detour round is
// followed by the SCA step; its step ends the descent after a rejected SCA
// round (a deterministic step would repeat it). The start patience does not
// apply.
BcdRules sca_rules(const model::ScenarioParams& p);

JobResult run_sca(const model::ScenarioParams& p, const scenario::Realization& r,
                  BcdTrace* trace = nullptr, std::vector<ScaRound>* log = nullptr);

}  // namespace isac::algorithms
