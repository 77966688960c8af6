// The small Hermitian eigen solver against matrices built from a known
// decomposition X = U diag(l) U^H (U a random unitary), and against Eigen's
// solver on random matrices: eigenvalues, the residual X V - V diag(l), the
// orthonormality of V, and the PSD projection, over every order it handles
// and spectra that stress a tridiagonal QR (clusters, exact repeats, zero
// and huge or tiny scales).
#include <complex>
#include <random>
#include <vector>

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include "solvers/conic/hermitian_eigen.hpp"
#include "solvers/conic/psd_vector.hpp"
#include "test_support.hpp"

using namespace isac::conic;

namespace {

Eigen::MatrixXcd vectors_of(const SmallHermitianEigen& eig) {
  const int n = eig.order();
  Eigen::MatrixXcd v(n, n);
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < n; ++i) v(i, k) = {eig.vector_re(i, k), eig.vector_im(i, k)};
  return v;
}

// Checks a decomposition of h against its defining properties and the
// ascending reference eigenvalues; tolerances relative to the norm of h.
void check(const Eigen::MatrixXcd& h, const Eigen::VectorXd& reference) {
  const int n = static_cast<int>(h.rows());
  SmallHermitianEigen eig;
  REQUIRE(eig.compute(hermitian_to_vector(h), n));
  const double norm = std::max(h.stableNorm(), 1e-300);
  const Eigen::MatrixXcd v = vectors_of(eig);
  Eigen::VectorXd lambda(n);
  for (int k = 0; k < n; ++k) lambda[k] = eig.value(k);
  for (int k = 0; k + 1 < n; ++k) CHECK(lambda[k] <= lambda[k + 1]);
  CHECK((lambda - reference).stableNorm() <= 1e-13 * norm);
  CHECK((h * v - v * lambda.asDiagonal()).stableNorm() <= 1e-13 * norm);
  CHECK((v.adjoint() * v - Eigen::MatrixXcd::Identity(n, n)).stableNorm() <= 1e-13);
  // The projection from the decomposition against the one from the reference.
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> ref(h);
  const Eigen::MatrixXcd plus = ref.eigenvectors() * ref.eigenvalues().cwiseMax(0.0).asDiagonal() *
                                ref.eigenvectors().adjoint();
  const Eigen::VectorXd z = hermitian_to_vector(h);
  Eigen::VectorXd projected(z.size());
  eig.project_rows(z, projected);
  CHECK((projected - hermitian_to_vector(plus)).stableNorm() <= 1e-12 * norm);
  // In place, as the cone projection calls it.
  Eigen::VectorXd in_place = z;
  eig.project_rows(in_place, in_place);
  CHECK((in_place - projected).stableNorm() == 0.0);
  // The projection without the whole decomposition where one eigenvalue has
  // its sign alone, in place too.
  SmallHermitianEigen partial;
  Eigen::VectorXd direct = z;
  REQUIRE(partial.project(direct, n, direct));
  CHECK((direct - hermitian_to_vector(plus)).stableNorm() <= 1e-12 * norm);
  const int negatives = static_cast<int>((reference.array() < 0.0).count());
  const bool separated = n < 2 || (reference[1] - reference[0] > 1e-6 * norm &&
                                   reference[n - 1] - reference[n - 2] > 1e-6 * norm);
  if ((negatives <= 1 || negatives >= n - 1) && separated) CHECK(partial.partial());
}

}  // namespace

TEST_CASE("small Hermitian eigen: known spectra at every order", "[conic][hermitian_eigen]") {
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  for (int n = 1; n <= SmallHermitianEigen::kMaxOrder; ++n) {
    std::vector<Eigen::VectorXd> spectra;
    Eigen::VectorXd l(n);
    for (int i = 0; i < n; ++i) l[i] = g(rng);
    spectra.push_back(l);
    l.setZero();
    l[n - 1] = 3.0;  // rank one, the beamforming optimum's shape
    spectra.push_back(l);
    for (int i = 0; i < n; ++i) l[i] = -1.0 - g(rng) * g(rng);  // one sign alone, either way
    l[0] = 2.0;
    spectra.push_back(l);
    spectra.push_back(-l);
    l.setConstant(-1.0);  // one positive eigenvalue next to a repeated negative one
    l[0] = 1e-9;
    spectra.push_back(l);
    l.setConstant(-2.0);  // scalar: already diagonal in any basis
    spectra.push_back(l);
    for (int i = 0; i < n; ++i) l[i] = (i % 2 ? 1.0 : -1.0) * (1.0 + 1e-9 * i);  // two clusters
    spectra.push_back(l);
    for (int i = 0; i < n; ++i) l[i] = std::pow(10.0, -8.0 + 16.0 * i / std::max(n - 1, 1));
    spectra.push_back(l);
    spectra.push_back(Eigen::VectorXd::Zero(n));
    for (const double scale : {1.0, 1e-200, 1e200}) {
      for (const Eigen::VectorXd& spectrum : spectra) {
        const Eigen::MatrixXcd u = test::random_unitary(n, rng);
        Eigen::MatrixXcd h = u * (scale * spectrum).asDiagonal() * u.adjoint();
        h = 0.5 * (h + h.adjoint()).eval();
        Eigen::VectorXd sorted = scale * spectrum;
        std::sort(sorted.data(), sorted.data() + n);
        INFO("order " << n << " scale " << scale << " spectrum " << spectrum.transpose());
        check(h, sorted);
      }
    }
  }
}

TEST_CASE("small Hermitian eigen: random and structured matrices against Eigen",
          "[conic][hermitian_eigen]") {
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  for (int n = 1; n <= SmallHermitianEigen::kMaxOrder; ++n) {
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::MatrixXcd m =
          Eigen::MatrixXcd::NullaryExpr(n, n, [&] { return std::complex<double>(g(rng), g(rng)); });
      if (trial % 4 == 1) m = m.real().cast<std::complex<double>>();           // real symmetric
      if (trial % 4 == 2) m.triangularView<Eigen::StrictlyLower>().setZero();  // diagonal-heavy
      if (trial % 4 == 3) m = m.diagonal().asDiagonal();                       // diagonal
      const Eigen::MatrixXcd h = 0.5 * (m + m.adjoint());
      INFO("order " << n << " trial " << trial);
      check(h, Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>(h).eigenvalues());
    }
  }
}
