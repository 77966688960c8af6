#include "solvers/conic/solver.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>

#include "solvers/conic/anderson.hpp"
#include "solvers/conic/cones.hpp"
#include "solvers/conic/equilibration.hpp"
#include "solvers/conic/kkt_system.hpp"
#include "solvers/conic/refinement.hpp"
#include "solvers/conic/termination.hpp"

namespace isac::conic {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// The metric weight of the zero-cone rows relative to the other rows: the
// equalities are enforced more tightly than the cone rows.
constexpr double kZeroRowWeight = 1e-3;
// Scale updates: the factor they must exceed and the iterations between them.
constexpr double kScaleTrigger = 3.0;
constexpr int kScaleMinInterval = 50;
constexpr double kScaleMaxStep = 100.0;
constexpr double kMinScale = 1e-6;
constexpr double kMaxScale = 1e6;
// Loosening of the tolerances that turns max_iters into inaccurate.
constexpr double kInaccurateFactor = 100.0;
// The cut of ||N|| an unfinished Newton attempt must make to be kept.
constexpr double kAdoptGain = 0.1;
// The nonmonotone Newton line search's memory (refine).
constexpr int kNewtonWindow = 3;

}  // namespace

struct Solver::Workspace {
  ConicProblem problem;  // original data
  Settings settings;
  Scaling scaling;
  SparseMatrix a_hat;
  Eigen::VectorXd b_hat, c_hat;
  int n = 0, m = 0;
  std::optional<KktSystem> kkt;
  ConeWorkspace cones;
  double scale = 3.0;
  Eigen::VectorXd dy;  // metric weights of the y rows
  Eigen::VectorXd p;   // Q^-1 h with h = (c_hat, b_hat)
  double hp = 0.0;     // h'p
  Eigen::VectorXd w, tw, ut, u, rhs, next, saved;
  Eigen::VectorXd s_hat;
  double kappa = 0.0;
  std::optional<AndersonAccelerator> accel;
  // The refinement's residual map and factorization keep their pattern and
  // analysis across the solves of this problem.
  std::optional<ResidualMap> residual_map;
  ConicSolution solution;
  bool has_solution = false;
  Summary summary;

  explicit Workspace(const ConicProblem& prob) : problem(prob), cones(prob.cone) {}

  void set_weights() {
    dy = Eigen::VectorXd::Constant(m, 1.0 / scale);
    dy.head(problem.cone.zero).setConstant(kZeroRowWeight / scale);
  }

  void refactor() {
    kkt->factor(settings.rho_x, dy);
    solve_p();
  }

  // p = Q^-1 h depends on the scaled b and c but needs no new factorization.
  void solve_p() {
    p.resize(n + m);
    p.head(n) = c_hat;
    p.tail(m) = b_hat;
    kkt->solve_q(p);
    hp = c_hat.dot(p.head(n)) + b_hat.dot(p.tail(m));
  }

  // With fresh_scales the b and c scale factors are chosen for the current
  // data; without, the previous ones are kept (a warm re-solve stays in the
  // scaled space its iterate and acceleration memory live in).
  void scale_vectors(bool fresh_scales = true) {
    if (settings.normalize && fresh_scales) choose_vector_scales(problem.b, problem.c, scaling);
    b_hat = problem.b.cwiseProduct(scaling.row) * scaling.b_scale;
    c_hat = problem.c.cwiseProduct(scaling.col) * scaling.c_scale;
  }

  // Data changed by update_* since the last solve: applied at the next solve,
  // when it is known whether that solve is warm. A cold solve equilibrates the
  // new data from scratch (its result does not depend on earlier solves); a
  // warm one keeps the equilibration, the dual scale and the Anderson memory
  // of the previous solve, so that its state remains meaningful.
  bool matrix_stale = false;
  bool vectors_stale = false;
  bool can_continue = false;  // w and the memory belong to a finished solve

