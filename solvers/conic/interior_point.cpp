#include "solvers/conic/interior_point.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "solvers/conic/schur_complement.hpp"
#include "solvers/conic/sdpa_operator.hpp"

namespace isac::conic {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Fraction of the way to the boundary a step goes: close enough that few
// iterations are lost, far enough that the Cholesky factors stay accurate.
constexpr double kStepFraction = 0.95;
constexpr int kRefinementSteps = 2;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// a b c, elementwise for a diagonal block (there the three commute).
Eigen::MatrixXd product(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                        const Eigen::MatrixXd& c, bool diagonal) {
  if (diagonal) return a.cwiseProduct(b).cwiseProduct(c);
  return a * (b * c);
}

Eigen::MatrixXd symmetric(const Eigen::MatrixXd& a, bool diagonal) {
  if (diagonal) return a;
  return 0.5 * (a + a.transpose());
}

using Factors = std::vector<Eigen::LLT<Eigen::MatrixXd>>;

// The Cholesky factor of each PSD block (diagonal blocks: none needed), or
// false when a block is not positive definite. Each iteration factors X and
// Y once, for X^-1 and for the four step lengths.
bool factor_blocks(const SdpaOperator& op, const BlockMatrices& v, Factors& factors) {
  factors.resize(v.size());
  for (std::size_t b = 0; b < v.size(); ++b) {
    if (op.blocks()[b].diagonal) {
      if (v[b].size() > 0 && v[b].minCoeff() <= 0.0) return false;
      continue;
    }
    factors[b].compute(v[b]);
    if (factors[b].info() != Eigen::Success) return false;
  }
  return true;
}

BlockMatrices inverse(const SdpaOperator& op, const BlockMatrices& v, const Factors& factors) {
  BlockMatrices out(v.size());
  for (std::size_t b = 0; b < v.size(); ++b)
    out[b] = op.blocks()[b].diagonal ? Eigen::MatrixXd(v[b].cwiseInverse())
                                     : Eigen::MatrixXd(factors[b].solve(
                                           Eigen::MatrixXd::Identity(v[b].rows(), v[b].cols())));
  return out;
}

// The largest t with v + t dv positive semidefinite (infinity when every
// t is), from the smallest eigenvalue of L^-1 dv L^-T, v = L L'.
double max_step(const SdpaOperator& op, const BlockMatrices& v, const Factors& factors,
                const BlockMatrices& dv) {
  double step = kInfinity;
  for (std::size_t b = 0; b < v.size(); ++b) {
    if (op.blocks()[b].diagonal) {
      for (Eigen::Index k = 0; k < v[b].rows(); ++k)
        if (dv[b](k, 0) < 0.0) step = std::min(step, -v[b](k, 0) / dv[b](k, 0));
      continue;
    }
    const auto lower = factors[b].matrixL();
    const Eigen::MatrixXd half = lower.solve(dv[b]);
    const Eigen::MatrixXd w = lower.solve(half.transpose());
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(0.5 * (w + w.transpose()),
                                                               Eigen::EigenvaluesOnly);
    const double lowest = eigen.eigenvalues()(0);
    if (lowest < 0.0) step = std::min(step, -1.0 / lowest);
  }
  return step;
}

void add_scaled(BlockMatrices& to, double t, const BlockMatrices& d) {
  for (std::size_t b = 0; b < to.size(); ++b) to[b] += t * d[b];
}

// Cholesky of the Schur complement; a tiny diagonal shift when rounding has
// made it indefinite (nearly dependent F_i late in the solve).
Eigen::LLT<Eigen::MatrixXd> factor(Eigen::MatrixXd m) {
  Eigen::LLT<Eigen::MatrixXd> llt(m);
  const double largest = std::max(1.0, m.diagonal().cwiseAbs().maxCoeff());
  for (double shift = 1e-14; llt.info() != Eigen::Success && shift < 1e-4; shift *= 100.0) {
    m.diagonal().array() += shift * largest;
    llt.compute(m);
  }
  return llt;
}

struct Point {
  Eigen::VectorXd x;
  BlockMatrices slack, y;  // X = F(x) - F_0 of (P) (kept separately: infeasible start), Y of (D)
};

struct Direction {
  Eigen::VectorXd x;
  BlockMatrices slack, y;
};

class InteriorPoint {
 public:
  InteriorPoint(const SdpaProblem& problem, const Settings& settings)
      : op_(problem), settings_(settings) {}

  InteriorPointResult run();

