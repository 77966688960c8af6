#include "engine/sweep/job_costs.hpp"

#include "engine/catalog/algorithm_catalog.hpp"

namespace isac::sweep {

JobCosts::JobCosts(const params::SweepPlan& plan) : plan_(plan) {
  const std::size_t algorithms = plan.algorithms.size();
  unit_.resize(plan.points.size() * algorithms);
  for (std::size_t p = 0; p < plan.points.size(); ++p)
    for (std::size_t a = 0; a < algorithms; ++a)
      unit_[p * algorithms + a] = catalog::expected_cost(plan.algorithms[a], plan.points[p].params);
}

double JobCosts::of(std::size_t job) const {
  const params::JobSpec j = plan_.job(job);
  return unit_[j.point * plan_.algorithms.size() + static_cast<std::size_t>(j.algorithm)];
}

}  // namespace isac::sweep
