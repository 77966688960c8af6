#include "engine/model/slot.hpp"

#include <cmath>

namespace isac::model {

LinkConstants link_constants(const ScenarioParams& p) {
  LinkConstants k;
  k.alpha0 = p.alpha0;
  k.noise_power = p.noise_power;
  k.rcs = p.rcs;
  k.kappa = p.kappa;
  k.los = {p.los_c, p.los_d};
  return k;
}

SlotChannels slot_channels(const std::vector<Vec3>& uavs, const GroundNodes& nodes,
                           const SlotFading& fading, const LinkConstants& k) {
  SlotChannels ch;
  ch.user.resize(uavs.size());
  for (std::size_t u = 0; u < uavs.size(); ++u) {
    ch.user[u].reserve(nodes.users.size());
    for (std::size_t v = 0; v < nodes.users.size(); ++v) {
      ch.user[u].push_back(user_channel(link_geometry(uavs[u], nodes.users[v]),
                                        fading.nlos_user[u][v], k.alpha0, k.los));
    }
  }
  ch.targets.reserve(nodes.targets.size());
  for (std::size_t t = 0; t < nodes.targets.size(); ++t) {
    const LinkGeometry link = link_geometry(uavs[nodes.target_uav[t]], nodes.targets[t]);
    ch.targets.push_back(target_sensing(link, fading.nlos_echo[t], k.rcs, k.kappa, k.los));
  }
  return ch;
}

SlotMetrics evaluate_slot(const SlotChannels& ch, const SlotBeams& beams, const GroundNodes& nodes,
                          int uavs, double noise_power, double tau) {
  const std::size_t users = nodes.users.size();
  const std::size_t targets = nodes.targets.size();
  SlotMetrics m;
  m.sinr.resize(users);
  m.rate.resize(users);
  m.crb.resize(targets);
  m.power.assign(uavs, 0.0);

  for (std::size_t v = 0; v < users; ++v) {
    double signal = 0;
    // Incoherent interference (MODEL.md 3): a sum of received powers.
    double interference = noise_power;
    for (std::size_t w = 0; w < users; ++w) {
      const CVector& h = ch.user[nodes.user_uav[w]][v];
      const double p = std::norm(h.dot(beams.user[w]));  // |h^H g|^2
      (w == v ? signal : interference) += p;
    }
    for (std::size_t t = 0; t < targets; ++t) {
      const CVector& h = ch.user[nodes.target_uav[t]][v];
      interference += (h.adjoint() * beams.target[t] * h).value().real();
    }
    m.sinr[v] = signal / interference;
    m.rate[v] = tau * std::log2(1.0 + m.sinr[v]);
  }
  for (std::size_t v = 0; v < users; ++v) m.power[nodes.user_uav[v]] += beams.user[v].squaredNorm();
  for (std::size_t t = 0; t < targets; ++t) {
    m.power[nodes.target_uav[t]] += beams.target[t].trace().real();
    m.crb[t] = crb(ch.targets[t], beams.target[t], noise_power);
  }
  return m;
}

}  // namespace isac::model
