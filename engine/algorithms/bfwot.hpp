#pragma once
// `bfwot` (beamforming without trajectory, docs/model.md §6.2): the FP beamforming of
// engine/beamforming on the straight-line trajectory.
#include <vector>

#include "engine/catalog/job_result.hpp"
#include "engine/model/slot.hpp"
#include "engine/model/trajectory.hpp"
#include "engine/scenario/realization.hpp"

namespace isac::algorithms {

JobResult run_bfwot(const model::ScenarioParams& p, const scenario::Realization& r);

// bfwot's beamforming and scoring on a trajectory of the caller's (U paths of
// N+1 positions), so that any flight is judged with the beams the engine
// would give it; run_bfwot is this on the straight line.
struct BeamformedTrajectory {
  JobResult result;
  std::vector<model::SlotBeams> beams;  // [N], the beams `result` scores
};

BeamformedTrajectory beamform_trajectory(const model::ScenarioParams& p,
                                         const scenario::Realization& r,
                                         const model::Trajectory& trajectory);

}  // namespace isac::algorithms
