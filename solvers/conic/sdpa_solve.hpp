#pragma once
// Solving an SDPA problem with the facial reduction presolve, as `isac sdp`
// does: the cheap single-constraint certificates always; the search for
// combined certificates (an auxiliary SDP, about as costly as a few hundred
// iterations of the problem itself) only when the solve has not converged
// after FaceOptions::first_attempt_iterations, so that well-posed problems,
// which converge early, never pay for it.
#include "solvers/conic/facial_reduction.hpp"
#include "solvers/conic/settings.hpp"
#include "solvers/conic/summary.hpp"

namespace isac::conic {

struct SdpaSolve {
  // The last solve's summary, with iterations and times summed over the
  // attempts; setup_ms includes the presolve.
  Summary summary;
  int reduced_constraints = 0;    // dropped by the presolve
  int combined_certificates = 0;  // faces cut by combined certificates
};

// settings.max_iters and time_limit_s bound the whole run; with reduce false
// the problem is solved as it is.
SdpaSolve solve_sdpa(const SdpaProblem& problem, const Settings& settings, bool reduce = true,
                     const FaceOptions& options = {});

}  // namespace isac::conic
