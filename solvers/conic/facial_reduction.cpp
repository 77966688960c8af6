#include "solvers/conic/facial_reduction.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include <Eigen/Eigenvalues>

#include "solvers/conic/solver.hpp"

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

// The sign of a matrix with blocks of signs a and b.
Sign combined(Sign a, Sign b) {
  if (a == Sign::zero) return b;
  if (b == Sign::zero) return a;
  return a == b ? a : Sign::indefinite;
}

Sparse identity(int n) {
  Sparse eye(n, n);
  eye.setIdentity();
  return eye;
}

double largest_entry(const Sparse& f) {
  double largest = 0.0;
  for (int k = 0; k < f.outerSize(); ++k)
    for (Sparse::InnerIterator it(f, k); it; ++it)
      largest = std::max(largest, std::abs(it.value()));
  return largest;
}

// V'FV with the rounding noise removed; zero when nothing above `vanish`
// (relative to F) is left: a face from an approximate certificate leaves
// residues of the size of its error, which equilibration would blow up into
// spurious constraints.
Sparse restrict_to_face(const Sparse& f, const Sparse& v, double vanish) {
  const double largest = largest_entry(f);
  Sparse restricted = v.transpose() * f * v;
  restricted.prune(kPruneTolerance * largest, 1.0);
  if (largest_entry(restricted) <= vanish * largest) restricted.setZero();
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

// Whether some constraint with c_k = 0 has a semidefinite F_k on the original
// blocks: a scan of those constraints alone, so that the common case (none)
// costs next to nothing (a cone program of thousands of small blocks would
// otherwise pay for splitting every matrix into blocks).
bool has_single_certificate(const SdpaProblem& problem) {
  std::vector<int> candidate(problem.m + 1, -1);
  int count = 0;
  for (int k = 1; k <= problem.m; ++k)
    if (problem.c[k - 1] == 0.0) candidate[k] = count++;
  if (count == 0) return false;
  // (candidate, block) -> triplets, both triangles.
  std::vector<std::map<int, std::vector<Eigen::Triplet<double>>>> parts(count);
  for (const SdpaEntry& e : problem.entries) {
    if (e.matrix == 0 || candidate[e.matrix] < 0 || e.value == 0.0) continue;
    auto& list = parts[candidate[e.matrix]][e.block];
    list.emplace_back(e.row, e.col, e.value);
    if (e.row != e.col) list.emplace_back(e.col, e.row, e.value);
  }
  for (const auto& blocks : parts) {
    if (blocks.empty()) return true;  // a zero matrix: x_k drops out
    Sign sign = Sign::zero;
    for (const auto& [block, triplets] : blocks) {
      const int n = std::abs(problem.blocks[block]);
      Sparse f(n, n);
      f.setFromTriplets(triplets.begin(), triplets.end());
      sign = combined(sign, definiteness(f).sign);
      if (sign == Sign::indefinite) break;
    }
    if (sign != Sign::indefinite) return true;
  }
  return false;
}

// The problem as it is being reduced: every F_i per block (both triangles
// stored), restricted to the faces found so far.
class Reduction {
 public:
  explicit Reduction(const SdpaProblem& problem)
      : problem_(&problem), m_(problem.m), mats_(problem.blocks.size()), active_(m_ + 1, 1) {
    const int nblocks = static_cast<int>(problem.blocks.size());
    std::vector<std::vector<std::vector<Eigen::Triplet<double>>>> triplets(
        nblocks, std::vector<std::vector<Eigen::Triplet<double>>>(m_ + 1));
    for (const SdpaEntry& e : problem.entries) {
      auto& list = triplets[e.block][e.matrix];
      list.emplace_back(e.row, e.col, e.value);
      if (e.row != e.col) list.emplace_back(e.col, e.row, e.value);
    }
    for (int b = 0; b < nblocks; ++b) {
      const int n = std::abs(problem.blocks[b]);
      for (int i = 0; i <= m_; ++i) {
        Sparse f(n, n);
        f.setFromTriplets(triplets[b][i].begin(), triplets[b][i].end());
        f.prune(0.0, 0.0);  // explicit zeros in the file carry no information
        mats_[b].push_back(std::move(f));
      }
      result_.bases.push_back(identity(n));
    }
  }

  // Single-constraint certificates, pass after pass until none is left.
  // False when a face leaves (D) infeasible.
  bool reduce_by_constraints() {
    const int nblocks = static_cast<int>(mats_.size());
    for (bool progress = true; progress;) {
      progress = false;
      for (int k = 1; k <= m_; ++k) {
        if (!active_[k] || problem_->c[k - 1] != 0.0) continue;
        if (is_zero(k)) {  // x_k enters neither (P)'s objective nor its matrix
          drop(k);
          progress = true;
          continue;
        }
        Sign sign = Sign::zero;
        std::vector<Definiteness> faces(nblocks);
        for (int b = 0; b < nblocks && sign != Sign::indefinite; ++b) {
          if (mats_[b][k].nonZeros() == 0) continue;
          faces[b] = definiteness(mats_[b][k]);
          sign = combined(sign, faces[b].sign);
        }
        if (sign == Sign::indefinite) continue;
        std::vector<const Sparse*> bases(nblocks, nullptr);
        for (int b = 0; b < nblocks; ++b)
          if (mats_[b][k].nonZeros()) bases[b] = &faces[b].null_basis;
        if (!leaves_a_face(bases)) continue;  // only Y = 0 would be left: the solver decides
        restrict_to(bases, kPruneTolerance);
        drop(k);
        progress = true;
        if (!drop_vanished()) return false;
      }
    }
    return true;
  }

  enum class Search { reduced, interior, unknown };

  // One certificate combining the constraints: lambda with Z = sum lambda_i
  // F_i semidefinite, c'lambda = 0 and tr Z = 1, from the project's own
  // solver within `iterations`. Its range is cut off every block (reduced).
  // Otherwise the solver proved that none exists (interior), or the budget or
  // the certificate's quality left it open (unknown).
  Search reduce_by_combination(int iterations) {
    if (none_left()) return Search::unknown;
    const ConicProblem aux = certificate_problem();
    Settings settings;
    settings.eps_abs = settings.eps_rel = kCertificateTolerance;
    settings.max_iters = iterations;
    Solver solver;
    solver.setup(aux, settings);
    const Status status = solver.solve().status;
    // Infeasible: no certificate, so (D) has an interior point (Gordan-Stiemke).
    if (status == Status::infeasible) return Search::interior;
    if (status != Status::solved) return Search::unknown;
    const Eigen::VectorXd& lambda = solver.solution().x;
    const int nblocks = static_cast<int>(mats_.size());
    std::vector<Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>> eig(nblocks);
    double largest = 0.0, smallest = 0.0, z_norm = 0.0, terms_norm = 0.0;
    for (int b = 0; b < nblocks; ++b) {
      Sparse z(mats_[b][0].rows(), mats_[b][0].cols());
      for (int i = 1, col = 0; i <= m_; ++i)
        if (active_[i]) {
          z += lambda[col] * mats_[b][i];
          terms_norm += std::abs(lambda[col++]) * mats_[b][i].norm();
        }
      z_norm += z.squaredNorm();
      if (z.rows() == 0) continue;
      eig[b].compute(Eigen::MatrixXd(z));
      largest = std::max(largest, eig[b].eigenvalues().maxCoeff());
      smallest = std::min(smallest, eig[b].eigenvalues().minCoeff());
    }
    // A certificate to the solver's tolerance is semidefinite to it; its
    // range is the eigenvalues clearly above it.
    if (!(largest > 0.0) || smallest < -kCertificateGap * largest) return Search::unknown;
    // Z as the difference of much larger terms: the relation tr(Z Y) =
    // c'lambda then holds only up to their size times the solver's tolerance,
    // far from 0 (SDPLIB's hinf1 has such a lambda, of order 1e8, after its
    // first face; test_facial_reduction.cpp).
    if (terms_norm > kMaxCancellation * std::sqrt(z_norm)) return Search::unknown;
    std::vector<Sparse> faces(nblocks);
    std::vector<const Sparse*> bases(nblocks, nullptr);
    for (int b = 0; b < nblocks; ++b) {
      if (mats_[b][0].rows() == 0) continue;
      const Eigen::VectorXd& values = eig[b].eigenvalues();
      const int keep = static_cast<int>((values.array() <= kCertificateGap * largest).count());
      if (keep == values.size()) continue;
      // Eigen sorts the eigenvalues increasingly: the face is the first keep.
      faces[b] = eig[b].eigenvectors().leftCols(keep).sparseView();
      bases[b] = &faces[b];
    }
    if (!leaves_a_face(bases)) return Search::unknown;
    restrict_to(bases, kCertificateVanish);
    ++result_.combined_certificates;
    return drop_vanished() ? Search::reduced : Search::unknown;
  }

  int combined_certificates() const { return result_.combined_certificates; }

  FacialReduction finish() {
    FacialReduction r = std::move(result_);
    // With every constraint gone the cone program would have no variables;
    // such a problem is trivial for the solver as it is.
    if (!r.changed() || none_left()) return unchanged(*problem_);
    r.reduced = current_problem(true, r.kept_constraints, r.kept_blocks);
    return r;
  }

 private:
  // The certificate's tolerance, and the fraction of its largest eigenvalue
  // below which an eigenvalue counts as zero (well above the tolerance).
  static constexpr double kCertificateTolerance = 1e-9;
  static constexpr double kCertificateGap = 1e-6;
  // A matrix that keeps less than this fraction on such a face vanishes on
  // it: the face's error is about kCertificateTolerance / kCertificateGap.
  static constexpr double kCertificateVanish = 1e-5;
  // The largest sum_i |lambda_i| ||F_i|| accepted against ||Z||.
  static constexpr double kMaxCancellation = 1e4;

  bool none_left() const {
    return std::none_of(active_.begin() + 1, active_.end(), [](char a) { return a != 0; });
  }

  bool is_zero(int i) const {
    return std::all_of(mats_.begin(), mats_.end(),
                       [i](const std::vector<Sparse>& block) { return block[i].nonZeros() == 0; });
  }

  void drop(int i) {
    active_[i] = 0;
    result_.dropped_constraints.push_back(i);
  }

  // Whether restricting the blocks with a basis leaves Y anything but 0.
  bool leaves_a_face(const std::vector<const Sparse*>& bases) const {
    for (std::size_t b = 0; b < mats_.size(); ++b)
      if ((bases[b] ? bases[b]->cols() : mats_[b][0].rows()) > 0) return true;
    return false;
  }

  void restrict_to(const std::vector<const Sparse*>& bases, double vanish) {
    for (std::size_t b = 0; b < mats_.size(); ++b) {
      if (!bases[b]) continue;
      for (int i = 0; i <= m_; ++i)
        if (i == 0 || active_[i]) mats_[b][i] = restrict_to_face(mats_[b][i], *bases[b], vanish);
      result_.bases[b] = Sparse(result_.bases[b] * *bases[b]);
    }
  }

  // Drops the constraints that read 0 = 0 on the face; false if one reads
  // 0 = c_j != 0 ((D) infeasible, which the solver certifies).
  bool drop_vanished() {
    for (int j = 1; j <= m_; ++j) {
      if (!active_[j] || !is_zero(j)) continue;
      if (problem_->c[j - 1] != 0.0) return false;
      drop(j);
    }
    return true;
  }

  // min 0 s.t. c'lambda = 0, sum_i lambda_i tr F_i = 1, sum_i lambda_i F_i
  // in the (current) cone, over the active constraints.
  ConicProblem certificate_problem() const {
    std::vector<int> index, blocks;
    SdpaProblem current = current_problem(false, index, blocks);
    current.c.setZero();
    Eigen::VectorXd trace = Eigen::VectorXd::Zero(current.m), cost(current.m);
    for (int col = 0; col < current.m; ++col) cost[col] = problem_->c[index[col] - 1];
    for (const SdpaEntry& e : current.entries)
      if (e.row == e.col) trace[e.matrix - 1] += e.value;
    const ConicProblem cone_part = to_conic(current);
    ConicProblem aux;
    const int rows = cone_part.constraints() + 2;
    std::vector<Eigen::Triplet<double>> triplets;
    for (int col = 0; col < current.m; ++col) {
      if (cost[col] != 0.0) triplets.emplace_back(0, col, cost[col]);
      if (trace[col] != 0.0) triplets.emplace_back(1, col, trace[col]);
    }
    for (int j = 0; j < cone_part.a.outerSize(); ++j)
      for (SparseMatrix::InnerIterator it(cone_part.a, j); it; ++it)
        triplets.emplace_back(it.row() + 2, j, it.value());
    aux.a.resize(rows, current.m);
    aux.a.setFromTriplets(triplets.begin(), triplets.end());
    aux.a.makeCompressed();
    aux.b = Eigen::VectorXd::Zero(rows);
    aux.b[1] = 1.0;
    aux.c = Eigen::VectorXd::Zero(current.m);
    aux.cone = cone_part.cone;
    aux.cone.zero = 2;
    return aux;
  }

  // The problem as reduced so far: the active constraints renumbered, the
  // blocks with a face left, F_0 only with_objective. kept receives the
  // original index (1-based) of each constraint, blocks that of each block.
  SdpaProblem current_problem(bool with_objective, std::vector<int>& kept,
                              std::vector<int>& blocks) const {
    SdpaProblem out;
    std::vector<int> new_index(m_ + 1, 0);
    kept.clear();
    blocks.clear();
    for (int i = 1; i <= m_; ++i)
      if (active_[i]) {
        kept.push_back(i);
        new_index[i] = static_cast<int>(kept.size());
      }
    out.m = static_cast<int>(kept.size());
    out.c.resize(out.m);
    for (int i = 0; i < out.m; ++i) out.c[i] = problem_->c[kept[i] - 1];
    for (std::size_t b = 0; b < mats_.size(); ++b) {
      const int order = static_cast<int>(mats_[b][0].rows());
      if (order == 0) continue;
      const int block = static_cast<int>(out.blocks.size());
      out.blocks.push_back(problem_->blocks[b] < 0 ? -order : order);
      blocks.push_back(static_cast<int>(b));
      for (int i = with_objective ? 0 : 1; i <= m_; ++i) {
        if (i > 0 && !active_[i]) continue;
        const Sparse& f = mats_[b][i];
        for (int col = 0; col < f.outerSize(); ++col)
          for (Sparse::InnerIterator it(f, col); it; ++it)
            if (it.row() <= it.col())
              out.entries.push_back({new_index[i], block, static_cast<int>(it.row()),
                                     static_cast<int>(it.col()), it.value()});
      }
    }
    return out;
  }

  const SdpaProblem* problem_;
  int m_;
  std::vector<std::vector<Sparse>> mats_;  // mats_[b][i]: F_i on block b
  std::vector<char> active_;
  FacialReduction result_;
};

}  // namespace

