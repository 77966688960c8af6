// Built into the isac_rl_kernels shared object with the host's instruction
// set and hidden visibility; see rl/CMakeLists.txt for why.
#include "rl/nn/kernels.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace isac::rl::kernels {
namespace {

template <class S>
using Mat = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
template <class S>
using Vec = Eigen::Matrix<S, Eigen::Dynamic, 1>;

template <class S>
void forward_impl(const S* w, const S* b, int outputs, int inputs, const S* x, int batch,
                  Activation act, S* y) {
  Eigen::Map<const Mat<S>> W(w, outputs, inputs);
  Eigen::Map<const Vec<S>> B(b, outputs);
  Eigen::Map<const Mat<S>> X(x, inputs, batch);
  Eigen::Map<Mat<S>> Y(y, outputs, batch);
  Y.noalias() = W * X;
  Y.colwise() += B;
  switch (act) {
    case Activation::kIdentity:
      break;
    case Activation::kRelu:
      Y = Y.cwiseMax(S(0));
      break;
    case Activation::kTanh:
      Y = Y.array().tanh().matrix();
      break;
  }
}

template <class S>
void backward_impl(const S* w, int outputs, int inputs, const S* x, const S* y, int batch,
                   Activation act, S* delta, S* dw, S* db, S* dx) {
  Eigen::Map<const Mat<S>> W(w, outputs, inputs);
  Eigen::Map<const Mat<S>> X(x, inputs, batch);
  Eigen::Map<const Mat<S>> Y(y, outputs, batch);
  Eigen::Map<Mat<S>> D(delta, outputs, batch);
  switch (act) {
    case Activation::kIdentity:
      break;
    case Activation::kRelu:
      D.array() *= (Y.array() > S(0)).template cast<S>();
      break;
    case Activation::kTanh:
      D.array() *= S(1) - Y.array().square();
      break;
  }
  if (dw != nullptr) {
    Eigen::Map<Mat<S>>(dw, outputs, inputs).noalias() = D * X.transpose();
    Eigen::Map<Vec<S>>(db, outputs).noalias() = D.rowwise().sum();
  }
  if (dx != nullptr) Eigen::Map<Mat<S>>(dx, inputs, batch).noalias() = W.transpose() * D;
}

template <class S>
void adam_impl(const AdamCoefficients& c, std::size_t n, S* params, const S* grads, S* m, S* v) {
  const auto size = static_cast<Eigen::Index>(n);
  Eigen::Map<Vec<S>> P(params, size), M(m, size), V(v, size);
  Eigen::Map<const Vec<S>> G(grads, size);
  const S b1 = static_cast<S>(c.beta1), b2 = static_cast<S>(c.beta2);
  M = b1 * M + (S(1) - b1) * G;
  V = b2 * V + (S(1) - b2) * G.cwiseAbs2();
  // Both bias corrections folded into the step size and epsilon: the same
  // update as Kingma & Ba's algorithm in a single pass.
  const double c1 = 1.0 - std::pow(c.beta1, double(c.step));
  const double c2 = 1.0 - std::pow(c.beta2, double(c.step));
  const S alpha = static_cast<S>(c.learning_rate * std::sqrt(c2) / c1);
  const S eps = static_cast<S>(c.epsilon * std::sqrt(c2));
  P.array() -= alpha * M.array() / (V.array().sqrt() + eps);
}

// Blocks small enough that the four streams of one block stay in L1 between
// the Adam step and the soft update.
constexpr std::size_t kFusedBlock = 1024;

}  // namespace

void adam_soft_step(const AdamCoefficients& c, double tau, std::size_t n, float* params,
                    const float* grads, float* m, float* v, float* target) {
  const float t = static_cast<float>(tau);
  for (std::size_t i = 0; i < n; i += kFusedBlock) {
    const std::size_t len = std::min(kFusedBlock, n - i);
    adam_impl(c, len, params + i, grads + i, m + i, v + i);
    Eigen::Map<Vec<float>> T(target + i, static_cast<Eigen::Index>(len));
    T = (1.0f - t) * T +
        t * Eigen::Map<const Vec<float>>(params + i, static_cast<Eigen::Index>(len));
  }
}

void dense_forward(const float* w, const float* b, int outputs, int inputs, const float* x,
                   int batch, Activation act, float* y) {
  forward_impl(w, b, outputs, inputs, x, batch, act, y);
}
void dense_forward(const double* w, const double* b, int outputs, int inputs, const double* x,
                   int batch, Activation act, double* y) {
  forward_impl(w, b, outputs, inputs, x, batch, act, y);
}
void dense_backward(const float* w, int outputs, int inputs, const float* x, const float* y,
                    int batch, Activation act, float* delta, float* dw, float* db, float* dx) {
  backward_impl(w, outputs, inputs, x, y, batch, act, delta, dw, db, dx);
}
void dense_backward(const double* w, int outputs, int inputs, const double* x, const double* y,
                    int batch, Activation act, double* delta, double* dw, double* db, double* dx) {
  backward_impl(w, outputs, inputs, x, y, batch, act, delta, dw, db, dx);
}
void adam_step(const AdamCoefficients& c, std::size_t n, float* params, const float* grads,
               float* m, float* v) {
  adam_impl(c, n, params, grads, m, v);
}
void adam_step(const AdamCoefficients& c, std::size_t n, double* params, const double* grads,
               double* m, double* v) {
  adam_impl(c, n, params, grads, m, v);
}

void soft_update(double tau, std::size_t n, const float* source, float* target) {
  const auto size = static_cast<Eigen::Index>(n);
  Eigen::Map<Vec<float>> T(target, size);
  const float t = static_cast<float>(tau);
  T = (1.0f - t) * T + t * Eigen::Map<const Vec<float>>(source, size);
}

double squared_norm(std::size_t n, const float* x) {
  return static_cast<double>(Eigen::Map<const Vec<float>>(x, static_cast<Eigen::Index>(n))
                                 .template cast<double>()
                                 .squaredNorm());
}

void scale(std::size_t n, double factor, float* x) {
  Eigen::Map<Vec<float>>(x, static_cast<Eigen::Index>(n)) *= static_cast<float>(factor);
}

}  // namespace isac::rl::kernels
