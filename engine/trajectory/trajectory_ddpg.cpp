#include <chrono>
#include <stdexcept>

#include "engine/trajectory/greedy_record.hpp"
#include "engine/trajectory/trajectory_learner.hpp"
#include "engine/trajectory/uav_env_projection.hpp"
#include "rl/ddpg/ddpg_agents.hpp"
#include "rl/evaluate.hpp"

namespace isac::trajectory {

LearnerSettings learner_settings(const model::ScenarioParams& p) {
  LearnerSettings s;
  s.episodes = p.algorithm.rl_episodes;
  s.hidden = p.algorithm.rl_hidden;
  s.replay_size = p.replay_size;
  s.batch_size = p.batch_size;
  return s;
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

rl::DdpgConfig ddpg_config(const LearnerSettings& s) {
  rl::DdpgConfig c;  // the UAV defaults of rl/ (lr, gamma, tau, Gaussian noise)
  c.actor_hidden = {s.hidden, s.hidden};
  c.critic_hidden = {s.hidden, s.hidden};
  c.replay_size = s.replay_size;
  c.batch_size = s.batch_size;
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
  std::vector<UavEnvironment*> envs;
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
  const int obs_size = envs[0]->observation_size(), act_size = envs[0]->action_size();
  const int length = envs[0]->episode_length();
  for (const UavEnvironment* e : envs)
    if (e->observation_size() != obs_size || e->action_size() != act_size ||
        e->episode_length() != length)
      throw std::invalid_argument("trajectory step: batched environments differ in shape");

  rl::DdpgAgents learners(obs_size, act_size, ddpg_config(s), seeds);
  learners.set_threads(threads);
  std::vector<GreedyRecord> records;
  records.reserve(agents);
  for (UavEnvironment* e : envs) records.emplace_back(*e);
  rl::MatrixX<float> obs(obs_size, agents), next(obs_size, agents), action(act_size, agents);
  rl::Rng unused(0);  // the UAV environment's start is deterministic
  const int every = std::max(1, s.episodes / s.evaluations);
  LearnerTiming t;

  for (int episode = 0; episode < s.episodes; ++episode) {
    const bool warmup = episode < s.warmup_episodes;
    // The demonstration's own episode is a candidate too: the step never
    // returns worse (in the environment's return) than what it started from.
    const auto episode_env = [&](int b) -> rl::Environment& {
      if (warmup && tasks[b].demonstration) return records[b];
      return *envs[b];
    };
    for (int b = 0; b < agents; ++b) {
      episode_env(b).reset(unused, obs.col(b));
      learners.reset_noise(b);
    }
    for (int k = 0; k < length; ++k) {
      const auto step_start = Clock::now();
      // Agents and environments are independent, so their order and thread
      // do not matter.
#pragma omp parallel for num_threads(threads) schedule(static) if (threads > 1)
      for (int b = 0; b < agents; ++b) {
        const model::Trajectory* demo = tasks[b].demonstration;
        if (warmup && demo)
          demonstration_action(*envs[b], *demo, envs[b]->params(), action.col(b));
        else if (warmup)
          learners.random_action(b, action.col(b));
        else
          learners.explore(b, obs.col(b), action.col(b));
        const rl::StepResult r = episode_env(b).step(action.col(b), next.col(b));
        learners.remember(b, obs.col(b), action.col(b), r.reward, next.col(b), r.terminal);
      }
      obs.swap(next);
      t.env_s += seconds_since(step_start);
      if (!warmup) {
        const auto update_start = Clock::now();
        learners.update();
        t.update_s += seconds_since(update_start);
      }
    }
    const bool warmup_done = episode + 1 == s.warmup_episodes;
    if (warmup_done) {
      const auto imitation_start = Clock::now();
      // Serial: imitate() uses the agents' first workspace.
      for (int b = 0; b < agents; ++b)
        if (tasks[b].demonstration) learners.imitate(b, s.imitation_steps);
      t.update_s += seconds_since(imitation_start);
    }
    // The first evaluation right after the warm-up sees the imitated policy.
    if (!warmup_done && (warmup || ((episode + 1) % every != 0 && episode + 1 != s.episodes)))
      continue;
    const auto eval_start = Clock::now();
#pragma omp parallel for num_threads(threads) schedule(static) if (threads > 1)
    for (int b = 0; b < agents; ++b) {
      const rl::Policy greedy = [&](const rl::ConstVectorRef<float>& o, rl::VectorRef<float> a) {
        learners.act(b, o, a);
      };
      rl::Rng rng(0);
      rl::evaluate_policy(records[b], greedy, 1, rng);
    }
    t.env_s += seconds_since(eval_start);
  }
  if (timing) {
    timing->update_s += t.update_s;
    timing->env_s += t.env_s;
  }
  std::vector<LearnedTrajectory> out(agents);
  for (int b = 0; b < agents; ++b)
    out[b] = {records[b].best_trajectory(), records[b].best_return()};
  return out;
}

}  // namespace isac::trajectory
