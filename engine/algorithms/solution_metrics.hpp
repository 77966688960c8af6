#pragma once
// Scores a complete solution (trajectory + beams of every slot) with the
// engine's own model, the same way for every algorithm: what goes into the
// results never comes from an optimizer's internal bookkeeping.
#include <vector>

#include "engine/catalog/job_result.hpp"
#include "engine/model/slot.hpp"
#include "engine/model/trajectory.hpp"
#include "engine/scenario/realization.hpp"

namespace isac::algorithms {

// Relative slack under which a constraint met "exactly" (e.g. a CRB beam
// sized to equality) still counts as met despite rounding.
inline constexpr double kRelativeTolerance = 1e-9;
inline constexpr double kLengthTolerance = 1e-6;  // m

// Channels of every slot for a trajectory: slot n (0-based) is served from
// o[n+1], the position reached by flying it.
std::vector<model::SlotChannels> trajectory_channels(const model::ScenarioParams& p,
                                                     const scenario::Realization& r,
                                                     const model::Trajectory& trajectory);

// Fills every field of JobResult except history and wall_time_s
// (learned_trajectory and learned_sum_rate: the solution's own). `channels`
// must be trajectory_channels(p, r, trajectory); algorithms that built them
// anyway pass them in rather than paying for them twice.
JobResult score_solution(const model::ScenarioParams& p, const scenario::Realization& r,
                         const model::Trajectory& trajectory,
                         const std::vector<model::SlotChannels>& channels,
                         const std::vector<model::SlotBeams>& beams);

}  // namespace isac::algorithms
