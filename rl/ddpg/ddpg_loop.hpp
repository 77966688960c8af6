#pragma once
// The one DDPG training loop: B agents of a DdpgAgents batch, agent b on its
// own environment, in lock-step. Every environment step of every agent is
// followed by one update of all agents (after the warm-up). Pendulum's
// validation (train_ddpg) and the UAV trajectory step run this loop; what
// differs between them is in the hooks.
//
// Step t = 1..steps of agent b: the action is the warm-up hook's (or a
// uniform random one) for t <= warmup_steps, else mu(obs) + noise; the
// transition goes into b's replay buffer; after an episode ends (terminal or
// truncated), b's environment is reset from b's Rng, and its noise, right
// before b's next step. After the
// step of all agents: update() if t > warmup_steps; the after-warm-up hook
// once at t == warmup_steps; greedy evaluations of every agent at t ==
// warmup_steps (if eval_after_warmup), every eval_every steps and after the
// last step.
#include <functional>
#include <span>

#include "rl/ddpg/ddpg_agents.hpp"
#include "rl/envs/environment.hpp"
#include "rl/evaluate.hpp"

namespace isac::rl {

struct DdpgLoopSettings {
  long steps = 0;         // environment steps per agent
  long warmup_steps = 0;  // warm-up actions, no updates
  long eval_every = 0;    // 0: only after the last step
  bool eval_after_warmup = false;
  int threads = 1;            // agents (with their environments) spread over threads
  double reward_scale = 1.0;  // rewards are multiplied by this for learning only

  void validate() const;  // throws InvalidConfig naming the key
};

struct DdpgLoopHooks {
  // Agent b's action in a warm-up step; unset or false: uniform random.
  std::function<bool(int agent, VectorRef<float> action)> warmup_action;
  // The environment of an episode that starts within the warm-up (it is
  // stepped to the episode's end); unset: the agent's own environment.
  std::function<Environment&(int agent)> warmup_environment;
  // Once, right after the last warm-up step (before any update).
  std::function<void(DdpgAgents&)> after_warmup;
  // Greedy evaluation of agent b after `step` steps.
  std::function<void(int agent, const Policy& greedy, long step)> evaluate;
  // Agent b's episode ended at `step` with this undiscounted return.
  std::function<void(int agent, long step, double episode_return)> episode_end;
};

// Where the loop's time went (seconds, accumulated).
struct DdpgLoopTiming {
  double update_s = 0;  // update() and the after-warm-up hook
  double env_s = 0;     // environment steps with the actions that drive them, evaluations
};

// envs[b] and rngs[b] belong to agent b; hooks may be called concurrently
// for different agents when threads > 1.
void run_ddpg_loop(DdpgAgents& agents, std::span<Environment* const> envs, std::span<Rng> rngs,
                   const DdpgLoopSettings& settings, const DdpgLoopHooks& hooks = {},
                   DdpgLoopTiming* timing = nullptr);

}  // namespace isac::rl
