#pragma once
// `fixed`: the BFWOT straight-line trajectory with the TWOBF fixed beams.
// No optimization at all: the floor every other algorithm must beat.
#include <vector>

#include "engine/catalog/job_result.hpp"
#include "engine/scenario/realization.hpp"

namespace isac::algorithms {

// The fixed beams of docs/model.md §6.3 (model::fixed_beams) of every slot, for the
// channels of some trajectory (also used by `twobf`).
std::vector<model::SlotBeams> fixed_slot_beams(const model::ScenarioParams& p,
                                               const scenario::Realization& r,
                                               const std::vector<model::SlotChannels>& channels);

JobResult run_fixed(const model::ScenarioParams& p, const scenario::Realization& r);

}  // namespace isac::algorithms
