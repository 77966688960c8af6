#include "engine/algorithms/bfwot.hpp"

#include <utility>

#include "engine/algorithms/solution_metrics.hpp"
#include "engine/beamforming/beamforming.hpp"
#include "engine/trajectory/straight_line.hpp"

namespace isac::algorithms {

BeamformedTrajectory beamform_trajectory(const model::ScenarioParams& p,
                                         const scenario::Realization& r,
                                         const model::Trajectory& trajectory) {
  const std::vector<model::SlotChannels> channels = trajectory_channels(p, r, trajectory);
  beamforming::BeamformingResult bf = beamforming::optimize_beams(p, r.nodes, trajectory, channels);
  JobResult out = score_solution(p, r, trajectory, channels, bf.beams);
  out.history = bf.history;
  out.rank_ratio = bf.rank_ratio;
  out.infeasible_pairs = bf.infeasible_pairs;
  // A slot-UAV pair that cannot meet its CRBs is reported as such even if
  // the scorer's own check (CRB within 1e-9) would say the same anyway.
  if (out.infeasible_pairs > 0 && out.status == JobStatus::ok) out.status = JobStatus::crb_unmet;
  return {std::move(out), std::move(bf.beams)};
}

JobResult run_bfwot(const model::ScenarioParams& p, const scenario::Realization& r) {
  return beamform_trajectory(p, r, trajectory::straight_line(p)).result;
}

}  // namespace isac::algorithms
