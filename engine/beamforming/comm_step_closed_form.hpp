#pragma once
// The G-update of the communication step in closed form. For a power
// multiplier mu_u of UAV u the surrogate (comm_weights.hpp) is maximized by
// the rank-one G_v = g_v g_v^H with
//   g_v = psi_v sqrt(1 + chi_v) (B_u + (price_u + mu_u) I)^{-1} h_v,
// and mu_u >= 0 is the least value whose beams fit the budget (bisection on
// the decreasing power). This is the exact optimum of the same convex
// program the conic step solves (tests compare them).
#include "engine/beamforming/comm_weights.hpp"

namespace isac::beamforming {

// The users' beams (M x V, P_max units); users of frozen UAVs get zero.
model::CMatrix comm_step_closed_form(const SlotProblem& sp, const CommWeights& cw);

}  // namespace isac::beamforming
