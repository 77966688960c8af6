// Projections against references that do not share code with the solver:
// Moreau's decomposition z = P(z) - P(-z) with both parts in K and
// orthogonal characterises the projection onto a self-dual cone, and
// membership is checked with Eigen's SVD-based eigenvalues.
#include <limits>
#include <random>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <catch2/catch.hpp>

#include "solvers/conic/cones.hpp"
#include "solvers/conic/psd_vector.hpp"
#include "test_support.hpp"

using namespace isac::conic;
using Catch::Matchers::Contains;

namespace {

Eigen::VectorXd random_vector(int n, std::mt19937& rng) {
  std::normal_distribution<double> g;
  return Eigen::VectorXd::NullaryExpr(n, [&] { return g(rng); });
}

// Smallest eigenvalue via the singular values of X + t I (t >= ||X||), so
// that it is independent of the tridiagonal solver the projection uses.
double min_eigenvalue(const Eigen::MatrixXd& m) {
  const double shift = m.norm() + 1.0;
  const Eigen::MatrixXd shifted = m + shift * Eigen::MatrixXd::Identity(m.rows(), m.cols());
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(shifted);
  return svd.singularValues().minCoeff() - shift;
}

void check_moreau(const ConeSpec& cone, const Eigen::VectorXd& z) {
  ConeWorkspace work(cone);
  Eigen::VectorXd plus = z;
  Eigen::VectorXd minus = -z;
  project_cone(cone, plus, work);
  project_cone(cone, minus, work);
  const double scale = 1.0 + z.norm();
  CHECK((plus - minus - z).norm() <= 1e-12 * scale);
  CHECK(std::abs(plus.dot(minus)) <= 1e-12 * scale * scale);
  CHECK(in_cone(cone, plus, 1e-12 * scale));
}

}  // namespace

TEST_CASE("svec packing preserves the trace inner product", "[cones]") {
  std::mt19937 rng(3);
  for (int n : {1, 2, 5}) {
    Eigen::MatrixXd a = Eigen::MatrixXd::Random(n, n), b = Eigen::MatrixXd::Random(n, n);
    a = (a + a.transpose()).eval();
    b = (b + b.transpose()).eval();
    Eigen::VectorXd va(psd_rows(n)), vb(psd_rows(n));
    matrix_to_svec(a, n, va);
    matrix_to_svec(b, n, vb);
    CHECK(va.dot(vb) == Approx((a * b).trace()).epsilon(1e-13));
    Eigen::MatrixXd back(n, n);
    svec_to_matrix(va, n, back);
    CHECK((back - a).norm() < 1e-14);
  }
}

TEST_CASE("PSD projection matches a brute-force eigen reconstruction", "[cones]") {
  std::mt19937 rng(11);
  // 3 and 4 have fixed-size paths, 5..19 share the stack-matrix one, 20 and
  // up go to LAPACK.
  for (int n : {1, 2, 3, 4, 6, 16, 19, 20}) {
    ConeSpec cone;
    cone.psd = {n};
    ConeWorkspace work(cone);
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n);
      const Eigen::VectorXd entries = random_vector(n * n, rng);
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) m(i, j) = entries[j * n + i];
      m = (0.5 * (m + m.transpose())).eval();
      // A general (non-symmetric) eigen solver as the reference.
      Eigen::EigenSolver<Eigen::MatrixXd> reference(m);
      const Eigen::MatrixXd vectors = reference.eigenvectors().real();
      Eigen::VectorXd values = reference.eigenvalues().real();
      Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(n, n);
      for (int k = 0; k < n; ++k) {
        const Eigen::VectorXd v = vectors.col(k).normalized();
        expected += std::max(values[k], 0.0) * v * v.transpose();
      }
      Eigen::VectorXd z(psd_rows(n));
      matrix_to_svec(m, n, z);
      project_psd(z, n, work);
      Eigen::MatrixXd got(n, n);
      svec_to_matrix(z, n, got);
      CHECK((got - expected).norm() <= 1e-10 * (1.0 + m.norm()));
      CHECK(min_eigenvalue(got) >= -1e-10);
    }
  }
}

TEST_CASE("block rows are counted in 64 bits and a cone past int is refused", "[cones]") {
  // n(n+1) first exceeds INT_MAX at n = 46341.
  STATIC_REQUIRE(psd_rows(46341) == 1073767311);
  STATIC_REQUIRE(psd_rows(70000) == 2450035000);
  ConeSpec fits;
  fits.psd = {46341};
  CHECK(fits.dim() == 1073767311);
  ConeSpec too_many;
  too_many.psd = {46341, 46341};  // 2147534622 rows
  CHECK_THROWS_WITH(too_many.dim(), Contains("2147534622 rows") && Contains("int row index"));
  CHECK_THROWS_AS(too_many.validate(), std::invalid_argument);
  ConeSpec large;
  large.psd = {70000};
  CHECK_THROWS_WITH(large.validate(), Contains("2450035000 rows"));
  ConeSpec hermitian;
  hermitian.hpsd = {46341};  // 46341^2 overflows int
  CHECK_THROWS_WITH(hermitian.validate(), Contains("2147488281 rows"));
  ConeSpec soc;
  soc.soc = {std::numeric_limits<int>::max(), 1};
  CHECK_THROWS_WITH(soc.dim(), Contains("2147483648 rows"));
}

