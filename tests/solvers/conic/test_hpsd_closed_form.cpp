// The closed-form Hermitian projections of order 2 and 3 against matrices
// built from a known eigen decomposition X = U diag(l) U^H (U a random
// unitary from a QR factorisation), whose projection U diag(max(l, 0)) U^H
// needs no eigen solver at all. The spectra are chosen to break a cubic
// formula: rank one, clustered, sign-split pairs near zero, all negative,
// scalar, zero, and widely spread magnitudes.
#include <complex>
#include <random>
#include <vector>

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include "solvers/conic/cones.hpp"
#include "solvers/conic/hpsd_closed_form.hpp"
#include "solvers/conic/psd_vector.hpp"
#include "test_support.hpp"

using namespace isac::conic;

namespace {

struct Case {
  Eigen::MatrixXcd x;
  Eigen::MatrixXcd projection;
};

Case make_case(const Eigen::VectorXd& lambda, std::mt19937& rng) {
  const auto n = static_cast<int>(lambda.size());
  const Eigen::MatrixXcd u = test::random_unitary(n, rng);
  Case c;
  c.x = u * lambda.cast<std::complex<double>>().asDiagonal() * u.adjoint();
  c.x = (0.5 * (c.x + c.x.adjoint())).eval();
  c.projection = u * lambda.cwiseMax(0.0).cast<std::complex<double>>().asDiagonal() * u.adjoint();
  return c;
}

// Spectra of order 3 that stress the cubic, each also scaled and negated.
std::vector<Eigen::Vector3d> adversarial_spectra() {
  std::vector<Eigen::Vector3d> base = {
      {5.0, 0.0, 0.0},           {1.0, 1.0, -2.0},          {1.0, 1.0 + 1e-12, -2.0},
      {-1.0, -1.0 - 1e-10, 3.0}, {1e-9, -1e-9, 1.0},        {1e-13, -1e-13, 2.0},
      {1e-15, 1.0, 2.0},         {-1e-15, 1.0, 2.0},        {1e-8, -1e-8, 1e-8},
      {-1.0, -2.0, -3.0},        {1.0, 2.0, 3.0},           {2.0, 2.0, 2.0},
      {0.0, 0.0, 0.0},           {1e8, -1.0, 1e-8},         {1e8, 1e8, -1e-6},
      {1e-6, 1e8, 1e8},          {1.0, -1.0, 0.0},          {3.0, 1e-7, -1e-7},
      {1e-300, -1e-300, 1e-300}, {1e-110, -2e-110, 3e-110}, {4.0, 4.0 - 1e-15, -1e-14}};
  std::vector<Eigen::Vector3d> spectra;
  for (const auto& l : base)
    for (double factor : {1.0, -1.0, 1e-6, 1e6}) spectra.push_back(factor * l);
  return spectra;
}

void check_projection(const Case& c, Eigen::VectorXd z) {
  const auto n = static_cast<int>(c.x.rows());
  project_hpsd(z, n);
  const Eigen::VectorXd expected = test::pack_hermitian(c.projection);
  // Rounding of X itself is ~eps ||X||; the closed form promises 1e-11
  // ||X||, and on these spectra it either does far better or declines.
  const double scale = c.x.norm();
  INFO("X =\n" << c.x << "\nexpected\n" << c.projection);
  CHECK((z - expected).norm() <= 1e-13 * scale + 1e-300);
}

}  // namespace

TEST_CASE("3x3 Hermitian projection matches the known decomposition on hostile spectra",
          "[cones][hpsd]") {
  std::mt19937 rng(31);
  for (const Eigen::Vector3d& l : adversarial_spectra())
    for (int rotation = 0; rotation < 3; ++rotation) {
      const Case c = make_case(l, rng);
      check_projection(c, test::pack_hermitian(c.x));
    }
}

