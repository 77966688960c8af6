#include "solvers/conic/hpsd_closed_form.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

#include "solvers/conic/psd_vector.hpp"

namespace isac::conic {

Psd2Projection psd2_projection(double a, double b_abs, double c) {
  const double mean = 0.5 * (a + c);
  const double radius = std::hypot(0.5 * (a - c), b_abs);
  const double hi = mean + radius;
  const double lo = mean - radius;
  if (lo >= 0.0) return {};
  if (hi <= 0.0) return {0.0, 0.0};
  return {hi / (hi - lo), lo};
}

void project_hpsd2_closed(Eigen::Ref<Eigen::VectorXd> z) {
  // z = (a, sqrt2 Re b, sqrt2 Im b, c) for [[a, conj b], [b, c]].
  const Psd2Projection p = psd2_projection(z[0], std::hypot(z[1], z[2]) / kSqrt2, z[3]);
  if (p.factor == 1.0 && p.shift == 0.0) return;
  z[0] = p.factor * (z[0] - p.shift);
  z[1] *= p.factor;
  z[2] *= p.factor;
  z[3] = p.factor * (z[3] - p.shift);
}

namespace {

using Complex = std::complex<double>;
using Vector3c = std::array<Complex, 3>;

// Bilinear cross product: u . (u x w) = w . (u x w) = 0 without conjugation,
// so the cross product of two rows of a rank-2 matrix spans its null space.
Vector3c cross(const Vector3c& u, const Vector3c& w) {
  return {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
}

double squared_norm(const Vector3c& v) {
  return std::norm(v[0]) + std::norm(v[1]) + std::norm(v[2]);
}

}  // namespace

bool project_hpsd3_closed(Eigen::Ref<Eigen::VectorXd> z) {
  constexpr double kAcceptedError = 1e-11;
  // Lower triangle h10 = d, h20 = e, h21 = f; diagonal a, b, c.
  const double a = z[0];
  const double b = z[5];
  const double c = z[8];
  const Complex d(z[1] / kSqrt2, z[2] / kSqrt2);
  const Complex e(z[3] / kSqrt2, z[4] / kSqrt2);
  const Complex f(z[6] / kSqrt2, z[7] / kSqrt2);
  const double q = (a + b + c) / 3.0;
  const double a0 = a - q;
  const double b0 = b - q;
  const double c0 = c - q;
  const double nd = std::norm(d);
  const double ne = std::norm(e);
  const double nf = std::norm(f);
  const double p2 = (a0 * a0 + b0 * b0 + c0 * c0 + 2.0 * (nd + ne + nf)) / 6.0;
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  if (p2 <= 0.0) {  // X = q I
    if (q < 0.0) z.setZero();
    return true;
  }
  const double p = std::sqrt(p2);
  // det(X - q I), X = [[a, conj d, conj e], [d, b, conj f], [e, f, c]].
  const double det =
      a0 * b0 * c0 + 2.0 * (std::conj(d) * std::conj(f) * e).real() - a0 * nf - b0 * ne - c0 * nd;
  const double r = std::clamp(det / (2.0 * p2 * p), -1.0, 1.0);
  const double phi = std::acos(r) / 3.0;
  constexpr double kThird = 2.0 * std::numbers::pi / 3.0;
  const double largest = q + 2.0 * p * std::cos(phi);
  const double smallest = q + 2.0 * p * std::cos(phi + kThird);
  const double middle = 3.0 * q - largest - smallest;
  // Error bounds: r carries a relative error of a few eps times (|q| + p) / p
  // (X - q I is formed in floating point); acos amplifies an error dr by
  // 1 / sqrt(1 - r^2), at most sqrt(2 dr), near a double eigenvalue; and
  // eigenvalue k moves by 2 p |sin(phi_k)| dphi, which vanishes for the
  // isolated eigenvalue of a clustered pair. Generous constants: a fallback
  // is only slower.
  const double scale = std::abs(q) + p;
  const double dr = 32.0 * kEps * scale / p;
  const double dphi = std::min(dr / std::sqrt(std::max(1.0 - r * r, 0.0)), std::sqrt(2.0 * dr));
  const double floor = 32.0 * kEps * scale;
  const double err_largest = 2.0 * p * (std::abs(std::sin(phi)) + dphi) * dphi + floor;
  const double err_smallest = 2.0 * p * (std::abs(std::sin(phi + kThird)) + dphi) * dphi + floor;
  const double err_middle = err_largest + err_smallest + floor;
  // Every sign must be certain (written so that a NaN, from p^3 underflowing
  // on a tiny block, also declines).
  if (!(std::abs(largest) > err_largest && std::abs(middle) > err_middle &&
        std::abs(smallest) > err_smallest))
    return false;
  const int negatives = (smallest < 0.0) + (middle < 0.0) + (largest < 0.0);
  if (negatives == 0) return true;
  if (negatives == 3) {
    z.setZero();
    return true;
  }
  // The eigenvalue of the lone sign: its gap to the others is at least its
  // own magnitude, so the eigenvector's error times |l| stays ~eps ||X||.
  const double l = negatives == 1 ? smallest : largest;
  // The projection inherits this eigenvalue's error. Accepted up to
  // kAcceptedError ||X||, far below any tolerance a first-order solver runs
  // at: the beamforming iterates often put l next to a small eigenvalue of
  // the other sign (bounds of 2e-13..3e-12 ||X||), and the fallback costs 5x.
  if ((negatives == 1 ? err_smallest : err_largest) > kAcceptedError * scale) return false;
  const Vector3c r0{a - l, std::conj(d), std::conj(e)};
  const Vector3c r1{d, b - l, std::conj(f)};
  const Vector3c r2{e, f, c - l};
  std::array<Vector3c, 3> candidates{cross(r0, r1), cross(r0, r2), cross(r1, r2)};
  std::array<double, 3> norms{squared_norm(candidates[0]), squared_norm(candidates[1]),
                              squared_norm(candidates[2])};
  const auto best =
      static_cast<std::size_t>(std::max_element(norms.begin(), norms.end()) - norms.begin());
  if (!(norms[best] > 0.0) || !std::isfinite(norms[best])) return false;
  const double inv = 1.0 / std::sqrt(norms[best]);
  const Vector3c v{candidates[best][0] * inv, candidates[best][1] * inv, candidates[best][2] * inv};
  // X+ = X - l v v^H (one negative eigenvalue) or l v v^H (one positive).
  const double w = negatives == 1 ? -l : l;
  if (negatives == 2) z.setZero();
  const Complex v10 = v[1] * std::conj(v[0]);
  const Complex v20 = v[2] * std::conj(v[0]);
  const Complex v21 = v[2] * std::conj(v[1]);
  const double s = w * kSqrt2;
  z[0] += w * std::norm(v[0]);
  z[1] += s * v10.real();
  z[2] += s * v10.imag();
  z[3] += s * v20.real();
  z[4] += s * v20.imag();
  z[5] += w * std::norm(v[1]);
  z[6] += s * v21.real();
  z[7] += s * v21.imag();
  z[8] += w * std::norm(v[2]);
  return true;
}

}  // namespace isac::conic
