#include <catch2/catch.hpp>

#include "solvers/conic/solver.hpp"

using namespace isac::conic;
using Catch::Matchers::Contains;

TEST_CASE("settings validation names the bad field", "[settings]") {
  Settings ok;
  CHECK_NOTHROW(ok.validate());
  auto expect = [](Settings s, const char* field) {
    CHECK_THROWS_WITH(s.validate(), Contains(field));
    CHECK_THROWS_AS(s.validate(), std::invalid_argument);
  };
  Settings s;
  s.eps_abs = -1.0;
  expect(s, "settings.eps_abs");
  s = Settings{};
  s.alpha = 2.0;
  expect(s, "settings.alpha");
  s = Settings{};
  s.max_iters = 0;
  expect(s, "settings.max_iters");
  s = Settings{};
  s.scale = 0.0;
  expect(s, "settings.scale");
  s = Settings{};
  s.acceleration_memory = -1;
  expect(s, "settings.acceleration_memory");
  s = Settings{};
  s.rho_x = std::nan("");
  expect(s, "settings.rho_x");
  s = Settings{};
  s.refine_gain = 1.0;
  expect(s, "settings.refine_gain");
  s = Settings{};
  s.refine_trigger = 0.5;
  expect(s, "settings.refine_trigger");
}

TEST_CASE("problem validation names the inconsistent field", "[settings]") {
  ConicProblem p;
  p.cone.nonneg = 2;
  p.a.resize(2, 1);
  p.a.insert(0, 0) = 1.0;
  p.a.makeCompressed();
  p.b = Eigen::VectorXd::Ones(3);
  p.c = Eigen::VectorXd::Ones(1);
  Solver solver;
  CHECK_THROWS_WITH(solver.setup(p), Contains("problem.b"));
  p.b = Eigen::VectorXd::Ones(2);
  p.c = Eigen::VectorXd::Ones(2);
  CHECK_THROWS_WITH(solver.setup(p), Contains("problem.c"));
  p.c = Eigen::VectorXd::Ones(1);
  p.cone.soc = {0};
  CHECK_THROWS_WITH(solver.setup(p), Contains("cone.soc[0]"));
}
