#pragma once
// `isac merge OUT SHARD...`: shard files of one sweep (`isac run --shard I/N`)
// into one results file whose datasets equal those of the same sweep run on
// one machine (docs/results-format.md, "Shards and merging"). Every check is
// made before OUT is touched: shards of different job files, of different
// builds (unless allowed), overlapping shards and missing jobs (unless
// partial) are refused with a one-line MergeError (exit 2).
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/io/results_provenance.hpp"
#include "engine/params/sweep_plan.hpp"

namespace isac::io {

class MergeError : public std::invalid_argument {
 public:
  explicit MergeError(const std::string& problem) : std::invalid_argument("merge: " + problem) {}
};

struct MergeOptions {
  bool allow_mixed_builds = false;
  // Merge what is done; the missing jobs stay not done, for `isac run --resume`.
  bool partial = false;
  bool force = false;  // overwrite OUT
  // Set (by a signal handler) to stop between blocks of rows; OUT is then
  // not written at all.
  const std::atomic<bool>* stop = nullptr;
};

// What a shard says about itself, read without its job table.
struct ShardHeader {
  std::string path;
  std::string job_file_path;
  std::string job_file_text;
  std::uint64_t job_file_hash = 0;
  std::uint64_t seed = 0;
  std::uint64_t job_count = 0;
  Provenance provenance;
  std::vector<std::uint8_t> done;  // of the shard's own range
};

struct MergePlan {
  std::vector<ShardHeader> shards;  // by first job
  std::uint64_t job_count = 0;
  std::uint64_t done = 0;
  std::string missing;  // the jobs not done anywhere, as ranges; empty when none
};

// Reads every shard's header and makes every check; throws MergeError.
MergePlan check_shards(const std::vector<std::string>& paths, const MergeOptions& options);

// Writes OUT from checked shards; `plan` is their job file expanded by this
// build (refused if it differs from the shards' job table). OUT appears only
// once complete; false (and no OUT) when options.stop ended it first.
bool write_merged(const std::string& out, const MergePlan& merge, const params::SweepPlan& plan,
                  const std::string& engine_version, const MergeOptions& options);

}  // namespace isac::io
