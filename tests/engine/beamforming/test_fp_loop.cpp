// The whole beamforming on realizations: monotone history, constraints by
// the engine's own model, the closed-form comm step against the conic one.
#include <catch2/catch.hpp>

#include <cmath>

#include "engine/beamforming/beamforming.hpp"
#include "engine/beamforming/fp_loop.hpp"
#include "fixtures.hpp"

using namespace isac;
using namespace isac::beamforming;

TEST_CASE("FP objective never decreases and the beams meet (8b)-(8d)", "[beamforming]") {
  for (const model::CommStep comm : {model::CommStep::closed_form, model::CommStep::conic}) {
    for (int r = 0; r < 3; ++r) {
      test::Case c = test::make_case(test::small_params(6), r);
      c.params.algorithm.bf_comm_step = comm;
      const BeamformingResult bf =
          optimize_beams(c.params, c.realization.nodes, c.trajectory, c.channels);
      INFO("realization " << r << (comm == model::CommStep::conic ? ", conic" : ", closed form"));
      REQUIRE(bf.history.size() >= 2);
      for (std::size_t i = 1; i < bf.history.size(); ++i) CHECK(bf.history[i] >= bf.history[i - 1]);
      CHECK(bf.history.back() > bf.history.front());
      const test::Violations v = test::check_constraints(c, bf.beams);
      CHECK(v.finite);
      CHECK(v.crb <= 1e-7);
      CHECK(v.power <= 1e-7);
      CHECK(v.energy <= 1e-7);
      CHECK(bf.rank_ratio >= 0);
      CHECK(bf.rank_ratio < 1e-2);
      CHECK((bf.conic_solves > 0) == (comm == model::CommStep::conic));
    }
  }
}

TEST_CASE("the relaxed FP step ends above the plain one, on both comm-step paths",
          "[beamforming]") {
  // docs/model.md §6.5: the plain step switches weak users off early and the
  // FP settles at a poorer fixed point; half steps keep them in play.
  constexpr int kRealizations = 6;
  double gain_closed = 0, gain_conic = 0;
  for (int r = 0; r < kRealizations; ++r) {
    test::Case c = test::make_case(test::small_params(8), r);
    const auto run = [&](model::CommStep comm, double relaxation) {
      c.params.algorithm.bf_comm_step = comm;
      c.params.algorithm.bf_relaxation = relaxation;
      return optimize_beams(c.params, c.realization.nodes, c.trajectory, c.channels);
    };
    const BeamformingResult plain = run(model::CommStep::closed_form, 1.0);
    const BeamformingResult relaxed = run(model::CommStep::closed_form, 0.5);
    const BeamformingResult conic = run(model::CommStep::conic, 0.5);
    INFO("realization " << r);
    for (const BeamformingResult* bf : {&relaxed, &conic}) {
      for (std::size_t i = 1; i < bf->history.size(); ++i)
        CHECK(bf->history[i] >= bf->history[i - 1]);
      const test::Violations v = test::check_constraints(c, bf->beams);
      CHECK(v.crb <= 1e-7);
      CHECK(v.power <= 1e-7);
      CHECK(v.energy <= 1e-7);
    }
    gain_closed += (relaxed.history.back() / plain.history.back() - 1) / kRealizations;
    gain_conic += (conic.history.back() / plain.history.back() - 1) / kRealizations;
  }
  INFO("mean gain of the relaxed step: closed form " << gain_closed << ", conic " << gain_conic);
  CHECK(gain_closed > 0.02);
  CHECK(gain_conic > 0.02);
}

TEST_CASE("inexact comm steps cost fewer solver iterations and reach the exact FP's rate",
          "[beamforming]") {
  // Both runs converge (bf_tolerance), at FP points that differ by a few
  // percent either way (measured -4.3 % .. +2.7 %, mean +0.3 %): the FP is a
  // local method and the path decides which stationary point it reaches.
  constexpr int kRealizations = 8;
  double mean_change = 0;
  for (int r = 0; r < kRealizations; ++r) {
    test::Case c = test::make_case(test::small_params(8), r);
    c.params.algorithm.bf_comm_step = model::CommStep::conic;
    c.params.algorithm.bf_relaxation = 1;  // the plain step, where these figures were measured
    FpOptions exact;
    exact.conic = default_conic_settings();
    exact.inexact_factor = 0;
    FpOptions inexact;
    inexact.conic = default_conic_settings();
    const BeamformingResult a =
        run_fp(c.params, c.realization.nodes, c.trajectory, c.channels, nullptr, exact);
    const BeamformingResult b =
        run_fp(c.params, c.realization.nodes, c.trajectory, c.channels, nullptr, inexact);
    INFO("realization " << r);
    const double per_solve_exact = double(a.conic_iterations) / a.conic_solves;
    const double per_solve_inexact = double(b.conic_iterations) / b.conic_solves;
    CHECK(per_solve_inexact < 0.6 * per_solve_exact);
    const double change = (b.history.back() - a.history.back()) / a.history.back();
    CHECK(std::abs(change) < 0.05);
    mean_change += change / kRealizations;
    for (std::size_t i = 1; i < b.history.size(); ++i) CHECK(b.history[i] >= b.history[i - 1]);
    const test::Violations v = test::check_constraints(c, b.beams);
    CHECK(v.crb <= 1e-7);
    CHECK(v.power <= 1e-7);
    CHECK(v.energy <= 1e-7);
  }
  CHECK(mean_change > -2e-3);
}
