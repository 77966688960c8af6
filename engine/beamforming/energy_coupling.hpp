#pragma once
// The energy budget (8d) couples the slots. The flight energy of a fixed
// trajectory is fixed, so each UAV u may spend on communication and sensing
// e_u = (E_th - E_fl,u) / (tau P_max) slot-powers in all (P_max units):
//   sum_n (users_u[n] + sensing_u[n]) <= e_u.
// A step's convex program over all slots with this row is solved exactly by
// one price per UAV on power (a Lagrange multiplier): for a given price the
// slots are independent. Each UAV's power depends only on its own price (the
// steps are separable by UAV once their weights are fixed), so all prices are
// searched at once, each in its own bracket.
#include <functional>
#include <vector>

#include "engine/beamforming/slot_problem.hpp"
#include "engine/model/trajectory.hpp"

namespace isac::beamforming {

// e_u of every UAV for the trajectory (may be negative if flight alone
// exceeds the budget).
Eigen::VectorXd energy_allowance(const model::ScenarioParams& p,
                                 const std::vector<model::Path>& paths);

// sum_n power of every UAV (P_max units).
Eigen::VectorXd energy_use(const std::vector<SlotProblem>& problems,
                           const std::vector<ScaledBeams>& beams);

using PricedStep = std::function<std::vector<ScaledBeams>(const Eigen::VectorXd& price)>;

struct CoupledStep {
  std::vector<ScaledBeams> beams;
  Eigen::VectorXd price;  // [U] the multipliers used (0 where the budget is slack)
  int evaluations = 0;    // calls of the step
};

// Runs `step` at price 0 and, for the UAVs whose energy exceeds the
// allowance, searches their prices (bisection on log price) until the bracket
// is tight; returns the feasible end. The result's users are then scaled by
// fit_user_energy, so the budget holds exactly.
CoupledStep couple_energy(const PricedStep& step, const std::vector<SlotProblem>& problems,
                          const Eigen::VectorXd& allowance);

// Scales each UAV's user beams in every slot by one factor so that its energy
// use fits the allowance (sensing is never scaled: it carries the CRBs). If
// sensing alone exceeds it, the users get nothing and the excess remains.
void fit_user_energy(const std::vector<SlotProblem>& problems, const Eigen::VectorXd& allowance,
                     std::vector<ScaledBeams>& beams);

}  // namespace isac::beamforming
