#include "engine/beamforming/top_eigenpair.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace isac::beamforming {
namespace {

// The bilinear cross product: r.dot-free orthogonality r0^T c = r1^T c = 0
// holds for complex rows as for real ones.
Eigen::Vector3cd cross(const Eigen::Vector3cd& x, const Eigen::Vector3cd& y) {
  return {x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]};
}

}  // namespace

bool top_eigenpair3(const Eigen::Matrix3cd& a, TopEigenpair& out) {
  const double a00 = a(0, 0).real(), a11 = a(1, 1).real(), a22 = a(2, 2).real();
  const double off = std::norm(a(0, 1)) + std::norm(a(0, 2)) + std::norm(a(1, 2));
  const double q = (a00 + a11 + a22) / 3;
  const double d0 = a00 - q, d1 = a11 - q, d2 = a22 - q;
  const double p = std::sqrt((d0 * d0 + d1 * d1 + d2 * d2 + 2 * off) / 6);
  if (!(p > 0) || !std::isfinite(p)) return false;  // a multiple of I: every vector is one
  // det((A - qI)/p) / 2 = cos(3 phi), real for a Hermitian matrix.
  const std::complex<double> b01 = a(0, 1) / p, b02 = a(0, 2) / p, b12 = a(1, 2) / p;
  const double e0 = d0 / p, e1 = d1 / p, e2 = d2 / p;
  const double det = e0 * e1 * e2 + 2 * std::real(b01 * b12 * std::conj(b02)) -
                     e0 * std::norm(b12) - e1 * std::norm(b02) - e2 * std::norm(b01);
  const double phi = std::acos(std::clamp(det / 2, -1.0, 1.0)) / 3;
  const double largest = q + 2 * p * std::cos(phi);
  const double smallest = q + 2 * p * std::cos(phi + 2 * std::numbers::pi / 3);
  const double middle = 3 * q - largest - smallest;
  if (!(largest - middle > 1e-6 * (largest - smallest))) return false;
  Eigen::Matrix3cd b = a;
  b.diagonal().array() -= largest;
  const Eigen::Vector3cd r0 = b.row(0).transpose(), r1 = b.row(1).transpose(),
                         r2 = b.row(2).transpose();
  Eigen::Vector3cd best = cross(r0, r1);
  for (const Eigen::Vector3cd& c : {cross(r0, r2), cross(r1, r2)})
    if (c.squaredNorm() > best.squaredNorm()) best = c;
  const double scale = b.squaredNorm();
  if (!(best.squaredNorm() > 1e-20 * scale * scale)) return false;
  out.value = largest;
  out.vector = best / best.norm();
  return true;
}

}  // namespace isac::beamforming
