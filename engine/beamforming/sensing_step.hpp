#pragma once
// The sensing step (paper Alg. 2 by minorize-maximize). log(1 + S/Theta) is
// convex and decreasing in Theta, so its tangent at the current Theta0 is a
// lower bound; maximizing it over the sensing covariances I_k means
//   min  sum_k tr((W_{u(k)} + price_u I) I_k)
//   s.t. tr(Q_k I_k) >= need_k               (CRB, 8b)
//        sum_{k in u} tr I_k <= budget_u      (8c with the users' beams fixed)
// with W_u = sum_v w_v H_{v,u}, w_v = S_v / (Theta0_v (S_v + Theta0_v)).
// For a multiplier mu_u the minimizer is rank one along the generalized
// eigenvector of (Q_k, W_u + (price_u + mu_u) I) with the least power meeting
// the CRB; mu_u >= 0 is found by a monotone search (the default path). The
// conic program is the reference (sensing_step_conic.hpp).
#include <vector>

#include "engine/beamforming/slot_problem.hpp"

namespace isac::beamforming {

struct SensingWeights {
  std::vector<model::CMatrix> cost;  // [U] W_u
  Eigen::VectorXd budget;            // [U] 1 - users' power, >= 0
  Eigen::VectorXd price;             // [U] energy multiplier per unit of power
};

SensingWeights sensing_weights(const SlotProblem& sp, const ScaledBeams& beams,
                               const Eigen::VectorXd& price);

// The linearized objective sum_k tr((W + price I) I_k) over the targets of
// UAVs not frozen.
double sensing_objective(const SlotProblem& sp, const SensingWeights& sw,
                         const std::vector<model::CMatrix>& covariances);

// The new covariances ([K]); targets of frozen UAVs keep `current`. When a
// UAV's budget cannot hold its CRB beams (cannot happen from a feasible
// point), it gets the least-power CRB beams.
std::vector<model::CMatrix> sensing_step_closed_form(const SlotProblem& sp,
                                                     const SensingWeights& sw,
                                                     const std::vector<model::CMatrix>& current);

// The least-power beam meeting target k's CRB: need_k along Q_k's principal
// eigenvector (fisher is scaled to unit largest eigenvalue).
model::CMatrix least_power_sensing(const SlotProblem& sp, int target);

}  // namespace isac::beamforming
