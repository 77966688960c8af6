// Microbenchmark of the real symmetric PSD projection (project_psd) at the
// orders SDPLIB and exported SDPA problems use below the LAPACK threshold:
// nanoseconds per call, next to the peer in the same run, Eigen's dynamic-size
// SelfAdjointEigenSolver decomposing the same matrices (eigenvalues and
// eigenvectors, no rebuild).
//
//   build/bench_psd [CALLS] [ROUNDS]   defaults 100000 (scaled down with the order), 5
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include <Eigen/Eigenvalues>

#include "solvers/conic/cones.hpp"
#include "solvers/conic/psd_vector.hpp"

namespace {

using namespace isac::conic;
using Clock = std::chrono::steady_clock;

// Random symmetric matrices with mixed-sign spectra (the projection is never
// trivial), and their packed rows.
struct Inputs {
  std::vector<Eigen::MatrixXd> matrices;
  std::vector<Eigen::VectorXd> packed;
};

Inputs inputs(int n, int count, std::mt19937& rng) {
  std::normal_distribution<double> g;
  Inputs in;
  for (int c = 0; c < count; ++c) {
    const Eigen::MatrixXd m = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return g(rng); });
    const Eigen::MatrixXd s = 0.5 * (m + m.transpose());
    Eigen::VectorXd v(psd_rows(n));
    matrix_to_svec(s, n, v);
    in.matrices.push_back(s);
    in.packed.push_back(v);
  }
  return in;
}

double ns_per_call(int calls, const auto& body) {
  const auto start = Clock::now();
  for (int c = 0; c < calls; ++c) body(c);
  return std::chrono::duration<double, std::nano>(Clock::now() - start).count() / calls;
}

// Best of `rounds` alternating rounds on each side: on a shared machine the
// fastest round is the one least disturbed by other processes.
void bench(int n, int calls, int rounds, std::mt19937& rng) {
  const int distinct = 1000;
  const Inputs in = inputs(n, distinct, rng);
  ConeSpec cone;
  cone.psd = {n};
  ConeWorkspace work(cone);
  Eigen::VectorXd z(psd_rows(n));
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(n);
  double sink = 0.0, ours = 1e300, eigen = 1e300;
  for (int r = 0; r < rounds; ++r) {
    ours = std::min(ours, ns_per_call(calls, [&](int c) {
                      z = in.packed[c % distinct];
                      project_psd(z, n, work);
                      sink += z[0];
                    }));
    eigen = std::min(eigen, ns_per_call(calls, [&](int c) {
                       eig.compute(in.matrices[c % distinct]);
                       sink += eig.eigenvalues()[0];
                     }));
  }
  std::printf(
      "order %2d: project_psd %6.0f ns/call, Eigen's dynamic solver alone %6.0f ns/call, "
      "ratio %.2f (%g)\n",
      n, ours, eigen, eigen / ours, sink);
}

}  // namespace

int main(int argc, char** argv) {
  const int calls = argc > 1 ? std::atoi(argv[1]) : 100000;
  const int rounds = argc > 2 ? std::atoi(argv[2]) : 5;
  std::mt19937 rng(7);
  for (int n : {3, 4, 5, 6, 7, 8, 10, 12, 16, 19}) bench(n, calls * 9 / (n * n), rounds, rng);
  return 0;
}
