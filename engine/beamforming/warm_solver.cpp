#include "engine/beamforming/warm_solver.hpp"

#include <algorithm>

namespace isac::beamforming {

namespace {

bool same_cone(const conic::ConeSpec& a, const conic::ConeSpec& b) {
  return a.zero == b.zero && a.nonneg == b.nonneg && a.soc == b.soc && a.psd == b.psd &&
         a.hpsd == b.hpsd;
}

}  // namespace

bool same_pattern(const conic::SparseMatrix& a, const conic::SparseMatrix& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols() || a.nonZeros() != b.nonZeros()) return false;
  return std::equal(a.outerIndexPtr(), a.outerIndexPtr() + a.outerSize() + 1, b.outerIndexPtr()) &&
         std::equal(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros(), b.innerIndexPtr());
}

std::shared_ptr<const conic::LdlSymbolic> SymbolicCache::find(const conic::SparseMatrix& a) const {
  for (const Entry& e : entries_)
    if (same_pattern(e.pattern, a)) return e.symbolic;
  return nullptr;
}

void SymbolicCache::add(const conic::SparseMatrix& a,
                        std::shared_ptr<const conic::LdlSymbolic> symbolic) {
  if (!find(a)) entries_.push_back({a, std::move(symbolic)});
}

const conic::Summary& WarmSolver::solve(const conic::ConicProblem& problem,
                                        const conic::Settings& settings, SymbolicCache& cache) {
  const bool reuse = settings.warm_start && ready_ &&
                     same_cone(solver_.problem().cone, problem.cone) &&
                     same_pattern(solver_.problem().a, problem.a);
  if (!reuse) {
    conic::Settings cold = settings;
    cold.warm_start = false;
    solver_.setup(problem, cold, cache.find(problem.a));
    cache.add(problem.a, solver_.symbolic());
    ready_ = true;
    return solver_.solve();
  }
  solver_.update_matrix(problem.a);
  solver_.update_b(problem.b);
  solver_.update_c(problem.c);
  conic::Settings warm = settings;
  warm.warm_start = true;
  solver_.update_settings(warm);
  const conic::Summary& s = solver_.solve();
  if (s.status == conic::Status::solved || s.status == conic::Status::inaccurate) return s;
  // A warm start that went astray: the same problem from a cold start.
  conic::Settings cold = settings;
  cold.warm_start = false;
  solver_.setup(problem, cold, cache.find(problem.a));
  return solver_.solve();
}

}  // namespace isac::beamforming
