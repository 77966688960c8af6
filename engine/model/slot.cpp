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
  const Eigen::Index users = static_cast<Eigen::Index>(nodes.users.size());
  ch.user.resize(uavs.size());
  for (std::size_t u = 0; u < uavs.size(); ++u) {
    const CMatrix& nlos = fading.nlos_user[u];
    ch.user[u].resize(nlos.rows(), users);
    for (Eigen::Index v = 0; v < users; ++v) {
      user_channel_into(link_geometry(uavs[u], nodes.users[v]), nlos.col(v), k.alpha0, k.los,
                        ch.user[u].col(v));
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

  // Incoherent interference (docs/model.md §3): a sum of received powers. Beam g_w
  // leaves UAV owner(w) and reaches user v through column v of that UAV's
  // channel matrix; the inner product is spelt out in real arithmetic
  // because this loop is most of the cost of scoring a slot.
  std::vector<double> signal(users, 0.0), interference(users, noise_power);
  const Eigen::Index m_ant = beams.user.rows();
  for (std::size_t w = 0; w < users; ++w) {
    const CMatrix& h = ch.user[nodes.user_uav[w]];
    const cdouble* g = beams.user.col(static_cast<Eigen::Index>(w)).data();
    for (std::size_t v = 0; v < users; ++v) {
      const cdouble* hv = h.col(static_cast<Eigen::Index>(v)).data();
      double re = 0, im = 0;
      for (Eigen::Index a = 0; a < m_ant; ++a) {
        re += hv[a].real() * g[a].real() + hv[a].imag() * g[a].imag();
        im += hv[a].real() * g[a].imag() - hv[a].imag() * g[a].real();
      }
      (v == w ? signal : interference)[v] += re * re + im * im;
    }
  }
  CMatrix sensing_sum(m_ant, m_ant);
  for (int u = 0; u < uavs; ++u) {
    sensing_sum.setZero();
    bool any = false;
    for (std::size_t t = 0; t < targets; ++t) {
      if (nodes.target_uav[t] != u) continue;
      sensing_sum += beams.target[t];
      any = true;
    }
    if (!any) continue;
    for (std::size_t v = 0; v < users; ++v)
      interference[v] += hermitian_form(sensing_sum, ch.user[u].col(static_cast<Eigen::Index>(v)));
  }
  for (std::size_t v = 0; v < users; ++v) {
    m.sinr[v] = signal[v] / interference[v];
    m.rate[v] = tau * std::log2(1.0 + m.sinr[v]);
    m.power[nodes.user_uav[v]] += beams.user.col(v).squaredNorm();
  }
  for (std::size_t t = 0; t < targets; ++t) {
    m.power[nodes.target_uav[t]] += beams.target[t].trace().real();
    m.crb[t] = crb(ch.targets[t], beams.target[t], noise_power);
  }
  return m;
}

}  // namespace isac::model