TEST_CASE("3x3 Hermitian projection of diagonal and block-diagonal matrices", "[cones][hpsd]") {
  // No rotation: the off-diagonal entries are exactly zero, so the cross
  // products of the eigenvector step have exact zeros to avoid.
  for (const Eigen::Vector3d& l : adversarial_spectra()) {
    Case c;
    c.x = l.cast<std::complex<double>>().asDiagonal();
    c.projection = l.cwiseMax(0.0).cast<std::complex<double>>().asDiagonal();
    check_projection(c, test::pack_hermitian(c.x));
  }
  Case block;
  block.x = Eigen::Matrix3cd::Zero();
  block.x(0, 0) = 1.0;
  block.x(1, 1) = block.x(2, 2) = 0.5;
  block.x(2, 1) = std::complex<double>(0.0, 1.5);
  block.x(1, 2) = std::conj(block.x(2, 1));
  // The (1, 2) block has eigenvalues 2 and -1, eigenvectors (1, i)/sqrt2 and
  // (1, -i)/sqrt2: X+ = X + w w^H with w the second.
  Eigen::Vector3cd w(0.0, 1.0 / kSqrt2, std::complex<double>(0.0, -1.0 / kSqrt2));
  block.projection = block.x + w * w.adjoint();
  check_projection(block, test::pack_hermitian(block.x));
}

TEST_CASE("3x3 closed form serves random matrices and declines only uncertain signs",
          "[cones][hpsd]") {
  std::mt19937 rng(37);
  std::normal_distribution<double> g;
  int served = 0;
  const int trials = 2000;
  for (int t = 0; t < trials; ++t) {
    const Eigen::Vector3d l(g(rng), g(rng), g(rng));
    const Case c = make_case(l, rng);
    Eigen::VectorXd z = test::pack_hermitian(c.x);
    if (project_hpsd3_closed(z)) {
      ++served;
      CHECK((z - test::pack_hermitian(c.projection)).norm() <= 1e-13 * c.x.norm());
    }
  }
  CHECK(served >= trials - 5);
  // A sign-split pair well above that level, as the beamforming iterates
  // have (spectrum taken from one): served, and within the promised 1e-11.
  for (int t = 0; t < 20; ++t) {
    const Case near = make_case(Eigen::Vector3d(-9.747e-4, 6.451e-4, 3.541e-1), rng);
    Eigen::VectorXd w = test::pack_hermitian(near.x);
    REQUIRE(project_hpsd3_closed(w));
    CHECK((w - test::pack_hermitian(near.projection)).norm() <= 1e-11 * near.x.norm());
  }
  // A sign-split pair at 1e-9 next to an eigenvalue of 1: the cubic cannot
  // resolve the pair (its error is ~sqrt(eps)), so the closed form declines.
  const Case split = make_case(Eigen::Vector3d(1.0, 1e-9, -1e-9), rng);
  Eigen::VectorXd z = test::pack_hermitian(split.x);
  CHECK_FALSE(project_hpsd3_closed(z));
  CHECK(z == test::pack_hermitian(split.x));
}

TEST_CASE("2x2 Hermitian closed form on the known decomposition", "[cones][hpsd]") {
  std::mt19937 rng(41);
  const std::vector<Eigen::Vector2d> spectra = {{3.0, -1.0}, {-3.0, -1.0},  {3.0, 1.0},
                                                {0.0, 0.0},  {1e-12, -1.0}, {1e8, -1e-8},
                                                {2.0, 2.0},  {-2.0, -2.0}};
  for (const Eigen::Vector2d& l : spectra) {
    const Case c = make_case(l, rng);
    check_projection(c, test::pack_hermitian(c.x));
  }
}

TEST_CASE("Hermitian projections of every order agree with Moreau's decomposition",
          "[cones][hpsd]") {
  std::mt19937 rng(43);
  std::normal_distribution<double> g;
  for (int n : {2, 3, 4, 8}) {
    for (int t = 0; t < 50; ++t) {
      Eigen::VectorXd l(n);
      for (int i = 0; i < n; ++i) l[i] = g(rng) * std::pow(10.0, 3.0 * g(rng));
      const Case c = make_case(l, rng);
      const double scale = c.x.norm();
      Eigen::VectorXd plus = test::pack_hermitian(c.x);
      Eigen::VectorXd minus = -plus;
      project_hpsd(plus, n);
      project_hpsd(minus, n);
      CHECK((plus - test::pack_hermitian(c.projection)).norm() <= 1e-12 * scale);
      CHECK((plus - minus - test::pack_hermitian(c.x)).norm() <= 1e-12 * scale);
      CHECK(std::abs(plus.dot(minus)) <= 1e-12 * scale * scale);
    }
  }
}
