#pragma once
// A hand-made UAV environment instance for the trajectory tests (the
// trajectory library knows nothing of engine/scenario): users and targets
// around the default cluster centres, CN(0,1) fading, and the fixed (TWOBF)
// beams of the straight-line trajectory in every slot.
#include <cmath>
#include <complex>
#include <vector>

#include "engine/model/fixed_beams.hpp"
#include "engine/trajectory/straight_line.hpp"
#include "rl/nn/rng.hpp"

namespace isac::test {

struct Instance {
  isac::model::ScenarioParams p;
  isac::model::GroundNodes nodes;
  std::vector<isac::model::SlotFading> fading;
  std::vector<isac::model::SlotBeams> beams;
};

inline std::complex<double> cn(isac::rl::Rng& r) {
  return {r.normal() * std::sqrt(0.5), r.normal() * std::sqrt(0.5)};
}

// end_x: where the UAVs end (the default 500 m needs at least 25 slots).
inline Instance make_instance(int slots, std::uint64_t seed, double end_x = 500.0) {
  Instance in;
  in.p.slots = slots;
  in.p.end.x = end_x;
  in.p.horizon = slots;  // tau = 1 s
  isac::rl::Rng r(seed);
  const int m = in.p.antennas;
  for (int u = 0; u < in.p.uavs; ++u) {
    const auto c = in.p.cluster_centres[u];
    for (int v = 0; v < in.p.users_per_uav[u]; ++v) {
      in.nodes.users.push_back({c.x + r.uniform(-30, 30), c.y + r.uniform(-30, 30)});
      in.nodes.user_uav.push_back(u);
    }
    for (int k = 0; k < in.p.targets_per_uav[u]; ++k) {
      in.nodes.targets.push_back({c.x + r.uniform(-60, 60), c.y + r.uniform(-60, 60)});
      in.nodes.target_uav.push_back(u);
    }
  }
  const auto users = static_cast<Eigen::Index>(in.nodes.users.size());
  const isac::model::Trajectory line = isac::trajectory::straight_line(in.p);
  for (int n = 0; n < slots; ++n) {
    isac::model::SlotFading f;
    for (int u = 0; u < in.p.uavs; ++u) {
      isac::model::CMatrix h(m, users);
      for (Eigen::Index j = 0; j < users; ++j)
        for (int i = 0; i < m; ++i) h(i, j) = cn(r);
      f.nlos_user.push_back(h);
    }
    for (std::size_t k = 0; k < in.nodes.targets.size(); ++k) {
      isac::model::CMatrix e(m, m);
      for (int j = 0; j < m; ++j)
        for (int i = 0; i < m; ++i) e(i, j) = cn(r);
      f.nlos_echo.push_back(e);
    }
    const auto ch =
        isac::model::slot_channels(line.at(n + 1), in.nodes, f, isac::model::link_constants(in.p));
    in.beams.push_back(isac::model::fixed_beams(
        ch, in.nodes, in.p.uavs, {in.p.p_max, in.p.noise_power, in.p.crb_threshold}));
    in.fading.push_back(std::move(f));
  }
  return in;
}

}  // namespace isac::test
