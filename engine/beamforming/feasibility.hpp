#pragma once
// Feasibility of one slot's beams: the best effort of a frozen (infeasible)
// UAV, the repair of a start that misses a CRB, and the per-UAV power (8c).
#include "engine/beamforming/slot_problem.hpp"

namespace isac::beamforming {

// A frozen UAV (sum_k need_k > 1: its CRBs cannot all be met within P_max):
// its users get nothing; its targets, cheapest first, get their least-power
// CRB beams while the budget lasts, and the remaining power goes to the
// others along their principal Fisher directions, in proportion to their
// need (each then misses its CRB by the same factor).
void best_effort_beams(const SlotProblem& sp, int uav, ScaledBeams& beams);

// Makes a start feasible for every UAV that is not frozen: if one of its
// targets misses its CRB, all its targets get their least-power beams; then
// fit_user_power. Frozen UAVs get best_effort_beams.
void repair_slot(const SlotProblem& sp, ScaledBeams& beams);

// Scales each UAV's user beams down so that users + sensing <= 1 (P_max);
// the sensing covariances are never touched (they carry the CRBs).
void fit_user_power(const SlotProblem& sp, ScaledBeams& beams);

// Whether every target of UAV u meets tr(Q_k I_k) >= need_k (relative slack 1e-12).
bool crbs_met(const SlotProblem& sp, const ScaledBeams& beams, int uav);

}  // namespace isac::beamforming
