#pragma once
// The algorithms `isac run` runs, by job-file name. What is known of them
// without running them (names, history capacities, expected costs):
// engine/catalog/algorithm_catalog.hpp.
#include <string>
#include <string_view>
#include <vector>

#include "engine/catalog/algorithm_catalog.hpp"
#include "engine/catalog/job_result.hpp"
#include "engine/scenario/realization.hpp"

namespace isac::algorithms {

// The names run_algorithm() knows: those of catalog::algorithm_names().
std::vector<std::string> runnable_algorithms();

// Runs one job. Throws std::invalid_argument for an unknown name.
JobResult run_algorithm(std::string_view algorithm, const model::ScenarioParams& p,
                        const scenario::Realization& r);

}  // namespace isac::algorithms
