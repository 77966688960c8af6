#include <sstream>

#include <catch2/catch.hpp>

#include "solvers/conic/sdpa_format.hpp"

using namespace isac::conic;
using Catch::Matchers::Contains;

namespace {

SdpaProblem parse(const std::string& text) {
  std::istringstream in(text);
  return parse_sdpa(in, "mem.dat-s");
}

}  // namespace

TEST_CASE("SDPA reader accepts comments, punctuation and header words", "[sdpa]") {
  const SdpaProblem p = parse(
      "\"a comment\n* another\n2 =mDIM\n2 =nBLOCK\n{2, -3}\n(1.0, -2.5D0)\n"
      "0 1 1 1 1.5\n1 1 2 1 0.5\n2 2 3 3 -1e-3\n");
  CHECK(p.m == 2);
  REQUIRE(p.blocks == std::vector<int>{2, -3});
  CHECK(p.c[0] == 1.0);
  CHECK(p.c[1] == -2.5);
  REQUIRE(p.entries.size() == 3);
  // (2, 1) is stored as the upper-triangle entry (1, 2), 0-based (0, 1).
  CHECK(p.entries[1].row == 0);
  CHECK(p.entries[1].col == 1);
  CHECK(p.entries[2].block == 1);
}

TEST_CASE("SDPA reader names the line of a malformed file", "[sdpa]") {
  CHECK_THROWS_WITH(parse("1\n1\n2\n1.0\n0 1 1 3 1.0\n"), Contains("mem.dat-s:5:"));
  CHECK_THROWS_WITH(parse("1\n1\n2\n1.0\n1 2 1 1 1.0\n"), Contains("mem.dat-s:5: block number"));
  CHECK_THROWS_WITH(parse("1\n1\n-2\n1.0\n1 1 1 2 1.0\n"), Contains("mem.dat-s:5: off-diagonal"));
  CHECK_THROWS_WITH(parse("1\n1\n2\nx\n"), Contains("mem.dat-s:4:"));
  CHECK_THROWS_WITH(parse("1\n1\n2\n1.0\n1 1 1 1 nan\n"), Contains("mem.dat-s:5:"));
  CHECK_THROWS_WITH(parse("1\n1\n2\n1.0\n1 1 1\n"), Contains("mem.dat-s:5:"));
  CHECK_THROWS_WITH(parse("1\n1\n2\n1.0\n1 1 1 1 1\n1 1 1 1 2\n"),
                    Contains("mem.dat-s:6: duplicate"));
  CHECK_THROWS_WITH(parse("0\n"), Contains("mem.dat-s:1:"));
  CHECK_THROWS_AS(parse("1\n1\n"), std::invalid_argument);
  CHECK_THROWS_WITH(read_sdpa("/nonexistent/file.dat-s"), Contains("/nonexistent/file.dat-s"));
}

TEST_CASE("SDPA writer round-trips exactly", "[sdpa]") {
  SdpaProblem p;
  p.m = 2;
  p.blocks = {3, -2};
  p.c = Eigen::Vector2d(0.1, -1.0 / 3.0);
  p.entries = {{0, 0, 0, 2, 1.0 / 7.0}, {1, 1, 1, 1, 2e-17}, {2, 0, 1, 1, -3.25}};
  std::stringstream buffer;
  write_sdpa(p, buffer);
  const SdpaProblem q = parse_sdpa(buffer, "round");
  CHECK(q.m == p.m);
  CHECK(q.blocks == p.blocks);
  CHECK(q.c == p.c);
  REQUIRE(q.entries.size() == p.entries.size());
  for (std::size_t k = 0; k < p.entries.size(); ++k) {
    CHECK(q.entries[k].matrix == p.entries[k].matrix);
    CHECK(q.entries[k].row == p.entries[k].row);
    CHECK(q.entries[k].col == p.entries[k].col);
    CHECK(q.entries[k].value == p.entries[k].value);
  }
}

