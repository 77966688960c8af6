#include <cmath>
#include <utility>
#include <vector>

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
  // Each bad value alone, on otherwise default settings.
  const std::vector<std::pair<const char*, void (*)(Settings&)>> cases{
      {"settings.eps_abs", [](Settings& s) { s.eps_abs = -1.0; }},
      {"settings.alpha", [](Settings& s) { s.alpha = 2.0; }},
      {"settings.max_iters", [](Settings& s) { s.max_iters = 0; }},
      {"settings.scale", [](Settings& s) { s.scale = 0.0; }},
      {"settings.acceleration_memory", [](Settings& s) { s.acceleration_memory = -1; }},
      {"settings.rho_x", [](Settings& s) { s.rho_x = std::nan(""); }},
      {"settings.refine_gain", [](Settings& s) { s.refine_gain = 1.0; }},
      {"settings.refine_trigger", [](Settings& s) { s.refine_trigger = 0.5; }},
  };
  for (const auto& [field, spoil] : cases) {
    Settings s;
    spoil(s);
    INFO(field);
    expect(s, field);
  }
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
