// A small change of the data re-solved from the previous solution must reach
// the optimum of a cold solve with at most a third of its iterations (which
// the Newton refinement makes possible; docs/performance.md has the measured
// ratios), and fewer iterations even without refinement.
#include <random>

#include <catch2/catch.hpp>

#include "solvers/conic/solver.hpp"
#include "test_support.hpp"

using namespace isac::conic;
using namespace isac::conic::test;

namespace {

struct WarmAndCold {
  Summary warm, cold;
};

// Solves prob, changes b and c by `change` (relative), re-solves warm, and
// solves the changed problem cold.
WarmAndCold warm_and_cold(const ConicProblem& prob, Settings settings, double change,
                          std::mt19937& rng) {
  Solver solver;
  solver.setup(prob, settings);
  REQUIRE(solver.solve().status == Status::solved);
  std::normal_distribution<double> g;
  Eigen::VectorXd b = prob.b, c = prob.c;
  for (int i = 0; i < b.size(); ++i) b[i] += change * g(rng);
  for (int i = 0; i < c.size(); ++i) c[i] *= 1.0 + change * g(rng);
  solver.update_b(b);
  solver.update_c(c);
  settings.warm_start = true;
  solver.update_settings(settings);
  WarmAndCold out;
  out.warm = solver.solve();
  ConicProblem changed = prob;
  changed.b = b;
  changed.c = c;
  Solver fresh;
  settings.warm_start = false;
  fresh.setup(changed, settings);
  out.cold = fresh.solve();
  return out;
}

}  // namespace

TEST_CASE("warm start after a small change of b and c takes a third of the cold iterations",
          "[warm]") {
  for (const double change : {1e-2, 1e-3, 1e-4}) {
    std::mt19937 rng(31);
    const SdpaProblem sdpa = random_feasible_sdpa({6, 6, 6, 2, 2, 2, -3}, 9, rng);
    Settings settings;
    settings.eps_abs = settings.eps_rel = 1e-7;
    const WarmAndCold r = warm_and_cold(to_conic(sdpa), settings, change, rng);
    INFO("change " << change << ": warm " << r.warm.brief() << "; cold " << r.cold.brief());
    REQUIRE(r.warm.status == Status::solved);
    REQUIRE(r.cold.status == Status::solved);
    CHECK(3 * r.warm.iterations <= r.cold.iterations);
    CHECK(r.warm.refinement_steps >= 1);
    CHECK(relative_error(r.warm.primal_objective, r.cold.primal_objective) < 1e-6);
  }
}

TEST_CASE("without refinement a warm start still saves iterations", "[warm]") {
  std::mt19937 rng(31);
  const SdpaProblem sdpa = random_feasible_sdpa({6, 6, 6, 2, 2, 2, -3}, 9, rng);
  Settings settings;
  settings.eps_abs = settings.eps_rel = 1e-7;
  settings.refine_steps = 0;
  const WarmAndCold r = warm_and_cold(to_conic(sdpa), settings, 1e-4, rng);
  INFO("warm " << r.warm.brief() << "; cold " << r.cold.brief());
  REQUIRE(r.warm.status == Status::solved);
  CHECK(r.warm.refinement_steps == 0);
  CHECK(r.warm.iterations < r.cold.iterations);
  CHECK(relative_error(r.warm.primal_objective, r.cold.primal_objective) < 1e-5);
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
