#include "solvers/conic/sdpa_solve.hpp"

#include <algorithm>
#include <chrono>

#include "solvers/conic/solver.hpp"

namespace isac::conic {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Adds the earlier attempts' work to the last attempt's summary.
Summary with_totals(Summary last, int iterations, double setup_ms, double solve_ms) {
  last.iterations += iterations;
  last.setup_ms += setup_ms;
  last.solve_ms += solve_ms;
  return last;
}

// The solution of `solved` (the problem after the presolve's faces, the
// innermost last) in the terms of the problem the faces were cut from.
SdpaSolution original_solution(const SdpaProblem& problem, const SdpaProblem& solved,
                               const ConicSolution& point,
                               const std::vector<const FacialReduction*>& faces) {
  SdpaSolution out;
  out.x = point.x;
  out.dual = sdpa_dual(solved, point.y);
  for (auto face = faces.rbegin(); face != faces.rend(); ++face) {
    const FacialReduction& r = **face;
    if (!r.changed()) continue;
    out.x = r.original_x(out.x);
    const SdpaProblem& before = face + 1 == faces.rend() ? problem : (*(face + 1))->reduced;
    out.dual = r.original_dual(before, out.dual);
  }
  out.slack = sdpa_slack(problem, out.x);
  return out;
}

}  // namespace

SdpaSolve solve_sdpa(const SdpaProblem& problem, const Settings& settings, bool reduce,
                     const FaceOptions& options, bool with_solution) {
  SdpaSolve result;
  const auto start = Clock::now();
  FaceOptions single_only = options;
  single_only.combined_passes = 0;
  FacialReduction first;
  if (reduce) first = reduce_faces(problem, single_only);
  const SdpaProblem& reduced = reduce ? first.reduced : problem;
  result.reduced_constraints = static_cast<int>(first.dropped_constraints.size());
  double presolve_ms = ms_since(start);

  const bool search = reduce && options.combined_passes > 0 &&
                      options.first_attempt_iterations < settings.max_iters;
  Settings attempt = settings;
  if (search) attempt.max_iters = options.first_attempt_iterations;
  Solver solver;
  solver.setup(to_conic(reduced), attempt);
  const Summary first_try = solver.solve();
  if (!search || first_try.status == Status::solved || first_try.status == Status::infeasible ||
      first_try.status == Status::unbounded) {
    result.summary = with_totals(first_try, 0, presolve_ms, 0.0);
    if (with_solution)
      result.solution = original_solution(problem, reduced, solver.solution(), {&first});
    return result;
  }

  // Not converged early: look for the faces a combined certificate cuts.
  const auto search_start = Clock::now();
  const FacialReduction second = reduce_faces(reduced, options);
  presolve_ms += ms_since(search_start);
  Settings rest = settings;
  rest.max_iters = settings.max_iters - first_try.iterations;
  if (settings.time_limit_s > 0.0)
    rest.time_limit_s = std::max(1e-3, settings.time_limit_s - 1e-3 * ms_since(start));
  const double spent_setup = presolve_ms + first_try.setup_ms;
  if (second.changed()) {
    result.reduced_constraints += static_cast<int>(second.dropped_constraints.size());
    result.combined_certificates = second.combined_certificates;
    Solver fresh;
    fresh.setup(to_conic(second.reduced), rest);
    result.summary =
        with_totals(fresh.solve(), first_try.iterations, spent_setup, first_try.solve_ms);
    if (with_solution)
      result.solution =
          original_solution(problem, second.reduced, fresh.solution(), {&first, &second});
  } else {
    // The same problem: go on from where the first attempt stopped.
    solver.update_settings(rest);
    const ConicSolution last = solver.solution();
    result.summary =
        with_totals(solver.solve(last), first_try.iterations, spent_setup, first_try.solve_ms);
    if (with_solution)
      result.solution = original_solution(problem, reduced, solver.solution(), {&first});
  }
  return result;
}

}  // namespace isac::conic
