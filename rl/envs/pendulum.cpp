#include "rl/envs/pendulum.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace isac::rl {

double wrap_angle(double theta) {
  const double two_pi = 2.0 * std::numbers::pi;
  // Python's % has the sign of the divisor; std::fmod has the dividend's.
  double r = std::fmod(theta + std::numbers::pi, two_pi);
  if (r < 0) r += two_pi;
  return r - std::numbers::pi;
}

void Pendulum::reset(Rng& rng, VectorRef<float> observation) {
  state_.theta = rng.uniform(-std::numbers::pi, std::numbers::pi);
  state_.theta_dot = rng.uniform(-1.0, 1.0);
  steps_ = 0;
  observe(observation);
}

void Pendulum::set_state(const PendulumState& s) {
  state_ = s;
  steps_ = 0;
}

double Pendulum::step_torque(double torque) {
  const double u = std::clamp(torque, -kMaxTorque, kMaxTorque);
  const double th = state_.theta, thdot = state_.theta_dot;
  const double wrapped = wrap_angle(th);
  const double cost = wrapped * wrapped + 0.1 * thdot * thdot + 0.001 * u * u;
  double new_thdot = thdot + (3.0 * kGravity / (2.0 * kLength) * std::sin(th) +
                              3.0 / (kMass * kLength * kLength) * u) *
                                 kDt;
  new_thdot = std::clamp(new_thdot, -kMaxSpeed, kMaxSpeed);
  state_.theta = th + new_thdot * kDt;
  state_.theta_dot = new_thdot;
  ++steps_;
  return -cost;
}

StepResult Pendulum::step(const ConstVectorRef<float>& action, VectorRef<float> observation) {
  if (action.size() != 1) throw std::invalid_argument("pendulum: action must have size 1");
  StepResult r;
  r.reward = step_torque(kMaxTorque * static_cast<double>(action[0]));
  r.truncated = steps_ >= kEpisodeSteps;
  observe(observation);
  return r;
}

void Pendulum::observe(VectorRef<float> observation) const {
  observation[0] = static_cast<float>(std::cos(state_.theta));
  observation[1] = static_cast<float>(std::sin(state_.theta));
  observation[2] = static_cast<float>(state_.theta_dot);
}

}  // namespace isac::rl
