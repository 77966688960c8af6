#include "engine/beamforming/sensing_step_conic.hpp"

#include "engine/beamforming/hermitian_vector.hpp"

namespace isac::beamforming {

SensingProgram sensing_program(const SlotProblem& sp, const SensingWeights& sw) {
  SensingProgram out;
  for (int k = 0; k < sp.targets(); ++k)
    if (!sp.frozen[sp.target_uav[k]]) out.targets.push_back(k);
  const int m = sp.antennas;
  const int block = hvec_size(m);
  const int count = static_cast<int>(out.targets.size());
  std::vector<int> owners;
  for (int k : out.targets) owners.push_back(sp.target_uav[k]);
  int power_count = 0;
  const std::vector<int> uav_row = power_rows(sp, owners, power_count);
  const int crb_start = power_count;
  const int hpsd_start = crb_start + count;
  const int rows = hpsd_start + count * block;

  conic::ConicProblem& p = out.problem;
  p.cone.nonneg = power_count + count;
  p.cone.hpsd.assign(count, m);
  p.b = Eigen::VectorXd::Zero(rows);
  p.c = Eigen::VectorXd::Zero(count * block);
  for (int u = 0; u < sp.uavs; ++u)
    if (uav_row[u] >= 0) p.b[uav_row[u]] = sw.budget[u];
  const Eigen::VectorXd identity = hvec(model::CMatrix::Identity(m, m));
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(count) * 3 * block);
  for (int j = 0; j < count; ++j) {
    const int k = out.targets[j];
    const int u = sp.target_uav[k];
    const int col = j * block;
    p.c.segment(col, block) = hvec(sw.cost[u]) + sw.price[u] * identity;
    const Eigen::VectorXd gain = hvec(sp.fisher[k]);
    p.b[crb_start + j] = -sp.need[k];
    for (int i = 0; i < block; ++i) {
      if (identity[i] != 0) t.emplace_back(uav_row[u], col + i, identity[i]);
      t.emplace_back(crb_start + j, col + i, -gain[i]);
      t.emplace_back(hpsd_start + col + i, col + i, -1.0);
    }
  }
  p.a.resize(rows, count * block);
  p.a.setFromTriplets(t.begin(), t.end());
  p.a.makeCompressed();
  return out;
}

std::vector<model::CMatrix> sensing_covariances(const SlotProblem& sp,
                                                const SensingProgram& program,
                                                const Eigen::VectorXd& x,
                                                const std::vector<model::CMatrix>& current) {
  const int block = hvec_size(sp.antennas);
  std::vector<model::CMatrix> out = current;
  for (std::size_t j = 0; j < program.targets.size(); ++j)
    out[program.targets[j]] =
        hmat(x.segment(static_cast<Eigen::Index>(j) * block, block), sp.antennas);
  return out;
}

}  // namespace isac::beamforming
