#pragma once
// The state behind a conic::Solver and the phases of one solve; internal to
// solvers/conic. The member functions live in the files named for them:
//   solver.cpp          the public API: setup, updates, accessors
//   splitting.cpp       the scaled problem, its linear system, the splitting map
//   solve_loop.cpp      one solve: start, iterate, check termination, finish
//   newton_attempt.cpp  Newton refinement of an iterate, and when to try it
//   adaptive_scale.cpp  rebalancing the dual scale during the iterations
#include <chrono>
#include <limits>
#include <optional>

#include "solvers/conic/anderson.hpp"
#include "solvers/conic/cones.hpp"
#include "solvers/conic/equilibration.hpp"
#include "solvers/conic/kkt_system.hpp"
#include "solvers/conic/refinement.hpp"
#include "solvers/conic/solver.hpp"
#include "solvers/conic/termination.hpp"

namespace isac::conic {

struct Solver::Workspace {
  using Clock = std::chrono::steady_clock;
  static double ms_since(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  }

  // When the dual scale may change next, and the data norms its balance of
  // the residuals is measured against (adaptive_scale.cpp).
  struct ScaleSchedule {
    explicit ScaleSchedule(const ConicProblem& problem);
    int last_change = 0;
    int interval = 0;
    double b_norm = 0.0, c_norm = 0.0;  // inf-norms of the original b and c
  };
  // When the splitting's iterate is next worth a Newton attempt: at this
  // iteration, or once this close to the tolerances (newton_attempt.cpp).
  struct RefinementSchedule {
    int iteration = 0;
    double distance = std::numeric_limits<double>::infinity();
  };
  // What one solve carries from one iteration to the next.
  struct Progress {
    explicit Progress(const ConicProblem& problem) : scale(problem) {}
    IterateQuality quality;    // of the last check or Newton step
    bool accelerated = false;  // w is an Anderson point, still to pass the safeguard
    double last_residual = std::numeric_limits<double>::infinity();  // ||w - T(w)||
    RefinementSchedule refinement;
    ScaleSchedule scale;
  };
  // How the iterations ended: the status and how many ran.
  struct Stop {
    Status status;
    int iterations;
  };
  // What a Newton attempt did to the current point.
  enum class Refinement { unchanged, moved, solved };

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
  Eigen::VectorXd x, y, s;  // the unscaled directions of u (unscale())
  std::optional<AndersonAccelerator> accel;
  // The refinement's residual map and factorization keep their pattern and
  // analysis across the solves of this problem.
  std::optional<ResidualMap> residual_map;
  ConicSolution solution;
  bool has_solution = false;
  Summary summary;
  Clock::time_point solve_start;

  // Data changed by update_* since the last solve: applied at the next solve,
  // when it is known whether that solve is warm. A cold solve equilibrates the
  // new data from scratch (its result does not depend on earlier solves); a
  // warm one keeps the equilibration, the dual scale and the Anderson memory
  // of the previous solve, so that its state remains meaningful.
  bool matrix_stale = false;
  bool vectors_stale = false;
  bool can_continue = false;  // w and the memory belong to a finished solve

  explicit Workspace(const ConicProblem& prob) : problem(prob), cones(prob.cone) {}

  // splitting.cpp
  void set_weights();
  void refactor();
  void solve_p();
  void scale_vectors(bool fresh_scales = true);
  void apply_updates(bool warm);
  void apply_map(const Eigen::VectorXd& from);
  void unscale();
  void warm_point(const ConicSolution& start);
  Eigen::VectorXd embedding_point() const;
  Eigen::VectorXd embedding_point(const ConicSolution& start) const;

  // solve_loop.cpp. start: the warm point, or null for a cold solve.
  // continue_previous: the warm point is the previous solution of this
  // solver, so its last iterate and acceleration memory carry over.
  const Summary& run(const ConicSolution* start, bool continue_previous = false);
  void begin(const ConicSolution* start, bool continue_previous);
  Stop iterate(Progress& progress);
  bool step(Progress& progress);
  IterateQuality assess_iterate();
  void accelerate(int iter, Progress& progress);
  bool out_of_time() const;
  const Summary& finish(Stop stop);
  Status unpack(Status status, const IterateQuality& quality);

  // newton_attempt.cpp
  bool refine_iterate(int iter, Progress& progress);
  Refinement refine(Eigen::VectorXd z, IterateQuality& quality);
  ResidualMap* newton_map();
  void adopt(const ResidualMap& map, const Eigen::VectorXd& z);

  // adaptive_scale.cpp
  bool adapt_scale(int iter, Progress& progress);
  void change_scale(double factor);
};

}  // namespace isac::conic
