// Partial facial reduction: problems built with a known face (a strictly
// feasible random problem hidden in a rotated, larger block, and certificates
// c_k = 0, F_k semidefinite pointing at the extra directions) reduce back to
// the original size and keep CSDP's optimum of the original problem.
#include <random>

#include <Eigen/Dense>
#include <Eigen/QR>
#include <catch2/catch.hpp>

#include "solvers/conic/facial_reduction.hpp"
#include "solvers/conic/sdpa_solve.hpp"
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

// The blocks {n, -k} problem `base` with block 0 enlarged by `extra`
// directions and rotated by q, and the LP block by one entry, which F_0 keeps
// out of (D)'s reach only through the certificates appended by the callers.
SdpaProblem embed(const SdpaProblem& base, int extra, const Eigen::MatrixXd& q, std::mt19937& rng) {
  std::normal_distribution<double> g;
  const int n = base.blocks[0], k = -base.blocks[1], m = base.m;
  SdpaProblem p;
  p.m = m;
  p.blocks = {n + extra, -(k + 1)};
  p.c = base.c;
  for (int i = 0; i <= m; ++i) {
    Eigen::MatrixXd f = Eigen::MatrixXd::Zero(n + extra, n + extra);
    f.topLeftCorner(n, n) = dense(base, i, 0);
    if (i == 0) {  // couples the hidden directions to the rest in (P) only
      f.block(0, n, n, extra) = Eigen::MatrixXd::NullaryExpr(n, extra, [&] { return g(rng); });
      f.block(n, 0, extra, n) = f.block(0, n, n, extra).transpose();
    }
    append(p, i, 0, q * f * q.transpose());
    Eigen::MatrixXd lp = Eigen::MatrixXd::Zero(k + 1, k + 1);
    lp.topLeftCorner(k, k) = dense(base, i, 1);
    if (i == 0) lp(k, k) = -1.0;
    append(p, i, 1, lp);
  }
  return p;
}

Eigen::MatrixXd random_rotation(int n, std::mt19937& rng) {
  std::normal_distribution<double> g;
  const Eigen::MatrixXd random = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return g(rng); });
  return Eigen::HouseholderQR<Eigen::MatrixXd>(random).householderQ();
}

// Adds a certificate constraint (c = 0) with these blocks.
void add_certificate(SdpaProblem& p, const Eigen::MatrixXd& psd, double lp_entry) {
  p.m += 1;
  p.c.conservativeResize(p.m);
  p.c[p.m - 1] = 0.0;
  append(p, p.m, 0, psd);
  if (lp_entry != 0.0) {
    Eigen::MatrixXd lp = Eigen::MatrixXd::Zero(-p.blocks[1], -p.blocks[1]);
    lp(lp.rows() - 1, lp.rows() - 1) = lp_entry;
    append(p, p.m, 1, lp);
  }
}

// Two hidden directions behind single certificates: F_{m+1} is indefinite
// until F_{m+2} = q1 q1' (+ the LP entry) has been used, so the reduction
// needs two passes.
SdpaProblem hide_behind_constraints(const SdpaProblem& base, std::mt19937& rng) {
  const int n = base.blocks[0];
  const Eigen::MatrixXd q = random_rotation(n + 2, rng);
  SdpaProblem p = embed(base, 2, q, rng);
  const Eigen::VectorXd q1 = q.col(n), q2 = q.col(n + 1);
  add_certificate(p, q2 * q2.transpose() + q1 * q2.transpose() + q2 * q1.transpose(), 0.0);
  add_certificate(p, q1 * q1.transpose(), 2.0);
  return p;
}

// One hidden direction behind two indefinite constraints whose sum is the
// certificate q1 q1' (+ the LP entry): only the combined search finds it.
SdpaProblem hide_behind_combination(const SdpaProblem& base, std::mt19937& rng) {
  const int n = base.blocks[0];
  const Eigen::MatrixXd q = random_rotation(n + 1, rng);
  SdpaProblem p = embed(base, 1, q, rng);
  std::normal_distribution<double> g;
  const Eigen::VectorXd q1 = q.col(n);
  const Eigen::VectorXd r = Eigen::VectorXd::NullaryExpr(n + 1, [&] { return g(rng); });
  const Eigen::MatrixXd cross = q1 * r.transpose() + r * q1.transpose();
  add_certificate(p, q1 * q1.transpose() + cross, 1.0);
  add_certificate(p, -cross, 0.0);
  return p;
}

double solve_objective(const SdpaProblem& p, double eps = 1e-8) {
  Settings settings;
  settings.eps_abs = settings.eps_rel = eps;
  Solver solver;
  solver.setup(to_conic(p), settings);
  const Summary& s = solver.solve();
  INFO(s.brief());
  CHECK(s.status == Status::solved);
  return 0.5 * (s.primal_objective + s.dual_objective);
}

