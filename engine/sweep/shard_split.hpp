#pragma once
// Splitting a sweep's jobs into N shards for N machines (`isac run --shard
// I/N`). Each shard is a contiguous range of job indices, cut where the
// running sum of the jobs' expected cost (catalog::expected_cost) crosses
// k/N of the total: the learned algorithms cost thousands of `fixed` jobs, so
// equal counts would leave most machines idle. Contiguous ranges keep every
// shard's rows one hyperslab per dataset, which makes merging a copy of
// ranges (and lets HDF5 virtual datasets map shards directly).
#include <cstddef>
#include <string>
#include <vector>

#include "engine/params/sweep_plan.hpp"

namespace isac::sweep {

// "I/N" as given on the command line.
struct ShardSpec {
  int index = 0;
  int count = 1;
};

// Parses "I/N" (0 <= I < N); throws std::invalid_argument naming `flag`.
ShardSpec parse_shard_spec(const std::string& text, const std::string& flag);

struct ShardSplit {
  std::vector<std::size_t> bounds;  // count + 1 entries: shard k is [bounds[k], bounds[k+1])
  std::vector<double> costs;        // expected seconds on one core, per shard
};

// Throws std::invalid_argument when count < 1 or count exceeds the job count,
// and for a precision-driven plan (params::PrecisionTarget) with count > 1.
ShardSplit split_shards(const params::SweepPlan& plan, int count);

// One line per shard: "shard 0/3: jobs 0-99 (100 jobs; expected 12.3 s on one core)".
std::string describe_split(const ShardSplit& split);

}  // namespace isac::sweep
