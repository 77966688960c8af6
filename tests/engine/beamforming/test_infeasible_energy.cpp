// Infeasible slot-UAV pairs (best effort, no NaN) and a binding energy budget.
#include <catch2/catch.hpp>

#include <cmath>

#include "engine/algorithms/registry.hpp"
#include "engine/beamforming/energy_coupling.hpp"
#include "fixtures.hpp"

using namespace isac;
using namespace isac::beamforming;

TEST_CASE("infeasible CRBs: detected, best effort, no NaN, never below fixed", "[beamforming]") {
  model::ScenarioParams p = test::small_params(4);
  p.crb_threshold = 1.5e-7;  // some pairs reachable within P_max, some not
  const test::Case c = test::make_case(p, 0);
  const BeamformingResult bf =
      optimize_beams(c.params, c.realization.nodes, c.trajectory, c.channels);
  CHECK(bf.infeasible_pairs > 0);
  CHECK(bf.infeasible_pairs < p.uavs * p.slots);
  const test::Violations v = test::check_constraints(c, bf.beams);
  CHECK(v.finite);
  CHECK(v.power <= 1e-7);
  CHECK(v.crb <= 1e-7);  // the pairs that are feasible still meet their CRBs
  for (double h : bf.history) CHECK(std::isfinite(h));
  const algorithms::JobResult ours = algorithms::run_algorithm("bfwot", p, c.realization);
  const algorithms::JobResult fixed = algorithms::run_algorithm("fixed", p, c.realization);
  CHECK(ours.status == algorithms::JobStatus::crb_unmet);
  CHECK(ours.infeasible_pairs == bf.infeasible_pairs);
  CHECK(ours.crb_satisfaction >= fixed.crb_satisfaction);
  CHECK(ours.sum_rate >= fixed.sum_rate);
  CHECK(std::isfinite(ours.worst_crb_margin));
}

TEST_CASE("every pair infeasible: users get nothing, the run goes on", "[beamforming]") {
  model::ScenarioParams p = test::small_params(2);
  p.crb_threshold = 1e-12;
  const test::Case c = test::make_case(p, 1);
  const BeamformingResult bf =
      optimize_beams(c.params, c.realization.nodes, c.trajectory, c.channels);
  CHECK(bf.infeasible_pairs == p.uavs * p.slots);
  CHECK(bf.conic_solves == 0);
  const test::Violations v = test::check_constraints(c, bf.beams);
  CHECK(v.finite);
  CHECK(v.power <= 1e-7);
  for (const model::SlotBeams& b : bf.beams) CHECK(b.user.norm() == 0.0);
}

TEST_CASE("a binding energy budget is met exactly and the FP still gains", "[beamforming]") {
  for (model::CommStep comm : {model::CommStep::conic, model::CommStep::closed_form}) {
    model::ScenarioParams p = test::small_params(4);
    p.algorithm.bf_comm_step = comm;
    p.algorithm.bf_max_iterations = 5;  // each step runs ~40 times in the price search
    const test::Case loose = test::make_case(p, 2);
    // Flight energy plus 40 % of full power in every slot.
    const Eigen::VectorXd full = energy_allowance(p, loose.trajectory.uav);
    p.energy_budget -= (full.minCoeff() - 0.4 * p.slots) * p.slot_duration() * p.p_max;
    const test::Case c = test::make_case(p, 2);
    const BeamformingResult bf =
        optimize_beams(c.params, c.realization.nodes, c.trajectory, c.channels);
    INFO("comm step " << (comm == model::CommStep::conic ? "conic" : "closed form"));
    const test::Violations v = test::check_constraints(c, bf.beams);
    CHECK(v.finite);
    CHECK(v.energy <= 1e-7);
    CHECK(v.power <= 1e-7);
    CHECK(v.crb <= 1e-7);
    // Binding: the UAV with the least allowance uses (almost) all of it.
    CHECK(v.energy > -1e-3 * p.slots * p.slot_duration() * p.p_max / p.energy_budget);
    for (std::size_t i = 1; i < bf.history.size(); ++i) CHECK(bf.history[i] >= bf.history[i - 1]);
    CHECK(bf.history.back() > bf.history.front());
  }
}
