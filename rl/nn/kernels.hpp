#pragma once
// The arithmetic of training, on raw column-major buffers: dense layer
// forward/backward (one GEMM per pass over a minibatch), Adam and soft target
// updates. These are the only functions that run in the update loop's inner
// part, so they are compiled separately for the host's vector units (see
// rl/CMakeLists.txt); the raw-pointer interface means no Eigen object ever
// crosses between code built for different instruction sets.
#include <cstddef>

#include "rl/nn/activation.hpp"

#define ISAC_RL_KERNEL_API __attribute__((visibility("default")))

namespace isac::rl::kernels {

// y = act(W x + b): W outputs x inputs, x inputs x batch, y outputs x batch.
ISAC_RL_KERNEL_API void dense_forward(const float* w, const float* b, int outputs, int inputs,
                                      const float* x, int batch, Activation act, float* y);
ISAC_RL_KERNEL_API void dense_forward(const double* w, const double* b, int outputs, int inputs,
                                      const double* x, int batch, Activation act, double* y);

// delta holds dL/dy on entry and dL/dz (z = W x + b) on exit. dw (outputs x
// inputs) and db (outputs) receive the parameter gradient unless dw is null;
// dx (inputs x batch) receives dL/dx unless null.
ISAC_RL_KERNEL_API void dense_backward(const float* w, int outputs, int inputs, const float* x,
                                       const float* y, int batch, Activation act, float* delta,
                                       float* dw, float* db, float* dx);
ISAC_RL_KERNEL_API void dense_backward(const double* w, int outputs, int inputs, const double* x,
                                       const double* y, int batch, Activation act, double* delta,
                                       double* dw, double* db, double* dx);

struct AdamCoefficients {
  double learning_rate, beta1, beta2, epsilon;
  long step;  // 1 for the first update
};
ISAC_RL_KERNEL_API void adam_step(const AdamCoefficients& c, std::size_t n, float* params,
                                  const float* grads, float* m, float* v);
ISAC_RL_KERNEL_API void adam_step(const AdamCoefficients& c, std::size_t n, double* params,
                                  const double* grads, double* m, double* v);

// Adam step on params followed by target <- (1 - tau) target + tau params,
// in one pass over memory (the DDPG update's last touch of each network).
ISAC_RL_KERNEL_API void adam_soft_step(const AdamCoefficients& c, double tau, std::size_t n,
                                       float* params, const float* grads, float* m, float* v,
                                       float* target);

// target <- (1 - tau) target + tau source
ISAC_RL_KERNEL_API void soft_update(double tau, std::size_t n, const float* source, float* target);

// Sum of squares of n entries (for global-norm gradient clipping).
ISAC_RL_KERNEL_API double squared_norm(std::size_t n, const float* x);
ISAC_RL_KERNEL_API void scale(std::size_t n, double factor, float* x);

}  // namespace isac::rl::kernels