  void apply_updates(bool warm) {
    const bool fresh = !warm;
    if (matrix_stale) {
      if (fresh)
        scaling = ruiz_scaling(problem.a, problem.cone,
                               settings.normalize ? settings.normalize_passes : 0);
      a_hat = scale_matrix(problem.a, scaling);
      kkt->set_matrix_values(a_hat);
    }
    if (matrix_stale || vectors_stale) scale_vectors(fresh);
    const bool rescale = fresh && scale != settings.scale;
    if (rescale) {
      scale = settings.scale;
      set_weights();
    }
    if (matrix_stale || rescale)
      refactor();
    else if (vectors_stale)
      solve_p();
    matrix_stale = vectors_stale = false;
  }

  // One application of the splitting map: tw = T(w), leaving the projected
  // point in u and the slack estimate in s_hat / kappa.
  void apply_map(const Eigen::VectorXd& from) {
    const int dim = n + m;
    rhs.head(n) = settings.rho_x * from.head(n);
    rhs.segment(n, m) = dy.cwiseProduct(from.segment(n, m));
    const double mu_tau = from[dim];
    kkt->solve_q(rhs.head(dim));
    const double h_z = c_hat.dot(rhs.head(n)) + b_hat.dot(rhs.segment(n, m));
    const double tau = (mu_tau + h_z) / (1.0 + hp);
    ut.head(dim) = rhs.head(dim) - tau * p;
    ut[dim] = tau;
    u = 2.0 * ut - from;
    s_hat = u.segment(n, m);
    project_dual_cone(problem.cone, u.segment(n, m), cones);
    s_hat = dy.cwiseProduct(u.segment(n, m) - s_hat);
    const double tau_pre = u[dim];
    u[dim] = std::max(tau_pre, 0.0);
    kappa = u[dim] - tau_pre;
    tw = from + settings.alpha * (u - ut);
  }

  // Unscaled directions of the current projected point.
  void unscale(Eigen::VectorXd& x, Eigen::VectorXd& y, Eigen::VectorXd& s) const {
    x = u.head(n).cwiseProduct(scaling.col) / scaling.b_scale;
    y = u.segment(n, m).cwiseProduct(scaling.row) / scaling.c_scale;
    s = s_hat.cwiseQuotient(scaling.row) / scaling.b_scale;
  }

  void warm_point(const ConicSolution& start) {
    const int dim = n + m;
    w.resize(dim + 1);
    w.head(n) = start.x.cwiseQuotient(scaling.col) * scaling.b_scale;
    const Eigen::VectorXd y_hat = start.y.cwiseQuotient(scaling.row) * scaling.c_scale;
    const Eigen::VectorXd s_scaled = start.s.cwiseProduct(scaling.row) * scaling.b_scale;
    w.segment(n, m) = y_hat + s_scaled.cwiseQuotient(dy);
    w[dim] = 1.0;
  }

  // The embedding point z = u - v of the current projected iterate.
  Eigen::VectorXd embedding_point() const {
    const int dim = n + m;
    Eigen::VectorXd z = u;
    z.segment(n, m) -= s_hat;
    z[dim] = u[dim] - kappa;
    return z;
  }

  // The embedding point of a candidate solution, in the scaled space.
  Eigen::VectorXd embedding_point(const ConicSolution& start) const {
    Eigen::VectorXd z(n + m + 1);
    z.head(n) = start.x.cwiseQuotient(scaling.col) * scaling.b_scale;
    z.segment(n, m) = start.y.cwiseQuotient(scaling.row) * scaling.c_scale -
                      start.s.cwiseProduct(scaling.row) * scaling.b_scale;
    z[n + m] = 1.0;
    return z;
  }

  // Makes the refined point z the current one: its projection u, slack and
  // kappa, and the splitting iterate w = u + R^-1 v that encodes them.
  void adopt(const ResidualMap& map, const Eigen::VectorXd& z) {
    const int dim = n + m;
    u = map.projected();
    s_hat = u.segment(n, m) - z.segment(n, m);
    kappa = u[dim] - z[dim];
    w = u;
    w.segment(n, m) += s_hat.cwiseQuotient(dy);
    w[dim] += kappa;
  }

