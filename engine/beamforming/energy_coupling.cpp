#include "engine/beamforming/energy_coupling.hpp"

#include <algorithm>
#include <cmath>

#include "engine/model/energy.hpp"

namespace isac::beamforming {

Eigen::VectorXd energy_allowance(const model::ScenarioParams& p,
                                 const std::vector<model::Path>& paths) {
  const double tau = p.slot_duration();
  Eigen::VectorXd e(p.uavs);
  for (int u = 0; u < p.uavs; ++u)
    e[u] = (p.energy_budget - model::path_flight_energy(paths[u], tau, p.energy)) / (tau * p.p_max);
  return e;
}

Eigen::VectorXd energy_use(const std::vector<SlotProblem>& problems,
                           const std::vector<ScaledBeams>& beams) {
  Eigen::VectorXd use = Eigen::VectorXd::Zero(problems.empty() ? 0 : problems[0].uavs);
  for (std::size_t n = 0; n < problems.size(); ++n)
    use += user_power(problems[n], beams[n]) + sensing_power(problems[n], beams[n]);
  return use;
}

void fit_user_energy(const std::vector<SlotProblem>& problems, const Eigen::VectorXd& allowance,
                     std::vector<ScaledBeams>& beams) {
  if (problems.empty()) return;
  const int uavs = problems[0].uavs;
  Eigen::VectorXd users = Eigen::VectorXd::Zero(uavs), sensing = Eigen::VectorXd::Zero(uavs);
  for (std::size_t n = 0; n < problems.size(); ++n) {
    users += user_power(problems[n], beams[n]);
    sensing += sensing_power(problems[n], beams[n]);
  }
  for (int u = 0; u < uavs; ++u) {
    if (users[u] + sensing[u] <= allowance[u]) continue;
    const double left = std::max(0.0, allowance[u] - sensing[u]);
    const double factor = users[u] > 0 ? std::sqrt(left / users[u]) * (1 - 1e-15) : 0.0;
    for (std::size_t n = 0; n < problems.size(); ++n)
      for (int v = 0; v < problems[n].users(); ++v)
        if (problems[n].user_uav[v] == u) beams[n].user.col(v) *= factor;
  }
}

CoupledStep couple_energy(const PricedStep& step, const std::vector<SlotProblem>& problems,
                          const Eigen::VectorXd& allowance) {
  const int uavs = static_cast<int>(allowance.size());
  CoupledStep out;
  out.price = Eigen::VectorXd::Zero(uavs);
  out.beams = step(out.price);
  out.evaluations = 1;
  Eigen::VectorXd use = energy_use(problems, out.beams);
  std::vector<bool> search(uavs);
  bool any = false;
  for (int u = 0; u < uavs; ++u) any |= (search[u] = use[u] > allowance[u]);
  if (any) {
    // Bracket: lo infeasible, hi feasible, per UAV; grow hi by factors of 8.
    Eigen::VectorXd lo = Eigen::VectorXd::Zero(uavs), hi = Eigen::VectorXd::Zero(uavs);
    for (int u = 0; u < uavs; ++u)
      if (search[u]) hi[u] = 1.0;
    std::vector<ScaledBeams> best;
    Eigen::VectorXd best_price = hi;
    for (int grow = 0; grow < 40; ++grow) {
      std::vector<ScaledBeams> trial = step(hi);
      ++out.evaluations;
      const Eigen::VectorXd e = energy_use(problems, trial);
      bool done = true;
      for (int u = 0; u < uavs; ++u)
        if (search[u] && e[u] > allowance[u]) {
          lo[u] = hi[u];
          hi[u] *= 8;
          done = false;
        }
      if (done) {
        best = std::move(trial);
        best_price = hi;
        break;
      }
    }
    // Bisection on log price (geometric mean of the bracket; the lower end
    // starts at 0 for the first doubling, where the arithmetic mean is used).
    for (int it = 0; it < 30 && !best.empty(); ++it) {
      Eigen::VectorXd mid = hi;
      for (int u = 0; u < uavs; ++u)
        if (search[u]) mid[u] = lo[u] > 0 ? std::sqrt(lo[u] * hi[u]) : 0.5 * hi[u];
      std::vector<ScaledBeams> trial = step(mid);
      ++out.evaluations;
      const Eigen::VectorXd e = energy_use(problems, trial);
      // Each UAV's energy depends only on its own price, so each bracket
      // moves on its own; the trial is kept when every UAV stays feasible.
      bool feasible = true;
      for (int u = 0; u < uavs; ++u) {
        if (!search[u]) continue;
        if (e[u] > allowance[u]) {
          lo[u] = mid[u];
          feasible = false;
        } else {
          hi[u] = mid[u];
        }
      }
      if (feasible) {
        best = std::move(trial);
        best_price = mid;
      }
    }
    if (!best.empty()) {
      // The upper ends together are feasible UAV by UAV; one more run gives
      // the beams of exactly those prices (the last feasible trial otherwise).
      std::vector<ScaledBeams> trial = step(hi);
      ++out.evaluations;
      const Eigen::VectorXd e = energy_use(problems, trial);
      bool feasible = true;
      for (int u = 0; u < uavs; ++u) feasible &= !search[u] || e[u] <= allowance[u];
      out.beams = feasible ? std::move(trial) : std::move(best);
      out.price = feasible ? hi : best_price;
    }
  }
  fit_user_energy(problems, allowance, out.beams);
  return out;
}

}  // namespace isac::beamforming
