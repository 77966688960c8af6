#include "rl/a2c/a2c_agent.hpp"

#include <cmath>
#include <numbers>

#include "rl/nn/adam.hpp"
#include "rl/nn/init.hpp"
#include "rl/nn/kernels.hpp"

namespace isac::rl {
namespace {

MlpLayout make_layout(int inputs, std::vector<int> hidden, int outputs, Activation act) {
  hidden.push_back(outputs);
  return MlpLayout(inputs, hidden, act, Activation::kIdentity);
}

// Scales a gradient (split over two vectors) to at most max_norm.
void clip_global_norm(double max_norm, Eigen::Map<VectorX<float>>& a,
                      Eigen::Map<VectorX<float>>* b) {
  double sq = kernels::squared_norm(static_cast<std::size_t>(a.size()), a.data());
  if (b) sq += kernels::squared_norm(static_cast<std::size_t>(b->size()), b->data());
  const double norm = std::sqrt(sq);
  if (norm <= max_norm) return;
  const double f = max_norm / (norm + 1e-6);
  kernels::scale(static_cast<std::size_t>(a.size()), f, a.data());
  if (b) kernels::scale(static_cast<std::size_t>(b->size()), f, b->data());
}

}  // namespace

Rollout::Rollout(int observation_size, int action_size, int envs, int t)
    : environments(envs),
      steps(t),
      obs(MatrixX<float>::Zero(observation_size, envs * t)),
      action(MatrixX<float>::Zero(action_size, envs * t)),
      reward(MatrixX<float>::Zero(1, envs * t)),
      done(MatrixX<float>::Zero(1, envs * t)),
      last_obs(MatrixX<float>::Zero(observation_size, envs)) {}

A2cAgent::A2cAgent(int observation_size, int action_size, const A2cConfig& config,
                   std::uint64_t seed)
    : config_((config.validate(), config)),
      act_size_(action_size),
      policy_net_(make_layout(observation_size, config.policy_hidden, action_size,
                              config.hidden_activation)),
      value_net_(make_layout(observation_size, config.value_hidden, 1, config.hidden_activation)),
      policy_store_(policy_net_.parameter_count(), 4),
      value_store_(value_net_.parameter_count(), 4),
      log_std_store_(static_cast<std::size_t>(action_size), 4),
      policy_(policy_store_.agent(0)),
      policy_grad_(policy_store_.agent(1)),
      policy_m_(policy_store_.agent(2)),
      policy_v_(policy_store_.agent(3)),
      value_(value_store_.agent(0)),
      value_grad_(value_store_.agent(1)),
      value_m_(value_store_.agent(2)),
      value_v_(value_store_.agent(3)),
      log_std_(log_std_store_.agent(0)),
      log_std_grad_(log_std_store_.agent(1)),
      log_std_m_(log_std_store_.agent(2)),
      log_std_v_(log_std_store_.agent(3)),
      act_policy_ws_(policy_net_.layout(), config.environments),
      act_value_ws_(value_net_.layout(), config.environments),
      train_policy_ws_(policy_net_.layout(), config.environments * config.rollout_steps),
      train_value_ws_(value_net_.layout(), config.environments * config.rollout_steps),
      rng_(seed, 2) {
  Rng init(seed, 0);
  // The banks start zero-filled: gradients and Adam moments need nothing more.
  // A small final policy layer starts every state near the same mean action.
  initialize_parameters<float>(policy_net_.layout(), init, policy_, 0.01);
  initialize_parameters<float>(value_net_.layout(), init, value_, 1.0);
  log_std_.setConstant(static_cast<float>(config_.log_std_init));
  const int n = config_.environments * config_.rollout_steps;
  returns_.setZero(1, n);
  advantages_.setZero(1, n);
  d_mean_.setZero(action_size, n);
  d_value_.setZero(1, n);
  bootstrap_.setZero(1, config_.environments);
}

Eigen::Map<const MatrixX<float>> A2cAgent::mean_action(const ConstMatrixRef<float>& obs) {
  return policy_net_.forward(policy_, obs, act_policy_ws_);
}

void A2cAgent::sample_actions(const ConstMatrixRef<float>& obs, MatrixRef<float> actions) {
  const auto mu = mean_action(obs);
  for (Eigen::Index j = 0; j < mu.cols(); ++j)
    for (Eigen::Index i = 0; i < mu.rows(); ++i)
      actions(i, j) = mu(i, j) + std::exp(log_std_[i]) * static_cast<float>(rng_.normal());
}

Eigen::Map<const MatrixX<float>> A2cAgent::value(const ConstMatrixRef<float>& obs) {
  return value_net_.forward(value_, obs, act_value_ws_);
}

A2cLosses A2cAgent::update(const Rollout& r) {
  const int envs = r.environments, steps = r.steps, n = envs * steps;
  const float gamma = static_cast<float>(config_.gamma);
  const float lambda = static_cast<float>(config_.gae_lambda);
  bootstrap_ = value(r.last_obs);
  const auto v = value_net_.forward(value_, r.obs, train_value_ws_);

  // GAE(lambda) advantages; lambda = 1 gives the n-step return minus V(s).
  for (int e = 0; e < envs; ++e) {
    float next_value = bootstrap_(0, e), adv = 0.0f;
    for (int t = steps - 1; t >= 0; --t) {
      const int j = t * envs + e;
      const float live = 1.0f - r.done(0, j);
      const float delta = r.reward(0, j) + gamma * live * next_value - v(0, j);
      adv = delta + gamma * lambda * live * adv;
      advantages_(0, j) = adv;
      returns_(0, j) = adv + v(0, j);
      next_value = v(0, j);
    }
  }
  if (config_.normalize_advantage && n > 1) {
    const float mean = advantages_.mean();
    const float sd = std::sqrt((advantages_.array() - mean).square().mean());
    advantages_ = ((advantages_.array() - mean) / (sd + 1e-8f)).matrix();
  }

  // Policy: L = -mean(A log pi(a|s)) - c_ent * entropy.
  A2cLosses losses;
  const auto mu = policy_net_.forward(policy_, r.obs, train_policy_ws_);
  log_std_grad_.setZero();
  double logp_adv = 0.0;
  for (int j = 0; j < n; ++j) {
    const float a = advantages_(0, j);
    for (int i = 0; i < act_size_; ++i) {
      const float inv_var = std::exp(-2.0f * log_std_[i]);
      const float diff = r.action(i, j) - mu(i, j);
      const float z2 = diff * diff * inv_var;
      logp_adv += a * (-0.5 * z2 - log_std_[i] - 0.5 * std::log(2 * std::numbers::pi));
      d_mean_(i, j) = -(a / n) * diff * inv_var;
      log_std_grad_[i] += -(a / n) * (z2 - 1.0f);
    }
  }
  losses.policy = -logp_adv / n;
  losses.entropy =
      log_std_.sum() + 0.5 * act_size_ * std::log(2 * std::numbers::pi * std::numbers::e);
  log_std_grad_.array() -= static_cast<float>(config_.entropy_coef);
  policy_net_.backward(policy_, d_mean_, train_policy_ws_, policy_grad_, false);
  clip_global_norm(config_.max_grad_norm, policy_grad_, &log_std_grad_);
  const long step = ++updates_;
  AdamSettings<float> ps;
  ps.learning_rate = static_cast<float>(config_.policy_lr);
  adam_step<float>(ps, step, policy_, policy_grad_, policy_m_, policy_v_);
  adam_step<float>(ps, step, log_std_, log_std_grad_, log_std_m_, log_std_v_);

  // Value: c_v * mean((V - R)^2).
  d_value_ = (static_cast<float>(2.0 * config_.value_coef) / n) * (v - returns_);
  losses.value = (v - returns_).squaredNorm() / n;
  value_net_.backward(value_, d_value_, train_value_ws_, value_grad_, false);
  clip_global_norm(config_.max_grad_norm, value_grad_, nullptr);
  AdamSettings<float> vs;
  vs.learning_rate = static_cast<float>(config_.value_lr);
  adam_step<float>(vs, step, value_, value_grad_, value_m_, value_v_);
  return losses;
}

}  // namespace isac::rl
