#include "engine/algorithms/fixed.hpp"

#include "engine/algorithms/solution_metrics.hpp"
#include "engine/model/fixed_beams.hpp"
#include "engine/trajectory/straight_line.hpp"

namespace isac::algorithms {

std::vector<model::SlotBeams> fixed_slot_beams(const model::ScenarioParams& p,
                                               const scenario::Realization& r,
                                               const std::vector<model::SlotChannels>& channels) {
  const model::FixedBeamSettings settings{p.p_max, p.noise_power, p.crb_threshold};
  std::vector<model::SlotBeams> beams;
  beams.reserve(channels.size());
  for (const model::SlotChannels& ch : channels)
    beams.push_back(model::fixed_beams(ch, r.nodes, p.uavs, settings));
  return beams;
}

JobResult run_fixed(const model::ScenarioParams& p, const scenario::Realization& r) {
  const model::Trajectory trajectory = trajectory::straight_line(p);
  const std::vector<model::SlotChannels> channels = trajectory_channels(p, r, trajectory);
  JobResult out = score_solution(p, r, trajectory, channels, fixed_slot_beams(p, r, channels));
  out.history = {out.sum_rate};
  return out;
}

}  // namespace isac::algorithms
