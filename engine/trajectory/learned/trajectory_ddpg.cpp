#include <algorithm>
#include <stdexcept>

#include "engine/trajectory/learned/greedy_record.hpp"
#include "engine/trajectory/learned/trajectory_learner.hpp"
#include "engine/trajectory/learned/uav_env_projection.hpp"
#include "rl/ddpg/ddpg_agents.hpp"
#include "rl/ddpg/ddpg_loop.hpp"
#include "rl/evaluate.hpp"

namespace isac::trajectory {

LearnerSettings learner_settings(const model::ScenarioParams& p) {
  LearnerSettings s;
  s.episodes = p.algorithm.rl_episodes;
  s.hidden = p.algorithm.rl_hidden;
  s.agents = p.algorithm.rl_agents;
  s.replay_size = p.replay_size;
  s.batch_size = p.batch_size;
  return s;
}

namespace {

rl::DdpgConfig ddpg_config(const LearnerSettings& s, int action_size) {
  rl::DdpgConfig c;  // rl/'s learning rates and tau; the rest from the step's settings
  c.actor_hidden = {s.hidden, s.hidden};
  c.critic_hidden = {s.hidden, s.hidden};
  c.replay_size = s.replay_size;
  c.batch_size = s.batch_size;
  if (s.noise_theta > 0)
    c.noise = rl::stationary_ou_noise(s.noise_sigma, s.noise_theta);
  else
    c.noise.sigma = s.noise_sigma;
  if (s.altitude_noise != 1.0) {
    // Exploring the altitude costs more than it finds: a jump of altitude
    // spends 11.5 J/m and exceeds a_max tau at full speed (docs/model.md §6.6).
    c.noise.component_scale.assign(action_size, 1.0);
    for (int i = 2; i < action_size; i += 3) c.noise.component_scale[i] = s.altitude_noise;
  }
  c.gamma = s.gamma;
  return c;
}

// The demonstration is flown with the full action box, so that it
// reproduces the trajectory (BFWOT flies at speed_min, an edge of the box).
constexpr float kDemoLimit = 1.0f;

// The action that steers every UAV of env towards its demonstration
// waypoint of the coming slot.
void demonstration_action(const UavEnvironment& env, const model::Trajectory& demo,
                          const model::ScenarioParams& p, rl::VectorRef<float> action) {
  const int n = env.slot() + 1;
  for (int u = 0; u < demo.uavs(); ++u)
    waypoint_to_action(env.trajectory().uav[u].back(), demo.uav[u][n], p, kDemoLimit,
                       action.data() + 3 * u);
}

}  // namespace

std::vector<LearnedTrajectory> learn_trajectories_ddpg(std::span<const TrajectoryTask> tasks,
                                                       const LearnerSettings& s, int threads,
                                                       LearnerTiming* timing) {
  const int agents = static_cast<int>(tasks.size());
  if (agents == 0) throw std::invalid_argument("trajectory step: no task");
  std::vector<rl::Environment*> envs;
  std::vector<std::uint64_t> seeds;
  for (const TrajectoryTask& t : tasks) {
    if (!t.env) throw std::invalid_argument("trajectory step: a task without environment");
    if (t.demonstration && (t.demonstration->uavs() != t.env->params().uavs ||
                            t.demonstration->slots() != t.env->episode_length()))
      throw std::invalid_argument("trajectory step: demonstration does not fit the environment");
    envs.push_back(t.env);
    seeds.push_back(t.seed);
  }
  if (s.episodes <= s.warmup_episodes || s.evaluations <= 0)
    throw std::invalid_argument("trajectory step: episodes must exceed the warm-up episodes");
  const int obs_size = tasks[0].env->observation_size(), act_size = tasks[0].env->action_size();
  const int length = tasks[0].env->episode_length();
  for (const TrajectoryTask& t : tasks)
    if (t.env->observation_size() != obs_size || t.env->action_size() != act_size ||
        t.env->episode_length() != length)
      throw std::invalid_argument("trajectory step: batched environments differ in shape");

  rl::DdpgAgents learners(obs_size, act_size, ddpg_config(s, act_size), seeds);
  std::vector<GreedyRecord> records;
  records.reserve(agents);
  for (const TrajectoryTask& t : tasks) records.emplace_back(*t.env);
  std::vector<rl::Rng> unused(agents, rl::Rng(0));  // the UAV environment's start is deterministic

  rl::DdpgLoopSettings loop;
  loop.steps = static_cast<long>(s.episodes) * length;
  loop.warmup_steps = static_cast<long>(s.warmup_episodes) * length;
  loop.eval_every = static_cast<long>(std::max(1, s.episodes / s.evaluations)) * length;
  // The first evaluation right after the warm-up sees the imitated policy.
  loop.eval_after_warmup = true;
  loop.threads = threads;
  loop.reward_scale = s.reward_scale;
  rl::DdpgLoopHooks hooks;
  // The demonstration's own episode is a candidate too: the step never
  // returns worse (in the environment's return) than what it started from.
  hooks.warmup_environment = [&](int b) -> rl::Environment& {
    if (tasks[b].demonstration) return records[b];
    return *tasks[b].env;
  };
  hooks.warmup_action = [&](int b, rl::VectorRef<float> action) {
    if (!tasks[b].demonstration) return false;
    demonstration_action(*tasks[b].env, *tasks[b].demonstration, tasks[b].env->params(), action);
    return true;
  };
  hooks.after_warmup = [&](rl::DdpgAgents& a) {
    // Serial: imitate() uses the agents' first workspace.
    for (int b = 0; b < agents; ++b)
      if (tasks[b].demonstration) a.imitate(b, s.imitation_steps);
  };
  hooks.evaluate = [&](int b, const rl::Policy& greedy, long) {
    rl::Rng rng(0);
    rl::evaluate_policy(records[b], greedy, 1, rng);
  };
  rl::DdpgLoopTiming t;
  rl::run_ddpg_loop(learners, envs, unused, loop, hooks, &t);
  if (timing) {
    timing->update_s += t.update_s;
    timing->env_s += t.env_s;
  }
  std::vector<LearnedTrajectory> out(agents);
  for (int b = 0; b < agents; ++b)
    out[b] = {records[b].best_trajectory(), records[b].best_score(), records[b].best_violations()};
  return out;
}

LearnedTrajectory learn_trajectory_ddpg(const UavEnvironment& env, std::uint64_t seed,
                                        const model::Trajectory* demonstration,
                                        const LearnerSettings& s, LearnerTiming* timing) {
  if (s.agents <= 0) throw std::invalid_argument("trajectory step: agents must be positive");
  std::vector<UavEnvironment> envs(s.agents, env);
  std::vector<TrajectoryTask> tasks;
  for (int b = 0; b < s.agents; ++b)
    tasks.push_back({&envs[b],
                     b == 0 ? seed : rl::Rng(seed, static_cast<std::uint64_t>(b)).next_u64(),
                     demonstration});
  std::vector<LearnedTrajectory> all = learn_trajectories_ddpg(tasks, s, 1, timing);
  std::size_t best = 0;
  for (std::size_t b = 1; b < all.size(); ++b)
    if (all[b].violations < all[best].violations ||
        (all[b].violations == all[best].violations && all[b].flight_score > all[best].flight_score))
      best = b;
  return std::move(all[best]);
}

}  // namespace isac::trajectory
