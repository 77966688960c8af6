// The SDPLIB problems that take seconds (see docs/performance.md for the list
// and for the problems the solver misses).
#include "sdplib_cases.hpp"

using isac::conic::test::SdplibCase;

TEST_CASE("SDPLIB longer problems reach the published optimum", "[sdplib][slow]") {
  const SdplibCase cases[] = {
      {"truss3", -9.109996211068566, 0.0},   {"mcp100", 226.15735057306784, 0.0},
      {"theta2", 32.87916895955413, 0.0},    {"truss5", -132.6356779543195, 0.0},
      {"mcp124-1", 141.99047672850196, 0.0}, {"gpp124-1", -7.343076230553258, 0.0},
  };
  for (const SdplibCase& c : cases) isac::conic::test::solve_sdplib(c);
}
