#pragma once
// The A2C learner: a Gaussian policy N(mu(s), diag(exp(2 log_std))) with a
// state-independent log_std, and a separate value network V(s). update()
// takes one lock-step rollout of all environments and performs one policy
// and one value step (policy gradient with the value baseline, entropy bonus,
// squared-error value loss, each network's gradient clipped to a global norm).
#include <cstdint>

#include "rl/a2c/a2c_config.hpp"
#include "rl/nn/mlp.hpp"
#include "rl/nn/rng.hpp"

namespace isac::rl {

// One rollout: column e*T... is laid out time-major, column t*E + e holds
// environment e at step t (E environments, T steps).
struct Rollout {
  Rollout(int observation_size, int action_size, int environments, int steps);
  int environments, steps;
  MatrixX<float> obs;       // obs_size x (T E)
  MatrixX<float> action;    // action_size x (T E), the unclipped Gaussian sample
  MatrixX<float> reward;    // 1 x (T E), already scaled, time-limit bootstrap included
  MatrixX<float> done;      // 1 x (T E): 1 where the episode ended after this step
  MatrixX<float> last_obs;  // obs_size x E, the observation after the last step
};

struct A2cLosses {
  double policy = 0, value = 0, entropy = 0;
};

class A2cAgent {
 public:
  A2cAgent(int observation_size, int action_size, const A2cConfig& config, std::uint64_t seed);
  // The vectors below view the agent's own aligned storage.
  A2cAgent(const A2cAgent&) = delete;
  A2cAgent& operator=(const A2cAgent&) = delete;

  // Mean actions for a batch of observations (one column each).
  Eigen::Map<const MatrixX<float>> mean_action(const ConstMatrixRef<float>& obs);
  // Gaussian samples around the mean, drawn from the agent's stream.
  void sample_actions(const ConstMatrixRef<float>& obs, MatrixRef<float> actions);
  // V(obs) for a batch of E observations (act-size workspace).
  Eigen::Map<const MatrixX<float>> value(const ConstMatrixRef<float>& obs);
  A2cLosses update(const Rollout& r);

  Eigen::Map<const VectorX<float>> log_std() const { return log_std_store_.agent(0); }
  long updates() const { return updates_; }

 private:
  A2cConfig config_;
  int act_size_;
  Mlp<float> policy_net_, value_net_;
  // Every vector the kernels read or write lives on a 64-byte boundary
  // (aligned_matrix.hpp): with heap vectors the rounding of Adam and of the
  // gradient norm depended on where malloc put them, so a job's A2C result
  // changed from run to run. Columns: parameters, gradient, Adam m, Adam v.
  ParameterBank<float> policy_store_, value_store_, log_std_store_;
  using Vec = Eigen::Map<VectorX<float>>;
  Vec policy_, policy_grad_, policy_m_, policy_v_;
  Vec value_, value_grad_, value_m_, value_v_;
  Vec log_std_, log_std_grad_, log_std_m_, log_std_v_;
  MlpWorkspace<float> act_policy_ws_, act_value_ws_;      // batch E
  MlpWorkspace<float> train_policy_ws_, train_value_ws_;  // batch T E
  MatrixX<float> returns_, advantages_, d_mean_, d_value_, bootstrap_;
  Rng rng_;
  long updates_ = 0;
};

}  // namespace isac::rl
