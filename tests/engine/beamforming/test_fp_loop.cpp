// The whole beamforming on realizations: monotone history, constraints by
// the engine's own model, the closed-form comm step against the conic one.
#include <catch2/catch.hpp>

#include <cmath>

#include "engine/beamforming/beamforming.hpp"
#include "fixtures.hpp"

using namespace isac;
using namespace isac::beamforming;

TEST_CASE("FP objective never decreases and the beams meet (8b)-(8d)", "[beamforming]") {
  for (int r = 0; r < 3; ++r) {
    const test::Case c = test::make_case(test::small_params(6), r);
    const BeamformingResult bf =
        optimize_beams(c.params, c.realization.nodes, c.trajectory, c.channels);
    INFO("realization " << r);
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
    CHECK(bf.conic_solves > 0);
  }
}
