#pragma once
// Helpers shared by the conic tests: random strictly feasible instances and a
// runner for the reference solver CSDP (/usr/bin/csdp).
#include <random>
#include <string>

#include "solvers/conic/problem.hpp"
#include "solvers/conic/sdpa_format.hpp"

namespace isac::conic::test {

struct CsdpResult {
  int exit_code = -1;
  double primal_objective = 0.0;  // CSDP's primal, tr(F0 Y): the SDPA (D) value
  bool has_objective = false;
};

// Writes the problem to a temporary .dat-s with our writer and runs csdp on
// it. A missing csdp is a test failure (scripts/install-deps.sh installs it).
CsdpResult run_csdp(const SdpaProblem& problem, const std::string& tag);

// A random SDPA problem over these blocks with strictly feasible (P) and (D),
// so that the optimum is attained with zero gap.
SdpaProblem random_feasible_sdpa(const std::vector<int>& blocks, int m, std::mt19937& rng);

// A random Hermitian n x n matrix: N(0,1) diagonal, CN entries above it.
Eigen::MatrixXcd random_hermitian(int n, std::mt19937& rng, std::normal_distribution<double>& g);

// A random n x n unitary (the Q of a complex Gaussian matrix).
Eigen::MatrixXcd random_unitary(int n, std::mt19937& rng);

// The cone rows of a Hermitian block (layout of cones.hpp).
Eigen::VectorXd pack_hermitian(const Eigen::MatrixXcd& h);

// As random_feasible_sdpa, but every block of order 2n is the real embedding
// [[A, -B], [B, A]] of a Hermitian matrix in every F_i.
SdpaProblem random_feasible_embedded_sdpa(const std::vector<int>& orders, int m, std::mt19937& rng);

// A random strictly feasible cone program over nonnegative and second-order
// cones, and the same problem as an SDPA problem (each cone as an arrow matrix).
struct SocpPair {
  ConicProblem conic;
  SdpaProblem sdpa;
};
SocpPair random_feasible_socp(int nonneg, const std::vector<int>& soc, int n, std::mt19937& rng);

// |a - b| / max(1, |b|)
double relative_error(double a, double b);

}  // namespace isac::conic::test
