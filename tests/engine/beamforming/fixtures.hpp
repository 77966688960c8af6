#pragma once
// Shared set-up of the beamforming tests: a realization, its straight-line
// trajectory and channels, and checks of (8b)-(8d) by the engine's model.
#include <vector>

#include <string>

#include "engine/beamforming/beamforming.hpp"
#include "engine/beamforming/fp_loop.hpp"
#include "engine/beamforming/slot_problem.hpp"
#include "engine/model/params.hpp"
#include "engine/scenario/realization.hpp"
#include "solvers/conic/sdpa_format.hpp"

namespace isac::beamforming::test {

struct Case {
  model::ScenarioParams params;
  scenario::Realization realization;
  model::Trajectory trajectory;
  std::vector<model::SlotChannels> channels;
};

// Realization `index` of seed 2026 on the BFWOT straight line.
Case make_case(const model::ScenarioParams& p, int index);

// A small instance (N slots) for the step-level tests.
model::ScenarioParams small_params(int slots);

// Worst relative violations of (8b) (CRB over Gamma, only for (slot, UAV)
// pairs that are not infeasible), (8c) and (8d) at the beams, by
// model::evaluate_slot.
struct Violations {
  double crb = 0;
  double power = 0;
  double energy = 0;
  bool finite = true;  // no NaN or infinity in any beam
};
Violations check_constraints(const Case& c, const std::vector<model::SlotBeams>& beams);

// The state one step of one slot started from, copied out of an FP run.
struct StepState {
  int iteration = 0;
  int slot = 0;
  SlotProblem problem;
  ScaledBeams beams;
  Eigen::VectorXd price;
};

// States of `step` at every iteration below `iterations`, for the slots in
// `slots`, from optimize_beams' loop on the case (conic comm step).
std::vector<StepState> collect_states(const Case& c, int iterations, StepKind step,
                                      const std::vector<int>& slots);

// Runs /usr/bin/csdp on an SDPA problem (written to a temporary file) and
// returns its primal objective; a missing csdp or a failed run fails the test.
double csdp_objective(const conic::SdpaProblem& problem, const std::string& tag);
// The same for a .dat-s file already on disk.
double csdp_objective_of_file(const std::string& path);

// Our solver on a program with tight tolerances; returns the primal objective.
double solve_tight(const conic::ConicProblem& problem, conic::ConicSolution* solution = nullptr);

double relative_error(double a, double b);

}  // namespace isac::beamforming::test
