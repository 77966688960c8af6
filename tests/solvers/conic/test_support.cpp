#include "test_support.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include <Eigen/QR>
#include <catch2/catch.hpp>

#include "solvers/conic/psd_vector.hpp"

namespace isac::conic::test {

namespace {

constexpr const char* kCsdp = "/usr/bin/csdp";

Eigen::MatrixXd random_symmetric(int n, std::mt19937& rng) {
  std::normal_distribution<double> g;
  Eigen::MatrixXd m(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = j; i < n; ++i) m(i, j) = m(j, i) = g(rng);
  return m;
}

Eigen::MatrixXd random_definite(int n, std::mt19937& rng) {
  const Eigen::MatrixXd g = random_symmetric(n, rng);
  return g * g.transpose() / n + Eigen::MatrixXd::Identity(n, n);
}

}  // namespace

double relative_error(double a, double b) {
  return std::abs(a - b) / std::max(1.0, std::abs(b));
}

CsdpResult run_csdp(const SdpaProblem& problem, const std::string& tag) {
  REQUIRE(std::filesystem::exists(kCsdp));  // installed by scripts/install-deps.sh
  const auto dir = std::filesystem::temp_directory_path();
  const std::string path =
      (dir / ("isac_conic_" + tag + "_" + std::to_string(::getpid()) + ".dat-s")).string();
  write_sdpa(problem, path);
  const std::string command = std::string(kCsdp) + " " + path + " 2>&1";
  CsdpResult result;
  FILE* pipe = ::popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::array<char, 512> buffer{};
  const std::string key = "Primal objective value:";
  while (std::fgets(buffer.data(), buffer.size(), pipe)) {
    const std::string line(buffer.data());
    const auto at = line.find(key);
    if (at != std::string::npos) {
      result.primal_objective = std::stod(line.substr(at + key.size()));
      result.has_objective = true;
    }
  }
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::filesystem::remove(path);
  return result;
}

SdpaProblem random_feasible_sdpa(const std::vector<int>& blocks, int m, std::mt19937& rng) {
  std::normal_distribution<double> g;
  SdpaProblem p;
  p.m = m;
  p.blocks = blocks;
  p.c = Eigen::VectorXd::Zero(m);
  const Eigen::VectorXd x0 = Eigen::VectorXd::NullaryExpr(m, [&] { return g(rng); });
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const int n = std::abs(blocks[k]);
    const bool diagonal = blocks[k] < 0;
    Eigen::MatrixXd x_strict = random_definite(n, rng);
    Eigen::MatrixXd y_strict = random_definite(n, rng);
    if (diagonal) {
      x_strict = Eigen::MatrixXd(x_strict.diagonal().asDiagonal());
      y_strict = Eigen::MatrixXd(y_strict.diagonal().asDiagonal());
    }
    Eigen::MatrixXd f0 = -x_strict;
    for (int i = 1; i <= m; ++i) {
      Eigen::MatrixXd f = random_symmetric(n, rng);
      if (diagonal) f = Eigen::MatrixXd(f.diagonal().asDiagonal());
      f0 += f * x0[i - 1];
      p.c[i - 1] += (f.cwiseProduct(y_strict)).sum();
      for (int col = 0; col < n; ++col)
        for (int row = 0; row <= col; ++row)
          if (f(row, col) != 0.0)
            p.entries.push_back({i, static_cast<int>(k), row, col, f(row, col)});
    }
    for (int col = 0; col < n; ++col)
      for (int row = 0; row <= col; ++row)
        if (f0(row, col) != 0.0)
          p.entries.push_back({0, static_cast<int>(k), row, col, f0(row, col)});
  }
  return p;
}

Eigen::MatrixXcd random_unitary(int n, std::mt19937& rng) {
  std::normal_distribution<double> g;
  const Eigen::MatrixXcd m =
      Eigen::MatrixXcd::NullaryExpr(n, n, [&] { return std::complex<double>(g(rng), g(rng)); });
  return Eigen::HouseholderQR<Eigen::MatrixXcd>(m).householderQ();
}

Eigen::MatrixXcd random_hermitian(int n, std::mt19937& rng, std::normal_distribution<double>& g) {
  Eigen::MatrixXcd h(n, n);
  for (int j = 0; j < n; ++j) {
    h(j, j) = g(rng);
    for (int i = j + 1; i < n; ++i) {
      h(i, j) = std::complex<double>(g(rng), g(rng));
      h(j, i) = std::conj(h(i, j));
    }
  }
  return h;
}

Eigen::VectorXd pack_hermitian(const Eigen::MatrixXcd& h) {
  return hermitian_to_vector(h);
}

