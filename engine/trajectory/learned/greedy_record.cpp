#include "engine/trajectory/learned/greedy_record.hpp"

namespace isac::trajectory {

void GreedyRecord::reset(rl::Rng& rng, rl::VectorRef<float> observation) {
  env_.reset(rng, observation);
  score_ = 0.0;
  violations_ = 0;
}

rl::StepResult GreedyRecord::step(const rl::ConstVectorRef<float>& action,
                                  rl::VectorRef<float> observation) {
  const rl::StepResult r = env_.step(action, observation);
  const UavStepReport& report = env_.last_step();
  score_ += report.score;
  violations_ += (report.energy_violations + report.separation_violations) > 0;
  if (r.terminal || r.truncated) {
    // Ties keep the earlier episode, so the choice does not depend on how
    // many evaluations follow.
    if (episodes_ == 0 || violations_ < best_violations_ ||
        (violations_ == best_violations_ && score_ > best_score_)) {
      best_violations_ = violations_;
      best_score_ = score_;
      best_ = env_.trajectory();
    }
    ++episodes_;
  }
  return r;
}

}  // namespace isac::trajectory
