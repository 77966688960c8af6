// The quick SDPLIB problems; the longer ones are in test_sdplib_slow.cpp.
#include "sdplib_cases.hpp"

using isac::conic::test::SdplibCase;

TEST_CASE("SDPLIB quick problems reach the published optimum", "[sdplib]") {
  const SdplibCase cases[] = {
      {"truss1", -8.999996318723444, 0.0},
      {"truss4", -9.00999629261215, 0.0},
      {"qap5", -436.0000013629288, 0.0},
      {"theta1", 22.999999854610227, 0.0},
      {"truss2", -123.38035641959013, 0.0},
      {"hinf1", 2.032635527470286, 0.0},
      {"gpp100", -44.94355092397264, 0.0},
      // The table's value, not the README's CSDP column (-381.430267): CSDP
      // ended qap6 with a gap (its objectives -381.4253 and -381.4319); on
      // the facially reduced problem CSDP and this solver agree on -381.4384
      // (test_facial_reduction.cpp), within the table's five digits.
      {"qap6", -381.44, 0.005 / 381.44},
  };
  for (const SdplibCase& c : cases) isac::conic::test::solve_sdplib(c);
}
