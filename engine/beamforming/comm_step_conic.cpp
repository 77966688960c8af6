#include "engine/beamforming/comm_step_conic.hpp"

#include <algorithm>
#include <cmath>

#include "engine/beamforming/hermitian_vector.hpp"

namespace isac::beamforming {

namespace {
constexpr double kSignalFloor = 0.1;  // relative to the slot's strongest S0
}

CommProgram comm_program(const SlotProblem& sp, const CommWeights& cw) {
  CommProgram out;
  out.users = active_users(sp);
  const int m = sp.antennas;
  const int block = hvec_size(m);
  const int count = static_cast<int>(out.users.size());
  std::vector<int> owners;
  for (int v : out.users) owners.push_back(sp.user_uav[v]);
  int power_count = 0;
  const std::vector<int> uav_row = power_rows(sp, owners, power_count);

  const int variables = count * block + count;  // G blocks, then tau
  const int psd_start = power_count;
  const int hpsd_start = psd_start + 3 * count;
  const int rows = hpsd_start + count * block;
  conic::ConicProblem& p = out.problem;
  p.cone.nonneg = power_count;
  p.cone.psd.assign(count, 2);
  p.cone.hpsd.assign(count, m);
  p.b = Eigen::VectorXd::Zero(rows);
  p.c = Eigen::VectorXd::Zero(variables);
  for (int u = 0; u < sp.uavs; ++u)
    if (uav_row[u] >= 0) p.b[uav_row[u]] = cw.budget[u];

  const Eigen::VectorXd identity = hvec(model::CMatrix::Identity(m, m));
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(count) * (3 * block + 2));
  Eigen::VectorXd gain(block);
  const double signal_floor = std::max(kSignalFloor * cw.signal.maxCoeff(), 1e-300);
  for (int j = 0; j < count; ++j) {
    const int v = out.users[j];
    const int u = sp.user_uav[v];
    const int col = j * block;
    const int tau = count * block + j;
    // The scale of t_v: its current optimum t0 = sqrt((1 + chi) S0). A user
    // the FP is switching off (S0 -> 0) would make the row 1/S0 large and
    // slow the solver down by an order of magnitude, so S0 is floored at a
    // fraction of the slot's strongest signal (any positive scale is exact).
    const auto h = sp.channel[u].col(v);
    const double s0 = std::max(cw.signal[v], signal_floor);
    const double t0 = std::sqrt((1 + cw.chi[v]) * s0);
    hvec_into(h * h.adjoint() / s0, gain);
    const Eigen::VectorXd cost = hvec(cw.cost[u]) + cw.price[u] * identity;
    p.c.segment(col, block) = cost;
    p.c[tau] = -2 * cw.psi[v] * t0;
    const int psd = psd_start + 3 * j;
    // Explicit entries even where a coefficient is zero, so that every
    // iteration has the same sparsity (warm updates need it).
    for (int i = 0; i < block; ++i) {
      if (identity[i] != 0) t.emplace_back(uav_row[u], col + i, identity[i]);
      t.emplace_back(psd, col + i, -gain[i]);
      t.emplace_back(hpsd_start + col + i, col + i, -1.0);
    }
    t.emplace_back(psd + 1, tau, -std::sqrt(2.0));
    p.b[psd + 2] = 1.0;
  }
  p.a.resize(rows, variables);
  p.a.setFromTriplets(t.begin(), t.end());
  p.a.makeCompressed();
  return out;
}

std::vector<model::CMatrix> comm_covariances(const SlotProblem& sp, const CommProgram& program,
                                             const Eigen::VectorXd& x) {
  const int m = sp.antennas;
  const int block = hvec_size(m);
  std::vector<model::CMatrix> g(sp.users(), model::CMatrix::Zero(m, m));
  for (std::size_t j = 0; j < program.users.size(); ++j)
    g[program.users[j]] = hmat(x.segment(static_cast<Eigen::Index>(j) * block, block), m);
  return g;
}

}  // namespace isac::beamforming
