#include "solvers/conic/facial_reduction.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/Eigenvalues>

namespace isac::conic {

namespace {

using Sparse = Eigen::SparseMatrix<double>;

// Eigenvalues within this fraction of the largest magnitude count as zero:
// the certificates of interest (SDPLIB's all-ones J, 0/1 patterns) have exact
// null spaces, found to rounding level.
constexpr double kRankTolerance = 1e-10;
// Entries of V'FV below this fraction of F's largest entry are rounding noise
// (about n eps for a dense orthonormal V): a certificate's restriction to its
// own face must come out exactly zero.
constexpr double kPruneTolerance = 1e-12;

enum class Sign { zero, positive, negative, indefinite };

struct Definiteness {
  Sign sign = Sign::indefinite;
  Sparse null_basis;  // columns spanning the null space, when semidefinite
};

Sparse identity(int n) {
  Sparse eye(n, n);
  eye.setIdentity();
  return eye;
}

// V'FV with the rounding noise removed.
Sparse restrict_to_face(const Sparse& f, const Sparse& v) {
  double largest = 0.0;
  for (int k = 0; k < f.outerSize(); ++k)
    for (Sparse::InnerIterator it(f, k); it; ++it)
      largest = std::max(largest, std::abs(it.value()));
  Sparse restricted = v.transpose() * f * v;
  restricted.prune(kPruneTolerance * largest, 1.0);
  return restricted;
}

// Whether the symmetric f is semidefinite, and if so the null space basis:
// the unit vectors off its support (the rows with a nonzero diagonal) and the
// null vectors of its restriction to the support.
Definiteness definiteness(const Sparse& f) {
  const int n = static_cast<int>(f.rows());
  if (f.nonZeros() == 0) return {Sign::zero, identity(n)};
  const Eigen::VectorXd diag = f.diagonal();
  const bool positive = (diag.array() > 0.0).any();
  const bool negative = (diag.array() < 0.0).any();
  if (positive == negative) return {};  // mixed signs, or a zero diagonal
  std::vector<int> position(n, -1), support;
  for (int i = 0; i < n; ++i)
    if (diag[i] != 0.0) {
      position[i] = static_cast<int>(support.size());
      support.push_back(i);
    }
  const int s = static_cast<int>(support.size());
  Eigen::MatrixXd restricted = Eigen::MatrixXd::Zero(s, s);
  for (int k = 0; k < f.outerSize(); ++k)
    for (Sparse::InnerIterator it(f, k); it; ++it) {
      // A semidefinite matrix has a zero row wherever its diagonal is zero.
      if (position[it.row()] < 0 || position[it.col()] < 0) return {};
      restricted(position[it.row()], position[it.col()]) = it.value();
    }
  Eigen::MatrixXd null(s, 0);
  if (f.nonZeros() > s) {  // not diagonal
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(restricted);
    const Eigen::VectorXd& values = eig.eigenvalues();
    const double tol = kRankTolerance * values.cwiseAbs().maxCoeff();
    if (positive ? values.minCoeff() < -tol : values.maxCoeff() > tol) return {};
    std::vector<int> zero;
    for (int i = 0; i < s; ++i)
      if (std::abs(values[i]) <= tol) zero.push_back(i);
    null.resize(s, static_cast<Eigen::Index>(zero.size()));
    for (std::size_t j = 0; j < zero.size(); ++j) null.col(j) = eig.eigenvectors().col(zero[j]);
  }
  std::vector<Eigen::Triplet<double>> triplets;
  int col = 0;
  for (int i = 0; i < n; ++i)
    if (position[i] < 0) triplets.emplace_back(i, col++, 1.0);
  for (int j = 0; j < null.cols(); ++j, ++col)
    for (int i = 0; i < s; ++i)
      if (null(i, j) != 0.0) triplets.emplace_back(support[i], col, null(i, j));
  Definiteness result{positive ? Sign::positive : Sign::negative, Sparse(n, col)};
  result.null_basis.setFromTriplets(triplets.begin(), triplets.end());
  return result;
}

FacialReduction unchanged(const SdpaProblem& problem) {
  FacialReduction r;
  r.reduced = problem;
  r.kept_constraints.resize(problem.m);
  std::iota(r.kept_constraints.begin(), r.kept_constraints.end(), 1);
  for (std::size_t b = 0; b < problem.blocks.size(); ++b) {
    r.bases.push_back(identity(std::abs(problem.blocks[b])));
    r.kept_blocks.push_back(static_cast<int>(b));
  }
  return r;
}

}  // namespace

FacialReduction reduce_faces(const SdpaProblem& problem) {
  const int m = problem.m;
  const int nblocks = static_cast<int>(problem.blocks.size());
  // mats[b][i]: F_i restricted to block b, both triangles stored.
  std::vector<std::vector<Sparse>> mats(nblocks);
  {
    std::vector<std::vector<std::vector<Eigen::Triplet<double>>>> triplets(
        nblocks, std::vector<std::vector<Eigen::Triplet<double>>>(m + 1));
    for (const SdpaEntry& e : problem.entries) {
      auto& list = triplets[e.block][e.matrix];
      list.emplace_back(e.row, e.col, e.value);
      if (e.row != e.col) list.emplace_back(e.col, e.row, e.value);
    }
    for (int b = 0; b < nblocks; ++b) {
      const int n = std::abs(problem.blocks[b]);
      for (int i = 0; i <= m; ++i) {
        Sparse f(n, n);
        f.setFromTriplets(triplets[b][i].begin(), triplets[b][i].end());
        f.prune(0.0, 0.0);  // explicit zeros in the file carry no information
        mats[b].push_back(std::move(f));
      }
    }
  }
  FacialReduction r;
  for (int b = 0; b < nblocks; ++b) r.bases.push_back(identity(std::abs(problem.blocks[b])));
  std::vector<char> active(m + 1, 1);
  auto is_zero = [&](int i) {
    return std::all_of(mats.begin(), mats.end(),
                       [i](const std::vector<Sparse>& block) { return block[i].nonZeros() == 0; });
  };
  auto drop = [&](int i) {
    active[i] = 0;
    r.dropped_constraints.push_back(i);
  };
  for (bool progress = true; progress;) {
    progress = false;
    for (int k = 1; k <= m; ++k) {
      if (!active[k] || problem.c[k - 1] != 0.0) continue;
      if (is_zero(k)) {  // x_k enters neither (P)'s objective nor its matrix
        drop(k);
        progress = true;
        continue;
      }
      Sign sign = Sign::zero;
      std::vector<Definiteness> faces(nblocks);
      for (int b = 0; b < nblocks && sign != Sign::indefinite; ++b) {
        if (mats[b][k].nonZeros() == 0) continue;
        faces[b] = definiteness(mats[b][k]);
        if (faces[b].sign == Sign::indefinite || (sign != Sign::zero && faces[b].sign != sign))
          sign = Sign::indefinite;
        else
          sign = faces[b].sign;
      }
      if (sign == Sign::indefinite) continue;
      bool face_left = false;
      for (int b = 0; b < nblocks; ++b)
        face_left |= (mats[b][k].nonZeros() ? faces[b].null_basis.cols() : mats[b][0].rows()) > 0;
      if (!face_left) continue;  // only Y = 0 would be left: the solver decides
      for (int b = 0; b < nblocks; ++b) {
        if (mats[b][k].nonZeros() == 0) continue;
        const Sparse& v = faces[b].null_basis;
        for (int i = 0; i <= m; ++i)
          if (i == 0 || active[i]) mats[b][i] = restrict_to_face(mats[b][i], v);
        r.bases[b] = Sparse(r.bases[b] * v);
      }
      drop(k);
      progress = true;
      for (int j = 1; j <= m; ++j) {
        if (!active[j] || !is_zero(j)) continue;
        // tr(0 W) = c_j != 0: (D) is infeasible, which the solver certifies.
        if (problem.c[j - 1] != 0.0) return unchanged(problem);
        drop(j);
      }
    }
  }
  if (!r.changed()) return unchanged(problem);

  SdpaProblem& out = r.reduced;
  std::vector<int> new_index(m + 1, 0);
  for (int i = 1; i <= m; ++i)
    if (active[i]) {
      r.kept_constraints.push_back(i);
      new_index[i] = static_cast<int>(r.kept_constraints.size());
    }
  out.m = static_cast<int>(r.kept_constraints.size());
  out.c.resize(out.m);
  for (int i = 0; i < out.m; ++i) out.c[i] = problem.c[r.kept_constraints[i] - 1];
  for (int b = 0; b < nblocks; ++b) {
    const int order = static_cast<int>(mats[b][0].rows());
    if (order == 0) continue;
    const int block = static_cast<int>(out.blocks.size());
    out.blocks.push_back(problem.blocks[b] < 0 ? -order : order);
    r.kept_blocks.push_back(b);
    for (int i = 0; i <= m; ++i) {
      if (i > 0 && !active[i]) continue;
      const Sparse& f = mats[b][i];
      for (int col = 0; col < f.outerSize(); ++col)
        for (Sparse::InnerIterator it(f, col); it; ++it)
          if (it.row() <= it.col())
            out.entries.push_back({new_index[i], block, static_cast<int>(it.row()),
                                   static_cast<int>(it.col()), it.value()});
    }
  }
  return r;
}

}  // namespace isac::conic
