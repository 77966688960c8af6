// The sca algorithm (docs/model.md §6.7): it improves on its BFWOT start
// with a feasible solution, its history never decreases, and it caps the FP
// of its SCA rounds only. Its step and its detour round:
// tests/engine/trajectory/test_sca_step.cpp, test_detour.cpp.
#include <catch2/catch.hpp>

#include "engine/algorithms/registry.hpp"
#include "engine/algorithms/sca.hpp"
#include "engine/trajectory/model_based/sca_step.hpp"
#include "engine/trajectory/straight_line.hpp"
#include "tests/engine/trajectory/flight_checks.hpp"

using namespace isac;
using namespace isac::test;

TEST_CASE("sca improves on its BFWOT start with a feasible solution") {
  const model::ScenarioParams p = small_params();
  const scenario::Realization real = scenario::make_realization(p, 32, 0);
  const algorithms::JobResult res = algorithms::run_algorithm("sca", p, real);
  REQUIRE(res.history.size() >= 2);
  for (std::size_t k = 1; k < res.history.size(); ++k) CHECK(res.history[k] >= res.history[k - 1]);
  CHECK(res.sum_rate > res.history.front());
  CHECK(res.status == algorithms::JobStatus::ok);
  CHECK(res.trajectory.size() == static_cast<std::size_t>(3 * (p.slots + 1) * 3));
  // Deterministic: the same job twice gives the same numbers.
  const algorithms::JobResult again = algorithms::run_algorithm("sca", p, real);
  CHECK(again.sum_rate == res.sum_rate);
  CHECK(again.history == res.history);
}

TEST_CASE("sca caps the FP of its SCA rounds, not the BFWOT start's or the detour round's") {
  model::ScenarioParams p = small_params();
  p.algorithm.bcd_tolerance = 0;  // every round that gains runs
  const scenario::Realization real = scenario::make_realization(p, 32, 0);
  algorithms::BcdTrace trace;
  std::vector<algorithms::ScaRound> log;
  const algorithms::JobResult res = algorithms::run_sca(p, real, &trace, &log);
  REQUIRE(trace.rounds.size() == res.history.size());
  // The start is the BFWOT job's own beamforming.
  const model::Trajectory line = trajectory::straight_line(p);
  const beamforming::BeamformingResult bfwot = beamforming::optimize_beams(
      p, real.nodes, line, algorithms::trajectory_channels(p, real, line));
  const int round_cap = trajectory::sca_settings(p).round_fp_iterations;
  CHECK(trace.rounds[0].fp_iterations == bfwot.fp_iterations);
  CHECK(res.history.front() == Approx(bfwot.history.back()).epsilon(1e-12));
  CHECK(bfwot.fp_iterations > round_cap);
  // Round 1 is the detour, whose FP starts from the fixed beams and runs in
  // full; the SCA rounds after it are capped.
  REQUIRE(log.size() + 1 == trace.rounds.size());
  REQUIRE(log.size() >= 2);
  CHECK(log[0].detour);
  CHECK(trace.rounds[1].fp_iterations <= p.algorithm.bf_max_iterations);
  for (std::size_t k = 2; k < trace.rounds.size(); ++k) {
    CHECK_FALSE(log[k - 1].detour);
    CHECK(trace.rounds[k].fp_iterations <= round_cap);
  }
  CHECK(trace.phase_seconds("merit") > 0);
  // A job's own smaller cap applies to the rounds too.
  p.algorithm.bf_max_iterations = 4;
  algorithms::BcdTrace tight;
  algorithms::run_sca(p, real, &tight);
  for (const algorithms::RoundTrace& t : tight.rounds) CHECK(t.fp_iterations <= 4);
}
