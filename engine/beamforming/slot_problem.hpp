#pragma once
// The data of one slot in the units every beamforming step works in: channels
// normalized by the noise (h_bar = h sqrt(P_max / sigma^2)) and powers by
// P_max, so that SINR_v = S_v / Theta_v with the noise term equal to 1 inside
// Theta_v. Every conic step is formulated on these numbers (well scaled).
#include <vector>

#include "engine/model/params.hpp"
#include "engine/model/slot.hpp"

namespace isac::beamforming {

struct SlotProblem {
  int uavs = 0;
  int antennas = 0;
  std::vector<int> user_uav;            // [V]
  std::vector<int> target_uav;          // [K]
  std::vector<model::CMatrix> channel;  // [U], M x V: column v is h_bar from UAV u to user v
  // Sensing (8b) as tr(fisher[k] I_bar_k) >= need[k], fisher scaled to unit
  // largest eigenvalue so that need[k] is the least power (in P_max) meeting it.
  std::vector<model::CMatrix> fisher;  // [K]
  std::vector<double> need;            // [K]
  // UAVs whose targets cannot all be met within P_max in this slot: their
  // beams are fixed to the best effort of best_effort_beams.
  std::vector<bool> frozen;  // [U]

  int users() const { return static_cast<int>(user_uav.size()); }
  int targets() const { return static_cast<int>(target_uav.size()); }
};

// Beams of one slot in units of P_max: g_bar = g / sqrt(P_max), I_bar = I / P_max.
using ScaledBeams = model::SlotBeams;

SlotProblem make_slot_problem(const model::ScenarioParams& p, const model::GroundNodes& nodes,
                              const model::SlotChannels& channels);

ScaledBeams to_scaled(const model::SlotBeams& beams, double p_max);
model::SlotBeams to_physical(const ScaledBeams& beams, double p_max);

// Received powers at every user: signal S_v and Theta_v = interference + 1.
struct ReceivedPowers {
  Eigen::VectorXd signal;  // [V]
  Eigen::VectorXd theta;   // [V], includes the unit noise
};
ReceivedPowers received_powers(const SlotProblem& sp, const ScaledBeams& beams);

// Per-UAV powers of the users' beams and of the sensing covariances (P_max units).
Eigen::VectorXd user_power(const SlotProblem& sp, const ScaledBeams& beams);
Eigen::VectorXd sensing_power(const SlotProblem& sp, const ScaledBeams& beams);

// Sum over the UAV's users of H_bar_{v,u} = h_bar h_bar^H weighted by w_v:
// sum_v w_v h_bar_{v,u} h_bar_{v,u}^H (the same matrix for every beam UAV u sends).
model::CMatrix weighted_channel_gram(const SlotProblem& sp, int uav, const Eigen::VectorXd& w);
// The same for every UAV ([U]).
std::vector<model::CMatrix> weighted_channel_grams(const SlotProblem& sp, const Eigen::VectorXd& w);

// 1 - used, floored at 0: what a step may spend per UAV besides `used`.
Eigen::VectorXd remaining_power(const Eigen::VectorXd& used);

// The row of each UAV's power constraint in a step's program (-1 for UAVs
// owning none of the blocks; `owners` is the owning UAV of each block) and
// the number of such rows.
std::vector<int> power_rows(const SlotProblem& sp, const std::vector<int>& owners, int& count);

}  // namespace isac::beamforming
