#pragma once
// `bfwot` (beamforming without trajectory, docs/model.md §6.2): the FP beamforming of
// engine/beamforming on the straight-line trajectory.
#include "engine/catalog/job_result.hpp"
#include "engine/scenario/realization.hpp"

namespace isac::algorithms {

JobResult run_bfwot(const model::ScenarioParams& p, const scenario::Realization& r);

}  // namespace isac::algorithms