// Reduces `hidden` and checks that it is `base` again: its sizes, and CSDP's
// optimum of `base`.
FacialReduction check_reduces_to(const SdpaProblem& base, const SdpaProblem& hidden,
                                 const std::string& tag) {
  FacialReduction r = reduce_faces(hidden);
  REQUIRE(r.changed());
  CHECK(r.reduced.m == base.m);
  CHECK(r.reduced.blocks == base.blocks);
  const CsdpResult ref = run_csdp(base, tag);
  REQUIRE(ref.has_objective);
  CHECK(relative_error(solve_objective(r.reduced), ref.primal_objective) < 1e-6);
  return r;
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
    const SdpaProblem hidden = hide_behind_constraints(base, rng);
    const FacialReduction r = check_reduces_to(base, hidden, "face" + std::to_string(trial));
    CHECK(r.combined_certificates == 0);
    // Found in two passes: first the rank-one certificate, then the other.
    CHECK(r.dropped_constraints == std::vector<int>{base.m + 2, base.m + 1});
    // The faces: V'V regular and F_k V = 0 for both certificates.
    const Eigen::MatrixXd v = r.bases[0];
    CHECK(Eigen::FullPivLU<Eigen::MatrixXd>(v.transpose() * v).rank() == base.blocks[0]);
    for (int k : {base.m + 1, base.m + 2}) CHECK((dense(hidden, k, 0) * v).norm() < 1e-12);
  }
}

TEST_CASE("a face certified by a combination of constraints is found by the auxiliary SDP",
          "[facial_reduction][csdp]") {
  std::mt19937 rng(47);
  for (int trial = 0; trial < 3; ++trial) {
    const SdpaProblem base = random_feasible_sdpa({4 + trial, -2}, 3 + trial, rng);
    const SdpaProblem hidden = hide_behind_combination(base, rng);
    FaceOptions single_only;
    single_only.combined_passes = 0;
    CHECK_FALSE(reduce_faces(hidden, single_only).changed());
    const FacialReduction r = check_reduces_to(base, hidden, "combined" + std::to_string(trial));
    CHECK(r.combined_certificates == 1);
    // On the face both certificate constraints read 0 = 0.
    CHECK(r.dropped_constraints == std::vector<int>{base.m + 1, base.m + 2});
    const Eigen::MatrixXd v = r.bases[0];
    CHECK(((dense(hidden, base.m + 1, 0) + dense(hidden, base.m + 2, 0)) * v).norm() < 1e-6);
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
  // A certificate that would leave no constraint at all: also left alone,
  // since the cone program would have no variables.
  SdpaProblem lone;
  lone.m = 1;
  lone.blocks = {2, -1};
  lone.c = Eigen::VectorXd::Zero(1);
  lone.entries = {{1, 0, 0, 0, 1.0}, {1, 1, 0, 0, 1.0}, {0, 1, 0, 0, 1.0}};
  CHECK_FALSE(reduce_faces(lone).changed());
  Settings settings;
  CHECK(solve_sdpa(lone, settings).summary.status == Status::solved);
}

TEST_CASE("SDPLIB's graph partitioning problems lose their all-ones constraint",
          "[facial_reduction][sdplib]") {
  const FacialReduction r =
      reduce_faces(read_sdpa(std::string(ISAC_DATA_DIR) + "/sdplib/gpp100.dat-s"));
  CHECK(r.dropped_constraints == std::vector<int>{1});
  CHECK(r.reduced.blocks == std::vector<int>{99});
  CHECK(r.reduced.m == 100);
}

TEST_CASE(
    "SDPLIB's qap6 reduces by a combined certificate to CSDP's optimum of the reduced problem",
    "[facial_reduction][sdplib][csdp]") {
  const FacialReduction r =
      reduce_faces(read_sdpa(std::string(ISAC_DATA_DIR) + "/sdplib/qap6.dat-s"));
  CHECK(r.combined_certificates >= 1);
  // The known face of the QAP relaxation: order (n-1)^2 + 1 for n = 6.
  CHECK(r.reduced.blocks == std::vector<int>{26});
  // CSDP on the original file stops with a primal-dual gap of 6.6e-3 (its
  // objectives -381.4253 and -381.4319); on the reduced problem it closes it.
  const CsdpResult ref = run_csdp(r.reduced, "qap6");
  REQUIRE(ref.has_objective);
  CHECK(relative_error(solve_objective(r.reduced, 1e-7), ref.primal_objective) < 1e-6);
  // And the SDPLIB table's -3.8144e+02 (five digits) agrees.
  CHECK(std::abs(ref.primal_objective + 381.44) <= 0.005);
}

TEST_CASE("a combined certificate that only cancels to rounding level is not used (hinf1)",
          "[facial_reduction][sdplib][csdp]") {
  // hinf1's second search returns lambda of order 1e8 on matrices left
  // nearly vanishing by the first face: c'lambda = 0 to the solver's
  // tolerance there proves nothing, and that face would cut the optimum from
  // 2.0326 to 0.8745 (CSDP agrees on the problem so reduced).
  const FacialReduction r =
      reduce_faces(read_sdpa(std::string(ISAC_DATA_DIR) + "/sdplib/hinf1.dat-s"));
  const CsdpResult ref = run_csdp(r.reduced, "hinf1");
  REQUIRE(ref.has_objective);
  CHECK(std::abs(ref.primal_objective - 2.0326) <= 5e-4);
}
