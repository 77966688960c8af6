#pragma once
// B independent DDPG agents (Lillicrap et al. 2016) trained in lock-step.
//
// Storage is batched: each parameter set (actor, critic, their targets, Adam
// moments) of all agents is one matrix with one column per agent, so a
// network's parameters are contiguous and the B agents' layers sit side by
// side. update() performs one gradient step of every agent, the agents spread
// over OpenMP threads; each agent's step is a fixed sequence of minibatch
// GEMMs on its own column and its own random streams (derived from the seed
// and the agent index, or from the agent's own seed), so agent b's result
// does not depend on B or on the thread count. Nothing in update() allocates: minibatches,
// activations and gradients live in per-thread workspaces made once.
#include <cstdint>
#include <memory>
#include <vector>

#include "rl/ddpg/ddpg_config.hpp"
#include "rl/ddpg/exploration_noise.hpp"
#include "rl/ddpg/replay_buffer.hpp"
#include "rl/nn/aligned_matrix.hpp"
#include "rl/nn/mlp.hpp"
#include "rl/nn/rng.hpp"

namespace isac::rl {

class DdpgAgents {
 public:
  // Agent b's streams derive from (seed, b): its result depends on its index.
  DdpgAgents(int observation_size, int action_size, const DdpgConfig& config, int agents,
             std::uint64_t seed);
  // One agent per seed, agent b's streams derived from seeds[b] alone, so an
  // agent trains the same whichever batch it is in and at whatever position
  // (the trajectory step of a job seeds its agent from the job).
  DdpgAgents(int observation_size, int action_size, const DdpgConfig& config,
             const std::vector<std::uint64_t>& seeds);
  // Where one agent's random streams come from: Rng(seed, first_stream + purpose).
  struct StreamKey {
    std::uint64_t seed, first_stream;
  };

  ~DdpgAgents();
  DdpgAgents(const DdpgAgents&) = delete;
  DdpgAgents& operator=(const DdpgAgents&) = delete;

  int agents() const { return agents_; }
  int observation_size() const { return obs_size_; }
  int action_size() const { return act_size_; }
  const DdpgConfig& config() const { return config_; }

  // Threads used by update(); 1 by default.
  void set_threads(int threads);
  int threads() const { return threads_; }

  // Greedy action mu(obs) in [-1, 1]. Calls for different agents may run
  // concurrently.
  void act(int agent, const ConstVectorRef<float>& obs, VectorRef<float> action);
  // mu(obs) plus exploration noise, clipped to [-1, 1].
  void explore(int agent, const ConstVectorRef<float>& obs, VectorRef<float> action);
  // A uniformly random action in [-1, 1] from the agent's exploration stream
  // (warm-up before learning starts).
  void random_action(int agent, VectorRef<float> action);
  void reset_noise(int agent);

  void remember(int agent, const ConstVectorRef<float>& obs, const ConstVectorRef<float>& action,
                double reward, const ConstVectorRef<float>& next_obs, bool terminal);
  const ReplayBuffer& replay(int agent) const { return replay_[agent]; }

  // Behaviour cloning of agent b's actor: `steps` Adam steps (actor_lr) on
  // the mean squared error between mu(obs) and the stored actions of
  // minibatches drawn from its replay buffer, which should then hold
  // demonstration transitions only. Afterwards the target actor equals the
  // actor and the actor's Adam moments restart, so the updates that follow
  // are ordinary DDPG from a policy that flies the demonstration.
  void imitate(int agent, int steps);

  // One gradient step (target, critic step, actor step, soft updates) of
  // every agent whose replay buffer is not empty.
  void update();
  long updates(int agent) const { return updates_[agent]; }

  Eigen::Map<const VectorX<float>> actor_parameters(int agent) const { return actor_.agent(agent); }
  Eigen::Map<const VectorX<float>> critic_parameters(int agent) const {
    return critic_.agent(agent);
  }
  // Floating-point work of one agent's update (for throughput figures).
  double update_flops() const;

 private:
  struct Workspace;
  DdpgAgents(int observation_size, int action_size, const DdpgConfig& config,
             const std::vector<StreamKey>& keys);
  void update_agent(int agent, Workspace& ws);

  int obs_size_, act_size_, agents_;
  DdpgConfig config_;
  Mlp<float> actor_net_, critic_net_;
  ParameterBank<float> actor_, actor_target_, actor_m_, actor_v_;
  ParameterBank<float> critic_, critic_target_, critic_m_, critic_v_;
  std::vector<ReplayBuffer> replay_;
  std::vector<ExplorationNoise> noise_;
  std::vector<Rng> sample_rng_, explore_rng_;
  std::vector<long> updates_;
  std::vector<std::unique_ptr<Workspace>> workspaces_;  // one per thread
  std::vector<MlpWorkspace<float>> act_ws_;             // one per agent, batch 1
  int threads_ = 1;
};

}  // namespace isac::rl