TEST_CASE("conversion to a cone program and back keeps the data", "[sdpa]") {
  SdpaProblem p;
  p.m = 2;
  p.blocks = {2, -2};
  p.c = Eigen::Vector2d(1.0, 2.0);
  p.entries = {{0, 0, 0, 1, 0.5}, {1, 0, 0, 0, 1.0}, {2, 1, 1, 1, 3.0}, {1, 0, 1, 1, -1.0}};
  const ConicProblem c = to_conic(p);
  CHECK(c.cone.nonneg == 2);
  CHECK(c.cone.psd == std::vector<int>{2});
  // The off-diagonal F0 entry 0.5 sits in the middle svec row scaled by sqrt(2).
  CHECK(c.b[3] == Approx(-0.5 * std::sqrt(2.0)));
  CHECK(c.a.coeff(1, 1) == -3.0);
  const SdpaProblem back = to_sdpa(c);
  const ConicProblem again = to_conic(back);
  CHECK((Eigen::MatrixXd(again.a) - Eigen::MatrixXd(c.a)).norm() < 1e-15);
  CHECK((again.b - c.b).norm() < 1e-15);
}

TEST_CASE("Hermitian detection accepts rounding and rejects broken structure", "[sdpa]") {
  // F1 = embedding of [[2, 1 + i], [1 - i, 3]]; the B diagonal of F0 carries
  // the 1e-17 rounding a sum of complex products leaves.
  SdpaProblem p;
  p.m = 1;
  p.blocks = {4, 2};
  p.c = Eigen::VectorXd::Ones(1);
  auto embedded = [&](int matrix, double a00, double a01, double a11, double b01, double b00) {
    p.entries.push_back({matrix, 0, 0, 0, a00});
    p.entries.push_back({matrix, 0, 0, 1, a01});
    p.entries.push_back({matrix, 0, 1, 1, a11});
    p.entries.push_back({matrix, 0, 2, 2, a00});
    p.entries.push_back({matrix, 0, 2, 3, a01});
    p.entries.push_back({matrix, 0, 3, 3, a11});
    p.entries.push_back({matrix, 0, 0, 3, -b01});  // -B(0, 1)
    p.entries.push_back({matrix, 0, 1, 2, b01});   // -B(1, 0)
    if (b00 != 0.0) p.entries.push_back({matrix, 0, 0, 2, b00});
  };
  embedded(1, 2.0, 1.0, 3.0, -1.0, 0.0);
  embedded(0, -1.0, 0.5, -2.0, 0.25, 3e-17);
  p.entries.push_back({1, 1, 0, 1, 1.0});  // the 2x2 block is not an embedding
  CHECK(hermitian_blocks(p) == std::vector<bool>{true, false});
  const ConicProblem c = to_conic(p);
  CHECK(c.cone.hpsd == std::vector<int>{2});
  CHECK(c.cone.psd == std::vector<int>{2});
  p.entries.push_back({1, 0, 0, 2, 0.5});  // a real B diagonal: not Hermitian
  CHECK(hermitian_blocks(p) == std::vector<bool>{false, false});
}

TEST_CASE("the dual in SDPA's blocks has the cone program's inner products", "[sdpa]") {
  // A Hermitian embedding (order 4), a real PSD block and a diagonal one.
  SdpaProblem p;
  p.m = 2;
  p.blocks = {4, 2, -2};
  p.c = Eigen::Vector2d(1.0, -1.0);
  for (int matrix = 0; matrix <= 2; ++matrix) {
    const double a00 = 1.0 + matrix, a01 = 0.5 - matrix, a11 = 2.0, b01 = 0.25 * (matrix + 1);
    p.entries.insert(p.entries.end(), {{matrix, 0, 0, 0, a00},
                                       {matrix, 0, 0, 1, a01},
                                       {matrix, 0, 1, 1, a11},
                                       {matrix, 0, 2, 2, a00},
                                       {matrix, 0, 2, 3, a01},
                                       {matrix, 0, 3, 3, a11},
                                       {matrix, 0, 0, 3, -b01},
                                       {matrix, 0, 1, 2, b01},
                                       {matrix, 1, 0, 1, 0.3 * matrix - 0.1},
                                       {matrix, 1, 1, 1, 1.0},
                                       {matrix, 2, matrix % 2, matrix % 2, 2.0 - matrix}});
  }
  REQUIRE(hermitian_blocks(p) == std::vector<bool>{true, false, false});
  // tr(F_i Y) over the blocks, from the upper-triangle entries.
  auto traces = [&](const std::vector<Eigen::MatrixXd>& y) {
    Eigen::VectorXd t = Eigen::VectorXd::Zero(p.m + 1);
    for (const SdpaEntry& e : p.entries) {
      const Eigen::MatrixXd& block = y[e.block];
      t[e.matrix] += p.blocks[e.block] < 0 ? e.value * block(e.row, 0)
                     : e.row == e.col      ? e.value * block(e.row, e.col)
                                           : 2.0 * e.value * block(e.row, e.col);
    }
    return t;
  };
  for (const bool detect : {true, false}) {
    const ConicProblem c = to_conic(p, detect);
    const Eigen::VectorXd y = Eigen::VectorXd::LinSpaced(c.constraints(), -1.0, 2.0);
    const std::vector<Eigen::MatrixXd> dual = sdpa_dual(p, y, detect);
    REQUIRE(dual.size() == 3);
    CHECK(dual[2].cols() == 1);
    for (int b = 0; b < 2; ++b) CHECK((dual[b] - dual[b].transpose()).norm() < 1e-15);
    const Eigen::VectorXd t = traces(dual);
    CHECK(t[0] == Approx(-c.b.dot(y)));
    for (int i = 1; i <= p.m; ++i) CHECK(t[i] == Approx(-c.a.col(i - 1).dot(y)));
  }
  CHECK_THROWS_AS(sdpa_dual(p, Eigen::VectorXd::Zero(3)), std::invalid_argument);
  // At x = (1, 2) the diagonal block is diag(0, 1 * 1) - diag(2, 0) (F_2's entry is 0).
  const std::vector<Eigen::MatrixXd> slack = sdpa_slack(p, Eigen::Vector2d(1.0, 2.0));
  CHECK(slack[2](0, 0) == -2.0);
  CHECK(slack[2](1, 0) == Approx(1.0));
  CHECK(slack[1](0, 1) == slack[1](1, 0));
  CHECK(slack[1](0, 1) == Approx(0.2 + 2.0 * 0.5 + 0.1));
}

