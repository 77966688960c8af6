// Gradient checks: every layer's backward pass against central finite
// differences of a scalar loss L = sum(R .* y), in double precision.
#include <catch2/catch.hpp>
#include <cmath>

#include "rl/nn/init.hpp"
#include "rl/nn/mlp.hpp"

using isac::rl::Activation;
using isac::rl::MatrixX;
using isac::rl::Mlp;
using isac::rl::MlpLayout;
using isac::rl::MlpWorkspace;
using isac::rl::Rng;
using isac::rl::VectorX;

namespace {

MatrixX<double> random_matrix(Rng& rng, int rows, int cols) {
  MatrixX<double> m(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) m(i, j) = rng.normal();
  return m;
}

double loss(const Mlp<double>& net, const VectorX<double>& p, const MatrixX<double>& x,
            const MatrixX<double>& r, MlpWorkspace<double>& ws) {
  return (net.forward(p, x, ws).array() * r.array()).sum();
}

// Relative error with a floor so that near-zero entries are compared absolutely.
double relative_error(double a, double b) {
  return std::abs(a - b) / std::max(1.0, std::max(std::abs(a), std::abs(b)));
}

void check_network(const MlpLayout& layout, std::uint64_t seed) {
  Rng rng(seed);
  const int batch = 5;
  Mlp<double> net(layout);
  VectorX<double> p(layout.parameter_count());
  isac::rl::initialize_parameters<double>(layout, rng, p);
  // Non-zero biases so that every bias gradient is exercised.
  for (const auto& l : layout.layers())
    for (int i = 0; i < l.outputs; ++i) p[l.bias_offset + i] = 0.1 * rng.normal();
  const MatrixX<double> x = random_matrix(rng, layout.inputs(), batch);
  const MatrixX<double> r = random_matrix(rng, layout.outputs(), batch);
  MlpWorkspace<double> ws(layout, batch);

  VectorX<double> g(p.size());
  net.forward(p, x, ws);
  net.backward(p, r, ws, g, true);
  const MatrixX<double> dx = ws.input_grad.view();

  const double h = 1e-6;
  double worst = 0;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    VectorX<double> q = p;
    q[i] += h;
    const double up = loss(net, q, x, r, ws);
    q[i] -= 2 * h;
    const double down = loss(net, q, x, r, ws);
    worst = std::max(worst, relative_error((up - down) / (2 * h), g[i]));
  }
  CHECK(worst < 1e-6);

  double worst_x = 0;
  for (int j = 0; j < batch; ++j)
    for (int i = 0; i < layout.inputs(); ++i) {
      MatrixX<double> y = x;
      y(i, j) += h;
      const double up = loss(net, p, y, r, ws);
      y(i, j) -= 2 * h;
      const double down = loss(net, p, y, r, ws);
      worst_x = std::max(worst_x, relative_error((up - down) / (2 * h), dx(i, j)));
    }
  CHECK(worst_x < 1e-6);

  // backward_input must agree with the full backward pass.
  net.forward(p, x, ws);
  net.backward_input(p, r, ws);
  CHECK((ws.input_grad.view() - dx).cwiseAbs().maxCoeff() < 1e-12);
}

}  // namespace

TEST_CASE("single dense layer gradients match finite differences for every activation") {
  for (Activation a : {Activation::kIdentity, Activation::kRelu, Activation::kTanh}) {
    INFO("activation " << isac::rl::to_string(a));
    check_network(MlpLayout(4, {3}, a, a), 11);
  }
}

TEST_CASE("MLP gradients match finite differences (relu hidden, tanh and identity outputs)") {
  check_network(MlpLayout(6, {8, 7, 3}, Activation::kRelu, Activation::kTanh), 12);
  check_network(MlpLayout(5, {9, 6, 1}, Activation::kRelu, Activation::kIdentity), 13);
  check_network(MlpLayout(3, {4, 2}, Activation::kTanh, Activation::kIdentity), 14);
}

TEST_CASE("float and double networks agree on the forward pass") {
  const MlpLayout layout(7, {16, 16, 2}, Activation::kRelu, Activation::kTanh);
  Rng rng(3);
  VectorX<double> p(layout.parameter_count());
  isac::rl::initialize_parameters<double>(layout, rng, p);
  const MatrixX<double> x = random_matrix(rng, 7, 4);
  MlpWorkspace<double> wd(layout, 4);
  MlpWorkspace<float> wf(layout, 4);
  const MatrixX<double> yd = Mlp<double>(layout).forward(p, x, wd);
  const VectorX<float> pf = p.cast<float>();
  const MatrixX<float> xf = x.cast<float>();
  const MatrixX<float> yf = Mlp<float>(layout).forward(pf, xf, wf);
  CHECK((yf.cast<double>() - yd).cwiseAbs().maxCoeff() < 1e-5);
}

TEST_CASE("He and Xavier initialisation have the stated variance and zero biases") {
  const MlpLayout layout(200, {300, 100}, Activation::kRelu, Activation::kTanh);
  Rng rng(5);
  VectorX<double> p(layout.parameter_count());
  isac::rl::initialize_parameters<double>(layout, rng, p);
  const auto& l0 = layout.layers()[0];
  const auto& l1 = layout.layers()[1];
  const auto w0 = p.segment(l0.weight_offset, l0.inputs * l0.outputs);
  const auto w1 = p.segment(l1.weight_offset, l1.inputs * l1.outputs);
  // Uniform(-a, a) has variance a^2/3: He gives 2/fan_in, Xavier 2/(fan_in+fan_out).
  CHECK(w0.squaredNorm() / w0.size() == Approx(2.0 / 200).epsilon(0.02));
  CHECK(w1.squaredNorm() / w1.size() == Approx(2.0 / 400).epsilon(0.02));
  CHECK(p.segment(l0.bias_offset, l0.outputs).cwiseAbs().maxCoeff() == 0.0);
}
