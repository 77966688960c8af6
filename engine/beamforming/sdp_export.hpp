#pragma once
// The conic steps in SDPA form, for comparison with other SDP solvers
// (csdp): each native Hermitian block G becomes the real embedding
// [[Re G, -Im G], [Im G, Re G]] >= 0 of order 2M (the same feasible set and
// optimal value; conic::to_conic detects the structure and maps it back).
#include <string>

#include "engine/beamforming/fp_loop.hpp"
#include "solvers/conic/sdpa_format.hpp"

namespace isac::beamforming {

// The same program with every Hermitian PSD block replaced by its real
// embedding (a real PSD block); no other cone changes.
conic::ConicProblem embed_hermitian_blocks(const conic::ConicProblem& problem);

// The SDPA form of a step's program (no equality or second-order rows).
conic::SdpaProblem step_sdpa(const conic::ConicProblem& problem);

// The conic program of `step` in `slot` at FP iteration `iteration`
// (0-based) of optimize_beams on these inputs, built from the state that step
// started from. Throws std::invalid_argument when the run stops before that
// iteration or the slot has no program (every UAV frozen).
conic::ConicProblem step_program(const model::ScenarioParams& p, const model::GroundNodes& nodes,
                                 const model::Trajectory& trajectory,
                                 const std::vector<model::SlotChannels>& channels, int slot,
                                 int iteration, StepKind step);

}  // namespace isac::beamforming
