#include "engine/beamforming/comm_step_closed_form.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "engine/beamforming/monotone_root.hpp"

namespace isac::beamforming {

model::CMatrix comm_step_closed_form(const SlotProblem& sp, const CommWeights& cw) {
  const int m = sp.antennas;
  model::CMatrix beams = model::CMatrix::Zero(m, sp.users());
  for (int u = 0; u < sp.uavs; ++u) {
    if (sp.frozen[u] || !(cw.budget[u] > 0)) continue;
    std::vector<int> mine;
    for (int v = 0; v < sp.users(); ++v)
      if (sp.user_uav[v] == u) mine.push_back(v);
    if (mine.empty()) continue;
    // In the eigenbasis of B_u every (B_u + mu I)^{-1} is diagonal, so the
    // power for a trial mu costs O(M V_u).
    const Eigen::SelfAdjointEigenSolver<model::CMatrix> eig(cw.cost[u]);
    const Eigen::VectorXd shift =
        eig.eigenvalues().cwiseMax(0.0) + Eigen::VectorXd::Constant(m, cw.price[u]);
    Eigen::MatrixXd weight2(m, mine.size());  // |a_v (U^H h_v)_i|^2
    model::CMatrix projected(m, mine.size());
    double total = 0;
    for (std::size_t j = 0; j < mine.size(); ++j) {
      const int v = mine[j];
      const double a = cw.psi[v] * std::sqrt(1 + cw.chi[v]);
      projected.col(j) = a * (eig.eigenvectors().adjoint() * sp.channel[u].col(v));
      weight2.col(j) = projected.col(j).cwiseAbs2();
      total += weight2.col(j).sum();
    }
    if (!(total > 0)) continue;
    auto power = [&](double mu) {
      double p = 0;
      for (int i = 0; i < m; ++i) {
        const double d = shift[i] + mu;
        const double row = weight2.row(i).sum();
        if (row > 0) p += d > 0 ? row / (d * d) : INFINITY;
      }
      return p;
    };
    const double mu =
        least_feasible_multiplier(power, cw.budget[u], std::sqrt(total / cw.budget[u]));
    const Eigen::VectorXd inverse =
        (shift + Eigen::VectorXd::Constant(m, mu)).cwiseMax(1e-300).cwiseInverse();
    for (std::size_t j = 0; j < mine.size(); ++j)
      beams.col(mine[j]) = eig.eigenvectors() * inverse.asDiagonal() * projected.col(j);
  }
  return beams;
}

}  // namespace isac::beamforming
