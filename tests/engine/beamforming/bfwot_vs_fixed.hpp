#pragma once
// bfwot >= fixed in sum rate and CRB satisfaction, realization by
// realization, at every point of experiments/quick/fig_rate_vs_crb.toml (read from the
// source tree, so the test follows that file). Header-only: the fast and the
// slow test programs each compile it.
#include <catch2/catch.hpp>

#include "engine/algorithms/registry.hpp"
#include "engine/catalog/algorithm_catalog.hpp"
#include "engine/scenario/realization.hpp"
#include "engine/sweep/job_file.hpp"

namespace isac::beamforming::test {

inline void compare_bfwot_with_fixed(int realizations) {
  const params::SweepPlan plan =
      sweep::load_job_file(std::string(ISAC_SOURCE_DIR) + "/experiments/quick/fig_rate_vs_crb.toml",
                           catalog::algorithm_names());
  REQUIRE(!plan.points.empty());
  const int count = std::min(realizations, plan.realizations);
  for (std::size_t i = 0; i < plan.points.size(); ++i) {
    const model::ScenarioParams& p = plan.points[i].params;
    for (int r = 0; r < count; ++r) {
      const scenario::Realization real = scenario::make_realization(p, plan.seed, r);
      const algorithms::JobResult ours = algorithms::run_algorithm("bfwot", p, real);
      const algorithms::JobResult fixed = algorithms::run_algorithm("fixed", p, real);
      INFO("point " << i << " (Gamma " << p.crb_threshold << ") realization " << r);
      CHECK(ours.sum_rate >= fixed.sum_rate);
      CHECK(ours.crb_satisfaction >= fixed.crb_satisfaction);
      CHECK(ours.status != algorithms::JobStatus::violated);
      CHECK(ours.status != algorithms::JobStatus::failed);
      CHECK(ours.history.size() <= static_cast<std::size_t>(p.algorithm.bf_max_iterations + 1));
      CHECK(ours.history.front() <= ours.history.back());
    }
  }
}

}  // namespace isac::beamforming::test