SdpaProblem random_feasible_embedded_sdpa(const std::vector<int>& orders, int m,
                                          std::mt19937& rng) {
  std::normal_distribution<double> g;
  auto hermitian = [&](int n) { return random_hermitian(n, rng, g); };
  auto embed = [](const Eigen::MatrixXcd& h) {
    const int n = static_cast<int>(h.rows());
    Eigen::MatrixXd e(2 * n, 2 * n);
    e << h.real(), -h.imag(), h.imag(), h.real();
    return e;
  };
  SdpaProblem p;
  p.m = m;
  p.c = Eigen::VectorXd::Zero(m);
  const Eigen::VectorXd x0 = Eigen::VectorXd::NullaryExpr(m, [&] { return g(rng); });
  for (std::size_t k = 0; k < orders.size(); ++k) {
    const int n = orders[k];
    p.blocks.push_back(2 * n);
    const Eigen::MatrixXcd gx = hermitian(n), gy = hermitian(n);
    const Eigen::MatrixXcd x_strict = gx * gx.adjoint() / n + Eigen::MatrixXcd::Identity(n, n);
    const Eigen::MatrixXcd y_strict = gy * gy.adjoint() / n + Eigen::MatrixXcd::Identity(n, n);
    Eigen::MatrixXd f0 = -embed(x_strict);
    const Eigen::MatrixXd y_real = 0.5 * embed(y_strict);
    auto push = [&](int matrix, const Eigen::MatrixXd& f) {
      for (int col = 0; col < 2 * n; ++col)
        for (int row = 0; row <= col; ++row)
          if (f(row, col) != 0.0)
            p.entries.push_back({matrix, static_cast<int>(k), row, col, f(row, col)});
    };
    for (int i = 1; i <= m; ++i) {
      const Eigen::MatrixXd f = embed(hermitian(n));
      f0 += f * x0[i - 1];
      p.c[i - 1] += f.cwiseProduct(y_real).sum();
      push(i, f);
    }
    push(0, f0);
  }
  return p;
}

SocpPair random_feasible_socp(int nonneg, const std::vector<int>& soc, int n, std::mt19937& rng) {
  std::normal_distribution<double> g;
  SocpPair pair;
  ConicProblem& c = pair.conic;
  c.cone.nonneg = nonneg;
  c.cone.soc = soc;
  const int rows = c.cone.dim();
  Eigen::MatrixXd a = Eigen::MatrixXd::NullaryExpr(rows, n, [&] { return g(rng); });
  // Interior points s0 of K and y0 of K*: t = 1 + ||x|| strictly.
  Eigen::VectorXd s0(rows), y0(rows);
  for (auto* v : {&s0, &y0}) {
    for (int i = 0; i < nonneg; ++i) (*v)[i] = 0.5 + std::abs(g(rng));
    int row = nonneg;
    for (int q : soc) {
      Eigen::VectorXd tail = Eigen::VectorXd::NullaryExpr(q - 1, [&] { return g(rng); });
      (*v)[row] = 0.5 + tail.norm();
      v->segment(row + 1, q - 1) = tail;
      row += q;
    }
  }
  const Eigen::VectorXd x0 = Eigen::VectorXd::NullaryExpr(n, [&] { return g(rng); });
  c.b = a * x0 + s0;
  c.c = -a.transpose() * y0;
  c.a = a.sparseView();
  c.a.makeCompressed();

  SdpaProblem& s = pair.sdpa;
  s.m = n;
  s.c = c.c;
  if (nonneg > 0) s.blocks.push_back(-nonneg);
  for (int q : soc) s.blocks.push_back(q);
  // Row r of s = b - Ax; in SDPA, sum F_i x_i - F0 = arrow(s) means
  // F_i = -arrow(A col i) and F0 = -arrow(b).
  auto add_vector = [&](int matrix, const Eigen::VectorXd& v, double sign) {
    int block = 0;
    if (nonneg > 0) {
      for (int i = 0; i < nonneg; ++i) s.entries.push_back({matrix, 0, i, i, sign * v[i]});
      block = 1;
    }
    int row = nonneg;
    for (int q : soc) {
      for (int i = 0; i < q; ++i) s.entries.push_back({matrix, block, i, i, sign * v[row]});
      for (int i = 1; i < q; ++i) s.entries.push_back({matrix, block, 0, i, sign * v[row + i]});
      row += q;
      ++block;
    }
  };
  add_vector(0, c.b, -1.0);
  for (int i = 0; i < n; ++i) add_vector(i + 1, a.col(i), -1.0);
  return pair;
}

}  // namespace isac::conic::test
