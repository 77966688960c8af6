#pragma once
// Where a results file comes from (docs/results-format.md, "Provenance"): the
// build that created it, the shard of the job list it holds, and one record
// per `isac run` that wrote into it (host, threads, start and end, build).
//
// The run log is a preallocated table of fixed-width rows, so recording a run
// writes raw data only and keeps the crash-safety rule of results_file.hpp:
// no HDF5 metadata changes after creation.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <hdf5.h>

#include <nlohmann/json.hpp>

#include "engine/io/build_identity.hpp"
#include "engine/io/hdf5_handle.hpp"

namespace isac::io {

// Shard `index` of `count` owns the jobs [begin, end). A whole file is shard
// 0 of 1 with every job.
struct ShardRange {
  std::int64_t index = 0;
  std::int64_t count = 1;
  std::uint64_t begin = 0;
  std::uint64_t end = 0;

  std::uint64_t size() const { return end - begin; }
  bool whole(std::uint64_t job_count) const { return begin == 0 && end == job_count; }
  // "shard 1/3 (jobs 100-199)" or "all 300 jobs".
  std::string describe(std::uint64_t job_count) const;
};

struct RunRecord {
  std::string host;
  int threads = 0;
  std::string start;  // UTC, ISO 8601 to the second
  std::string end;    // empty: the run did not finish (killed, or still running)
  std::string build;  // BuildIdentity::key() of the program that ran
  std::int64_t shard_index = 0;
  std::int64_t shard_count = 1;
  std::uint64_t jobs_run = 0;  // jobs this run wrote (known at its end)
};

struct Provenance {
  bool recorded = false;  // false for a file written without provenance
  BuildIdentity build;    // the build that created the file
  ShardRange shard;
  std::vector<RunRecord> runs;
};

// What ResultsFile::create records besides the plan.
struct FileOrigin {
  BuildIdentity build = this_build();
  // count == 0: the whole plan, shard 0 of 1. Otherwise a shard file: only the
  // storage of its own jobs is allocated, the rest reads as zeros.
  ShardRange shard{0, 0, 0, 0};
  std::vector<RunRecord> runs;  // earlier runs to carry over (a merge's shards)
};

inline constexpr std::size_t kRunLogSpare = 64;  // free rows in a new run log
inline constexpr std::size_t kRunRowBytes = 1024;

// Root attributes build_* and shard_*, and the run log holding `runs` plus
// kRunLogSpare free rows.
void write_provenance(hid_t file_id, const BuildIdentity& build, const ShardRange& shard,
                      const std::vector<RunRecord>& runs, const std::string& path);

// A file without provenance gives recorded = false and the whole job range.
// Throws ResultsFileError for provenance that is there but damaged.
Provenance read_provenance(hid_t file_id, std::uint64_t job_count, const std::string& path);

// The run log of a file open for writing: begin() takes the first free row
// (the last row once all are used), end() completes that row.
class RunLog {
 public:
  static RunLog open(hid_t file_id, const std::string& path);
  void begin(const RunRecord& record);
  void end(std::uint64_t jobs_run);

 private:
  RunLog(DatasetHandle table, std::size_t rows, std::size_t next, std::string path);
  void write_row(std::size_t row, const RunRecord& record);

  DatasetHandle table_;
  std::size_t rows_ = 0;
  std::size_t next_ = 0;
  std::size_t current_ = 0;
  RunRecord record_;
  std::string path_;
};

// A job-file hash as it is printed: 16 hex digits.
std::string hash_hex(std::uint64_t hash);

// A record for a run starting now on this host.
RunRecord start_record(int threads, const ShardRange& shard);
std::string utc_now();

// Everything above in one line, for `isac summary`. `done` counts the file's
// done jobs: a file whose shard is complete is not "(unfinished)", whatever
// runs were killed on the way.
std::string provenance_line(const Provenance& provenance, const std::string& job_file_path,
                            std::uint64_t job_file_hash, std::uint64_t job_count,
                            std::uint64_t done);

// The same for `isac summary --json` (docs/results-format.md).
nlohmann::json provenance_json(const Provenance& provenance, std::uint64_t job_file_hash);

}  // namespace isac::io
