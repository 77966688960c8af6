// The table of every scenario key. To add a key: add its field (with its
// default) to model::ScenarioParams, then one entry here; see README.md.
#include <cmath>

#include "engine/params/param_key.hpp"

namespace isac::params {

namespace {

using P = model::ScenarioParams;
using E = model::EnergyConstants;
using A = model::AlgorithmSettings;

// Decibel inputs are limited so that their linear value stays a normal double.
constexpr NumberRange kDecibels = closed(-300, 300);
constexpr double kHalfPi = 1.57079632679489661923;
constexpr double kPi = 3.14159265358979323846;

std::vector<ParamKey> table() {
  return {
      {.name = "uavs",
       .field = &member<&P::uavs>,
       .range = closed(1, 1000),
       .meaning = "number of UAVs U"},
      {.name = "antennas",
       .field = &member<&P::antennas>,
       .range = closed(1, 1024),
       .meaning = "antennas per UAV M (ULA, half-wavelength spacing)"},
      {.name = "users_per_uav",
       .field = &member<&P::users_per_uav>,
       .range = closed(1, 10000),
       .meaning = "users V_u of each UAV"},
      {.name = "targets_per_uav",
       .field = &member<&P::targets_per_uav>,
       .range = closed(1, 10000),
       .meaning = "targets K_u of each UAV"},
      {.name = "area_size",
       .field = &member<&P::area_size>,
       .range = above(0),
       .unit = "m",
       .meaning = "side of the square area"},
      {.name = "start",
       .field = &member<&P::start>,
       .unit = "m",
       .meaning = "start o_0 of every UAV"},
      {.name = "end", .field = &member<&P::end>, .unit = "m", .meaning = "end o_f of every UAV"},
      {.name = "horizon",
       .field = &member<&P::horizon>,
       .range = above(0),
       .unit = "s",
       .meaning = "horizon T"},
      {.name = "slots",
       .field = &member<&P::slots>,
       .range = closed(2, 1000000),
       .meaning = "slots N (slot length tau = T/N)"},
      {.name = "speed_min",
       .field = &member<&P::speed_min>,
       .range = at_least(0),
       .unit = "m/s",
       .meaning = "least horizontal speed per slot (trajectory action range)"},
      {.name = "speed_max",
       .field = &member<&P::speed_max>,
       .range = above(0),
       .unit = "m/s",
       .meaning = "greatest horizontal speed per slot (trajectory action range)"},
      {.name = "heading_max",
       .field = &member<&P::heading_max>,
       .range = {0, kHalfPi, true, false},
       .unit = "rad",
       .meaning = "largest heading away from the direction start -> end (default 5 pi/12)"},
      {.name = "heading_change_max",
       .field = &member<&P::heading_change_max>,
       .range = {0, kPi, true, false},
       .unit = "rad",
       .meaning = "largest change of heading between consecutive slots that both move "
                  "horizontally (default pi: unbounded, as in the paper)"},
      {.name = "altitude_min",
       .field = &member<&P::altitude_min>,
       .range = above(0),
       .unit = "m",
       .meaning = "lowest altitude H_min"},
      {.name = "altitude_max",
       .field = &member<&P::altitude_max>,
       .range = above(0),
       .unit = "m",
       .meaning = "highest altitude H_max"},
      {.name = "speed_max_3d",
       .field = &member<&P::speed_max_3d>,
       .range = above(0),
       .unit = "m/s",
       .meaning = "greatest 3D speed a_max (8e)"},
      {.name = "separation_min",
       .field = &member<&P::separation_min>,
       .range = at_least(0),
       .unit = "m",
       .meaning = "least UAV separation d_min (8h), slots 1..N-1"},
      {.name = "alpha0_db",
       .field = &member<&P::alpha0>,
       .scale = Scale::decibel,
       .range = kDecibels,
       .unit = "dB",
       .meaning = "channel power gain alpha0 at 1 m"},
      {.name = "noise_dbm",
       .field = &member<&P::noise_power>,
       .scale = Scale::dbm,
       .range = kDecibels,
       .unit = "dBm",
       .meaning = "noise power sigma^2 (users and radar receivers)"},
      {.name = "p_max_dbm",
       .field = &member<&P::p_max>,
       .scale = Scale::dbm,
       .range = kDecibels,
       .unit = "dBm",
       .meaning = "per-UAV transmit power budget P_max"},
      {.name = "los_c",
       .field = &member<&P::los_c>,
       .range = above(0),
       .meaning = "LoS probability constant C"},
      {.name = "los_d",
       .field = &member<&P::los_d>,
       .range = above(0),
       .meaning = "LoS probability constant D"},
      {.name = "kappa",
       .field = &member<&P::kappa>,
       .range = at_least(0),
       .meaning = "NLoS echo scale kappa"},
      {.name = "rcs_dbsm",
       .field = &member<&P::rcs>,
       .scale = Scale::decibel,
       .range = kDecibels,
       .unit = "dBsm",
       .meaning = "radar cross-section sigma_rcs"},
      {.name = "crb_threshold",
       .field = &member<&P::crb_threshold>,
       .range = above(0),
       .unit = "rad^2",
       .meaning = "CRB threshold Gamma of every target"},
      {.name = "energy_budget",
       .field = &member<&P::energy_budget>,
       .range = above(0),
       .unit = "J",
       .meaning = "energy budget E_th of each UAV over the horizon"},
      // Acts through the defaults of the energy constants below (complete_point).
      {.name = "energy_preset",
       .choices = {"paper", "zeng2019"},
       .meaning = "defaults of the energy constants: the paper's table, or zeng2019 (energy_c0 "
                  "79.86, energy_c1 88.63, rotor_solidity 0.05, hover_velocity 4.03, the rest as "
                  "the paper)"},
      {.name = "energy_c0",
       .field = &nested<&P::energy, &E::c0>,
       .range = above(0),
       .unit = "W",
       .meaning = "flight power constant C0 (the (1 + 3V^2/U_tip^2) term, blade profile)"},
      {.name = "energy_c1",
       .field = &nested<&P::energy, &E::c1>,
       .range = above(0),
       .unit = "W",
       .meaning = "flight power constant C1 (the induced-power term)"},
      {.name = "energy_c2",
       .field = &nested<&P::energy, &E::c2>,
       .range = at_least(0),
       .unit = "W s/m",
       .meaning = "flight power constant C2 per m/s of climb or descent"},
      {.name = "rotor_tip_speed",
       .field = &nested<&P::energy, &E::rotor_tip_speed>,
       .range = above(0),
       .unit = "m/s",
       .meaning = "rotor tip speed U_tip"},
      {.name = "fuselage_drag_ratio",
       .field = &nested<&P::energy, &E::fuselage_drag_ratio>,
       .range = at_least(0),
       .meaning = "fuselage drag ratio psi0"},
      {.name = "rotor_solidity",
       .field = &nested<&P::energy, &E::rotor_solidity>,
       .range = above(0),
       .meaning = "rotor solidity r~"},
      {.name = "air_density",
       .field = &nested<&P::energy, &E::air_density>,
       .range = above(0),
       .unit = "kg/m^3",
       .meaning = "air density rho"},
      {.name = "rotor_disc_area",
       .field = &nested<&P::energy, &E::rotor_disc_area>,
       .range = above(0),
       .unit = "m^2",
       .meaning = "rotor disc area G"},
      {.name = "hover_velocity",
       .field = &nested<&P::energy, &E::hover_velocity>,
       .range = above(0),
       .unit = "m/s",
       .meaning = "mean rotor induced velocity a0 at hover"},
      {.name = "replay_size",
       .field = &member<&P::replay_size>,
       .range = closed(1, 100000000),
       .meaning = "DDPG replay buffer size"},
      {.name = "batch_size",
       .field = &member<&P::batch_size>,
       .range = closed(1, 1000000),
       .meaning = "DDPG batch size"},
      {.name = "bf_max_iterations",
       .field = &nested<&P::algorithm, &A::bf_max_iterations>,
       .range = closed(1, 10000),
       .meaning = "most fractional-programming iterations of one beamforming step (a cap: on "
                  "default realizations the FP meets bf_tolerance after 45-80)"},
      {.name = "bf_tolerance",
       .field = &nested<&P::algorithm, &A::bf_tolerance>,
       .range = above(0),
       .meaning = "beamforming stops when the relative objective gain falls below this"},
      // In the order of model::CommStep.
      {.name = "bf_comm_step",
       .field = &nested<&P::algorithm, &A::bf_comm_step>,
       .choices = {"conic", "closed_form"},
       .meaning =
           "the G-update of the communication step: the conic program, or its exact closed form"},
      {.name = "bf_relaxation",
       .field = &nested<&P::algorithm, &A::bf_relaxation>,
       .range = closed(1e-3, 1),
       .meaning = "each communication step moves the user beams this fraction of the way to the "
                  "step's solution (1: the plain FP step)"},
      {.name = "bcd_max_iterations",
       .field = &nested<&P::algorithm, &A::bcd_max_iterations>,
       .range = closed(1, 1000),
       .meaning = "most beamforming/trajectory rounds of the BCD (proposed, a2c, sca)"},
      {.name = "bcd_tolerance",
       .field = &nested<&P::algorithm, &A::bcd_tolerance>,
       .range = above(0),
       .meaning = "the BCD stops when the relative objective gain falls below this"},
      {.name = "bcd_patience",
       .field = &nested<&P::algorithm, &A::bcd_patience>,
       .range = closed(0, 1000),
       .meaning = "rejected rounds in a row after which the BCD of proposed and a2c goes on "
                  "(their agents are seeded anew each round; sca ignores it)"},
      {.name = "bcd_start_patience",
       .field = &nested<&P::algorithm, &A::bcd_start_patience>,
       .range = closed(0, 1000),
       .meaning = "rounds without a gain of bcd_tolerance that the BCD of proposed and a2c "
                  "goes on after until its first such gain (sca ignores it)"},
      {.name = "rl_episodes",
       .field = &nested<&P::algorithm, &A::rl_episodes>,
       .range = closed(1, 1000000),
       .meaning = "training episodes of one trajectory step (DDPG or A2C)"},
      {.name = "rl_hidden",
       .field = &nested<&P::algorithm, &A::rl_hidden>,
       .range = closed(1, 4096),
       .meaning = "width of each of the two hidden layers of the trajectory networks"},
      {.name = "rl_agents",
       .field = &nested<&P::algorithm, &A::rl_agents>,
       .range = closed(1, 64),
       .meaning = "copies of the environment a trajectory step trains in lock-step, each for "
                  "`rl_episodes` episodes: `proposed` and `twobf` train an independent DDPG "
                  "learner on each and keep the best greedy flight, `a2c` one learner on all of "
                  "them (its synchronous actors)"},
      {.name = "cluster_centres",
       .field = &member<&P::cluster_centres>,
       .unit = "m",
       .meaning = "centre c_u of the users and targets of each UAV"},
      {.name = "user_radius",
       .field = &member<&P::user_radius>,
       .range = at_least(0),
       .unit = "m",
       .meaning = "users of UAV u are uniform in this disc around c_u"},
      {.name = "target_radius",
       .field = &member<&P::target_radius>,
       .range = at_least(0),
       .unit = "m",
       .meaning = "targets of UAV u are uniform in this disc around c_u"},
  };
}

std::vector<ParamKey> keys_with_defaults() {
  std::vector<ParamKey> keys = table();
  const model::ScenarioParams defaults;
  for (ParamKey& k : keys) k.default_value = k.read(defaults);
  return keys;
}

}  // namespace

const std::vector<ParamKey>& scenario_keys() {
  static const std::vector<ParamKey> keys = keys_with_defaults();
  return keys;
}

std::optional<std::size_t> find_scenario_key(std::string_view name) {
  const auto& keys = scenario_keys();
  for (std::size_t i = 0; i < keys.size(); ++i)
    if (keys[i].name == name) return i;
  return std::nullopt;
}

std::size_t key_index(std::string_view name) {
  return *find_scenario_key(name);
}

std::vector<std::string> scenario_key_names() {
  std::vector<std::string> names;
  for (const ParamKey& k : scenario_keys()) names.push_back(k.name);
  return names;
}

}  // namespace isac::params