 private:
  void start();
  // The HKM direction for the target mu, with Mehrotra's second-order term
  // correction = dY_a dX_a X^-1 of the predictor (empty for the predictor).
  Direction direction(const Eigen::LLT<Eigen::MatrixXd>& schur, double mu,
                      const BlockMatrices& correction) const;

  SdpaOperator op_;
  Settings settings_;
  Point point_;
  BlockMatrices slack_inverse_, primal_residual_;
  Eigen::VectorXd dual_residual_;  // c - tr(F_i Y)
  double negligible_miss_ = 0.0;   // of tr(F_i dY) = c_i - tr(F_i Y), see direction
  double order_ = 0.0;             // sum of the block orders: <X, Y> = order mu on the central path
};

void InteriorPoint::start() {
  const int m = op_.constraints();
  point_.x = Eigen::VectorXd::Zero(m);
  point_.slack = op_.zeros();
  point_.y = op_.zeros();
  for (std::size_t b = 0; b < op_.blocks().size(); ++b) {
    const OperatorBlock& block = op_.blocks()[b];
    const double n = block.order;
    order_ += n;
    // Scaled to the data so that both sides start well inside their cones
    // and the residuals shrink at comparable rates.
    double y_scale = 0.0, largest = op_.objective_norm(static_cast<int>(b));
    for (int i : block.constraints) {
      const double norm = op_.constraint_norm(static_cast<int>(b), i);
      y_scale = std::max(y_scale, (1.0 + std::abs(op_.cost()(i))) / (1.0 + norm));
      largest = std::max(largest, norm);
    }
    const double y0 = 10.0 * std::max(1.0, n * y_scale);
    const double x0 = 10.0 * (1.0 + largest) / std::sqrt(n);
    if (block.diagonal) {
      point_.y[b].setConstant(y0);
      point_.slack[b].setConstant(x0);
    } else {
      point_.y[b].diagonal().setConstant(y0);
      point_.slack[b].diagonal().setConstant(x0);
    }
  }
}

Direction InteriorPoint::direction(const Eigen::LLT<Eigen::MatrixXd>& schur, double mu,
                                   const BlockMatrices& correction) const {
  // dY = mu X^-1 - Y - Y dX X^-1 - correction with dX = sum dx_i F_i + R_p
  // and tr(F_i dY) = c_i - tr(F_i Y) give M dx = tr(F_i H) - c_i for
  // H = mu X^-1 - Y R_p X^-1 - correction.
  const std::size_t blocks = op_.blocks().size();
  BlockMatrices h(blocks);
  for (std::size_t b = 0; b < blocks; ++b) {
    const bool diagonal = op_.blocks()[b].diagonal;
    h[b] = mu * slack_inverse_[b] -
           product(point_.y[b], primal_residual_[b], slack_inverse_[b], diagonal);
    if (!correction.empty()) h[b] -= correction[b];
  }
  Direction d;
  d.x = schur.solve(op_.apply(h) - op_.cost());
  // tr(F_i dY) = c_i - tr(F_i Y) holds only as well as M was formed and
  // solved; on the ill-conditioned problems (hinf*) the miss keeps (D)'s
  // residual from falling. Each refinement step solves for the miss with the
  // same factor (tr(F_i dY) moves by -M dx); a miss far below the tolerance
  // (well-conditioned problems) is not worth the dense products of a step.
  for (int refinement = 0;; ++refinement) {
    d.slack = op_.adjoint(d.x);
    add_scaled(d.slack, 1.0, primal_residual_);
    d.y.resize(blocks);
    for (std::size_t b = 0; b < blocks; ++b) {
      const bool diagonal = op_.blocks()[b].diagonal;
      Eigen::MatrixXd dy = mu * slack_inverse_[b] - point_.y[b] -
                           product(point_.y[b], d.slack[b], slack_inverse_[b], diagonal);
      if (!correction.empty()) dy -= correction[b];
      d.y[b] = symmetric(dy, diagonal);
    }
    if (refinement == kRefinementSteps) break;
    const Eigen::VectorXd miss = op_.apply(d.y) - dual_residual_;
    if (miss.size() == 0 || miss.cwiseAbs().maxCoeff() <= negligible_miss_) break;
    d.x += schur.solve(miss);
  }
  return d;
}

InteriorPointResult InteriorPoint::run() {
  const auto start_time = Clock::now();
  start();
  const double primal_scale = 1.0 + max_abs(op_.affine(Eigen::VectorXd::Zero(op_.constraints())));
  const double dual_scale = 1.0 + (op_.cost().size() ? op_.cost().cwiseAbs().maxCoeff() : 0.0);
  const double eps = settings_.eps_rel;
  negligible_miss_ = 1e-3 * eps * dual_scale;

  InteriorPointResult best;
  best.summary.phase = Phase::interior_point;
  best.summary.status = Status::max_iters;
  double best_measure = kInfinity;
  int since_best = 0;
  int iteration = 0;
  for (;; ++iteration) {
    primal_residual_ = op_.affine(point_.x);
    add_scaled(primal_residual_, -1.0, point_.slack);
    dual_residual_ = op_.cost() - op_.apply(point_.y);
    const double pobj = op_.cost().dot(point_.x), dobj = op_.objective(point_.y);
    const double pres = max_abs(primal_residual_);
    const double dres = dual_residual_.size() ? dual_residual_.cwiseAbs().maxCoeff() : 0.0;
    const double gap = std::abs(pobj - dobj);
    const double measure = std::max(
        {pres / primal_scale, dres / dual_scale, gap / (1.0 + std::abs(pobj) + std::abs(dobj))});
    if (measure < best_measure) {
      since_best = measure < 0.9 * best_measure ? 0 : since_best + 1;
      best_measure = measure;
      best.x = point_.x;
      best.y = point_.y;
      Summary& s = best.summary;
      s.primal_objective = pobj;
      s.dual_objective = dobj;
      s.primal_residual = pres;
      s.dual_residual = dres;
      s.gap = gap;
    } else {
      ++since_best;
    }
    if (best_measure <= eps) break;
    // No 10 % gain in a dozen iterations: rounding has taken over.
    if (since_best > 12 || iteration >= kMaxInteriorPointIterations) break;
    if (settings_.time_limit_s > 0.0 && seconds_since(start_time) > settings_.time_limit_s) break;

    Factors slack_factors, y_factors;
    if (!factor_blocks(op_, point_.slack, slack_factors) ||
        !factor_blocks(op_, point_.y, y_factors))
      break;
    slack_inverse_ = inverse(op_, point_.slack, slack_factors);
    const Eigen::LLT<Eigen::MatrixXd> schur =
        factor(schur_complement(op_, point_.y, slack_inverse_));
    if (schur.info() != Eigen::Success) break;
    const double mu = inner(point_.slack, point_.y) / order_;
    if (!(mu > 0.0)) break;

    // Predictor: the affine-scaling direction, and how far it could go.
    const Direction affine = direction(schur, 0.0, {});
    const double primal_affine =
        std::min(1.0, kStepFraction * max_step(op_, point_.slack, slack_factors, affine.slack));
    const double dual_affine =
        std::min(1.0, kStepFraction * max_step(op_, point_.y, y_factors, affine.y));
    BlockMatrices slack_trial = point_.slack, y_trial = point_.y;
    add_scaled(slack_trial, primal_affine, affine.slack);
    add_scaled(y_trial, dual_affine, affine.y);
    const double ratio = std::max(0.0, inner(slack_trial, y_trial)) / (order_ * mu);
    const double sigma = std::min(1.0, ratio * ratio * ratio);

    // Corrector: centred at sigma mu, with the predictor's second-order term.
    BlockMatrices correction(op_.blocks().size());
    for (std::size_t b = 0; b < correction.size(); ++b)
      correction[b] =
          product(affine.y[b], affine.slack[b], slack_inverse_[b], op_.blocks()[b].diagonal);
    const Direction d = direction(schur, sigma * mu, correction);
    const double primal_step =
        std::min(1.0, kStepFraction * max_step(op_, point_.slack, slack_factors, d.slack));
    const double dual_step = std::min(1.0, kStepFraction * max_step(op_, point_.y, y_factors, d.y));
    if (primal_step < 1e-10 && dual_step < 1e-10) break;
    point_.x += primal_step * d.x;
    add_scaled(point_.slack, primal_step, d.slack);
    add_scaled(point_.y, dual_step, d.y);
  }
  Summary& s = best.summary;
  s.iterations = s.interior_point_iterations = iteration;
  s.solve_ms = 1e3 * seconds_since(start_time);
  if (best_measure <= eps)
    s.status = Status::solved;
  else if (best_measure <= 100.0 * eps)
    s.status = Status::inaccurate;
  return best;
}

}  // namespace

bool interior_point_affordable(const SdpaProblem& problem) {
  constexpr int kMaxConstraints = 3000, kMaxOrder = 1000;
  if (problem.m > kMaxConstraints) return false;
  return std::all_of(problem.blocks.begin(), problem.blocks.end(),
                     [](int size) { return size <= kMaxOrder; });
}

InteriorPointResult solve_interior_point(const SdpaProblem& problem, const Settings& settings) {
  return InteriorPoint(problem, settings).run();
}

}  // namespace isac::conic
