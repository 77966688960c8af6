#pragma once
// The conic solver: an ADMM (Douglas-Rachford splitting) on the homogeneous
// self-dual embedding of
//   min c'x  s.t.  Ax + s = b, s in K        (dual: max -b'y, A'y + c = 0, y in K*)
// with K a product of zero, nonnegative, second-order and PSD cones.
//
//   Solver solver;
//   solver.setup(problem, settings);   // validate, equilibrate, analyse, factor
//   solver.solve();                    // cold start
//   solver.update_b(new_b);            // same matrix: nothing is refactored
//   solver.solve();                    // warm if settings.warm_start
//
// Problems with the same sparsity can share one symbolic analysis of the
// linear system (pass another solver's symbolic() to setup).
#include <memory>

#include "solvers/conic/ldl_factor.hpp"
#include "solvers/conic/problem.hpp"
#include "solvers/conic/settings.hpp"
#include "solvers/conic/summary.hpp"

namespace isac::conic {

class Solver {
 public:
  Solver();
  ~Solver();
  Solver(Solver&&) noexcept;
  Solver& operator=(Solver&&) noexcept;

  // Throws std::invalid_argument naming a bad settings field or problem field.
  void setup(const ConicProblem& problem, const Settings& settings = {},
             std::shared_ptr<const LdlSymbolic> symbolic = nullptr);

  // New data with the sparsity of setup; the factorization is redone only for
  // a new matrix (numerically, reusing the symbolic analysis).
  void update_b(const Eigen::VectorXd& b);
  void update_c(const Eigen::VectorXd& c);
  void update_matrix(const SparseMatrix& a);
  // New settings (validated); the equilibration choice is fixed at setup.
  void update_settings(const Settings& settings);

  // Solves from a cold start, or from the last solution when
  // settings.warm_start is set and a previous solve exists.
  const Summary& solve();
  // Solves starting from the given point (warm start).
  const Summary& solve(const ConicSolution& start);

  // The last solution. For an infeasible problem, y is the certificate
  // (A'y = 0, b'y = -1) and x = s = 0; for an unbounded one, (x, s) is the
  // ray (Ax + s = 0, c'x = -1) and y = 0.
  const ConicSolution& solution() const;
  const Summary& summary() const;
  const ConicProblem& problem() const;
  const Settings& settings() const;
  std::shared_ptr<const LdlSymbolic> symbolic() const;

 private:
  struct Workspace;
  std::unique_ptr<Workspace> work_;
  Workspace& ready() const;
};

}  // namespace isac::conic
