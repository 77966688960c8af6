#pragma once
// The expected seconds of every job of a plan (catalog::expected_cost of
// its point and algorithm): the weights of the shard split and of the
// progress line's ETA, where a job of `proposed` weighs thousands of `fixed`.
#include <cstddef>
#include <vector>

#include "engine/params/sweep_plan.hpp"

namespace isac::sweep {

class JobCosts {
 public:
  explicit JobCosts(const params::SweepPlan& plan);
  // Expected seconds of job i on one core.
  double of(std::size_t job) const;

 private:
  const params::SweepPlan& plan_;
  std::vector<double> unit_;  // [point * algorithms + algorithm]
};

}  // namespace isac::sweep
