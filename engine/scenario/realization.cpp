#include "engine/scenario/realization.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace isac::scenario {

model::Point2 draw_in_disc(RandomStream& s, const model::Point2& centre, double radius,
                           double area_size) {
  const double rho = radius * std::sqrt(s.uniform());
  const double phi = 2.0 * std::numbers::pi * s.uniform();
  return {std::clamp(centre.x + rho * std::cos(phi), 0.0, area_size),
          std::clamp(centre.y + rho * std::sin(phi), 0.0, area_size)};
}

Realization make_realization(const model::ScenarioParams& p, std::uint64_t seed, int realization) {
  const auto r = static_cast<std::uint64_t>(realization);
  Realization out;
  out.seed = seed;
  out.index = realization;
  model::GroundNodes& nodes = out.nodes;
  // Local indices of each user/target within its UAV: they name the streams.
  std::vector<std::pair<int, int>> user_id, target_id;
  const auto place = [&](StreamTag tag, int u, int count, double radius,
                         std::vector<model::Point2>& where, std::vector<int>& owner,
                         std::vector<std::pair<int, int>>& ids) {
    for (int i = 0; i < count; ++i) {
      RandomStream s(seed, {r, static_cast<std::uint64_t>(tag), static_cast<std::uint64_t>(u),
                            static_cast<std::uint64_t>(i)});
      where.push_back(draw_in_disc(s, p.cluster_centres[u], radius, p.area_size));
      owner.push_back(u);
      ids.emplace_back(u, i);
    }
  };
  for (int u = 0; u < p.uavs; ++u) {
    place(StreamTag::user_position, u, p.users_per_uav[u], p.user_radius, nodes.users,
          nodes.user_uav, user_id);
    place(StreamTag::target_position, u, p.targets_per_uav[u], p.target_radius, nodes.targets,
          nodes.target_uav, target_id);
  }

  const int m = p.antennas;
  out.slots.resize(p.slots);
  for (int n = 0; n < p.slots; ++n) {
    model::SlotFading& f = out.slots[n];
    const auto slot = static_cast<std::uint64_t>(n);
    f.nlos_user.resize(p.uavs);
    for (int from = 0; from < p.uavs; ++from) {
      model::CMatrix& h = f.nlos_user[from];
      h.resize(m, static_cast<Eigen::Index>(user_id.size()));
      for (std::size_t v = 0; v < user_id.size(); ++v) {
        const auto [owner, i] = user_id[v];
        RandomStream s(seed, {r, static_cast<std::uint64_t>(StreamTag::user_fading),
                              static_cast<std::uint64_t>(from), static_cast<std::uint64_t>(owner),
                              static_cast<std::uint64_t>(i), slot});
        for (int a = 0; a < m; ++a) h(a, static_cast<Eigen::Index>(v)) = s.complex_normal();
      }
    }
    f.nlos_echo.reserve(target_id.size());
    for (const auto& [owner, i] : target_id) {
      RandomStream s(seed,
                     {r, static_cast<std::uint64_t>(StreamTag::echo_fading),
                      static_cast<std::uint64_t>(owner), static_cast<std::uint64_t>(i), slot});
      model::CMatrix phi(m, m);
      for (int a = 0; a < m; ++a)
        for (int b = 0; b < m; ++b) phi(a, b) = s.complex_normal();
      f.nlos_echo.push_back(std::move(phi));
    }
  }
  return out;
}

}  // namespace isac::scenario
