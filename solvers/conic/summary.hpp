#pragma once
// What one solve did and how it ended.
#include <string>

namespace isac::conic {

enum class Status {
  solved,      // residuals and gap within tolerance
  infeasible,  // primal infeasible: a certificate y was found
  unbounded,   // dual infeasible: a primal ray x with c'x < 0 was found
  max_iters,   // iteration or time limit reached far from a solution
  inaccurate,  // limit reached near a solution (within 100x the tolerances)
  unsolved,    // setup done, no solve yet
};

std::string to_string(Status status);

// Which method produced the result: the first-order splitting (solver.hpp)
// or the interior-point phase solve_sdpa hands hard SDPA problems to
// (interior_point.hpp).
enum class Phase { splitting, interior_point };

std::string to_string(Phase phase);

struct Summary {
  Status status = Status::unsolved;
  int iterations = 0;
  double primal_objective = 0.0;  // c'x
  double dual_objective = 0.0;    // -b'y
  double primal_residual = 0.0;   // ||Ax + s - b||_inf
  double dual_residual = 0.0;     // ||A'y + c||_inf
  double gap = 0.0;               // |c'x + b'y|
  double setup_ms = 0.0;          // analysis, equilibration and factorization
  double solve_ms = 0.0;
  int refactorizations = 0;  // scale updates during the solve
  int accelerations_rejected = 0;
  int refinement_steps = 0;  // Newton steps on the residual map (one sparse LU each)
  double final_scale = 0.0;
  Phase phase = Phase::splitting;
  int interior_point_iterations = 0;  // of `iterations`, those of the interior-point phase

  // One line: status, iterations, residuals, gap, times.
  std::string brief() const;
};

}  // namespace isac::conic
