#include "engine/model/sensing.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace isac::model {

CMatrix echo_response(double elevation, const CMatrix& phi, double kappa, const LosConstants& k) {
  const double p = los_probability(elevation, k);
  const CVector a = steering_vector(elevation, static_cast<int>(phi.rows()));
  return std::sqrt(p) * (a * a.adjoint()) + std::sqrt(kappa * (1.0 - p)) * phi;
}

CMatrix echo_derivative(double elevation, const CMatrix& phi, double kappa, const LosConstants& k) {
  const Eigen::Index m = phi.rows();
  const double p = los_probability(elevation, k);
  const double slope = k.d * 180.0 / std::numbers::pi;  // dP/dtheta = p (1 - p) slope
  const double sqrt_los = std::sqrt(p);
  const double d_sqrt_los = 0.5 * sqrt_los * (1.0 - p) * slope;
  const double d_sqrt_nlos = -0.5 * std::sqrt(kappa) * p * std::sqrt(1.0 - p) * slope;
  const CVector a = steering_vector(elevation, static_cast<int>(m));
  const CVector da = steering_vector_derivative(elevation, static_cast<int>(m));
  // Entry by entry: sqrt(P)(da a^H + a da^H) + (d sqrt(P)) a a^H + (d sqrt(kappa P_NLoS)) Phi.
  CMatrix out(m, m);
  for (Eigen::Index j = 0; j < m; ++j) {
    const cdouble aj = std::conj(a[j]), daj = std::conj(da[j]);
    for (Eigen::Index i = 0; i < m; ++i)
      out(i, j) =
          sqrt_los * (da[i] * aj + a[i] * daj) + d_sqrt_los * (a[i] * aj) + d_sqrt_nlos * phi(i, j);
  }
  return out;
}

double reflection_coefficient(double rcs, double distance) {
  return rcs / (2.0 * distance);
}

TargetSensing target_sensing(const LinkGeometry& link, const CMatrix& phi, double rcs, double kappa,
                             const LosConstants& k) {
  const CMatrix da = echo_derivative(link.elevation, phi, kappa, k);
  TargetSensing t;
  t.fisher_gain = da.adjoint().lazyProduct(da);
  t.beta = reflection_coefficient(rcs, link.distance);
  t.elevation = link.elevation;
  return t;
}

double crb(const TargetSensing& t, const CMatrix& covariance, double noise_power) {
  // tr(Q I) = sum_ij Q_ij I_ji, without forming the product.
  const double trace = t.fisher_gain.cwiseProduct(covariance.transpose()).sum().real();
  if (!(trace > 0.0)) return std::numeric_limits<double>::infinity();
  return noise_power / (2.0 * t.beta * t.beta * trace);
}

double required_fisher_trace(const TargetSensing& t, double noise_power, double threshold) {
  return noise_power / (2.0 * threshold * t.beta * t.beta);
}

double least_sensing_power(const TargetSensing& t, double noise_power, double threshold) {
  const Eigen::SelfAdjointEigenSolver<CMatrix> eig(t.fisher_gain, Eigen::EigenvaluesOnly);
  const double largest = eig.eigenvalues().size() > 0 ? eig.eigenvalues().maxCoeff() : 0.0;
  if (!(largest > 0)) return std::numeric_limits<double>::infinity();
  return required_fisher_trace(t, noise_power, threshold) / largest;
}

}  // namespace isac::model
