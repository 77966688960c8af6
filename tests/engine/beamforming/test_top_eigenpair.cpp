// The closed-form top eigenpair of 3 x 3 Hermitian matrices, and the
// refinement from a nearby vector at order 6, against Eigen's solver: random
// spectra, widely spread and nearly degenerate ones.
#include <catch2/catch.hpp>

#include <random>

#include <Eigen/Eigenvalues>

#include "engine/beamforming/top_eigenpair.hpp"
#include "engine/beamforming/warm_top_eigenpair.hpp"

using namespace isac::beamforming;

namespace {

// U diag(values) U^H with a random unitary U.
Eigen::Matrix3cd with_spectrum(std::mt19937_64& rng, const Eigen::Vector3d& values) {
  std::normal_distribution<double> n;
  Eigen::Matrix3cd g;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) g(i, j) = {n(rng), n(rng)};
  const Eigen::HouseholderQR<Eigen::Matrix3cd> qr(g);
  const Eigen::Matrix3cd u = qr.householderQ();
  return u * values.cast<std::complex<double>>().asDiagonal() * u.adjoint();
}

}  // namespace

TEST_CASE("top_eigenpair3 matches Eigen's largest eigenpair", "[beamforming]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  int closed = 0, refused = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    Eigen::Vector3d values(unit(rng), unit(rng), unit(rng));
    if (trial % 3 == 1) values[1] = values[0] + 1e-9 * unit(rng);  // a near-double eigenvalue
    if (trial % 3 == 2) values *= std::pow(10.0, 8 * unit(rng));   // scales 1e-8 .. 1e8
    const Eigen::Matrix3cd a = with_spectrum(rng, values);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3cd> eig(a);
    const double spread = eig.eigenvalues()[2] - eig.eigenvalues()[0];
    TopEigenpair pair;
    if (!top_eigenpair3(a, pair)) {
      ++refused;
      // Refused only where the top eigenvalue is (nearly) double.
      CHECK(eig.eigenvalues()[2] - eig.eigenvalues()[1] <= 1e-5 * spread);
      continue;
    }
    ++closed;
    const double scale = eig.eigenvalues().cwiseAbs().maxCoeff();
    CHECK(std::abs(pair.value - eig.eigenvalues()[2]) <= 1e-12 * scale);
    CHECK(std::abs(pair.vector.norm() - 1) <= 1e-12);
    // The residual of the eigen equation, relative to the gap that
    // determines the eigenvector.
    const double gap = eig.eigenvalues()[2] - eig.eigenvalues()[1];
    const double residual = (a * pair.vector - pair.value * pair.vector).norm();
    CHECK(residual <= 1e-10 * scale);
    const double overlap = std::abs(eig.eigenvectors().col(2).dot(pair.vector));
    CHECK(1 - overlap <= 1e-8 * scale / gap);
  }
  CHECK(closed > 2000);
  CHECK(refused > 0);
}

TEST_CASE("top_eigenpair3 refuses a multiple of the identity", "[beamforming]") {
  TopEigenpair pair;
  CHECK_FALSE(top_eigenpair3(2.5 * Eigen::Matrix3cd::Identity(), pair));
  CHECK_FALSE(top_eigenpair3(Eigen::Matrix3cd::Zero(), pair));
}

namespace {

using Matrix6 = Eigen::Matrix<std::complex<double>, 6, 6>;
using Vector6 = Eigen::Matrix<std::complex<double>, 6, 1>;

Matrix6 with_spectrum6(std::mt19937_64& rng, const Eigen::Matrix<double, 6, 1>& values) {
  std::normal_distribution<double> n;
  Matrix6 g;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) g(i, j) = {n(rng), n(rng)};
  const Eigen::HouseholderQR<Matrix6> qr(g);
  const Matrix6 u = qr.householderQ();
  return u * values.cast<std::complex<double>>().asDiagonal() * u.adjoint();
}

}  // namespace

TEST_CASE("refine_top_eigenpair finds the top pair from nearby and far starts", "[beamforming]") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::normal_distribution<double> n;
  int refined = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Eigen::Matrix<double, 6, 1> values;
    for (int i = 0; i < 6; ++i) values[i] = unit(rng);
    if (trial % 4 == 1) values *= std::pow(10.0, 8 * unit(rng));  // scales 1e-8 .. 1e8
    if (trial % 4 == 2) values = values.cwiseAbs();               // semidefinite
    const Matrix6 a = with_spectrum6(rng, values);
    const Eigen::SelfAdjointEigenSolver<Matrix6> eig(a);
    const auto& ev = eig.eigenvalues();
    const double scale = ev.cwiseAbs().maxCoeff(), gap = ev[5] - ev[4];
    // Starts: the top vector perturbed by 1e-6 .. 1, or exactly the second
    // eigenvector (whose own quotient has residual 0 and must not be taken).
    Vector6 start;
    if (trial % 5 == 4) {
      start = eig.eigenvectors().col(4);
    } else {
      Vector6 noise;
      for (int i = 0; i < 6; ++i) noise[i] = {n(rng), n(rng)};
      start = eig.eigenvectors().col(5) + std::pow(10.0, -6 * (trial % 5) / 4.0) * noise;
      start.normalize();
    }
    double value = 0;
    if (!refine_top_eigenpair(a, start, value)) continue;
    if (trial % 5 != 4) ++refined;
    CHECK(std::abs(value - ev[5]) <= 1e-6 * scale + 1e-12 * scale);
    if (gap > 1e-5 * scale) {
      CHECK(std::abs(value - ev[5]) <= 1e-12 * scale);
      CHECK((a * start - value * start).norm() <= 1e-13 * scale);
      CHECK(1 - std::abs(eig.eigenvectors().col(5).dot(start)) <= 1e-10 * scale / gap);
    }
  }
  // Of the 1600 starts near the top vector (the rest may be refused).
  CHECK(refined > 1560);
}
