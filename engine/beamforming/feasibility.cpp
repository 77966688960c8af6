#include "engine/beamforming/feasibility.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "engine/beamforming/sensing_step.hpp"

namespace isac::beamforming {

void best_effort_beams(const SlotProblem& sp, int uav, ScaledBeams& beams) {
  for (int v = 0; v < sp.users(); ++v)
    if (sp.user_uav[v] == uav) beams.user.col(v).setZero();
  std::vector<int> mine;
  for (int k = 0; k < sp.targets(); ++k)
    if (sp.target_uav[k] == uav) mine.push_back(k);
  std::stable_sort(mine.begin(), mine.end(), [&](int a, int b) { return sp.need[a] < sp.need[b]; });
  double left = 1.0;
  std::size_t met = 0;
  while (met < mine.size() && sp.need[mine[met]] <= left) {
    beams.target[mine[met]] = least_power_sensing(sp, mine[met]);
    left -= sp.need[mine[met]];
    ++met;
  }
  // The rest share what is left in proportion to their (finite) need; a
  // target with no Fisher gain at all cannot use power and gets none.
  double rest = 0;
  for (std::size_t j = met; j < mine.size(); ++j)
    if (std::isfinite(sp.need[mine[j]])) rest += sp.need[mine[j]];
  for (std::size_t j = met; j < mine.size(); ++j) {
    const int k = mine[j];
    beams.target[k].setZero();
    if (!std::isfinite(sp.need[k]) || !(rest > 0)) continue;
    const double share = std::max(0.0, left) * sp.need[k] / rest;
    beams.target[k] = least_power_sensing(sp, k) * (share / sp.need[k]);
  }
}

bool crbs_met(const SlotProblem& sp, const ScaledBeams& beams, int uav) {
  for (int k = 0; k < sp.targets(); ++k) {
    if (sp.target_uav[k] != uav) continue;
    const double gain = (sp.fisher[k] * beams.target[k]).trace().real();
    if (!(gain >= sp.need[k] * (1 - 1e-12))) return false;
  }
  return true;
}

void fit_user_power(const SlotProblem& sp, ScaledBeams& beams) {
  const Eigen::VectorXd users = user_power(sp, beams);
  const Eigen::VectorXd sensing = sensing_power(sp, beams);
  for (int u = 0; u < sp.uavs; ++u) {
    if (users[u] + sensing[u] <= 1.0) continue;
    const double left = std::max(0.0, 1.0 - sensing[u]);
    // A hair below the exact factor so that rounding cannot push it over.
    const double factor = users[u] > 0 ? std::sqrt(left / users[u]) * (1 - 1e-15) : 0.0;
    for (int v = 0; v < sp.users(); ++v)
      if (sp.user_uav[v] == u) beams.user.col(v) *= factor;
  }
}

void repair_slot(const SlotProblem& sp, ScaledBeams& beams) {
  for (int u = 0; u < sp.uavs; ++u) {
    if (sp.frozen[u]) {
      best_effort_beams(sp, u, beams);
    } else if (!crbs_met(sp, beams, u)) {
      for (int k = 0; k < sp.targets(); ++k)
        if (sp.target_uav[k] == u) beams.target[k] = least_power_sensing(sp, k);
    }
  }
  fit_user_power(sp, beams);
}

}  // namespace isac::beamforming
