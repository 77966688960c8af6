// Partial facial reduction: problems built with a known face (a strictly
// feasible random problem hidden in a rotated, larger block, and certificates
// c_k = 0, F_k semidefinite pointing at the extra directions) reduce back to
// the original size and keep CSDP's optimum of the original problem.
#include <random>

#include <Eigen/Dense>
#include <Eigen/QR>
#include <catch2/catch.hpp>

#include "solvers/conic/facial_reduction.hpp"
#include "solvers/conic/solver.hpp"
#include "test_support.hpp"

using namespace isac::conic;
using namespace isac::conic::test;

namespace {

Eigen::MatrixXd dense(const SdpaProblem& p, int matrix, int block) {
  const int n = std::abs(p.blocks[block]);
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(n, n);
  for (const SdpaEntry& e : p.entries)
    if (e.matrix == matrix && e.block == block) f(e.row, e.col) = f(e.col, e.row) = e.value;
  return f;
}

void append(SdpaProblem& p, int matrix, int block, const Eigen::MatrixXd& f) {
  for (int col = 0; col < f.cols(); ++col)
    for (int row = 0; row <= col; ++row)
      if (f(row, col) != 0.0) p.entries.push_back({matrix, block, row, col, f(row, col)});
}

// The blocks {n, -k} problem `base` with block 0 enlarged by two directions
// and rotated, the LP block by one entry, and two certificates appended:
// F_{m+1} is indefinite until F_{m+2} = q2 q2' + (LP entry) has been used, so
// the reduction needs two passes.
SdpaProblem hide_in_larger_blocks(const SdpaProblem& base, std::mt19937& rng) {
  std::normal_distribution<double> g;
  const int n = base.blocks[0], k = -base.blocks[1], m = base.m;
  const Eigen::MatrixXd random = Eigen::MatrixXd::NullaryExpr(n + 2, n + 2, [&] { return g(rng); });
  const Eigen::MatrixXd q = Eigen::HouseholderQR<Eigen::MatrixXd>(random).householderQ();
  SdpaProblem p;
  p.m = m + 2;
  p.blocks = {n + 2, -(k + 1)};
  p.c = Eigen::VectorXd::Zero(m + 2);
  p.c.head(m) = base.c;
  for (int i = 0; i <= m; ++i) {
    Eigen::MatrixXd f = Eigen::MatrixXd::Zero(n + 2, n + 2);
    f.topLeftCorner(n, n) = dense(base, i, 0);
    if (i == 0) {  // couples the hidden directions to the rest in (P) only
      f.block(0, n, n, 2) = Eigen::MatrixXd::NullaryExpr(n, 2, [&] { return g(rng); });
      f.block(n, 0, 2, n) = f.block(0, n, n, 2).transpose();
    }
    append(p, i, 0, q * f * q.transpose());
    Eigen::MatrixXd lp = Eigen::MatrixXd::Zero(k + 1, k + 1);
    lp.topLeftCorner(k, k) = dense(base, i, 1);
    if (i == 0) lp(k, k) = -1.0;
    append(p, i, 1, lp);
  }
  const Eigen::VectorXd q1 = q.col(n), q2 = q.col(n + 1);
  append(p, m + 1, 0, q2 * q2.transpose() + q1 * q2.transpose() + q2 * q1.transpose());
  append(p, m + 2, 0, q1 * q1.transpose());
  Eigen::MatrixXd lp = Eigen::MatrixXd::Zero(k + 1, k + 1);
  lp(k, k) = 2.0;
  append(p, m + 2, 1, lp);
  return p;
}

double solve_objective(const SdpaProblem& p) {
  Settings settings;
  settings.eps_abs = settings.eps_rel = 1e-8;
  Solver solver;
  solver.setup(to_conic(p), settings);
  const Summary& s = solver.solve();
  INFO(s.brief());
  CHECK(s.status == Status::solved);
  return 0.5 * (s.primal_objective + s.dual_objective);
}

}  // namespace

TEST_CASE("a problem without certificates is returned unchanged", "[facial_reduction]") {
  std::mt19937 rng(5);
  const SdpaProblem p = random_feasible_sdpa({5, -3, 2}, 4, rng);
  const FacialReduction r = reduce_faces(p);
  CHECK_FALSE(r.changed());
  CHECK(r.reduced.entries.size() == p.entries.size());
  CHECK(r.kept_constraints == std::vector<int>{1, 2, 3, 4});
  CHECK(r.kept_blocks == std::vector<int>{0, 1, 2});
}

TEST_CASE("hidden faces are found and the optimum is CSDP's", "[facial_reduction][csdp]") {
  std::mt19937 rng(31);
  for (int trial = 0; trial < 3; ++trial) {
    const SdpaProblem base = random_feasible_sdpa({4 + trial, -2}, 3 + trial, rng);
    const SdpaProblem hidden = hide_in_larger_blocks(base, rng);
    const FacialReduction r = reduce_faces(hidden);
    REQUIRE(r.changed());
    // Found in two passes: first the rank-one certificate, then the other.
    CHECK(r.dropped_constraints == std::vector<int>{base.m + 2, base.m + 1});
    CHECK(r.reduced.m == base.m);
    CHECK(r.reduced.blocks == base.blocks);
    // The faces: V'V regular and F_k V = 0 for both certificates.
    const Eigen::MatrixXd v = r.bases[0];
    CHECK(Eigen::FullPivLU<Eigen::MatrixXd>(v.transpose() * v).rank() == base.blocks[0]);
    for (int k : {base.m + 1, base.m + 2}) CHECK((dense(hidden, k, 0) * v).norm() < 1e-12);

    const CsdpResult ref = run_csdp(base, "face" + std::to_string(trial));
    REQUIRE(ref.has_objective);
    CHECK(relative_error(solve_objective(r.reduced), ref.primal_objective) < 1e-6);
  }
}

TEST_CASE("a face on which (D) is infeasible is left to the solver", "[facial_reduction]") {
  std::mt19937 rng(8);
  SdpaProblem p = random_feasible_sdpa({4, -2}, 3, rng);
  // tr(uu' Y) = 0 and tr(uu' Y) = 1 together: no face reduction applies.
  const Eigen::Vector4d u(1.0, -2.0, 0.5, 3.0);
  p.m += 2;
  p.c.conservativeResize(p.m);
  p.c.tail(2) << 0.0, 1.0;
  append(p, p.m - 1, 0, u * u.transpose());
  append(p, p.m, 0, u * u.transpose());
  CHECK_FALSE(reduce_faces(p).changed());
  // A positive definite certificate leaves only Y = 0: not reduced either.
  SdpaProblem q = random_feasible_sdpa({3}, 2, rng);
  q.m += 1;
  q.c.conservativeResize(q.m);
  q.c[q.m - 1] = 0.0;
  append(q, q.m, 0, Eigen::Matrix3d::Identity());
  CHECK_FALSE(reduce_faces(q).changed());
}

TEST_CASE("SDPLIB's graph partitioning problems lose their all-ones constraint",
          "[facial_reduction][sdplib]") {
  const FacialReduction r =
      reduce_faces(read_sdpa(std::string(ISAC_DATA_DIR) + "/sdplib/gpp100.dat-s"));
  CHECK(r.dropped_constraints == std::vector<int>{1});
  CHECK(r.reduced.blocks == std::vector<int>{99});
  CHECK(r.reduced.m == 100);
}
