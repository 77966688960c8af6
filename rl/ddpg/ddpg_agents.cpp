#include "rl/ddpg/ddpg_agents.hpp"

#include <omp.h>

#include <stdexcept>

#include "rl/nn/adam.hpp"
#include "rl/nn/init.hpp"
#include "rl/nn/kernels.hpp"

namespace isac::rl {
namespace {

// Stream purposes of one agent, offsets from its first stream id.
constexpr std::uint64_t kInitStream = 0, kSampleStream = 1, kExploreStream = 2;
// Stream ids per agent of the (seed, b) keying: 4 b + purpose.
constexpr std::uint64_t kStreamsPerAgent = 4;

MlpLayout actor_layout(int obs, int act, const DdpgConfig& c) {
  std::vector<int> w = c.actor_hidden;
  w.push_back(act);
  return MlpLayout(obs, w, Activation::kRelu, Activation::kTanh);
}

MlpLayout critic_layout(int obs, int act, const DdpgConfig& c) {
  std::vector<int> w = c.critic_hidden;
  w.push_back(1);
  return MlpLayout(obs + act, w, Activation::kRelu, Activation::kIdentity);
}

// Adam with AdamSettings' constants at learning rate lr.
kernels::AdamCoefficients adam_with(double lr, long step) {
  AdamSettings<double> a;
  a.learning_rate = lr;
  return adam_coefficients(a, step);
}

}  // namespace

struct DdpgAgents::Workspace {
  Workspace(const Mlp<float>& actor, const Mlp<float>& critic, int obs, int act, int batch)
      : sample(obs, act, batch),
        actor(actor.layout(), batch),
        critic(critic.layout(), batch),
        critic_input(MatrixX<float>::Zero(obs + act, batch)),
        target(MatrixX<float>::Zero(1, batch)),
        dq(MatrixX<float>::Zero(1, batch)),
        daction(MatrixX<float>::Zero(act, batch)),
        grads_actor(actor.parameter_count(), 1),
        grads_critic(critic.parameter_count(), 1) {}