  // Up to settings.refine_steps Newton steps from z, stopping when a step
  // gains less than settings.refine_gain. Returns true when the refined point
  // meets the tolerances. Otherwise the refined point is kept (moved) only if
  // it cut ||N|| by kAdoptGain: a point that is merely better than the
  // splitting iterate would cost the acceleration its memory, and Newton
  // steps far from the solution often stall on a wrong active set.
  bool refine(Eigen::VectorXd z, IterateQuality& quality, Clock::time_point clock_start,
              bool& moved) {
    moved = false;
    if (settings.refine_steps == 0) return false;
    if (!residual_map)
      residual_map.emplace(a_hat, b_hat, c_hat, problem.cone, settings.refine_max_block_rows);
    ResidualMap& map = *residual_map;
    if (!map.assembles()) return false;
    map.refresh();
    const double start_norm = map.evaluate(z);
    if (!std::isfinite(start_norm)) return false;
    const Eigen::VectorXd saved_u = u, saved_s = s_hat, saved_w = w;
    const double saved_kappa = kappa;
    const IterateQuality saved_quality = quality;
    double norm = start_norm;
    // A nonmonotone line search (Grippo, Lampariello and Lucidi): a step
    // must only fall below the largest of the last kNewtonWindow norms. Where
    // the active set changes, the monotone search crept in quarter steps
    // that each gained a few percent; full steps through such a bump reach
    // the quadratic phase sooner. The attempt ends when kNewtonWindow steps
    // in a row bring no gain of refine_gain on the best norm.
    std::array<double, kNewtonWindow> recent;
    recent.fill(start_norm);
    double best = start_norm;
    int without_gain = 0;
    Eigen::VectorXd x, y, s;
    for (int k = 0; k < settings.refine_steps; ++k) {
      const double ceiling = *std::max_element(recent.begin(), recent.end());
      const RefinementStep step = refinement_step(map, z, ceiling);
      ++summary.refinement_steps;
      if (settings.verbose)
        std::fprintf(stderr, "refine: |N| %.3e -> %.3e (%s)\n", step.norm_before, step.norm_after,
                     step.improved ? "taken" : "rejected");
      if (!step.improved) break;
      norm = step.norm_after;
      recent[k % kNewtonWindow] = norm;
      adopt(map, z);
      moved = true;
      unscale(x, y, s);
      quality = assess(problem, settings, x, y, s, u[n + m]);
      if (quality.optimal()) return true;
      if (norm < settings.refine_gain * best) {
        best = norm;
        without_gain = 0;
      } else if (++without_gain >= kNewtonWindow) {
        break;
      }
      if (settings.time_limit_s > 0.0 && ms_since(clock_start) > 1e3 * settings.time_limit_s) break;
    }
    if (moved && norm > kAdoptGain * start_norm) {
      u = saved_u;
      s_hat = saved_s;
      w = saved_w;
      kappa = saved_kappa;
      quality = saved_quality;
      moved = false;
    }
    return false;
  }

  void change_scale(double factor) {
    const double new_scale = std::clamp(scale * factor, kMinScale, kMaxScale);
    if (new_scale == scale) return;
    const Eigen::VectorXd old_dy = dy;
    scale = new_scale;
    set_weights();
    // Keep the point (u, v) the iterate encodes: w = u + R^-1 v.
    const Eigen::VectorXd uy = u.segment(n, m);
    w.segment(n, m) = uy + (w.segment(n, m) - uy).cwiseProduct(old_dy).cwiseQuotient(dy);
    refactor();
    ++summary.refactorizations;
  }

