#include "engine/model/params.hpp"

#include <numeric>

namespace isac::model {

int ScenarioParams::total_users() const {
  return std::accumulate(users_per_uav.begin(), users_per_uav.end(), 0);
}

int ScenarioParams::total_targets() const {
  return std::accumulate(targets_per_uav.begin(), targets_per_uav.end(), 0);
}

}  // namespace isac::model
