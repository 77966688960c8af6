#include "engine/run/shard_run.hpp"

#include <algorithm>
#include <stdexcept>

#include "engine/io/results_error.hpp"

namespace isac::run {

io::ShardRange shard_range(const params::SweepPlan& plan,
                           const std::optional<sweep::ShardSpec>& spec) {
  if (!spec) return {0, 1, 0, plan.job_count()};
  const sweep::ShardSplit split = sweep::split_shards(plan, spec->count);
  const auto k = static_cast<std::size_t>(spec->index);
  return {spec->index, spec->count, split.bounds[k], split.bounds[k + 1]};
}

io::ShardRange check_resumable(const io::ResultsFile& file, const params::SweepPlan& plan,
                               const std::optional<sweep::ShardSpec>& spec, bool strict,
                               std::ostream& warnings) {
  // Through the writer's own handle: HDF5 refuses a second, unlocked open of
  // a file this process holds open for writing.
  const std::string& path = file.path();
  const io::Provenance stored = io::read_provenance(file.hdf5_id(), file.job_count(), path);
  if (spec) {
    const io::ShardRange asked = shard_range(plan, spec);
    if (asked.index != stored.shard.index || asked.count != stored.shard.count ||
        asked.begin != stored.shard.begin || asked.end != stored.shard.end) {
      throw io::ResultsFileError(path, "holds " + stored.shard.describe(file.job_count()) +
                                           ", not " + asked.describe(plan.job_count()) +
                                           "; resume it without --shard or with its own");
    }
  }
  const std::string mine = io::this_build().key();
  const std::string theirs = stored.recorded ? stored.build.key() : "(not recorded)";
  if (theirs != mine) {
    const std::string what = "was started by build " + theirs + ", and this is build " + mine;
    if (strict) throw io::ResultsFileError(path, what + "; --strict refuses to mix builds");
    warnings << "isac run: warning: " << path << " " << what
             << "; its results will mix two builds (--strict refuses)\n";
  }
  return stored.shard;
}

std::vector<bool> jobs_to_skip(const std::vector<std::uint8_t>& done, const io::ShardRange& range) {
  std::vector<bool> skip(done.size(), true);
  for (std::uint64_t i = range.begin; i < range.end; ++i) skip[i] = done[i] != 0;
  return skip;
}

std::size_t done_within(const std::vector<std::uint8_t>& done, const io::ShardRange& range) {
  return static_cast<std::size_t>(
      std::count(done.begin() + static_cast<std::ptrdiff_t>(range.begin),
                 done.begin() + static_cast<std::ptrdiff_t>(range.end), std::uint8_t{1}));
}

std::optional<io::RunLog> begin_run_record(const io::ResultsFile& file, int threads,
                                           const io::ShardRange& range) {
  const io::Provenance p = io::read_provenance(file.hdf5_id(), file.job_count(), file.path());
  if (!p.recorded) return std::nullopt;
  io::RunLog log = io::RunLog::open(file.hdf5_id(), file.path());
  log.begin(io::start_record(threads, range));
  return log;
}

}  // namespace isac::run
