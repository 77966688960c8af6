#pragma once
// The formulas of docs/model.md (geometry, LoS probability, steering vector,
// user channel, echo derivative, Fisher trace, flight power) written over any
// real scalar T, so that T = Dual<N> gives their exact derivatives with
// respect to the UAV positions. With T = double each equals the model's own
// function (geometry.*, channel.*, sensing.*, energy.*) to rounding (tests).
#include <cmath>
#include <numbers>
#include <vector>

#include "engine/model/complex_types.hpp"
#include "engine/model/dual.hpp"
#include "engine/model/params.hpp"
#include "engine/model/sensing.hpp"

namespace isac::model {

template <typename T>
struct PositionT {
  T x{}, y{}, z{};
};

template <typename T>
struct LinkT {
  T horizontal{}, distance{}, elevation{};
};

// A complex M-vector and a row-major M x M matrix over T.
template <typename T>
using ComplexVectorT = std::vector<Complex<T>>;

template <typename T>
LinkT<T> link_geometry_t(const PositionT<T>& o, const Point2& ground) {
  using std::atan2;
  using std::hypot;
  LinkT<T> l;
  l.horizontal = hypot(o.x - ground.x, o.y - ground.y);
  l.distance = hypot(l.horizontal, o.z);
  l.elevation = atan2(o.z, l.horizontal);
  return l;
}

template <typename T>
T los_probability_t(const T& elevation, const LosConstants& k) {
  using std::exp;
  return 1.0 / (1.0 + k.c * exp(-k.d * ((180.0 / std::numbers::pi) * elevation - k.c)));
}

// exp(-j pi m sin(theta)) for m = 0..M-1.
template <typename T>
ComplexVectorT<T> steering_vector_t(const T& elevation, int antennas) {
  using std::sin;
  ComplexVectorT<T> a(antennas);
  const T s = sin(elevation);
  for (int m = 0; m < antennas; ++m) a[m] = phasor<T>((-std::numbers::pi * m) * s);
  return a;
}

// h = sqrt(alpha0 / d^2) (sqrt(P_LoS) a(theta) + sqrt(P_NLoS) h~).
template <typename T, typename Column>
ComplexVectorT<T> user_channel_t(const LinkT<T>& link, const Column& nlos, double alpha0,
                                 const LosConstants& k) {
  using std::sqrt;
  const T p = los_probability_t(link.elevation, k);
  const T scale = std::sqrt(alpha0) / link.distance;
  const T los = scale * sqrt(p), scatter = scale * sqrt(1.0 - p);
  ComplexVectorT<T> h = steering_vector_t(link.elevation, static_cast<int>(nlos.size()));
  for (std::size_t m = 0; m < h.size(); ++m) {
    const cdouble n = nlos[static_cast<Eigen::Index>(m)];
    h[m] = los * h[m] + Complex<T>(scatter * n.real(), scatter * n.imag());
  }
  return h;
}

// dA/dtheta of A = sqrt(P_LoS) a a^H + sqrt(kappa P_NLoS) Phi (Phi fixed), row
// major, with the derivatives of the square roots written as in sensing.cpp.
template <typename T>
std::vector<Complex<T>> echo_derivative_t(const T& elevation, const CMatrix& phi, double kappa,
                                          const LosConstants& k) {
  using std::cos;
  using std::sqrt;
  const int m = static_cast<int>(phi.rows());
  const double slope = k.d * 180.0 / std::numbers::pi;
  const T p = los_probability_t(elevation, k);
  const T sqrt_los = sqrt(p);
  const T d_sqrt_los = 0.5 * slope * sqrt_los * (1.0 - p);
  const T d_sqrt_nlos = (-0.5 * std::sqrt(kappa) * slope) * p * sqrt(1.0 - p);
  const ComplexVectorT<T> a = steering_vector_t(elevation, m);
  const T c = std::numbers::pi * cos(elevation);
  ComplexVectorT<T> da(m);
  for (int i = 0; i < m; ++i) da[i] = Complex<T>(T(0.0), -(c * static_cast<double>(i))) * a[i];
  std::vector<Complex<T>> out(static_cast<std::size_t>(m) * m);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < m; ++j) {
      const cdouble f = phi(i, j);
      out[i * m + j] = sqrt_los * (da[i] * conj(a[j]) + a[i] * conj(da[j])) +
                       d_sqrt_los * (a[i] * conj(a[j])) +
                       Complex<T>(d_sqrt_nlos * f.real(), d_sqrt_nlos * f.imag());
    }
  }
  return out;
}

// Re tr(dA^H dA I) for a row-major M x M covariance I over T.
template <typename T>
T fisher_trace_t(const std::vector<Complex<T>>& da, const std::vector<Complex<T>>& cov, int m) {
  T sum(0.0);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < m; ++j) {
      Complex<T> b;  // (dA I)_ij
      for (int l = 0; l < m; ++l) b += da[i * m + l] * cov[l * m + j];
      sum += (conj(da[i * m + j]) * b).re;
    }
  }
  return sum;
}

// Propulsion power (W) at horizontal speed v >= 0 and climb rate `climb`;
// |climb| has the zero subgradient at 0.
template <typename T>
T flight_power_t(const T& v, const T& climb, const EnergyConstants& c) {
  using std::sqrt;
  const T v2 = v * v;
  const double a0sq = c.hover_velocity * c.hover_velocity;
  const T blade = c.c0 * (1.0 + (3.0 / (c.rotor_tip_speed * c.rotor_tip_speed)) * v2);
  const T parasite =
      (0.5 * c.fuselage_drag_ratio * c.rotor_solidity * c.air_density * c.rotor_disc_area) * v2 * v;
  const T x = v2 / (2.0 * a0sq);
  const T induced = c.c1 * sqrt(1.0 / (sqrt(1.0 + x * x) + x));
  const T rise = value(climb) < 0 ? -climb : climb;
  return blade + parasite + induced + c.c2 * rise;
}

}  // namespace isac::model
