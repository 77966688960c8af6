// HermitianBasis against Eigen's complex products: V^H X V and V X V^H on
// packed rows for random Hermitian matrices and for the structured ones it
// takes shortcuts for (multiples of the identity, rank one, zero), at the
// orders of the beamforming blocks and around them.
#include <complex>
#include <random>

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include "solvers/conic/hermitian_basis.hpp"
#include "solvers/conic/psd_vector.hpp"
#include "test_support.hpp"

using namespace isac::conic;

namespace {

Eigen::MatrixXcd random_matrix(int n, std::mt19937& rng) {
  std::normal_distribution<double> g;
  return Eigen::MatrixXcd::NullaryExpr(n, n, [&] { return std::complex<double>(g(rng), g(rng)); });
}

}  // namespace

TEST_CASE("Hermitian basis changes match Eigen's products", "[conic][hermitian_basis]") {
  std::mt19937 rng(3);
  for (int n = 1; n <= 9; ++n) {
    const Eigen::MatrixXcd v =
        Eigen::HouseholderQR<Eigen::MatrixXcd>(random_matrix(n, rng)).householderQ();
    HermitianBasis basis;
    basis.assign(v);
    REQUIRE(basis.order() == n);
    const Eigen::MatrixXcd m = random_matrix(n, rng);
    const Eigen::VectorXcd h = random_matrix(n, rng).col(0);
    const Eigen::MatrixXcd cases[] = {
        0.5 * (m + m.adjoint()),                     // generic
        -2.5 * Eigen::MatrixXcd::Identity(n, n),     // a trace constraint
        0.7 * h * h.adjoint(),                       // a channel
        -h * h.adjoint(),                            // negative rank one
        Eigen::MatrixXcd::Zero(n, n),                // no entries in this block
        h * h.adjoint() + 1e-9 * (m + m.adjoint()),  // nearly, not, rank one
    };
    for (const Eigen::MatrixXcd& x : cases) {
      INFO("order " << n);
      const Eigen::VectorXd packed = hermitian_to_vector(x);
      const double scale = std::max(1.0, x.norm());
      Eigen::VectorXd into(packed.size()), back(packed.size());
      basis.change(packed, into, true);
      CHECK((into - hermitian_to_vector(v.adjoint() * x * v)).norm() <= 1e-13 * scale);
      basis.change(packed, back, false);
      CHECK((back - hermitian_to_vector(v * x * v.adjoint())).norm() <= 1e-13 * scale);
      // Round trip, in place.
      Eigen::VectorXd trip = packed;
      basis.change(trip, trip, true);
      basis.change(trip, trip, false);
      CHECK((trip - packed).norm() <= 1e-13 * scale);
    }
  }
}
