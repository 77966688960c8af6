// A small change of the data re-solved from the previous solution must take
// fewer iterations than a cold solve and reach the same optimum. (The issue's
// target of a third of the cold iterations is met only for the smallest
// changes: docs/performance.md gives the measured ratios.)
#include <random>

#include <catch2/catch.hpp>

#include "solvers/conic/solver.hpp"
#include "test_support.hpp"

using namespace isac::conic;
using namespace isac::conic::test;

TEST_CASE("warm start after a small change of b and c is cheaper than a cold solve", "[warm]") {
  std::mt19937 rng(31);
  const SdpaProblem sdpa = random_feasible_sdpa({6, 6, 6, 2, 2, 2, -3}, 9, rng);
  const ConicProblem prob = to_conic(sdpa);
  Settings settings;
  settings.eps_abs = settings.eps_rel = 1e-7;
  Solver solver;
  solver.setup(prob, settings);
  const Summary cold = solver.solve();
  REQUIRE(cold.status == Status::solved);

  std::normal_distribution<double> g;
  Eigen::VectorXd b = prob.b, c = prob.c;
  for (int i = 0; i < b.size(); ++i) b[i] += 1e-4 * g(rng);
  for (int i = 0; i < c.size(); ++i) c[i] *= 1.0 + 1e-4 * g(rng);
  solver.update_b(b);
  solver.update_c(c);
  settings.warm_start = true;
  solver.update_settings(settings);
  const Summary warm = solver.solve();

  ConicProblem changed = prob;
  changed.b = b;
  changed.c = c;
  Solver fresh;
  settings.warm_start = false;
  fresh.setup(changed, settings);
  const Summary recold = fresh.solve();
  INFO("cold " << cold.iterations << " warm " << warm.iterations << " cold again "
               << recold.iterations);
  REQUIRE(warm.status == Status::solved);
  CHECK(warm.iterations < recold.iterations);
  CHECK(relative_error(warm.primal_objective, recold.primal_objective) < 1e-5);
}

TEST_CASE("update_matrix keeps the pattern and refactors", "[warm]") {
  std::mt19937 rng(8);
  const SdpaProblem sdpa = random_feasible_sdpa({4, -2}, 4, rng);
  ConicProblem prob = to_conic(sdpa);
  Solver solver;
  solver.setup(prob);
  REQUIRE(solver.solve().status == Status::solved);
  SparseMatrix a = prob.a;
  for (int k = 0; k < a.nonZeros(); ++k) a.valuePtr()[k] *= 1.01;
  solver.update_matrix(a);
  const Summary updated = solver.solve();
  prob.a = a;
  Solver fresh;
  fresh.setup(prob);
  const Summary reference = fresh.solve();
  CHECK(relative_error(updated.primal_objective, reference.primal_objective) < 1e-5);
  SparseMatrix other = a;
  other.coeffRef(0, 0) += 1.0;  // may add an entry: a different pattern
  other.makeCompressed();
  if (other.nonZeros() != a.nonZeros())
    CHECK_THROWS_AS(solver.update_matrix(other), std::invalid_argument);
}

TEST_CASE("solvers with one sparsity share a symbolic analysis", "[warm]") {
  std::mt19937 rng(12);
  const SdpaProblem base = random_feasible_sdpa({5, 2, -2}, 5, rng);
  ConicProblem first = to_conic(base);
  Solver a;
  a.setup(first);
  ConicProblem second = first;
  for (int k = 0; k < second.a.nonZeros(); ++k) second.a.valuePtr()[k] *= 0.9;
  Solver b;
  b.setup(second, Settings{}, a.symbolic());
  CHECK(b.symbolic() == a.symbolic());
  CHECK(b.solve().status == Status::solved);
  ConicProblem different = to_conic(random_feasible_sdpa({3}, 2, rng));
  Solver c;
  CHECK_THROWS_AS(c.setup(different, Settings{}, a.symbolic()), std::invalid_argument);
}