  Minibatch sample;
  MlpWorkspace<float> actor, critic;
  MatrixX<float> critic_input;  // [obs; action] stacked
  MatrixX<float> target, dq;
  MatrixX<float> daction;                          // imitation: dL/dmu
  ParameterBank<float> grads_actor, grads_critic;  // one column each
};

namespace {

std::vector<DdpgAgents::StreamKey> indexed_keys(int agents, std::uint64_t seed) {
  if (agents <= 0) throw InvalidConfig("ddpg: agents must be positive");
  std::vector<DdpgAgents::StreamKey> keys;
  for (int b = 0; b < agents; ++b) keys.push_back({seed, kStreamsPerAgent * b});
  return keys;
}

std::vector<DdpgAgents::StreamKey> own_keys(const std::vector<std::uint64_t>& seeds) {
  std::vector<DdpgAgents::StreamKey> keys;
  for (std::uint64_t s : seeds) keys.push_back({s, 0});
  return keys;
}

}  // namespace

DdpgAgents::DdpgAgents(int observation_size, int action_size, const DdpgConfig& config, int agents,
                       std::uint64_t seed)
    : DdpgAgents(observation_size, action_size, config, indexed_keys(agents, seed)) {}

DdpgAgents::DdpgAgents(int observation_size, int action_size, const DdpgConfig& config,
                       const std::vector<std::uint64_t>& seeds)
    : DdpgAgents(observation_size, action_size, config, own_keys(seeds)) {}

DdpgAgents::DdpgAgents(int observation_size, int action_size, const DdpgConfig& config,
                       const std::vector<StreamKey>& keys)
    : obs_size_(observation_size),
      act_size_(action_size),
      agents_(static_cast<int>(keys.size())),
      config_(config),
      actor_net_(actor_layout(observation_size, action_size, config)),
      critic_net_(critic_layout(observation_size, action_size, config)) {
  config_.validate();
  if (agents_ <= 0) throw InvalidConfig("ddpg: agents must be positive");
  const int agents = agents_;
  const std::size_t pa = actor_net_.parameter_count();
  const std::size_t pc = critic_net_.parameter_count();
  actor_ = ParameterBank<float>(pa, agents);
  critic_ = ParameterBank<float>(pc, agents);
  for (int b = 0; b < agents; ++b) {
    const StreamKey& k = keys[b];
    Rng init(k.seed, k.first_stream + kInitStream);
    initialize_parameters<float>(actor_net_.layout(), init, actor_.agent(b),
                                 config_.output_init_scale);
    initialize_parameters<float>(critic_net_.layout(), init, critic_.agent(b),
                                 config_.output_init_scale);
    replay_.emplace_back(config_.replay_size, observation_size, action_size);
    noise_.emplace_back(config_.noise, action_size);
    sample_rng_.emplace_back(k.seed, k.first_stream + kSampleStream);
    explore_rng_.emplace_back(k.seed, k.first_stream + kExploreStream);
    act_ws_.emplace_back(actor_net_.layout(), 1);
  }
  actor_target_ = actor_;
  critic_target_ = critic_;
  actor_m_ = ParameterBank<float>(pa, agents);
  actor_v_ = ParameterBank<float>(pa, agents);
  critic_m_ = ParameterBank<float>(pc, agents);
  critic_v_ = ParameterBank<float>(pc, agents);
  updates_.assign(agents, 0);
  set_threads(1);
}

DdpgAgents::~DdpgAgents() = default;

void DdpgAgents::set_threads(int threads) {
  if (threads <= 0) throw InvalidConfig("ddpg: threads must be positive");
  threads_ = threads;
  workspaces_.clear();
  for (int t = 0; t < threads; ++t)
    workspaces_.push_back(std::make_unique<Workspace>(actor_net_, critic_net_, obs_size_, act_size_,
                                                      config_.batch_size));
}

void DdpgAgents::act(int agent, const ConstVectorRef<float>& obs, VectorRef<float> action) {
  action = actor_net_.forward(actor_.agent(agent), obs, act_ws_[agent]).col(0);
}

void DdpgAgents::explore(int agent, const ConstVectorRef<float>& obs, VectorRef<float> action) {
  act(agent, obs, action);
  noise_[agent].perturb(explore_rng_[agent], action);
  action = action.cwiseMax(-1.0f).cwiseMin(1.0f);
}

void DdpgAgents::random_action(int agent, VectorRef<float> action) {
  for (Eigen::Index i = 0; i < action.size(); ++i)
    action[i] = static_cast<float>(explore_rng_[agent].uniform(-1.0, 1.0));
}

void DdpgAgents::reset_noise(int agent) {
  noise_[agent].reset();
}

void DdpgAgents::remember(int agent, const ConstVectorRef<float>& obs,
                          const ConstVectorRef<float>& action, double reward,
                          const ConstVectorRef<float>& next_obs, bool terminal) {
  replay_[agent].add(obs, action, reward, next_obs, terminal);
}

void DdpgAgents::imitate(int b, int steps) {
  if (replay_[b].size() == 0 || steps <= 0) return;
  Workspace& ws = *workspaces_[0];
  const float scale = 2.0f / config_.batch_size;
  const std::size_t n = actor_.parameters();
  for (long k = 1; k <= steps; ++k) {
    replay_[b].sample(sample_rng_[b], ws.sample);
    const auto a = actor_net_.forward(actor_.agent(b), ws.sample.obs, ws.actor);
    ws.daction = scale * (a - ws.sample.action);
    actor_net_.backward(actor_.agent(b), ws.daction, ws.actor, ws.grads_actor.agent(0), false);
    // tau = 1: the target follows the actor exactly.
    kernels::adam_soft_step(adam_with(config_.actor_lr, k), 1.0, n, actor_.agent(b).data(),
                            ws.grads_actor.agent(0).data(), actor_m_.agent(b).data(),
                            actor_v_.agent(b).data(), actor_target_.agent(b).data());
  }
  actor_m_.agent(b).setZero();
  actor_v_.agent(b).setZero();
}

void DdpgAgents::update() {
  // Static scheduling over agents: which thread runs an agent does not
  // matter, because every agent's arithmetic is the same sequence on its own
  // data and the workspaces are fully overwritten before they are read.
#pragma omp parallel for num_threads(threads_) schedule(static)
  for (int b = 0; b < agents_; ++b) {
    if (replay_[b].size() == 0) continue;
    update_agent(b, *workspaces_[omp_get_thread_num()]);
  }
}

void DdpgAgents::update_agent(int b, Workspace& ws) {
  const int n = config_.batch_size;
  const float gamma = static_cast<float>(config_.gamma);
  replay_[b].sample(sample_rng_[b], ws.sample);
  const Minibatch& mb = ws.sample;

  // Target y = r + gamma (1 - terminal) Q'(s', mu'(s')).
  const auto next_action = actor_net_.forward(actor_target_.agent(b), mb.next_obs, ws.actor);
  ws.critic_input.topRows(obs_size_) = mb.next_obs;
  ws.critic_input.bottomRows(act_size_) = next_action;
  const auto q_next = critic_net_.forward(critic_target_.agent(b), ws.critic_input, ws.critic);
  ws.target = mb.reward + gamma * mb.not_terminal.cwiseProduct(q_next);

  // Critic: minimise the mean squared TD error.
  ws.critic_input.topRows(obs_size_) = mb.obs;
  ws.critic_input.bottomRows(act_size_) = mb.action;
  const auto q = critic_net_.forward(critic_.agent(b), ws.critic_input, ws.critic);
  ws.dq = (2.0f / n) * (q - ws.target);
  critic_net_.backward(critic_.agent(b), ws.dq, ws.critic, ws.grads_critic.agent(0), false);
  const long step = ++updates_[b];
  kernels::adam_soft_step(adam_with(config_.critic_lr, step), config_.tau, critic_.parameters(),
                          critic_.agent(b).data(), ws.grads_critic.agent(0).data(),
                          critic_m_.agent(b).data(), critic_v_.agent(b).data(),
                          critic_target_.agent(b).data());

  // Actor: ascend Q(s, mu(s)) through the updated critic.
  const auto a = actor_net_.forward(actor_.agent(b), mb.obs, ws.actor);
  ws.critic_input.bottomRows(act_size_) = a;
  critic_net_.forward(critic_.agent(b), ws.critic_input, ws.critic);
  ws.dq.setConstant(-1.0f / n);
  critic_net_.backward_input(critic_.agent(b), ws.dq, ws.critic);
  actor_net_.backward(actor_.agent(b), ws.critic.input_grad.view().bottomRows(act_size_), ws.actor,
                      ws.grads_actor.agent(0), false);
  kernels::adam_soft_step(adam_with(config_.actor_lr, step), config_.tau, actor_.parameters(),
                          actor_.agent(b).data(), ws.grads_actor.agent(0).data(),
                          actor_m_.agent(b).data(), actor_v_.agent(b).data(),
                          actor_target_.agent(b).data());
}

double DdpgAgents::update_flops() const {
  const double n = config_.batch_size;
  const double a = static_cast<double>(actor_net_.layout().forward_macs());
  const double c = static_cast<double>(critic_net_.layout().forward_macs());
  // Multiply-adds per sample: target (actor + critic forward), critic step
  // (forward, weight gradient, input gradient), actor step (actor forward,
  // critic forward, critic input gradient, actor weight and input gradients).
  // The first layers' input gradients are not formed; ignored here.
  const double macs = (a + c) + 3 * c + (a + c + c + 2 * a);
  const double params = static_cast<double>(actor_.parameters() + critic_.parameters());
  // Adam (~10 flops per parameter) and soft updates (3 per parameter).
  return 2 * macs * n + 13 * params;
}

}  // namespace isac::rl
