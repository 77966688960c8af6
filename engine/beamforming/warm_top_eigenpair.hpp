#pragma once
// The largest eigenpair of a Hermitian matrix, refined from a nearby vector
// by inverse iteration with a shift just above it. The sensing step's
// multiplier search needs the top pair of D(mu)^-1/2 R D(mu)^-1/2 for a
// sequence of multipliers mu: the pair moves little from one trial to the
// next, so a few iterations from the last trial's vector replace a full
// decomposition at every trial, which is most of a beamforming's time above
// three antennas (order 3 has its closed form, top_eigenpair.hpp).
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include <Eigen/Core>

namespace isac::beamforming {

// L L^H = s for a Hermitian s, L lower with a real diagonal; false when s is
// not positive definite. Written out because the matrices are tiny and
// called for hundreds of thousands of times per job: the real diagonal
// makes every division real, where a generic factorization divides complex
// numbers.
template <class Matrix>
bool hermitian_cholesky(Matrix& s) {
  const Eigen::Index n = s.rows();
  for (Eigen::Index j = 0; j < n; ++j) {
    double d = s(j, j).real();
    for (Eigen::Index k = 0; k < j; ++k) d -= std::norm(s(j, k));
    if (!(d > 0)) return false;
    const double root = std::sqrt(d), inverse = 1 / root;
    s(j, j) = root;
    for (Eigen::Index i = j + 1; i < n; ++i) {
      std::complex<double> v = s(i, j);
      for (Eigen::Index k = 0; k < j; ++k) v -= s(i, k) * std::conj(s(j, k));
      s(i, j) = v * inverse;
    }
  }
  return true;
}

// x = (L L^H)^-1 x for the lower triangle of a hermitian_cholesky() result.
template <class Matrix, class Vector>
void cholesky_solve(const Matrix& l, Vector& x) {
  const Eigen::Index n = l.rows();
  for (Eigen::Index i = 0; i < n; ++i) {
    std::complex<double> v = x[i];
    for (Eigen::Index k = 0; k < i; ++k) v -= l(i, k) * x[k];
    x[i] = v / l(i, i).real();
  }
  for (Eigen::Index i = n - 1; i >= 0; --i) {
    std::complex<double> v = x[i];
    for (Eigen::Index k = i + 1; k < n; ++k) v -= std::conj(l(k, i)) * x[k];
    x[i] = v / l(i, i).real();
  }
}

// On entry `vector` is a unit vector near the top eigenvector of `a`; on
// success `vector` and `value` are the top pair, with the residual
// |a v - value v| at most 1e-14 |value|. Returns false, leaving `vector`
// unspecified, when the iteration does not settle within a few steps: the
// caller then decomposes `a` in full.
//
// Each step solves with sigma I - a for a shift sigma above the quotient
// rho by about the residual r (an eigenvalue lies within r of rho), raised
// until the Cholesky factorization succeeds, which holds exactly when sigma
// lies above every eigenvalue (at the latest at twice |a|_F above rho).
// With sigma above the spectrum every solve amplifies the top eigenvector most, and with sigma -
// rho of order r the convergence is that of Rayleigh quotient iteration. The settled quotient is
// the top one if a shift within 1e-6 of the scale above it factors: the last one, or one more.
template <class Matrix, class Vector>
bool refine_top_eigenpair(const Matrix& a, Vector& vector, double& value) {
  constexpr int kMaxSteps = 10;
  constexpr double kResidual = 1e-14;
  // The Frobenius norm bounds every eigenvalue's magnitude, so a shift of
  // twice it above rho is above the spectrum whatever rho is.
  const double scale = a.norm();
  if (!(scale > 0) || !std::isfinite(scale)) return false;
  Matrix shifted;
  const auto above_spectrum = [&](double shift) {
    shifted = -a;
    shifted.diagonal().array() += shift;
    return hermitian_cholesky(shifted);
  };
  double sigma = std::numeric_limits<double>::infinity();  // the last shift proved above
  for (int step = 0;; ++step) {
    const Vector image = a * vector;
    const double rho = vector.dot(image).real();
    const double residual = (image - rho * vector).norm();
    if (!std::isfinite(residual)) return false;
    if (residual <= kResidual * std::abs(rho)) {
      // The top one: nothing lies above rho by more than 1e-6 of the scale
      // (a closer eigenvalue leaves the top vector ill-determined anyway).
      const double margin = 1e-6 * (std::abs(rho) + scale);
      if (!(sigma - rho <= margin) && !above_spectrum(rho + margin)) return false;
      value = rho;
      return true;
    }
    if (step == kMaxSteps) return false;
    bool above = false;
    for (double offset = std::max(2 * residual, 1e-12 * scale);; offset *= 16) {
      const double shift = std::min(offset, 2 * scale);
      above = above_spectrum(rho + shift);
      if (above) sigma = rho + shift;
      if (above || shift == 2 * scale) break;
    }
    if (!above) return false;
    Vector next = vector;
    cholesky_solve(shifted, next);
    const double length = next.norm();
    if (!(length > 0) || !std::isfinite(length)) return false;
    vector = next / length;
  }
}

}  // namespace isac::beamforming
