#pragma once
// Watches the greedy episodes a learner plays on a UAV environment and keeps
// the trajectory of the best one: fewest slots violating a constraint the
// trajectory alone decides (energy, separation: the projection guarantees
// the others), then the highest score, the sum of the slots'
// UavStepReport::score (the return without the projection's correction
// penalty: two actions that fly the same trajectory score the same). The trajectory step's
// result is the greedy policy's trajectory; evaluating the policy at a few
// points of training and keeping the best of those episodes protects the
// step from a policy that was good and then drifted.
#include "engine/trajectory/learned/uav_env.hpp"

namespace isac::trajectory {

class GreedyRecord final : public rl::Environment {
 public:
  explicit GreedyRecord(UavEnvironment& env) : env_(env) {}

  int observation_size() const override { return env_.observation_size(); }
  int action_size() const override { return env_.action_size(); }
  void reset(rl::Rng& rng, rl::VectorRef<float> observation) override;
  rl::StepResult step(const rl::ConstVectorRef<float>& action,
                      rl::VectorRef<float> observation) override;

  bool has_best() const { return episodes_ > 0; }
  int episodes() const { return episodes_; }
  double best_score() const { return best_score_; }
  int best_violations() const { return best_violations_; }
  // Only meaningful once has_best().
  const model::Trajectory& best_trajectory() const { return best_; }

 private:
  UavEnvironment& env_;
  model::Trajectory best_;
  double best_score_ = 0.0;
  double score_ = 0.0;
  int best_violations_ = 0;
  int violations_ = 0;
  int episodes_ = 0;
};

}  // namespace isac::trajectory
