#pragma once
// Eigen decompositions of the small Hermitian blocks of the PSD projections
// and of their derivative. Eigen's solver spends most of an 8x8 complex
// decomposition applying each QR rotation to complex vectors, in generic
// Householder code and in calls to hypot; here the matrix is reduced by
// Householder reflections to a real tridiagonal one, whose implicit QR
// rotations (Wilkinson shifts) are accumulated in a real matrix and applied
// to the complex reflections once at the end, all in plain real arithmetic
// (timings against Eigen's solver: docs/performance.md, Conic solver).
#include <Eigen/Core>

namespace isac::conic {

class SmallHermitianEigen {
 public:
  // Largest order decomposed here; callers use Eigen's solver above it.
  static constexpr int kMaxOrder = 16;

  // Decomposes the Hermitian matrix of order n (1 <= n <= kMaxOrder) held in
  // the packed rows z (the layout of ConeSpec::hpsd). Returns false if the QR
  // iteration did not converge (never seen; callers then fall back to Eigen).
  bool compute(const Eigen::Ref<const Eigen::VectorXd>& z, int n);

  int order() const { return n_; }
  // Eigenvalues, ascending.
  double value(int k) const { return values_[k]; }
  // Entry i of the unit eigenvector k.
  double vector_re(int i, int k) const { return vre_[i + k * n_]; }
  double vector_im(int i, int k) const { return vim_[i + k * n_]; }
  // Number of negative eigenvalues.
  int negatives() const;

  // The projection onto the PSD cone of the matrix z decomposed last, in
  // packed rows (out may alias z): V diag(max(lambda, 0)) V^H, built from the
  // smaller eigenspace.
  void project_rows(const Eigen::Ref<const Eigen::VectorXd>& z,
                    Eigen::Ref<Eigen::VectorXd> out) const;

  // The same projection of the matrix in packed rows z without the whole
  // decomposition where it is not needed: the inertia of the tridiagonal
  // matrix decides, and when one eigenvalue alone has its sign (the common
  // case of the beamforming blocks, whose optimum has rank one) only its
  // eigenpair is computed. Returns false as compute does; the accessors are
  // meaningful only after compute.
  bool project(const Eigen::Ref<const Eigen::VectorXd>& z, int n, Eigen::Ref<Eigen::VectorXd> out);
  // Whether the last project call got by without the whole decomposition.
  bool partial() const { return partial_; }

 private:
  void load(const Eigen::Ref<const Eigen::VectorXd>& z, int n);
  void tridiagonalize();
  bool decompose_tridiagonal();
  void reflect(int k, double* xr, double* xi) const;
  void accumulate_reflections();
  bool diagonalize();
  void sort_and_form_vectors();
  int tridiagonal_negatives() const;
  bool extreme_pair(double sign, double& lambda, double* w) const;
  // out = (subtract ? z - S : S), S = sum over eigenpairs [from, to) of
  // lambda v v^H, in packed rows.
  void write_rows(const Eigen::Ref<const Eigen::VectorXd>& z, Eigen::Ref<Eigen::VectorXd> out,
                  bool subtract, int from, int to) const;

  int n_ = 0;
  double scale_ = 1.0;
  bool partial_ = false;
  // The working matrix (full, column-major), then the reflections' product Q.
  double re_[kMaxOrder * kMaxOrder];
  double im_[kMaxOrder * kMaxOrder];
  // Householder vectors v_k (rows k+1.., v_k[k+1] = 1) and factors tau_k.
  double hre_[kMaxOrder * kMaxOrder];
  double him_[kMaxOrder * kMaxOrder];
  double tau_re_[kMaxOrder];
  double tau_im_[kMaxOrder];
  // The real tridiagonal matrix and the rotations applied to it.
  double diag_[kMaxOrder];
  double sub_[kMaxOrder];
  double rot_[kMaxOrder * kMaxOrder];
  double values_[kMaxOrder];
  double vre_[kMaxOrder * kMaxOrder];
  double vim_[kMaxOrder * kMaxOrder];
};

}  // namespace isac::conic
