// The public API of the solver: setup, data and settings updates, the two
// solve entry points and the accessors. One solve is solve_loop.cpp.
#include "solvers/conic/solver.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "solvers/conic/solver_workspace.hpp"

namespace isac::conic {

Solver::Solver() = default;
Solver::~Solver() = default;
Solver::Solver(Solver&&) noexcept = default;
Solver& Solver::operator=(Solver&&) noexcept = default;

Solver::Workspace& Solver::ready() const {
  if (!work_) throw std::logic_error("conic::Solver used before setup()");
  return *work_;
}

void Solver::setup(const ConicProblem& problem, const Settings& settings,
                   std::shared_ptr<const LdlSymbolic> symbolic) {
  const auto start = Workspace::Clock::now();
  settings.validate();
  problem.validate();
  auto work = std::make_unique<Workspace>(problem);
  Workspace& ws = *work;
  ws.settings = settings;
  ws.n = problem.variables();
  ws.m = problem.constraints();
  ws.scaling =
      ruiz_scaling(problem.a, problem.cone, settings.normalize ? settings.normalize_passes : 0);
  ws.a_hat = scale_matrix(problem.a, ws.scaling);
  ws.scale_vectors();
  ws.scale = settings.scale;
  ws.set_weights();
  ws.kkt.emplace(ws.a_hat, std::move(symbolic));
  ws.refactor();
  const int dim = ws.n + ws.m + 1;
  ws.w = Eigen::VectorXd::Zero(dim);
  ws.tw = ws.ut = ws.u = ws.rhs = ws.next = ws.saved = ws.w;
  ws.accel.emplace(dim, settings.acceleration_memory, settings.acceleration_regularization,
                   settings.acceleration_type);
  ws.summary = Summary{};
  ws.summary.setup_ms = Workspace::ms_since(start);
  work_ = std::move(work);
}

void Solver::update_b(const Eigen::VectorXd& b) {
  Workspace& ws = ready();
  if (b.size() != ws.m)
    throw std::invalid_argument("update_b: b has size " + std::to_string(b.size()) + ", expected " +
                                std::to_string(ws.m));
  if (!b.allFinite()) throw std::invalid_argument("update_b: b has a non-finite entry");
  ws.problem.b = b;
  ws.vectors_stale = true;
}

void Solver::update_c(const Eigen::VectorXd& c) {
  Workspace& ws = ready();
  if (c.size() != ws.n)
    throw std::invalid_argument("update_c: c has size " + std::to_string(c.size()) + ", expected " +
                                std::to_string(ws.n));
  if (!c.allFinite()) throw std::invalid_argument("update_c: c has a non-finite entry");
  ws.problem.c = c;
  ws.vectors_stale = true;
}

void Solver::update_matrix(const SparseMatrix& a) {
  Workspace& ws = ready();
  const SparseMatrix& old = ws.problem.a;
  const bool same_pattern =
      a.isCompressed() && a.rows() == old.rows() && a.cols() == old.cols() &&
      a.nonZeros() == old.nonZeros() &&
      std::equal(a.outerIndexPtr(), a.outerIndexPtr() + a.cols() + 1, old.outerIndexPtr()) &&
      std::equal(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros(), old.innerIndexPtr());
  if (!same_pattern)
    throw std::invalid_argument("update_matrix: problem.a must keep the sparsity pattern of setup");
  ConicProblem candidate = ws.problem;
  candidate.a = a;
  candidate.validate();
  ws.problem.a = a;
  ws.matrix_stale = true;
}

void Solver::update_settings(const Settings& settings) {
  Workspace& ws = ready();
  settings.validate();
  const bool refactor = settings.rho_x != ws.settings.rho_x;
  const bool memory =
      settings.acceleration_memory != ws.settings.acceleration_memory ||
      settings.acceleration_type != ws.settings.acceleration_type ||
      settings.acceleration_regularization != ws.settings.acceleration_regularization;
  if (settings.refine_max_block_rows != ws.settings.refine_max_block_rows) ws.residual_map.reset();
  const bool keep_normalize = ws.settings.normalize;
  const int keep_passes = ws.settings.normalize_passes;
  ws.settings = settings;
  ws.settings.normalize = keep_normalize;
  ws.settings.normalize_passes = keep_passes;
  if (refactor) ws.refactor();
  if (memory)
    ws.accel.emplace(ws.n + ws.m + 1, settings.acceleration_memory,
                     settings.acceleration_regularization, settings.acceleration_type);
}

const Summary& Solver::solve() {
  Workspace& ws = ready();
  if (ws.settings.warm_start && ws.has_solution) {
    const ConicSolution start = ws.solution;
    return ws.run(&start, ws.can_continue);
  }
  return ws.run(nullptr);
}

const Summary& Solver::solve(const ConicSolution& start) {
  Workspace& ws = ready();
  if (start.x.size() != ws.n || start.y.size() != ws.m || start.s.size() != ws.m)
    throw std::invalid_argument("warm start: x, y, s must have sizes " + std::to_string(ws.n) +
                                ", " + std::to_string(ws.m) + ", " + std::to_string(ws.m));
  if (!start.x.allFinite() || !start.y.allFinite() || !start.s.allFinite())
    throw std::invalid_argument("warm start: non-finite entry");
  return ws.run(&start);
}

const ConicSolution& Solver::solution() const {
  return ready().solution;
}
const Summary& Solver::summary() const {
  return ready().summary;
}
const ConicProblem& Solver::problem() const {
  return ready().problem;
}
const Settings& Solver::settings() const {
  return ready().settings;
}
std::shared_ptr<const LdlSymbolic> Solver::symbolic() const {
  return ready().kkt->symbolic();
}

}  // namespace isac::conic
