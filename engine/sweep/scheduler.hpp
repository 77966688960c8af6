#pragma once
// Runs the jobs of a SweepPlan across OpenMP threads and hands finished
// results, in batches, to one writer. Each job is a pure function of its
// JobSpec (and the plan's seed), so results do not depend on the thread
// count, the order jobs finish in, or which subset is run (resume).
#include <atomic>
#include <cstddef>
#include <span>
#include <utility>
#include <vector>

#include "engine/catalog/job_result.hpp"
#include "engine/params/sweep_plan.hpp"
#include "engine/sweep/progress.hpp"

namespace isac::sweep {

using params::JobSpec;
using params::SweepPlan;

// (job index, its result); the same type as io::JobRecord, so that a batch
// reaches the results file without a copy.
using CompletedJob = std::pair<std::size_t, algorithms::JobResult>;

// Where finished jobs go; called from one thread only (the writer).
class ResultSink {
 public:
  virtual ~ResultSink() = default;
  virtual void write(std::span<const CompletedJob> batch) = 0;
};

struct SchedulerOptions {
  int threads = 0;                          // 0: OpenMP's default
  std::size_t batch_size = 1024;            // jobs per write at most
  double flush_interval_s = 0.5;            // a batch is written at least this often
  const std::atomic<bool>* stop = nullptr;  // set (e.g. by SIGINT) to stop early
};

struct SweepStats {
  std::size_t completed = 0;  // jobs run and written by this call
  std::size_t skipped = 0;    // already done before the call
  double seconds = 0;
  bool interrupted = false;
};

// Runs every job whose `done[i]` is false (done may be empty: run all).
// Exceptions from a job or from the sink stop the sweep; what was written
// stays written, and the first exception is rethrown.
SweepStats run_sweep(const SweepPlan& plan, const std::vector<bool>& done, ResultSink& sink,
                     const SchedulerOptions& options, ProgressMeter* progress);

// One job on its own: the realization of (seed, realization) and the algorithm.
algorithms::JobResult run_job(const SweepPlan& plan, std::size_t index);

}  // namespace isac::sweep
