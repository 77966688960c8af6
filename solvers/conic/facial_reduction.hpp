#pragma once
// Partial facial reduction of an SDPA problem (a presolve).
//
// A constraint tr(F_k Y) = c_k with c_k = 0 and F_k semidefinite (every
// block of one sign) forces Y_b F_kb = 0 in each block: the dual feasible set
// lies in the face Y_b = V_b W_b V_b' with V_b a basis of the null space of
// F_kb, so (D) has no interior point. First-order methods converge slowly on
// such problems (the optimal x of (P) runs off to infinity along x_k; SDPLIB's
// gpp problems, tr(J Y) = 0, are the classic case). Restricting every matrix
// to the face, F_i -> V' F_i V, and dropping constraint k gives an equivalent
// problem of the same optimal value, repeated until no such constraint is
// left. A certificate may also combine constraints: Z = sum lambda_i F_i
// semidefinite with c'lambda = 0 (SDPLIB's qap problems); those are searched
// by solving an auxiliary SDP with a small iteration budget; each one found
// restricts the blocks to the null space of Z (the constraints then become
// linearly dependent but stay), and they are kept only when the search ends
// with a proof that the reduced (D) has an interior point. This is facial
// reduction in the sense of Borwein and Wolkowicz, with the cheap
// single-constraint certificates first.
//
// The objective is unchanged: c_k = 0, and tr(F_0 Y) = tr(V'F_0 V W). What
// the reduction does not give back is the dropped x_k: (P) attains its
// optimum only in the limit x_k -> infinity, when at all.
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "solvers/conic/sdpa_format.hpp"

namespace isac::conic {

struct FacialReduction {
  SdpaProblem reduced;
  // The original index (1-based) of each reduced F_1..F_m'.
  std::vector<int> kept_constraints;
  // The original constraints dropped (their certificates, and those that
  // became 0 = 0 on the face), in the order they were found.
  std::vector<int> dropped_constraints;
  // For each original block, the basis V of its face (order x reduced order):
  // Y_b = V W_b V'. An eliminated block has no columns.
  std::vector<Eigen::SparseMatrix<double>> bases;
  // The original block (0-based) of each reduced block.
  std::vector<int> kept_blocks;
  // Faces cut by certificates that combine several constraints.
  int combined_certificates = 0;

  bool changed() const { return !dropped_constraints.empty() || combined_certificates > 0; }

  // (P)'s x of the original problem from that of the reduced one. The
  // dropped x_k have no finite optimal value in general (the optimum is
  // approached as x_k grows without bound) and are returned as 0; sum F_i
  // x_i - F_0 is then semidefinite on the faces (V' . V) but not
  // necessarily on the whole blocks.
  Eigen::VectorXd original_x(const Eigen::VectorXd& reduced_x) const;
  // (D)'s Y_b = V_b W_b V_b' of the original blocks from the reduced
  // blocks' W, in the layout of sdpa_dual (sdpa_format.hpp); 0 on the
  // eliminated blocks. `original` is the problem reduce_faces was given.
  // It is feasible for the original (D) to the accuracy of W for the
  // reduced one, up to the rounding the faces were found with (V'F_kV = 0
  // to 1e-12 of F_k for single certificates; combined certificates accept
  // V'F_kV below 1e-5 of F_k as 0).
  std::vector<Eigen::MatrixXd> original_dual(const SdpaProblem& original,
                                             const std::vector<Eigen::MatrixXd>& reduced) const;
};

struct FaceOptions {
  // Searches for certificates combining constraints (each search an
  // auxiliary SDP solved by the project's solver within
  // certificate_iterations) after the single ones are used up. The faces they
  // give are kept only if a last search proves that no certificate is left,
  // and at most combined_passes of them; 0 turns the search off.
  int combined_passes = 4;
  int certificate_iterations = 200;
  // solve_sdpa (sdpa_solve.hpp) searches only after a first attempt of this
  // many iterations has not converged.
  int first_attempt_iterations = 1000;
};

// The reduced problem, or the problem unchanged (changed() false) when no
// constraint certifies a face, or when the face would leave (D) infeasible
// or empty: those cases are left to the solver's certificates.
FacialReduction reduce_faces(const SdpaProblem& problem, const FaceOptions& options = {});

}  // namespace isac::conic
