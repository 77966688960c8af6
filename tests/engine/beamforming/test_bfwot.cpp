// bfwot against fixed on the points of experiments/quick.toml (a few
// realizations each here; test_bfwot_slow.cpp runs more).
#include <catch2/catch.hpp>

#include "bfwot_vs_fixed.hpp"

TEST_CASE("bfwot beats fixed in rate and CRB satisfaction on quick.toml's points",
          "[beamforming][bfwot]") {
  isac::beamforming::test::compare_bfwot_with_fixed(2);
}
