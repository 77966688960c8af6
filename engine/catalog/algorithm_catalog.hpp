#pragma once
// What is known of each algorithm without running it: its job-file name, the
// most history entries it writes and the expected cost of one job. The
// parameter rules, the sweep planner and the results files need these; they
// depend on this catalog (and the model's parameters) alone, not on the
// solvers and learners behind the algorithms (engine/algorithms/registry.hpp
// runs them, by the same names).
#include <string>
#include <string_view>
#include <vector>

#include "engine/model/params.hpp"

namespace isac::catalog {

// Every algorithm's job-file name, in the catalog's order.
std::vector<std::string> algorithm_names();

// Most entries the algorithm writes into its history: FP iterations + 1 for
// `bfwot`, BCD rounds + 1 for the descents, 1 for the others. Throws
// std::invalid_argument for an unknown name.
int history_capacity(std::string_view algorithm, const model::ScenarioParams& p);

// Expected CPU seconds of one job on one core: what balances the shards of a
// sweep (sweep/shard_split.hpp), weights the progress line's ETA and makes
// `isac validate`'s time. A wrong estimate costs balance and a wrong ETA,
// never correctness. Throws std::invalid_argument for an unknown name.
double expected_cost(std::string_view algorithm, const model::ScenarioParams& p);

}  // namespace isac::catalog
