#include "engine/params/sweep_plan.hpp"

#include "engine/catalog/algorithm_catalog.hpp"

namespace isac::params {

JobSpec SweepPlan::job(std::size_t index) const {
  JobSpec j;
  j.index = index;
  j.algorithm = static_cast<int>(index % algorithms.size());
  const std::size_t rest = index / algorithms.size();
  j.realization = static_cast<int>(rest % realizations);
  j.point = rest / realizations;
  return j;
}

JobShapes SweepPlan::shapes(std::size_t index) const {
  const JobSpec j = job(index);
  const model::ScenarioParams& p = points[j.point].params;
  JobShapes s;
  s.uavs = p.uavs;
  s.slots = p.slots;
  s.users = p.total_users();
  s.targets = p.total_targets();
  s.history_capacity = catalog::history_capacity(algorithms[j.algorithm], p);
  return s;
}

}  // namespace isac::params
