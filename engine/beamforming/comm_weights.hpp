#pragma once
// The fractional-programming weights of the communication step (docs/model.md
// §6.5, Shen & Yu 2018, natural logs) at the current beams of one slot:
//   chi_v = S_v / Theta_v               (Lagrangian dual transform)
//   psi_v = sqrt((1 + chi_v) S_v) / (S_v + Theta_v)   (quadratic transform)
// With them fixed, the G-update maximizes the concave surrogate
//   sum_v [2 psi_v sqrt((1 + chi_v) tr(H_{v,u(v)} G_v)) - tr(B_{u(v)} G_v)]
//     - sum_u price_u sum_{v in u} tr G_v
// over G_v >= 0 with sum_{v in u} tr G_v <= budget_u, where
// B_u = sum_v' psi_v'^2 H_{v',u} is the same for every beam UAV u sends.
#include <vector>

#include "engine/beamforming/slot_problem.hpp"

namespace isac::beamforming {

struct CommWeights {
  Eigen::VectorXd chi;               // [V]
  Eigen::VectorXd psi;               // [V]
  Eigen::VectorXd signal;            // [V] S_v at the current beams
  std::vector<model::CMatrix> cost;  // [U] B_u
  Eigen::VectorXd budget;            // [U] 1 - sensing power, >= 0
  Eigen::VectorXd price;             // [U] energy multiplier per unit of power (>= 0)
};

CommWeights comm_weights(const SlotProblem& sp, const ScaledBeams& beams,
                         const Eigen::VectorXd& price);

// The surrogate above at the given Hermitian G_v (one per user); users of
// frozen UAVs are skipped. The conic and closed-form steps both maximize it.
double comm_surrogate(const SlotProblem& sp, const CommWeights& cw,
                      const std::vector<model::CMatrix>& covariances);

// The users whose beams the step optimizes (those of UAVs not frozen).
std::vector<int> active_users(const SlotProblem& sp);

}  // namespace isac::beamforming
