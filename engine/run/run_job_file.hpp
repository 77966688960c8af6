#pragma once
// The whole of `isac run` as a library call, shared by the command line and
// the Python module: read and check the job file, create or resume the
// results file, run the jobs (or one shard's) across threads, record the run.
// The caller owns the signals: it passes a stop flag and where messages go.
#include <atomic>
#include <cstddef>
#include <optional>
#include <ostream>
#include <string>

#include "engine/sweep/scheduler.hpp"

namespace isac::run {

struct RunRequest {
  // Names the job file in messages, in the results file and in the resume
  // hint; it is read from this path unless `job_text` is given.
  std::string job_file;
  std::optional<std::string> job_text;
  std::string output;
  int threads = 0;  // 0: all cores
  bool resume = false;
  bool force = false;
  bool quiet = false;                // no progress and no closing line
  bool strict = false;               // --resume refuses a file of another build
  std::optional<std::string> shard;  // "I/N" as given to --shard; none: the whole job file
};

struct RunHooks {
  std::ostream* messages = nullptr;         // progress, warnings and the closing line (stderr)
  bool interactive = false;                 // progress redraws one line (a terminal)
  const std::atomic<bool>* stop = nullptr;  // set to stop between jobs
};

struct RunReport {
  sweep::SweepStats stats;
  std::size_t already = 0;  // jobs of the run's range done before it started
  std::size_t owned = 0;    // jobs of the run's range (all, or the shard's)
  // The exit code of `isac run`: 0, or 130 when stopped before the end.
  int exit_code() const { return stats.interrupted ? 130 : 0; }
};

// Bad input (flags, the job file, an output that exists or belongs to another
// sweep) throws an exception derived from std::invalid_argument with the
// one-line message `isac run` prints; sweep::JobFileError for the job file.
// A stopped run returns normally with its results kept in the file.
RunReport run_job_file(const RunRequest& request, const RunHooks& hooks);

}  // namespace isac::run
