#pragma once
// What a training run reports: the return of every training episode, the
// periodic greedy evaluations, and the final evaluation.
#include <string>
#include <vector>

namespace isac::rl {

struct EvaluationResult {
  double mean_return = 0.0;
  double std_return = 0.0;
  int episodes = 0;
};

struct LearningCurve {
  std::string algorithm;
  std::vector<long> episode_end_step;  // environment steps when each episode ended
  std::vector<double> episode_return;
  std::vector<long> eval_step;  // environment steps at each evaluation
  std::vector<double> eval_mean_return;
  std::vector<double> eval_std_return;
  EvaluationResult final_eval;
  long environment_steps = 0;
  long updates = 0;
  double seconds = 0.0;
};

}  // namespace isac::rl
