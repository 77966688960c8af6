#pragma once
// The sensing step of sensing_step.hpp as a conic program (the reference the
// closed form is tested against; also exported to SDPA for csdp):
//   min  sum_k tr((W_u + price_u I) I_k)
//   s.t. budget_u - sum_{k in u} tr I_k >= 0,  tr(Q_k I_k) - need_k >= 0,  I_k >= 0
// over the targets of UAVs not frozen.
#include <vector>

#include "engine/beamforming/sensing_step.hpp"
#include "solvers/conic/problem.hpp"

namespace isac::beamforming {

struct SensingProgram {
  conic::ConicProblem problem;
  std::vector<int> targets;  // the target of each I block, in order
};

SensingProgram sensing_program(const SlotProblem& sp, const SensingWeights& sw);

// I_k of every target ([K]; `current` for targets not in the program).
std::vector<model::CMatrix> sensing_covariances(const SlotProblem& sp,
                                                const SensingProgram& program,
                                                const Eigen::VectorXd& x,
                                                const std::vector<model::CMatrix>& current);

}  // namespace isac::beamforming
