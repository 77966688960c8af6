// bfwot against fixed on the points of experiments/quick/fig_rate_vs_crb.toml: one
// realization per point here (a few seconds of bfwot each);
// test_bfwot_slow.cpp runs six.
#include <catch2/catch.hpp>

#include "bfwot_vs_fixed.hpp"

TEST_CASE("bfwot beats fixed in rate and CRB satisfaction on the quick Fig. 1(b) points",
          "[beamforming][bfwot]") {
  isac::beamforming::test::compare_bfwot_with_fixed(1);
}
