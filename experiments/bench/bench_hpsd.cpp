// Microbenchmark of the Hermitian PSD projections of the beamforming block
// orders: nanoseconds per project_hpsd call, next to two eigen solvers alone:
// Eigen's of the same fixed size (what the 3x3 path used before its closed
// form) and SmallHermitianEigen (what orders 4 and up use).
//
//   build/bench_hpsd [CALLS]
#include <chrono>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include <Eigen/Eigenvalues>

#include "solvers/conic/cones.hpp"
#include "solvers/conic/hermitian_eigen.hpp"
#include "solvers/conic/psd_vector.hpp"

namespace {

using namespace isac::conic;
using Clock = std::chrono::steady_clock;

// Random Hermitian matrices (mixed-sign spectra: the projection is never
// trivial).
template <int N>
std::vector<Eigen::Matrix<std::complex<double>, N, N>> matrices(int count, std::mt19937& rng) {
  std::normal_distribution<double> g;
  std::vector<Eigen::Matrix<std::complex<double>, N, N>> out(count);
  for (auto& h : out) {
    const Eigen::Matrix<std::complex<double>, N, N> m =
        Eigen::Matrix<std::complex<double>, N, N>::NullaryExpr(
            [&] { return std::complex<double>(g(rng), g(rng)); });
    h = 0.5 * (m + m.adjoint());
  }
  return out;
}

template <int N>
void bench(int calls, std::mt19937& rng) {
  const int distinct = 1000;
  const auto hs = matrices<N>(distinct, rng);
  std::vector<Eigen::VectorXd> packed;
  for (const auto& h : hs) packed.push_back(hermitian_to_vector(h));
  Eigen::VectorXd z(N * N);
  double sink = 0.0;
  auto start = Clock::now();
  for (int c = 0; c < calls; ++c) {
    z = packed[c % distinct];
    project_hpsd(z, N);
    sink += z[0];
  }
  const double ours = std::chrono::duration<double, std::nano>(Clock::now() - start).count();
  start = Clock::now();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<std::complex<double>, N, N>> eig;
  for (int c = 0; c < calls; ++c) {
    eig.compute(hs[c % distinct]);
    sink += eig.eigenvalues()[0];
  }
  const double eigen = std::chrono::duration<double, std::nano>(Clock::now() - start).count();
  start = Clock::now();
  SmallHermitianEigen small;
  for (int c = 0; c < calls; ++c) {
    small.compute(packed[c % distinct], N);
    sink += small.value(0);
  }
  const double ours_alone = std::chrono::duration<double, std::nano>(Clock::now() - start).count();
  std::printf(
      "order %d: project_hpsd %.0f ns/call; eigen solvers alone: Eigen's %.0f ns/call, "
      "SmallHermitianEigen %.0f ns/call, ratio %.2f (%g)\n",
      N, ours / calls, eigen / calls, ours_alone / calls, eigen / ours_alone, sink);
}

}  // namespace

int main(int argc, char** argv) {
  const int calls = argc > 1 ? std::atoi(argv[1]) : 200000;
  std::mt19937 rng(7);
  bench<2>(calls, rng);
  bench<3>(calls, rng);
  bench<4>(calls / 4, rng);
  bench<8>(calls / 10, rng);
  bench<16>(calls / 50, rng);
  return 0;
}
