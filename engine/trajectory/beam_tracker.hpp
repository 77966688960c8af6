#pragma once
// The beams of one solution carried to other positions (model::BeamTracking,
// docs/model.md §6.7, "Merit"): per slot, the user beams re-solved in the
// FP's closed form with the solution's weights, the power split re-solved
// for every UAV whose CRBs fitted in P_max at the reference. The `sca` merit
// scores trajectories with them, and a BCD round starts its FP from them
// (an FP continued from beams aimed at the new positions ends higher than
// one started from the fixed beams: docs/model.md §6.4).
#include <vector>

#include "engine/model/params.hpp"
#include "engine/model/slot.hpp"
#include "engine/model/slot_gradient.hpp"
#include "engine/model/trajectory.hpp"

namespace isac::trajectory {

class BeamTracker {
 public:
  // `beams[s]` were designed for slot s at reference.at(s + 1).
  BeamTracker(const model::ScenarioParams& p, const model::GroundNodes& nodes,
              const std::vector<model::SlotFading>& fading, const model::Trajectory& reference,
              const std::vector<model::SlotBeams>& beams);

  const model::BeamTracking& slot(int s) const { return tracking_[s]; }
  const model::LinkConstants& constants() const { return k_; }

  // The tracked beams of every slot at `trajectory` (a slot's beams are
  // unchanged where its tracking is infeasible, model::tracked_beams).
  std::vector<model::SlotBeams> beams_at(const model::Trajectory& trajectory) const;

 private:
  const model::ScenarioParams& p_;
  const model::GroundNodes& nodes_;
  const std::vector<model::SlotFading>& fading_;
  const std::vector<model::SlotBeams>& beams_;
  model::LinkConstants k_;
  std::vector<model::BeamTracking> tracking_;
};

}  // namespace isac::trajectory
