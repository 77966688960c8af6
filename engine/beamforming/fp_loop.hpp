#pragma once
// The FP loop behind optimize_beams, with a hook that sees the state before
// every step (used by `isac bf export-sdp` to write the conic step of one
// slot and iteration, and by tests).
#include <functional>

#include "engine/beamforming/beamforming.hpp"
#include "engine/beamforming/slot_problem.hpp"
#include "solvers/conic/settings.hpp"

namespace isac::beamforming {

enum class StepKind { comm, sensing };

// The state a step of one slot starts from: its data, the beams before the
// step and the energy prices the step was finally solved with.
struct StepTrace {
  int iteration = 0;  // 0-based FP iteration
  StepKind step = StepKind::comm;
  int slot = 0;
  const SlotProblem* problem = nullptr;
  const ScaledBeams* beams = nullptr;
  const Eigen::VectorXd* price = nullptr;
};

using StepObserver = std::function<void(const StepTrace&)>;

struct FpOptions {
  conic::Settings conic;  // the conic comm step's settings; its eps is the tightest used
  // A slot's comm step is solved to eps = inexact_factor x (its last FP
  // iteration's relative gain), clamped to [conic.eps_abs, loosest_eps];
  // inexact_factor 0 solves every step to conic.eps_abs.
  double inexact_factor = 0.01;
  double loosest_eps = 1e-3;
  StepObserver observer;  // may be empty
};

// The settings the loop uses by default: eps 1e-6 at the tightest (the steps
// of a converging slot are accurate well beyond the FP tolerance; every step
// is checked on the true objective anyway), warm starts across FP iterations
// (consecutive steps of a slot differ little, so a warm solve needs fewer
// iterations; docs/experiments-log.md, "Beamforming (plain FP step, conic
// path)"), at most 20000 iterations.
conic::Settings default_conic_settings();

BeamformingResult run_fp(const model::ScenarioParams& p, const model::GroundNodes& nodes,
                         const model::Trajectory& trajectory,
                         const std::vector<model::SlotChannels>& channels,
                         const std::vector<model::SlotBeams>* start, const FpOptions& options);

}  // namespace isac::beamforming