TEST_CASE("SDPA reader refuses a line with the wrong count of tokens", "[sdpa]") {
  // 3 blocks declared, 2 sizes given: the c line must not be taken as the third.
  CHECK_THROWS_WITH(parse("1\n3\n2 2\n1\n0 1 1 1 1\n"),
                    Contains("mem.dat-s:3:") && Contains("block sizes"));
  CHECK_THROWS_WITH(parse("1\n2\n2 2 2\n1\n0 1 1 1 1\n"), Contains("mem.dat-s:3:"));
  CHECK_THROWS_WITH(parse("1 2\n1\n2\n1\n0 1 1 1 1\n"), Contains("mem.dat-s:1:"));
  CHECK_THROWS_WITH(parse("2\n1\n2\n1\n0 1 1 1 1\n"), Contains("mem.dat-s:4:"));
  CHECK_THROWS_WITH(parse("1\n1\n2\n1 2\n0 1 1 1 1\n"), Contains("mem.dat-s:4:"));
  CHECK_THROWS_WITH(parse("1\n1\n2\n1\n0 1 1 1 1 5\n"), Contains("mem.dat-s:5:"));
  CHECK_THROWS_WITH(parse("1\n1\n2.5\n1\n"), Contains("mem.dat-s:3:"));
  // Header words after the numbers stay comments.
  CHECK(parse("1 =mDIM\n1 =nBLOCK\n2 =bLOCKsTRUCT\n1\n0 1 1 1 1\n").blocks == std::vector<int>{2});
}

TEST_CASE("SDPA reader refuses block sizes the solver cannot index or hold", "[sdpa]") {
  // Order 70000 overflowed int n(n+1)/2; 46341 is the first order to do so.
  CHECK_THROWS_WITH(parse("1\n1\n70000\n1\n0 1 1 1 1\n"),
                    Contains("mem.dat-s:3:") && Contains("index range"));
  CHECK_THROWS_WITH(parse("1\n1\n46341\n1\n"), Contains("index range"));
  CHECK_THROWS_WITH(parse("1\n2\n40000 40000\n1\n"), Contains("index range"));
  // Indexable, but no machine this runs on has the 590 GB it needs.
  CHECK_THROWS_WITH(parse("1\n1\n40000\n1\n0 1 1 1 1\n"),
                    Contains("mem.dat-s:3:") && Contains("GB of memory"));
  CHECK(parse("1\n1\n-100000\n1\n0 1 7 7 1\n").blocks == std::vector<int>{-100000});
}

TEST_CASE("SDPA reader names a directory and an unwritable output", "[sdpa]") {
  CHECK_THROWS_WITH(read_sdpa(ISAC_DATA_DIR), Contains("is a directory"));
  SdpaProblem p;
  p.m = 1;
  p.blocks = {1};
  p.c = Eigen::VectorXd::Ones(1);
  CHECK_THROWS_AS(write_sdpa(p, "/nonexistent/dir/x.dat-s"), std::invalid_argument);
}
