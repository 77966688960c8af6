#pragma once
// The trajectory step of docs/model.md §6.6 (paper Algorithm 3): an agent learns
// to fly one realization (the UavEnvironment), and the best greedy episode's
// trajectory is the result. DDPG is the proposed learner,
// A2C the baseline's. Every agent is seeded explicitly by its caller.
#include <cstdint>
#include <span>
#include <vector>

#include "engine/model/params.hpp"
#include "engine/trajectory/learned/uav_env.hpp"

namespace isac::trajectory {

// The values below the paper's are ours, measured on the UAV task
// (docs/model.md §6.6; docs/rl.md).
// The first five default to the job-file keys' defaults (rl_episodes,
// rl_hidden, rl_agents, replay_size, batch_size), defined once in
// engine/model/params.hpp.
struct LearnerSettings {
  int episodes = model::AlgorithmSettings{}.rl_episodes;  // training episodes of N steps each
  int hidden = model::AlgorithmSettings{}.rl_hidden;      // width of both hidden layers
  int agents =
      model::AlgorithmSettings{}.rl_agents;   // environment copies per step (DDPG: a learner each)
  int replay_size = model::kPaperReplaySize;  // DDPG replay buffer
  int batch_size = model::kPaperBatchSize;    // DDPG minibatch
  int warmup_episodes = 1;      // DDPG: the demonstration or random actions, no updates
  int imitation_steps = 200;    // DDPG: behaviour cloning of a demonstration after warm-up
  int evaluations = 20;         // greedy episodes spread over training; the best is kept
  double noise_sigma = 0.5;     // DDPG: exploration noise (standard deviation) in the action box
  double noise_theta = 0.02;    // DDPG: OU mean reversion per step; 0 for Gaussian noise
  double altitude_noise = 0.2;  // DDPG: factor on the noise of the altitude components
  double reward_scale = 0.1;    // DDPG: rewards are multiplied by this for learning
  double gamma = 0.9;           // DDPG: discount
};

// rl_episodes, rl_hidden, rl_agents, replay_size and batch_size of p.
LearnerSettings learner_settings(const model::ScenarioParams& p);

// Where the time of a trajectory step went (seconds).
struct LearnerTiming {
  double update_s = 0;  // gradient updates of the agents
  double env_s = 0;     // environment steps, with the actions that drive them
};

struct LearnedTrajectory {
  model::Trajectory trajectory;  // the best greedy episode's
  double flight_score = 0;       // its score (GreedyRecord: the return without corrections)
  int violations = 0;            // its slots violating energy or separation
};

// One agent's task: its environment, its seed and optionally a trajectory
// to start from. A demonstration is flown in the warm-up episodes (the
// actions that track its waypoints, waypoint_to_action) instead of random
// actions, and the actor then imitates those transitions
// (DdpgAgents::imitate), so exploration starts around the demonstration: in
// the BCD, the current trajectory.
struct TrajectoryTask {
  UavEnvironment* env = nullptr;
  std::uint64_t seed = 0;
  const model::Trajectory* demonstration = nullptr;
};

// B DDPG agents, agent b trained on tasks[b], in lock-step (one batched
// update of all agents per environment step, the agents spread over
// `threads`). Agent b's result depends only on its task, not on B or threads.
// All environments must have the same observation size and episode length.
std::vector<LearnedTrajectory> learn_trajectories_ddpg(std::span<const TrajectoryTask> tasks,
                                                       const LearnerSettings& s, int threads = 1,
                                                       LearnerTiming* timing = nullptr);

// The DDPG trajectory step of one realization: s.agents independent agents
// on copies of env, in lock-step (learn_trajectories_ddpg), all from the same
// demonstration; agent 0 is seeded with `seed`, agent b > 0 with the first
// draw of rl::Rng(seed, b). The result is the best of their greedy flights: fewest slots
// violating energy or separation, then the highest score, ties to the
// lower index. Independent restarts make the step robust to a learner that
// never leaves its demonstration (docs/model.md §6.6).
LearnedTrajectory learn_trajectory_ddpg(const UavEnvironment& env, std::uint64_t seed,
                                        const model::Trajectory* demonstration,
                                        const LearnerSettings& s, LearnerTiming* timing = nullptr);

// A2C (Gaussian policy, value baseline) with the budget of the DDPG step:
// s.agents copies of env, each flown s.episodes episodes of N steps, in
// lock-step as the synchronous actors of one learner.
LearnedTrajectory learn_trajectory_a2c(const UavEnvironment& env, std::uint64_t seed,
                                       const LearnerSettings& s);

}  // namespace isac::trajectory
