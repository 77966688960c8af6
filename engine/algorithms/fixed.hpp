#pragma once
// `fixed`: the BFWOT straight-line trajectory with the TWOBF fixed beams.
// No optimization at all: the floor every other algorithm must beat.
#include "engine/algorithms/job_result.hpp"
#include "engine/scenario/realization.hpp"

namespace isac::algorithms {

JobResult run_fixed(const model::ScenarioParams& p, const scenario::Realization& r);

}  // namespace isac::algorithms
