#include "engine/trajectory/beam_tracker.hpp"

#include <limits>

namespace isac::trajectory {

BeamTracker::BeamTracker(const model::ScenarioParams& p, const model::GroundNodes& nodes,
                         const std::vector<model::SlotFading>& fading,
                         const model::Trajectory& reference,
                         const std::vector<model::SlotBeams>& beams)
    : p_(p), nodes_(nodes), fading_(fading), beams_(beams), k_(model::link_constants(p)) {
  tracking_.resize(p.slots);
  for (int s = 0; s < p.slots; ++s) {
    model::BeamTracking& t = tracking_[s];
    t.reference = reference.at(s + 1);
    t.crb_threshold = p.crb_threshold;
    // The CRB-exact sensing power at the reference decides which UAVs
    // re-solve their power split: those whose CRBs fit in P_max there.
    t.adapt.assign(p.uavs, true);
    t.p_max = std::numeric_limits<double>::max();
    const model::SlotRateGradient at = model::slot_rate_gradient(
        t.reference, nodes, fading[s], beams[s], k_, p.slot_duration(), &t, false);
    for (int u = 0; u < p.uavs; ++u) t.adapt[u] = at.sensing_power[u] <= p.p_max;
    t.p_max = p.p_max;
    // The user beams follow in the FP's closed form (fitted to the beams here).
    model::fit_fp_tracking(t.reference, nodes, fading[s], beams[s], k_, t);
  }
}

std::vector<model::SlotBeams> BeamTracker::beams_at(const model::Trajectory& trajectory) const {
  std::vector<model::SlotBeams> out;
  out.reserve(p_.slots);
  for (int s = 0; s < p_.slots; ++s)
    out.push_back(model::tracked_beams(trajectory.at(s + 1), nodes_, fading_[s], beams_[s], k_,
                                       tracking_[s]));
  return out;
}

}  // namespace isac::trajectory
