#include "engine/model/energy.hpp"

#include <algorithm>
#include <cmath>

#include "engine/model/geometry.hpp"

namespace isac::model {

double flight_power(double v, double vertical_speed, const EnergyConstants& c) {
  const double v2 = v * v;
  const double a0sq = c.hover_velocity * c.hover_velocity;
  const double blade = c.c0 * (1.0 + 3.0 * v2 / (c.rotor_tip_speed * c.rotor_tip_speed));
  const double parasite =
      0.5 * c.fuselage_drag_ratio * c.rotor_solidity * c.air_density * c.rotor_disc_area * v2 * v;
  // sqrt(1 + x^2) - x with x = v^2 / (2 a0^2) loses every digit for fast
  // flight when written directly; 1 / (sqrt(1 + x^2) + x) is the same number.
  const double x = v2 / (2.0 * a0sq);
  const double induced = c.c1 * std::sqrt(1.0 / (std::sqrt(1.0 + x * x) + x));
  return blade + parasite + induced + c.c2 * std::abs(vertical_speed);
}

double least_power_speed(const EnergyConstants& c, double v_max) {
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  double lo = 0, hi = std::max(v_max, 0.0);
  for (int it = 0; it < 100 && hi - lo > 1e-9; ++it) {
    const double a = hi - ratio * (hi - lo), b = lo + ratio * (hi - lo);
    if (flight_power(a, 0, c) <= flight_power(b, 0, c))
      hi = b;
    else
      lo = a;
  }
  return 0.5 * (lo + hi);
}

double slot_flight_energy(const Vec3& from, const Vec3& to, double tau, const EnergyConstants& c) {
  const double v = horizontal_distance(from, to) / tau;
  const double climb = (to.z - from.z) / tau;
  return tau * flight_power(v, climb, c);
}

double path_flight_energy(const std::vector<Vec3>& path, double tau, const EnergyConstants& c) {
  double e = 0;
  for (std::size_t n = 1; n < path.size(); ++n)
    e += slot_flight_energy(path[n - 1], path[n], tau, c);
  return e;
}

}  // namespace isac::model