TEST_CASE("2x2 closed form handles the definite, indefinite and negative cases", "[cones]") {
  ConeSpec cone;
  cone.psd = {2};
  ConeWorkspace work(cone);
  // diag(3, -1) rotated by 30 degrees: projection is 3 v v'.
  const double c = std::cos(0.5235987755982988), s = std::sin(0.5235987755982988);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  const Eigen::Matrix2d m = r * Eigen::Vector2d(3.0, -1.0).asDiagonal() * r.transpose();
  const Eigen::Matrix2d expected = r * Eigen::Vector2d(3.0, 0.0).asDiagonal() * r.transpose();
  Eigen::VectorXd z(3);
  matrix_to_svec(m, 2, z);
  project_psd(z, 2, work);
  Eigen::MatrixXd got(2, 2);
  svec_to_matrix(z, 2, got);
  CHECK((got - expected).norm() < 1e-14);
  Eigen::VectorXd definite(3);
  definite << 2.0, 0.1, 1.0;
  Eigen::VectorXd same = definite;
  project_psd(same, 2, work);
  CHECK(same == definite);
  Eigen::VectorXd negative(3);
  negative << -2.0, 0.1, -1.0;
  project_psd(negative, 2, work);
  CHECK(negative.isZero(0.0));
}

TEST_CASE("second-order cone projection has the three textbook cases", "[cones]") {
  Eigen::VectorXd inside(3);
  inside << 2.0, 1.0, -1.0;
  Eigen::VectorXd z = inside;
  project_soc(z);
  CHECK(z == inside);
  Eigen::VectorXd polar(3);
  polar << -2.0, 1.0, 1.0;
  project_soc(polar);
  CHECK(polar.isZero(0.0));
  // (0, 3, 4): ||x|| = 5, projection = (5/2)(1, 3/5, 4/5).
  Eigen::VectorXd outside(3);
  outside << 0.0, 3.0, 4.0;
  project_soc(outside);
  CHECK(outside[0] == Approx(2.5));
  CHECK(outside[1] == Approx(1.5));
  CHECK(outside[2] == Approx(2.0));
}

TEST_CASE("every cone satisfies Moreau's decomposition", "[cones]") {
  std::mt19937 rng(5);
  ConeSpec cone;
  cone.nonneg = 4;
  cone.soc = {1, 3, 7};
  cone.psd = {1, 2, 3, 6, 9};
  cone.hpsd = {1, 2, 3, 5, 8};
  for (int trial = 0; trial < 30; ++trial) check_moreau(cone, random_vector(cone.dim(), rng));
}

TEST_CASE("the dual of the zero cone is free, the zero cone itself is {0}", "[cones]") {
  ConeSpec cone;
  cone.zero = 3;
  cone.nonneg = 2;
  ConeWorkspace work(cone);
  Eigen::VectorXd z(5);
  z << 1.0, -2.0, 3.0, -4.0, 5.0;
  Eigen::VectorXd dual = z, primal = z;
  project_dual_cone(cone, dual, work);
  project_cone(cone, primal, work);
  Eigen::VectorXd expected_dual(5), expected_primal(5);
  expected_dual << 1.0, -2.0, 3.0, 0.0, 5.0;
  expected_primal << 0.0, 0.0, 0.0, 0.0, 5.0;
  CHECK(dual == expected_dual);
  CHECK(primal == expected_primal);
}

TEST_CASE("Hermitian projection agrees with the PSD projection of the real embedding", "[cones]") {
  std::mt19937 rng(21);
  std::normal_distribution<double> g;
  for (int n : {2, 3, 4, 6}) {
    const Eigen::MatrixXcd h = test::random_hermitian(n, rng, g);
    Eigen::VectorXd z = test::pack_hermitian(h);
    project_hpsd(z, n);
    Eigen::MatrixXd e(2 * n, 2 * n);
    e << h.real(), -h.imag(), h.imag(), h.real();
    ConeSpec cone;
    cone.psd = {2 * n};
    ConeWorkspace work(cone);
    Eigen::VectorXd ez(psd_rows(2 * n));
    matrix_to_svec(e, 2 * n, ez);
    project_psd(ez, 2 * n, work);
    Eigen::MatrixXd ep(2 * n, 2 * n);
    svec_to_matrix(ez, 2 * n, ep);
    int k = 0;
    for (int j = 0; j < n; ++j) {
      CHECK(z[k++] == Approx(ep(j, j)).margin(1e-12));
      for (int i = j + 1; i < n; ++i) {
        CHECK(z[k++] == Approx(kSqrt2 * ep(i, j)).margin(1e-12));
        CHECK(z[k++] == Approx(kSqrt2 * ep(n + i, j)).margin(1e-12));
      }
    }
  }
}
