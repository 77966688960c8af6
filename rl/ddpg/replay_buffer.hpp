#pragma once
// A ring buffer of transitions, stored column-wise so that a sampled
// minibatch is gathered into preallocated matrices without allocating.
#include "rl/nn/rng.hpp"
#include "rl/nn/tensor_types.hpp"

namespace isac::rl {

class Minibatch {
 public:
  Minibatch(int observation_size, int action_size, int batch);
  int batch() const { return static_cast<int>(obs.cols()); }

  MatrixX<float> obs;           // observation_size x batch
  MatrixX<float> action;        // action_size x batch
  MatrixX<float> reward;        // 1 x batch
  MatrixX<float> next_obs;      // observation_size x batch
  MatrixX<float> not_terminal;  // 1 x batch: 0 where the transition ended the task
};

class ReplayBuffer {
 public:
  ReplayBuffer(int capacity, int observation_size, int action_size);

  void add(const ConstVectorRef<float>& obs, const ConstVectorRef<float>& action, double reward,
           const ConstVectorRef<float>& next_obs, bool terminal);
  // Uniform sampling with replacement of out.batch() stored transitions.
  void sample(Rng& rng, Minibatch& out) const;
  void clear();

  int size() const { return size_; }
  int capacity() const { return static_cast<int>(obs_.cols()); }

 private:
  MatrixX<float> obs_, action_, next_obs_;
  VectorX<float> reward_, not_terminal_;
  int next_ = 0;
  int size_ = 0;
};

}  // namespace isac::rl
