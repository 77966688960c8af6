#include "engine/model/params.hpp"

#include <numeric>

namespace isac::model {

std::vector<int> default_users_per_uav(int uavs) {
  std::vector<int> out;
  for (int u = 0; u < uavs; ++u) out.push_back(3 + u % 3);
  return out;
}

std::vector<int> default_targets_per_uav(int uavs) {
  std::vector<int> out;
  for (int u = 0; u < uavs; ++u) out.push_back(2 + u % 3);
  return out;
}

std::vector<Point2> default_cluster_centres(int uavs) {
  std::vector<Point2> out;
  for (int u = 0; u < uavs; ++u)
    out.push_back({500.0 * (u + 1) / (uavs + 1), u % 2 == 0 ? 125.0 : 400.0});
  return out;
}

int ScenarioParams::total_users() const {
  return std::accumulate(users_per_uav.begin(), users_per_uav.end(), 0);
}

int ScenarioParams::total_targets() const {
  return std::accumulate(targets_per_uav.begin(), targets_per_uav.end(), 0);
}

}  // namespace isac::model
