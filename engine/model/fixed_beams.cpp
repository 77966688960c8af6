#include "engine/model/fixed_beams.hpp"

#include <cmath>

namespace isac::model {

SlotBeams fixed_beams(const SlotChannels& ch, const GroundNodes& nodes, int uavs,
                      const FixedBeamSettings& s) {
  const std::size_t targets = nodes.targets.size();
  const std::size_t users = nodes.users.size();
  SlotBeams b;
  b.target.resize(targets);

  std::vector<double> sensing_power(uavs, 0.0);
  std::vector<double> target_power(targets, 0.0);
  std::vector<CVector> direction(targets);
  for (std::size_t t = 0; t < targets; ++t) {
    const TargetSensing& ts = ch.targets[t];
    const int m = static_cast<int>(ts.fisher_gain.rows());
    direction[t] = steering_vector(ts.elevation, m) / std::sqrt(static_cast<double>(m));
    const double gain = hermitian_form(ts.fisher_gain, direction[t]);
    const double need = required_fisher_trace(ts, s.noise_power, s.crb_threshold);
    // A target the steering beam cannot see at all gets the whole budget.
    target_power[t] = gain > 0 ? need / gain : s.p_max;
    sensing_power[nodes.target_uav[t]] += target_power[t];
  }
  for (std::size_t t = 0; t < targets; ++t) {
    const double total = sensing_power[nodes.target_uav[t]];
    const double p = total > s.p_max ? target_power[t] * s.p_max / total : target_power[t];
    b.target[t] = p * (direction[t] * direction[t].adjoint());
  }

  std::vector<int> users_of(uavs, 0);
  for (std::size_t v = 0; v < users; ++v) ++users_of[nodes.user_uav[v]];
  const Eigen::Index m = ch.user.empty() ? 0 : ch.user[0].rows();
  b.user.setZero(m, static_cast<Eigen::Index>(users));
  for (std::size_t v = 0; v < users; ++v) {
    const int u = nodes.user_uav[v];
    const double left = std::max(0.0, s.p_max - std::min(sensing_power[u], s.p_max));
    const auto h = ch.user[u].col(v);
    const double norm = h.norm();
    if (norm > 0) b.user.col(v) = h * (std::sqrt(left / users_of[u]) / norm);
  }
  return b;
}

}  // namespace isac::model
