#pragma once
// A slot's sum rate as a function of the UAV positions, with its exact
// gradient (forward-mode, engine/model/dual.hpp), for beams held fixed or
// re-adapted to the positions (docs/model.md §6, "Trajectory optimization
// (sca)"). The same for a target's CRB and a path's flight energy.
#include <optional>
#include <vector>

#include "engine/model/slot.hpp"

namespace isac::model {

// How the beams of a slot follow the UAVs when these move away from the
// positions the beams were designed for. Without it the beams stay as they
// are (the rate of evaluate_slot). With it, for each UAV u:
// - each beam (g_v of its users, I_k of its targets) is re-phased per antenna
//   by exp(-j pi m (sin theta - sin theta_ref)), theta the elevation of the
//   beam's own user or target: the line-of-sight response a(theta)^H g the
//   beam was designed with is kept as the node moves across the array;
// - where `adapt[u]`, each I_k is scaled to meet its CRB with equality at the
//   new position, and the user beams are scaled by one factor so that the
//   UAV spends exactly P_max (the power split re-solved in closed form).
struct BeamTracking {
  std::vector<Vec3> reference;  // [U] positions the beams were designed for
  std::vector<bool> adapt;      // [U] re-solve the power split of UAV u
  double p_max = 1.0;
  double crb_threshold = 1e-6;
  // Optional (empty: the user beams are re-phased instead). The user beams
  // re-solved in the closed form of the FP communication step with its
  // weights held: g_v = c_v (B_u + mu_u I)^{-1} h_{v,u}, B_u = sum_w
  // psi_w^2 h_{w,u} h_{w,u}^H, then scaled by one factor per UAV to the power
  // the UAV gives its users (P_max less sensing where adapted, else as
  // before).
  std::vector<double> fp_weight;          // [V] psi_w^2
  std::vector<double> fp_coefficient;     // [V] c_v = psi_v sqrt(1 + chi_v)
  std::vector<double> fp_regularization;  // [U] mu_u
};

// The FP weights of `beams` at `positions` (from their SINRs) and the mu_u
// that fits the beams to the closed form best (least squares), stored in
// `tracking`.
void fit_fp_tracking(const std::vector<Vec3>& positions, const GroundNodes& nodes,
                     const SlotFading& fading, const SlotBeams& beams, const LinkConstants& k,
                     BeamTracking& tracking);

struct SlotRateGradient {
  double sum_rate = 0;                 // sum_v tau log2(1 + SINR_v) (bit/Hz)
  std::vector<Vec3> gradient;          // [U] d sum_rate / d o_u
  std::vector<double> sensing_power;   // [U] sum_k tr I_k of each UAV's (tracked) beams (W)
  std::vector<Vec3> sensing_gradient;  // [U] d sensing_power_u / d o_u (it depends on o_u only)
  // False when a UAV with adapt[u] needs more than P_max for its CRBs (the
  // tracked beams do not exist there); sum_rate is then -infinity.
  bool feasible = true;
};

// `with_gradient` false gives the values only (one pass in doubles).
SlotRateGradient slot_rate_gradient(const std::vector<Vec3>& positions, const GroundNodes& nodes,
                                    const SlotFading& fading, const SlotBeams& beams,
                                    const LinkConstants& k, double tau,
                                    const BeamTracking* tracking, bool with_gradient);

// The tracked beams themselves (the beams slot_rate_gradient scores) at
// `positions`; `beams` unchanged where the tracking is infeasible.
SlotBeams tracked_beams(const std::vector<Vec3>& positions, const GroundNodes& nodes,
                        const SlotFading& fading, const SlotBeams& beams, const LinkConstants& k,
                        const BeamTracking& tracking);

struct ScalarGradient {
  double value = 0;
  Vec3 gradient;  // with respect to the UAV position
};

// CRB_k = noise / (2 beta^2 tr(Q I)) of a target seen from `uav`, for a fixed
// covariance; +infinity (zero gradient) without sensing power towards it.
ScalarGradient crb_gradient(const Vec3& uav, const Point2& target, const CMatrix& echo_nlos,
                            const CMatrix& covariance, const LinkConstants& k);

struct PathEnergyGradient {
  double value = 0;            // flight energy of o[0..N] (J)
  std::vector<Vec3> gradient;  // [N+1] d value / d o[n]
};

PathEnergyGradient path_energy_gradient(const std::vector<Vec3>& path, double tau,
                                        const EnergyConstants& c);

}  // namespace isac::model
