#pragma once
// The algorithms `isac run` knows, by job-file name.
#include <string>
#include <string_view>
#include <vector>

#include "engine/algorithms/job_result.hpp"
#include "engine/scenario/realization.hpp"

namespace isac::algorithms {

std::vector<std::string> algorithm_names();

// Most entries the algorithm writes into JobResult::history.
int history_capacity(std::string_view algorithm, const model::ScenarioParams& p);

// Expected wall seconds of one job on one core, only to balance shards of a
// sweep across machines (sweep/shard_split.hpp): a wrong estimate costs
// balance, never correctness. Throws std::invalid_argument for an unknown name.
double expected_cost(std::string_view algorithm, const model::ScenarioParams& p);

// Runs one job. Throws std::invalid_argument for an unknown name.
JobResult run_algorithm(std::string_view algorithm, const model::ScenarioParams& p,
                        const scenario::Realization& r);

}  // namespace isac::algorithms
