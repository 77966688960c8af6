#pragma once
// Rotary-wing flight energy of docs/model.md §5.
#include <vector>

#include "engine/model/params.hpp"

namespace isac::model {

// Propulsion power (W) at horizontal speed v and climb/descent rate |a_c|.
double flight_power(double horizontal_speed, double vertical_speed, const EnergyConstants& c);

// The level-flight speed in [0, v_max] with the least propulsion power
// (m/s), by golden-section search (the power is unimodal in the speed).
double least_power_speed(const EnergyConstants& c, double v_max);

// Energy (J) of the slot flown from `from` to `to` in tau seconds.
double slot_flight_energy(const Vec3& from, const Vec3& to, double tau, const EnergyConstants& c);

// Energy of a whole path o[0..N] (sum over n = 1..N).
double path_flight_energy(const std::vector<Vec3>& path, double tau, const EnergyConstants& c);

}  // namespace isac::model
