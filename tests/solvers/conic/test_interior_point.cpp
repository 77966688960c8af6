// The interior-point phase: a problem with a closed-form optimum, and the
// SDPLIB problems the splitting does not finish, through solve_sdpa as
// `isac sdp` runs them (the first attempt, then the interior point).
#include <cmath>
#include <string>

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include "solvers/conic/interior_point.hpp"
#include "solvers/conic/sdpa_solve.hpp"

using namespace isac::conic;

namespace {

// min x_1 + x_2 s.t. x_1 I - A >= 0 (a PSD block) and x_2 >= 1, x_1 >= 1
// (an LP block): the optimum is lambda_max(A) + 1, with (D)'s Y = v v' on
// the PSD block (v the top eigenvector) and 1 on x_2's row of the LP block.
SdpaProblem largest_eigenvalue_problem() {
  SdpaProblem p;
  p.m = 2;
  p.blocks = {3, -2};
  p.c = Eigen::Vector2d(1.0, 1.0);
  const double a[3][3] = {{2.0, 1.0, 0.0}, {1.0, 3.0, 1.0}, {0.0, 1.0, 4.0}};
  for (int r = 0; r < 3; ++r) {
    for (int c = r; c < 3; ++c)
      if (a[r][c] != 0.0) p.entries.push_back({0, 0, r, c, a[r][c]});
    p.entries.push_back({1, 0, r, r, 1.0});
  }
  p.entries.push_back({1, 1, 0, 0, 1.0});
  p.entries.push_back({0, 1, 0, 0, 1.0});
  p.entries.push_back({2, 1, 1, 1, 1.0});
  p.entries.push_back({0, 1, 1, 1, 1.0});
  return p;
}

double relative(double value, double reference) {
  return std::abs(value - reference) / std::max(1.0, std::abs(reference));
}

SdpaProblem sdplib(const std::string& name) {
  return read_sdpa(std::string(ISAC_DATA_DIR) + "/sdplib/" + name + ".dat-s");
}

Settings settings_at(double eps) {
  Settings settings;
  settings.eps_abs = settings.eps_rel = eps;
  settings.time_limit_s = 60.0;
  return settings;
}

// tr(F_i Y) for the SDPA blocks of sdpa_dual's layout.
Eigen::VectorXd traces(const SdpaProblem& p, const std::vector<Eigen::MatrixXd>& y) {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(p.m + 1);
  for (const SdpaEntry& e : p.entries) {
    const double v = p.blocks[e.block] < 0 ? y[e.block](e.row, 0)
                     : e.row == e.col      ? y[e.block](e.row, e.row)
                                           : 2.0 * y[e.block](e.row, e.col);
    out(e.matrix) += e.value * v;
  }
  return out;
}

// solve_sdpa with the solution vectors, as `isac sdp` runs it at eps 1e-7;
// the problem must end solved in the interior-point phase.
SdpaSolve solve_in_interior_point(const SdpaProblem& problem) {
  const SdpaSolve run = solve_sdpa(problem, settings_at(1e-7), true, {}, true);
  const Summary& s = run.summary;
  INFO(s.brief());
  CHECK(s.status == Status::solved);
  CHECK(s.phase == Phase::interior_point);
  CHECK(s.interior_point_iterations > 0);
  CHECK(s.interior_point_iterations < s.iterations);  // after the first attempt
  return run;
}

double lowest_eigenvalue(const Eigen::MatrixXd& block) {
  if (block.cols() == 1) return block.minCoeff();
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(block, Eigen::EigenvaluesOnly)
      .eigenvalues()(0);
}

}  // namespace

