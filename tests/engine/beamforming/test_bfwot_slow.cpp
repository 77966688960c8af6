// The slow version of test_bfwot.cpp: more realizations of every point.
#include <catch2/catch.hpp>

#include "bfwot_vs_fixed.hpp"

TEST_CASE("bfwot beats fixed on 6 realizations of every quick Fig. 1(b) point",
          "[beamforming][slow]") {
  isac::beamforming::test::compare_bfwot_with_fixed(6);
}
