#include "solvers/conic/sdpa_solve.hpp"

#include <algorithm>
#include <chrono>
#include <utility>

#include "solvers/conic/interior_point.hpp"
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

// The point (x, dual) of `solved` (the problem after the presolve's faces,
// the innermost last; dual in the layout of sdpa_dual) in the terms of the
// problem the faces were cut from.
SdpaSolution original_solution(const SdpaProblem& problem, Eigen::VectorXd x,
                               std::vector<Eigen::MatrixXd> dual,
                               const std::vector<const FacialReduction*>& faces) {
  SdpaSolution out;
  out.x = std::move(x);
  out.dual = std::move(dual);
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

SdpaSolution original_solution(const SdpaProblem& problem, const SdpaProblem& solved,
                               const ConicSolution& point,
                               const std::vector<const FacialReduction*>& faces) {
  return original_solution(problem, point.x, sdpa_dual(solved, point.y), faces);
}

bool has_hermitian_block(const SdpaProblem& problem) {
  const std::vector<bool> hermitian = hermitian_blocks(problem);
  return std::find(hermitian.begin(), hermitian.end(), true) != hermitian.end();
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
  int spent_iterations = first_try.iterations;
  double spent_solve = first_try.solve_ms;
  if (second.changed()) {
    result.reduced_constraints += static_cast<int>(second.dropped_constraints.size());
    result.combined_certificates = second.combined_certificates;
  }
  const SdpaProblem& target = second.changed() ? second.reduced : reduced;
  std::vector<const FacialReduction*> faces{&first};
  if (second.changed()) faces.push_back(&second);

  // The interior-point phase (interior_point.hpp), for real blocks of
  // affordable size only: a problem that needs more than the first attempt
  // is one where the splitting's iterations are many or stall, and a few
  // dozen second-order steps do better. Solved, it is the result; otherwise the splitting goes
  // on as before with what is left of the limits, and its result stands
  // (the interior point claims neither infeasibility nor an inaccurate
  // optimum: on hinf1 it stalls where the splitting goes on to solve).
  InteriorPointResult ipm;
  if (!has_hermitian_block(target) && interior_point_affordable(target)) {
    ipm = solve_interior_point(target, rest);
    if (ipm.summary.status == Status::solved) {
      result.summary = with_totals(ipm.summary, spent_iterations, spent_setup, spent_solve);
      if (with_solution) result.solution = original_solution(problem, ipm.x, ipm.y, faces);
      return result;
    }
    spent_iterations += ipm.summary.iterations;
    spent_solve += ipm.summary.solve_ms;
    rest.max_iters = std::max(1, rest.max_iters - ipm.summary.iterations);
    if (settings.time_limit_s > 0.0)
      rest.time_limit_s = std::max(1e-3, settings.time_limit_s - 1e-3 * ms_since(start));
  }
  Solver fresh;
  Solver& splitting = second.changed() ? fresh : solver;
  if (second.changed()) {
    fresh.setup(to_conic(second.reduced), rest);
    result.summary = with_totals(fresh.solve(), spent_iterations, spent_setup, spent_solve);
  } else {
    // The same problem: go on from where the first attempt stopped.
    solver.update_settings(rest);
    const ConicSolution last = solver.solution();
    result.summary = with_totals(solver.solve(last), spent_iterations, spent_setup, spent_solve);
  }
  result.summary.interior_point_iterations = ipm.summary.iterations;
  if (with_solution)
    result.solution = original_solution(problem, target, splitting.solution(), faces);
  return result;
}

}  // namespace isac::conic