TEST_CASE("the interior point reaches a closed-form optimum and its dual", "[interior_point]") {
  Eigen::Matrix3d a;
  a << 2.0, 1.0, 0.0, 1.0, 3.0, 1.0, 0.0, 1.0, 4.0;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(a);
  const double top = eigen.eigenvalues()(2);
  const Eigen::Vector3d v = eigen.eigenvectors().col(2);

  Settings settings;
  settings.eps_rel = 1e-9;
  const InteriorPointResult r = solve_interior_point(largest_eigenvalue_problem(), settings);
  INFO(r.summary.brief());
  CHECK(r.summary.status == Status::solved);
  CHECK(r.summary.phase == Phase::interior_point);
  CHECK(r.summary.iterations < 30);
  CHECK(relative(r.summary.primal_objective, top + 1.0) < 1e-8);
  CHECK(relative(r.summary.dual_objective, top + 1.0) < 1e-8);
  CHECK(r.x(0) == Approx(top).epsilon(1e-8));
  CHECK(r.x(1) == Approx(1.0).epsilon(1e-8));
  REQUIRE(r.y.size() == 2);
  CHECK((r.y[0] - v * v.transpose()).cwiseAbs().maxCoeff() < 1e-7);
  CHECK(std::abs(r.y[1](0, 0)) < 1e-7);
  CHECK(r.y[1](1, 0) == Approx(1.0).epsilon(1e-7));
}

TEST_CASE("control1 reaches the published optimum in the interior-point phase",
          "[interior_point][sdplib]") {
  const SdpaProblem problem = sdplib("control1");
  const SdpaSolve run = solve_in_interior_point(problem);
  const Summary& s = run.summary;
  CHECK(relative(0.5 * (s.primal_objective + s.dual_objective), 17.784626684746556) < 1e-6);
  // The solution vectors: (D)'s Y feasible and psd, (P)'s slack psd.
  const Eigen::VectorXd t = traces(problem, run.solution.dual);
  CHECK((t.tail(problem.m) - problem.c).cwiseAbs().maxCoeff() < 1e-6);
  CHECK(relative(t(0), s.dual_objective) < 1e-9);
  CHECK(relative(problem.c.dot(run.solution.x), s.primal_objective) < 1e-12);
  for (std::size_t b = 0; b < problem.blocks.size(); ++b) {
    CHECK(lowest_eigenvalue(run.solution.dual[b]) > -1e-9);
    CHECK(lowest_eigenvalue(run.solution.slack[b]) > -1e-9);
  }
}

TEST_CASE("qap6: the interior point's solution maps back through a combined certificate's face",
          "[interior_point][sdplib]") {
  const SdpaProblem problem = sdplib("qap6");
  const SdpaSolve run = solve_in_interior_point(problem);
  const Summary& s = run.summary;
  CHECK(run.combined_certificates == 1);  // solved on the block of order 26
  REQUIRE(run.solution.dual.size() == 1);
  REQUIRE(run.solution.dual[0].rows() == 37);
  const Eigen::VectorXd t = traces(problem, run.solution.dual);
  CHECK((t.tail(problem.m) - problem.c).cwiseAbs().maxCoeff() < 1e-6);
  CHECK(relative(t(0), s.dual_objective) < 1e-8);
  CHECK(std::abs(0.5 * (s.primal_objective + s.dual_objective) + 381.44) <= 0.005);
  CHECK(lowest_eigenvalue(run.solution.dual[0]) > -1e-8);
  // No check of the slack: the face restricts Y, so x solves the reduced
  // (P), a relaxation whose slack is psd only on the face (so it is with
  // the splitting's x too).
}

TEST_CASE("where the interior point stalls the splitting's result stands",
          "[interior_point][sdplib]") {
  // hinf1: the interior point ends 3e-5 short in the gap; the splitting
  // goes on and solves it.
  const Summary s = solve_sdpa(sdplib("hinf1"), settings_at(1e-6)).summary;
  INFO(s.brief());
  CHECK(s.status == Status::solved);
  CHECK(s.phase == Phase::splitting);
  CHECK(s.interior_point_iterations > 0);
  CHECK(relative(0.5 * (s.primal_objective + s.dual_objective), 2.032635527470286) < 1e-5);
}
