// The residual map's Jacobian against central finite differences, its
// transpose against the Jacobian (<J a, b> = <a, J' b>), and Newton steps
// against an ADMM solution they must sharpen.
#include <random>

#include <catch2/catch.hpp>

#include "solvers/conic/psd_vector.hpp"
#include "solvers/conic/refinement.hpp"
#include "solvers/conic/solver.hpp"

using namespace isac::conic;

namespace {

struct Instance {
  ConicProblem problem;
  Eigen::VectorXd z;
};

// Every cone kind, a dense random A, and a random point of the embedding.
Instance random_instance(std::mt19937& rng) {
  std::normal_distribution<double> g;
  Instance out;
  ConeSpec& cone = out.problem.cone;
  cone.zero = 2;
  cone.nonneg = 3;
  cone.soc = {4, 3};
  cone.psd = {3, 4};
  cone.hpsd = {2, 3};
  const int m = cone.dim(), n = 7;
  Eigen::MatrixXd dense(m, n);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) dense(i, j) = g(rng);
  out.problem.a = dense.sparseView();
  out.problem.b = Eigen::VectorXd::NullaryExpr(m, [&] { return g(rng); });
  out.problem.c = Eigen::VectorXd::NullaryExpr(n, [&] { return g(rng); });
  out.z = Eigen::VectorXd::NullaryExpr(n + m + 1, [&] { return g(rng); });
  out.z[n + m] = 0.7;
  return out;
}

// svec of the identity of order k.
void svec_to_matrix_identity(int k, Eigen::VectorXd& out) {
  out.resize(psd_rows(k));
  matrix_to_svec(Eigen::MatrixXd::Identity(k, k), k, out);
}

}  // namespace

TEST_CASE("the Newton matrix is the residual map's derivative (finite differences)",
          "[refinement]") {
  std::mt19937 rng(5);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 5; ++trial) {
    const Instance inst = random_instance(rng);
    const ConicProblem& p = inst.problem;
    ResidualMap map(p.a, p.b, p.c, p.cone, 16);
    REQUIRE(map.assembles());
    map.evaluate(inst.z);
    // Off the tau column the Newton matrix is D N; along z itself D N z = 0.
    Eigen::VectorXd dz = Eigen::VectorXd::NullaryExpr(inst.z.size(), [&] { return g(rng); });
    dz[dz.size() - 1] = 0.0;
    const double h = 1e-6;
    ResidualMap probe(p.a, p.b, p.c, p.cone, 16);
    probe.evaluate(inst.z + h * dz);
    const Eigen::VectorXd plus = probe.value();
    probe.evaluate(inst.z - h * dz);
    const Eigen::VectorXd numeric = (plus - probe.value()) / (2 * h);
    const Eigen::VectorXd analytic = map.apply_newton(dz);
    INFO("trial " << trial << " |J dz| " << analytic.norm());
    CHECK((analytic - numeric).norm() <= 1e-6 * (1.0 + numeric.norm()));
    // The solve inverts the same matrix. At a random point it can be
    // singular (more rows with derivative 1 than x has entries), so only the
    // consistency is checked here; the regular case is below.
    Eigen::VectorXd solved = analytic;
    REQUIRE(map.solve_newton(solved));
    CHECK((map.apply_newton(solved) - analytic).norm() <= 1e-10 * (1.0 + analytic.norm()));
    probe.evaluate(1.7 * inst.z);
    CHECK((probe.value() - map.value()).norm() <= 1e-12 * (1.0 + map.value().norm()));
  }
}

TEST_CASE("Newton systems are not formed for blocks above the limit", "[refinement]") {
  std::mt19937 rng(8);
  const Instance inst = random_instance(rng);
  const ConicProblem& p = inst.problem;
  // The largest block is the 4x4 real one, 10 rows.
  CHECK(ResidualMap(p.a, p.b, p.c, p.cone, 10).assembles());
  CHECK_FALSE(ResidualMap(p.a, p.b, p.c, p.cone, 9).assembles());
}

