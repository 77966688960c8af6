#pragma once
// The fixed beams of the TWOBF baseline (docs/model.md §6.3): a steering beam towards
// each target with the least power that meets its CRB, and MRT for the users
// with the rest of P_max split equally.
#include "engine/model/slot.hpp"

namespace isac::model {

struct FixedBeamSettings {
  double p_max = 1.0;
  double noise_power = 1e-14;
  double crb_threshold = 1e-6;
};

// When a UAV's targets together need more than P_max, their powers are
// scaled down in proportion so that they use exactly P_max (best effort: those
// CRBs are then unmet) and its users get nothing.
SlotBeams fixed_beams(const SlotChannels& channels, const GroundNodes& nodes, int uavs,
                      const FixedBeamSettings& s);

}  // namespace isac::model
