#pragma once
// Seeds of the learning agents inside an algorithm. They derive from what
// identifies the work -- the sweep's seed and the realization (both carried
// by the Realization), the algorithm's name and the BCD round -- and from
// nothing about how it is run (thread, batch, position in a batch), so a
// job's result is bit-identical however the sweep is scheduled. The
// parameter point is left out on purpose: like the realization's draws, the
// agents' streams are common random numbers across CRB thresholds or powers.
#include <cstdint>
#include <string_view>

#include "engine/scenario/realization.hpp"

namespace isac::algorithms {

std::uint64_t agent_seed(const scenario::Realization& r, std::string_view algorithm, int round);

}  // namespace isac::algorithms