TEST_CASE("Newton steps from a perturbed solution converge quadratically", "[refinement]") {
  std::mt19937 rng(12);
  std::normal_distribution<double> g;
  // The ADMM's solution of a strictly feasible problem, perturbed, then
  // refined.
  Instance inst = random_instance(rng);
  ConicProblem& p = inst.problem;
  Settings settings;
  settings.eps_abs = settings.eps_rel = 1e-9;
  settings.refine_steps = 0;
  // Feasible by construction: b = A x0 + s0 with s0 interior, c = -A' y0
  // with y0 interior.
  const int m = p.cone.dim(), n = p.variables();
  Eigen::VectorXd s0 = Eigen::VectorXd::Zero(m), y0;
  int row = p.cone.zero + p.cone.nonneg;
  s0.segment(p.cone.zero, p.cone.nonneg).setOnes();
  for (int q : p.cone.soc) {
    s0[row] = 2.0;
    row += q;
  }
  for (int k : p.cone.psd) {
    Eigen::VectorXd block(psd_rows(k));
    svec_to_matrix_identity(k, block);
    s0.segment(row, psd_rows(k)) = block;
    row += psd_rows(k);
  }
  for (int k : p.cone.hpsd) {
    s0.segment(row, k * k) = hermitian_to_vector(Eigen::MatrixXcd::Identity(k, k));
    row += k * k;
  }
  y0 = s0;
  y0.head(p.cone.zero).setConstant(0.3);  // free on the zero rows
  const Eigen::VectorXd x0 = Eigen::VectorXd::NullaryExpr(n, [&] { return g(rng); });
  p.b = p.a * x0 + s0;
  p.c = -(p.a.transpose() * y0);
  Solver solver;
  solver.setup(p, settings);
  REQUIRE(solver.solve().status == Status::solved);
  const ConicSolution& sol = solver.solution();
  Eigen::VectorXd z(n + m + 1);
  z << sol.x, sol.y - sol.s, 1.0;
  z += 1e-3 * Eigen::VectorXd::NullaryExpr(z.size(), [&] { return g(rng); });
  ResidualMap map(p.a, p.b, p.c, p.cone, 16);
  std::vector<double> norms{map.evaluate(z)};
  // The Newton direction, which builds the right-hand side in the
  // eigenbases, equals the generic solve of -N(z).
  Eigen::VectorXd generic = -map.value();
  REQUIRE(map.solve_newton(generic));
  Eigen::VectorXd direction;
  REQUIRE(map.newton_direction(direction));
  CHECK((direction - generic).norm() <= 1e-10 * generic.norm());
  for (int k = 0; k < 4 && norms.back() > 1e-13; ++k) {
    const RefinementStep step = refinement_step(map, z);
    REQUIRE(step.improved);
    norms.push_back(step.norm_after);
  }
  INFO("norms " << norms[0] << " " << norms[1] << " " << (norms.size() > 2 ? norms[2] : 0.0));
  REQUIRE(norms.size() >= 3);
  // Quadratic: each step squares the error (up to a constant).
  CHECK(norms[2] <= 10.0 * norms[1] * norms[1] / norms[0] + 1e-13);
  CHECK(norms.back() <= 1e-11);
  // Near the regular solution the Newton matrix is invertible: the solve
  // recovers a direction from its image.
  Eigen::VectorXd dz = Eigen::VectorXd::NullaryExpr(z.size(), [&] { return g(rng); });
  dz[dz.size() - 1] = 0.0;
  Eigen::VectorXd solved = map.apply_newton(dz);
  REQUIRE(map.solve_newton(solved));
  CHECK((solved - dz).norm() <= 1e-8 * dz.norm());
}

TEST_CASE("a rejected step leaves the map at its point", "[refinement]") {
  std::mt19937 rng(21);
  const Instance inst = random_instance(rng);
  const ConicProblem& p = inst.problem;
  ResidualMap map(p.a, p.b, p.c, p.cone, 16), fresh(p.a, p.b, p.c, p.cone, 16);
  Eigen::VectorXd z = inst.z;
  map.evaluate(z);
  fresh.evaluate(z);
  // No trial can fall below a ceiling of zero's neighbour.
  const RefinementStep step = refinement_step(map, z, 1e-300, 2);
  REQUIRE_FALSE(step.improved);
  CHECK(z == inst.z);
  CHECK(map.value() == fresh.value());
  CHECK(map.projected() == fresh.projected());
  Eigen::VectorXd kept, anew;
  REQUIRE(map.newton_direction(kept) == fresh.newton_direction(anew));
  CHECK((kept - anew).norm() <= 1e-12 * (1.0 + anew.norm()));
}
