#include <catch2/catch.hpp>

#include "engine/algorithms/registry.hpp"
#include "engine/catalog/algorithm_catalog.hpp"

using namespace isac;

TEST_CASE("the registry runs exactly the algorithms the catalog names") {
  // The job-file reader and the results files know the catalog's names; a
  // name without a run function would validate and then fail every job.
  REQUIRE(algorithms::runnable_algorithms() == catalog::algorithm_names());
}

TEST_CASE("the catalog refuses an unknown algorithm by name") {
  const model::ScenarioParams p;
  CHECK_THROWS_WITH(catalog::history_capacity("bend", p), Catch::Contains("'bend'"));
  CHECK_THROWS_WITH(catalog::expected_cost("bend", p), Catch::Contains("'bend'"));
  CHECK_THROWS_WITH(algorithms::run_algorithm("bend", p, scenario::make_realization(p, 1, 0)),
                    Catch::Contains("'bend'"));
}

TEST_CASE("history capacities follow the settings they count") {
  model::ScenarioParams p;
  p.algorithm.bf_max_iterations = 7;
  p.algorithm.bcd_max_iterations = 3;
  CHECK(catalog::history_capacity("bfwot", p) == 8);
  for (const char* descent : {"proposed", "a2c", "sca"})
    CHECK(catalog::history_capacity(descent, p) == 4);
  CHECK(catalog::history_capacity("fixed", p) == 1);
  CHECK(catalog::history_capacity("twobf", p) == 1);
}