  // start: the warm point, or null for a cold solve. continue_previous: the
  // warm point is the previous solution of this solver, so its last iterate
  // and acceleration memory carry over.
  const Summary& run(const ConicSolution* start, bool continue_previous = false);
};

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
  const auto start = Clock::now();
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
  ws.summary.setup_ms = ms_since(start);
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

const Summary& Solver::Workspace::run(const ConicSolution* start, bool continue_previous) {
  const auto clock_start = Clock::now();
  const double setup_ms = summary.setup_ms;
  summary = Summary{};
  summary.setup_ms = setup_ms;
  const int dim = n + m;
  // A cold solve starts from the configured scale so that its result does
  // not depend on earlier solves; a warm one keeps the scale it adapted to.
  apply_updates(start != nullptr);
  if (continue_previous) {
    // w is the last iterate of the previous solve, in the same scaled space.
    accel->restart_sequence();
  } else {
    if (start) {
      warm_point(*start);
    } else {
      w.setZero();
      w[dim] = 1.0;
    }
    accel->reset();
  }

  Eigen::VectorXd x, y, s;
  IterateQuality quality;
  Status status = Status::max_iters;
  bool accelerated = false;
  bool refined = false;
  if (start) {
    // After a small data change the previous solution is near a regular
    // solution of the new problem, where Newton steps converge quadratically
    // and the splitting only linearly.
    bool moved = false;
    refined = refine(embedding_point(*start), quality, clock_start, moved);
    if (moved && !refined) accel->reset();
  }
  int next_refinement = 0;
  double next_refinement_distance = std::numeric_limits<double>::infinity();
  double last_residual = std::numeric_limits<double>::infinity();
  int last_scale_change = 0;
  int scale_interval = kScaleMinInterval;
  const double b_norm = problem.b.size() ? problem.b.lpNorm<Eigen::Infinity>() : 0.0;
  const double c_norm = problem.c.size() ? problem.c.lpNorm<Eigen::Infinity>() : 0.0;
  int iter = 0;
  if (refined) status = Status::solved;
  for (; !refined && iter < settings.max_iters; ++iter) {
    apply_map(w);
    const double residual = (w - tw).norm();
    if (accelerated && residual > settings.acceleration_safeguard * last_residual) {
      // The accelerated point made things worse: fall back to the plain step.
      w = saved;
      accel->reset();
      accelerated = false;
      ++summary.accelerations_rejected;
      apply_map(w);
    }
    if (!tw.allFinite()) {
      status = Status::inaccurate;
      break;
    }
    if ((iter + 1) % settings.check_interval == 0 || iter + 1 == settings.max_iters) {
      unscale(x, y, s);
      quality = assess(problem, settings, x, y, s, u[dim]);
      if (quality.optimal()) {
        status = Status::solved;
        ++iter;
        break;
      }
      if (quality.infeasibility <= settings.eps_infeas) {
        status = Status::infeasible;
        ++iter;
        break;
      }
      if (quality.unboundedness <= settings.eps_infeas) {
        status = Status::unbounded;
        ++iter;
        break;
      }
      // Newton attempts: once within refine_trigger of the tolerances, then
      // whenever the splitting has come ten times closer than at the last
      // failed attempt, or has run twice as many iterations.
      const double distance = quality.distance();
      if (distance <= settings.refine_trigger && u[dim] > 0.0 &&
          (distance <= next_refinement_distance || iter >= next_refinement)) {
        bool moved = false;
        if (refine(embedding_point(), quality, clock_start, moved)) {
          status = Status::solved;
          ++iter;
          break;
        }
        if (moved) {
          tw = w;
          accel->reset();
          accelerated = false;
        }
        next_refinement = 2 * iter + 10;
        next_refinement_distance = 0.1 * std::min(distance, quality.distance());
      }
    }
    if (settings.time_limit_s > 0.0 && ms_since(clock_start) > 1e3 * settings.time_limit_s) {
      ++iter;
      break;
    }
    last_residual = (w - tw).norm();
    saved = tw;
    if (settings.adaptive_scale && iter - last_scale_change >= scale_interval &&
        std::isfinite(quality.primal_residual)) {
      // Balance the distances to the primal and dual tolerances: a relatively
      // large primal residual asks for a larger scale (less weight on y).
      // The residuals are measured against the data norms only: the
      // termination tolerances also grow with the iterate norms, and with
      // them runaway iterates hid a growing primal residual and drove the
      // scale to its floor (control1, hinf1).
      const double ratio =
          (quality.primal_residual / (1.0 + b_norm)) / (quality.dual_residual / (1.0 + c_norm));
      const double factor = std::clamp(std::sqrt(ratio), 1.0 / kScaleMaxStep, kScaleMaxStep);
      if (std::isfinite(factor) && (factor > kScaleTrigger || factor < 1.0 / kScaleTrigger)) {
        w = tw;
        change_scale(factor);
        accel->reset();
        accelerated = false;
        last_scale_change = iter;
        // Each change waits longer than the last, so that the scale settles
        // instead of oscillating.
        scale_interval *= 2;
        continue;
      }
    }
    accelerated = accel->step(w, tw, next);
    w.swap(next);
    if (settings.verbose && iter % 100 == 0)
      std::fprintf(stderr, "iter %6d pres %.3e dres %.3e gap %.3e scale %.2e\n", iter,
                   quality.primal_residual, quality.dual_residual, quality.gap, scale);
  }
  summary.iterations = iter;
  summary.final_scale = scale;
  unscale(x, y, s);
  quality = assess(problem, settings, x, y, s, u[dim]);
  if (status == Status::max_iters && !quality.optimal() && u[dim] > 0.0) {
    // A last attempt for a run stopped by its limits.
    bool moved = false;
    IterateQuality refined_quality = quality;
    if (refine(embedding_point(), refined_quality, clock_start, moved)) status = Status::solved;
    if (moved) {
      quality = refined_quality;
      unscale(x, y, s);
    }
  }
  if (status == Status::max_iters && quality.optimal(kInaccurateFactor))
    status = Status::inaccurate;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  solution.x = Eigen::VectorXd::Zero(n);
  solution.y = Eigen::VectorXd::Zero(m);
  solution.s = Eigen::VectorXd::Zero(m);
  if (status == Status::infeasible) {
    solution.y = y / -problem.b.dot(y);
    summary.primal_objective = summary.dual_objective = kInf;
    summary.primal_residual = summary.dual_residual = summary.gap = 0.0;
    summary.dual_residual = (problem.a.transpose() * solution.y).lpNorm<Eigen::Infinity>();
  } else if (status == Status::unbounded) {
    const double scale_ray = -problem.c.dot(x);
    solution.x = x / scale_ray;
    solution.s = s / scale_ray;
    summary.primal_objective = summary.dual_objective = -kInf;
    summary.primal_residual = (problem.a * solution.x + solution.s).lpNorm<Eigen::Infinity>();
  } else if (u[dim] > 0.0 && std::isfinite(quality.primal_residual)) {
    solution.x = x / u[dim];
    solution.y = y / u[dim];
    solution.s = s / u[dim];
    summary.primal_objective = quality.primal_objective;
    summary.dual_objective = quality.dual_objective;
    summary.primal_residual = quality.primal_residual;
    summary.dual_residual = quality.dual_residual;
    summary.gap = quality.gap;
  } else {
    status = Status::inaccurate;
    summary.primal_residual = summary.dual_residual = summary.gap = kInf;
  }
  if (!solution.x.allFinite() || !solution.y.allFinite() || !solution.s.allFinite()) {
    solution.x.setZero();
    solution.y.setZero();
    solution.s.setZero();
    status = Status::inaccurate;
  }
  summary.status = status;
  has_solution = status == Status::solved || status == Status::inaccurate;
  can_continue = has_solution && w.allFinite() && w[dim] > 0.0;
  summary.solve_ms = ms_since(clock_start);
  return summary;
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
