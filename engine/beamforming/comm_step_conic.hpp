#pragma once
// The G-update of the communication step as a conic program (the reference
// path). Variables: G_v (native Hermitian PSD block, one per active user)
// and tau_v = t_v / t0_v, scaled by the current t0_v = sqrt((1 + chi_v) S_v):
//   min  sum_v tr((B_u + price_u I) G_v) - 2 psi_v t0_v tau_v
//   s.t. [[tr(H_v G_v) / S0_v, tau_v], [tau_v, 1]] >= 0   (t_v^2 <= (1 + chi_v) S_v(G))
//        budget_u - sum_{v in u} tr G_v >= 0               (per-UAV power, 8c)
//        G_v >= 0.
// No equality rows, so it has an SDPA form (sdp_export.hpp).
#include <vector>

#include "engine/beamforming/comm_weights.hpp"
#include "solvers/conic/problem.hpp"

namespace isac::beamforming {

struct CommProgram {
  conic::ConicProblem problem;
  std::vector<int> users;  // the active user of each G block, in order
};

CommProgram comm_program(const SlotProblem& sp, const CommWeights& cw);

// G_v of every user ([V], zero for users not in the program) from a solution x.
std::vector<model::CMatrix> comm_covariances(const SlotProblem& sp, const CommProgram& program,
                                             const Eigen::VectorXd& x);

}  // namespace isac::beamforming
