#pragma once
// `twobf` (trajectory without beamforming, docs/model.md §6.2): a DDPG trajectory
// for the fixed beams of docs/model.md §6.3, which the environment recomputes from
// the channels at the positions actually flown (UavEnvSettings::
// fixed_beams_at_positions); the solution is that trajectory with those
// beams. One trajectory step, seeded with agent_seed(r, "twobf", 0), with
// the BFWOT straight line as its demonstration (as the first BCD round of
// `proposed` has).
#include "engine/catalog/job_result.hpp"
#include "engine/scenario/realization.hpp"

namespace isac::algorithms {

JobResult run_twobf(const model::ScenarioParams& p, const scenario::Realization& r);

}  // namespace isac::algorithms
