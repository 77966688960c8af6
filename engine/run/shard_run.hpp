#pragma once
// The shard and provenance side of `isac run`: which jobs of the plan a run
// owns (all, or shard I/N of --shard), the checks of a --resume against the
// file's shard and build, and the run's record in the file's run log.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "engine/io/results_file.hpp"
#include "engine/io/results_provenance.hpp"
#include "engine/params/sweep_plan.hpp"
#include "engine/sweep/shard_split.hpp"

namespace isac::run {

// The jobs a new file owns: all of them, or shard `spec` of the cost-balanced split.
io::ShardRange shard_range(const params::SweepPlan& plan,
                           const std::optional<sweep::ShardSpec>& spec);

// The jobs a resumed file owns, as stored in it. Throws std::invalid_argument
// when --shard names another shard; a file written by another build is
// refused when `strict`, else a warning goes to `warnings`.
io::ShardRange check_resumable(const io::ResultsFile& file, const params::SweepPlan& plan,
                               const std::optional<sweep::ShardSpec>& spec, bool strict,
                               std::ostream& warnings);

// true for every job the run must not run: done already, or another shard's.
std::vector<bool> jobs_to_skip(const std::vector<std::uint8_t>& done, const io::ShardRange& range);
std::size_t done_within(const std::vector<std::uint8_t>& done, const io::ShardRange& range);

// The run's record, begun now (none for a file written without provenance).
std::optional<io::RunLog> begin_run_record(const io::ResultsFile& file, int threads,
                                           const io::ShardRange& range);

}  // namespace isac::run
