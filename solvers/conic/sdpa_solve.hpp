#pragma once
// Solving an SDPA problem with the facial reduction presolve, as `isac sdp`
// does: the cheap single-constraint certificates always; the search for
// combined certificates (an auxiliary SDP, about as costly as a few hundred
// iterations of the problem itself) only when the solve has not converged
// after FaceOptions::first_attempt_iterations, so that well-posed problems,
// which converge early, never pay for it. After that search, a problem
// without Hermitian blocks goes to the interior-point phase
// (interior_point.hpp); only if that does not solve it does the splitting
// take the rest of the budget, and its result stands (Summary::phase says
// which one produced the result).
#include "solvers/conic/facial_reduction.hpp"
#include "solvers/conic/settings.hpp"
#include "solvers/conic/summary.hpp"

namespace isac::conic {

// The last attempt's point in the original problem's terms (through the
// presolve's faces, FacialReduction::original_x and original_dual), blocks
// in the layout of sdpa_dual (sdpa_format.hpp). For an infeasible or
// unbounded status it is the solver's certificate (solver.hpp): Y with
// tr(F_i Y) = 0 and tr(F_0 Y) = 1, or the ray x with sum F_i x_i psd and
// c'x = -1 (Y, x and the slack then 0 where the certificate has none).
struct SdpaSolution {
  Eigen::VectorXd x;                   // (P), size m
  std::vector<Eigen::MatrixXd> dual;   // (D)'s Y
  std::vector<Eigen::MatrixXd> slack;  // sum F_i x_i - F_0 at x
};

struct SdpaSolve {
  // The last solve's summary, with iterations and times summed over the
  // attempts; setup_ms includes the presolve.
  Summary summary;
  int reduced_constraints = 0;    // dropped by the presolve
  int combined_certificates = 0;  // faces cut by combined certificates
  // Filled only when asked for: the dense blocks can need far more memory
  // than the solve (a block of order n takes n^2 doubles, not n(n+1)/2 rows).
  SdpaSolution solution;
};

// settings.max_iters and time_limit_s bound the whole run; with reduce false
// the problem is solved as it is.
SdpaSolve solve_sdpa(const SdpaProblem& problem, const Settings& settings, bool reduce = true,
                     const FaceOptions& options = {}, bool with_solution = false);

}  // namespace isac::conic
