#include "rl/ddpg/replay_buffer.hpp"

#include <stdexcept>

namespace isac::rl {

Minibatch::Minibatch(int observation_size, int action_size, int batch)
    : obs(MatrixX<float>::Zero(observation_size, batch)),
      action(MatrixX<float>::Zero(action_size, batch)),
      reward(MatrixX<float>::Zero(1, batch)),
      next_obs(MatrixX<float>::Zero(observation_size, batch)),
      not_terminal(MatrixX<float>::Ones(1, batch)) {}

ReplayBuffer::ReplayBuffer(int capacity, int observation_size, int action_size) {
  if (capacity <= 0) throw std::invalid_argument("replay buffer: capacity must be positive");
  obs_.setZero(observation_size, capacity);
  action_.setZero(action_size, capacity);
  next_obs_.setZero(observation_size, capacity);
  reward_.setZero(capacity);
  not_terminal_.setZero(capacity);
}

void ReplayBuffer::add(const ConstVectorRef<float>& obs, const ConstVectorRef<float>& action,
                       double reward, const ConstVectorRef<float>& next_obs, bool terminal) {
  if (obs.size() != obs_.rows() || next_obs.size() != obs_.rows() ||
      action.size() != action_.rows())
    throw std::invalid_argument("replay buffer: transition has the wrong size");
  obs_.col(next_) = obs;
  action_.col(next_) = action;
  next_obs_.col(next_) = next_obs;
  reward_[next_] = static_cast<float>(reward);
  not_terminal_[next_] = terminal ? 0.0f : 1.0f;
  next_ = (next_ + 1) % capacity();
  if (size_ < capacity()) ++size_;
}

void ReplayBuffer::sample(Rng& rng, Minibatch& out) const {
  if (size_ == 0) throw std::logic_error("replay buffer: sampling from an empty buffer");
  for (int j = 0; j < out.batch(); ++j) {
    const auto i = static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(size_)));
    out.obs.col(j) = obs_.col(i);
    out.action.col(j) = action_.col(i);
    out.next_obs.col(j) = next_obs_.col(i);
    out.reward(0, j) = reward_[i];
    out.not_terminal(0, j) = not_terminal_[i];
  }
}

void ReplayBuffer::clear() {
  next_ = 0;
  size_ = 0;
}

}  // namespace isac::rl
