// Infeasible and unbounded instances: we must return a valid certificate, and
// CSDP must agree on the diagnosis (CSDP's primal is the SDPA (D), so an
// infeasible (P) is "dual infeasible", exit code 2, for CSDP, and an unbounded
// (P) is "primal infeasible", exit code 1).
#include <catch2/catch.hpp>

#include "solvers/conic/solver.hpp"
#include "test_support.hpp"

using namespace isac::conic;
using namespace isac::conic::test;

namespace {

// [[x, 1], [1, -x]] psd has no solution (its determinant is -x^2 - 1).
SdpaProblem infeasible_sdp() {
  SdpaProblem p;
  p.m = 1;
  p.blocks = {2, -1};
  p.c = Eigen::VectorXd::Ones(1);
  p.entries = {{1, 0, 0, 0, 1.0}, {1, 0, 1, 1, -1.0}, {0, 0, 0, 1, -1.0}, {1, 1, 0, 0, 1.0}};
  return p;
}

// min -x s.t. diag(x, 1) psd, x + 1 >= 0: x grows without bound.
SdpaProblem unbounded_sdp() {
  SdpaProblem p;
  p.m = 1;
  p.blocks = {2, -1};
  p.c = -Eigen::VectorXd::Ones(1);
  p.entries = {{1, 0, 0, 0, 1.0}, {0, 0, 1, 1, -1.0}, {1, 1, 0, 0, 1.0}, {0, 1, 0, 0, -1.0}};
  return p;
}

}  // namespace

TEST_CASE("an infeasible SDP returns a primal infeasibility certificate", "[certificates]") {
  const SdpaProblem sdpa = infeasible_sdp();
  const ConicProblem prob = to_conic(sdpa);
  Solver solver;
  solver.setup(prob);
  const Summary& s = solver.solve();
  INFO(s.brief());
  REQUIRE(s.status == Status::infeasible);
  const ConicSolution& cert = solver.solution();
  CHECK(prob.b.dot(cert.y) == Approx(-1.0));
  CHECK((prob.a.transpose() * cert.y).norm() < 1e-6);
  CHECK(in_cone(prob.cone, cert.y, 1e-9));
  CHECK(run_csdp(sdpa, "infeasible").exit_code == 2);
}

TEST_CASE("an unbounded SDP returns a primal ray", "[certificates]") {
  const SdpaProblem sdpa = unbounded_sdp();
  const ConicProblem prob = to_conic(sdpa);
  Solver solver;
  solver.setup(prob);
  const Summary& s = solver.solve();
  INFO(s.brief());
  REQUIRE(s.status == Status::unbounded);
  const ConicSolution& ray = solver.solution();
  CHECK(prob.c.dot(ray.x) == Approx(-1.0));
  CHECK((prob.a * ray.x + ray.s).norm() < 1e-6);
  CHECK(in_cone(prob.cone, ray.s, 1e-9));
  CHECK(run_csdp(sdpa, "unbounded").exit_code == 1);
}

TEST_CASE("an infeasible SOCP with an equality is detected", "[certificates]") {
  // x = 2 (zero cone) and ||(x)|| <= 1 (second-order cone).
  ConicProblem p;
  p.cone.zero = 1;
  p.cone.soc = {2};
  p.a.resize(3, 1);
  p.a.insert(0, 0) = 1.0;
  p.a.insert(2, 0) = -1.0;
  p.a.makeCompressed();
  p.b = Eigen::Vector3d(2.0, 1.0, 0.0);
  p.c = Eigen::VectorXd::Ones(1);
  Solver solver;
  solver.setup(p);
  CHECK(solver.solve().status == Status::infeasible);
}
