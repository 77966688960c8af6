// Random strictly feasible SDP, SOCP and LP instances solved by us and by
// CSDP (an interior-point method), compared on the optimal value.
#include <catch2/catch.hpp>

#include "solvers/conic/solver.hpp"
#include "test_support.hpp"

using namespace isac::conic;
using namespace isac::conic::test;

namespace {

Settings tight() {
  Settings s;
  s.eps_abs = s.eps_rel = 1e-8;
  return s;
}

}  // namespace

TEST_CASE("random SDPs match CSDP", "[csdp]") {
  std::mt19937 rng(2024);
  const std::vector<std::vector<int>> shapes = {{3}, {4, 2, -3}, {6, 6, 2, 2, -2}, {8, 1}};
  int index = 0;
  for (const auto& blocks : shapes) {
    for (int m : {3, 7}) {
      const SdpaProblem sdpa = random_feasible_sdpa(blocks, m, rng);
      Solver solver;
      solver.setup(to_conic(sdpa), tight());
      const Summary& s = solver.solve();
      const CsdpResult ref = run_csdp(sdpa, "sdp" + std::to_string(index++));
      INFO("blocks " << blocks.size() << " m " << m << ": " << s.brief());
      REQUIRE(ref.exit_code == 0);
      REQUIRE(ref.has_objective);
      CHECK(s.status == Status::solved);
      CHECK(relative_error(s.primal_objective, ref.primal_objective) < 1e-6);
      CHECK(relative_error(s.dual_objective, ref.primal_objective) < 1e-6);
    }
  }
}

TEST_CASE("random SOCPs (native cones) match CSDP on the arrow-matrix form", "[csdp]") {
  std::mt19937 rng(77);
  int index = 0;
  for (const auto& soc : std::vector<std::vector<int>>{{3}, {4, 2, 5}, {3, 3, 3, 3}}) {
    const SocpPair pair = random_feasible_socp(2, soc, 4, rng);
    Solver solver;
    solver.setup(pair.conic, tight());
    const Summary& s = solver.solve();
    const CsdpResult ref = run_csdp(pair.sdpa, "socp" + std::to_string(index++));
    INFO(s.brief());
    REQUIRE(ref.exit_code == 0);
    CHECK(s.status == Status::solved);
    CHECK(relative_error(s.primal_objective, ref.primal_objective) < 1e-6);
  }
}

TEST_CASE("random LPs match CSDP", "[csdp]") {
  std::mt19937 rng(9);
  for (int trial = 0; trial < 3; ++trial) {
    const SocpPair pair = random_feasible_socp(12, {}, 5, rng);
    Solver solver;
    solver.setup(pair.conic, tight());
    const Summary& s = solver.solve();
    const CsdpResult ref = run_csdp(to_sdpa(pair.conic), "lp" + std::to_string(trial));
    INFO(s.brief());
    REQUIRE(ref.exit_code == 0);
    CHECK(s.status == Status::solved);
    CHECK(relative_error(s.primal_objective, ref.primal_objective) < 1e-6);
  }
}

TEST_CASE("embedded Hermitian blocks are detected and give CSDP's optimum", "[csdp]") {
  std::mt19937 rng(4);
  int index = 0;
  for (const auto& orders : std::vector<std::vector<int>>{{3}, {3, 3, 2}, {4, 1}}) {
    const SdpaProblem sdpa = random_feasible_embedded_sdpa(orders, 5, rng);
    const ConicProblem native = to_conic(sdpa);
    CHECK(native.cone.hpsd == orders);
    CHECK(native.cone.psd.empty());
    const ConicProblem real = to_conic(sdpa, false);
    CHECK(real.cone.hpsd.empty());
    const CsdpResult ref = run_csdp(sdpa, "herm" + std::to_string(index++));
    REQUIRE(ref.exit_code == 0);
    for (const ConicProblem* prob : {&native, &real}) {
      Solver solver;
      solver.setup(*prob, tight());
      const Summary& s = solver.solve();
      INFO(s.brief());
      CHECK(s.status == Status::solved);
      CHECK(relative_error(s.primal_objective, ref.primal_objective) < 1e-6);
      CHECK(relative_error(s.dual_objective, ref.primal_objective) < 1e-6);
    }
  }
}

TEST_CASE("Hermitian 8x8 blocks are refined by Newton steps to CSDP's optimum", "[csdp]") {
  // The large ISAC shape's block order: 64 rows each, within the
  // refinement's default limit, so cold solves end in Newton steps.
  std::mt19937 rng(11);
  for (int trial = 0; trial < 2; ++trial) {
    const SdpaProblem sdpa = random_feasible_embedded_sdpa({8, 8, 2}, 6, rng);
    const ConicProblem native = to_conic(sdpa);
    REQUIRE(native.cone.hpsd == std::vector<int>{8, 8, 2});
    const CsdpResult ref = run_csdp(sdpa, "herm8_" + std::to_string(trial));
    REQUIRE(ref.exit_code == 0);
    Solver solver;
    solver.setup(native, tight());
    const Summary& s = solver.solve();
    INFO(s.brief());
    CHECK(s.status == Status::solved);
    CHECK(s.refinement_steps > 0);
    CHECK(relative_error(s.primal_objective, ref.primal_objective) < 1e-6);
    CHECK(relative_error(s.dual_objective, ref.primal_objective) < 1e-6);
  }
}
