#pragma once
// Pendulum-v1 with gymnasium's dynamics: g = 10, m = l = 1, dt = 0.05,
// |thetadot| <= 8, |u| <= 2, cost theta^2 + 0.1 thetadot^2 + 0.001 u^2 on the
// pre-step state (theta wrapped to [-pi, pi)), 200-step episodes, reset
// theta ~ U[-pi, pi], thetadot ~ U[-1, 1]. Observation (cos, sin, thetadot);
// the action a in [-1, 1] is the torque u = 2a.
#include "rl/envs/environment.hpp"

namespace isac::rl {

struct PendulumState {
  double theta = 0.0;
  double theta_dot = 0.0;
};

class Pendulum final : public Environment {
 public:
  static constexpr double kGravity = 10.0;
  static constexpr double kMass = 1.0;
  static constexpr double kLength = 1.0;
  static constexpr double kDt = 0.05;
  static constexpr double kMaxSpeed = 8.0;
  static constexpr double kMaxTorque = 2.0;
  static constexpr int kEpisodeSteps = 200;

  int observation_size() const override { return 3; }
  int action_size() const override { return 1; }
  void reset(Rng& rng, VectorRef<float> observation) override;
  StepResult step(const ConstVectorRef<float>& action, VectorRef<float> observation) override;

  // For tests: set the state exactly and step with a physical torque.
  void set_state(const PendulumState& s);
  const PendulumState& state() const { return state_; }
  double step_torque(double torque);  // returns the reward
  int elapsed_steps() const { return steps_; }

 private:
  void observe(VectorRef<float> observation) const;
  PendulumState state_;
  int steps_ = 0;
};

// theta wrapped to [-pi, pi) the way gymnasium's angle_normalize does.
double wrap_angle(double theta);

}  // namespace isac::rl