Eigen::VectorXd FacialReduction::original_x(const Eigen::VectorXd& reduced_x) const {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(
      static_cast<Eigen::Index>(kept_constraints.size() + dropped_constraints.size()));
  for (std::size_t i = 0; i < kept_constraints.size(); ++i)
    x[kept_constraints[i] - 1] = reduced_x[static_cast<Eigen::Index>(i)];
  return x;
}

std::vector<Eigen::MatrixXd> FacialReduction::original_dual(
    const SdpaProblem& original, const std::vector<Eigen::MatrixXd>& reduced) const {
  std::vector<Eigen::MatrixXd> y;
  y.reserve(original.blocks.size());
  for (const int size : original.blocks)
    y.push_back(size < 0 ? Eigen::MatrixXd::Zero(-size, 1) : Eigen::MatrixXd::Zero(size, size));
  for (std::size_t j = 0; j < kept_blocks.size(); ++j) {
    const int b = kept_blocks[j];
    const Sparse& v = bases[b];
    if (original.blocks[b] > 0) {
      const Eigen::MatrixXd vw = v * reduced[j];
      y[b] = vw * v.transpose();
    } else {
      // A diagonal block's faces keep some of its coordinates (V selects
      // them), so its diagonal is all of V diag(w) V'.
      for (int k = 0; k < v.outerSize(); ++k)
        for (Sparse::InnerIterator it(v, k); it; ++it)
          y[b](it.row(), 0) += it.value() * it.value() * reduced[j](k, 0);
    }
  }
  return y;
}

FacialReduction reduce_faces(const SdpaProblem& problem, const FaceOptions& options) {
  if (options.combined_passes == 0 && !has_single_certificate(problem)) return unchanged(problem);
  Reduction reduction(problem);
  if (!reduction.reduce_by_constraints()) return unchanged(problem);
  // Combined certificates come from a first-order solve, so a face is kept
  // only once the search has proved the reduced (D) to have an interior
  // point: a partial reduction (hinf1 has certificates beyond the first the
  // search finds) can leave a problem harder than the original.
  if (options.combined_passes > 0) {
    Reduction trial = reduction;
    for (;;) {
      const auto search = trial.reduce_by_combination(options.certificate_iterations);
      if (search == Reduction::Search::interior) {
        if (trial.combined_certificates() > 0) reduction = std::move(trial);
        break;
      }
      if (search == Reduction::Search::unknown ||
          trial.combined_certificates() > options.combined_passes || !trial.reduce_by_constraints())
        break;
    }
  }
  return reduction.finish();
}

}  // namespace isac::conic
