// `isac run JOB.toml -o out.h5`: validate, expand, run every job across
// threads, stream results into HDF5; `--resume` completes an interrupted file.
#include <omp.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <optional>

#include "engine/catalog/algorithm_catalog.hpp"
#include "engine/cli/commands.hpp"
#include "engine/cli/precision_run.hpp"
#include "engine/cli/run_shard.hpp"
#include "engine/cli/stop_signals.hpp"
#include "engine/io/results_file.hpp"
#include "engine/sweep/job_file.hpp"
#include "engine/sweep/scheduler.hpp"

namespace isac::cli {

namespace {

class FileSink : public sweep::ResultSink {
 public:
  explicit FileSink(io::ResultsFile& file) : file_(file) {}
  void write(std::span<const sweep::CompletedJob> batch) override { file_.write(batch); }

 private:
  io::ResultsFile& file_;
};

struct RunOptions {
  std::string job_file;
  std::string output;
  int threads = 0;
  bool resume = false;
  bool force = false;
  bool quiet = false;
  std::string shard;         // "I/N"
  bool shard_given = false;  // else the whole job file
  bool strict = false;       // --resume refuses a file of another build
};

int run(const RunOptions& o) {
  const StopOnSignals signals;
  if (o.resume && o.force)
    throw std::invalid_argument("--resume and --force contradict each other: pick one");
  // Given but empty (`--shard ""`) is refused by the parser, not taken as none.
  const std::optional<sweep::ShardSpec> shard =
      o.shard_given ? std::optional(sweep::parse_shard_spec(o.shard, "--shard")) : std::nullopt;
  const params::SweepPlan plan = sweep::load_job_file(o.job_file, catalog::algorithm_names());
  io::FileOrigin origin;
  if (shard) origin.shard = shard_range(plan, shard);
  const bool existed = o.resume && std::filesystem::exists(o.output);
  io::ResultsFile file =
      o.resume ? io::ResultsFile::resume_or_create(o.output, plan, ISAC_VERSION, origin)
               : io::ResultsFile::create(o.output, plan, ISAC_VERSION, o.force, origin);
  // After resume() has checked the job file: a file of another sweep is
  // refused for that first, whichever build wrote it.
  const io::ShardRange range =
      existed ? check_resumable(file, plan, shard, o.strict, std::cerr) : shard_range(plan, shard);
  const std::vector<bool> skip = jobs_to_skip(file.done(), range);
  const std::size_t already = done_within(file.done(), range);
  const int threads = o.threads > 0 ? o.threads : omp_get_max_threads();
  std::optional<io::RunLog> record = begin_run_record(file, threads, range);

  sweep::ProgressMeter progress("isac run", range.size(), already, o.quiet ? nullptr : &std::cerr,
                                isatty(STDERR_FILENO) != 0);
  FileSink sink(file);
  sweep::SchedulerOptions options;
  options.threads = o.threads;
  options.stop = signals.flag();
  const sweep::SweepStats stats = plan.precision.active()
                                      ? run_to_precision(plan, file, sink, options, &progress)
                                      : sweep::run_sweep(plan, skip, sink, options, &progress);
  if (record) record->end(stats.completed);
  const std::size_t done_now = file.done_count();
  file.close();

  const std::string what = range.describe(plan.job_count());
  if (stats.interrupted) {
    std::cerr << "isac run: interrupted after " << stats.completed << " new jobs; "
              << already + stats.completed << "/" << range.size() << " of " << what << " are in "
              << o.output << "; continue with: isac run " << o.job_file << " -o " << o.output
              << " --resume\n";
    return 130;
  }
  if (!o.quiet && plan.precision.active())
    std::cerr << "isac run: every point has settled its realizations: " << done_now
              << " of at most " << range.size() << " jobs in " << o.output << " ("
              << stats.completed << " run now, " << already << " already done)\n";
  else if (!o.quiet)
    std::cerr << "isac run: " << what << " in " << o.output << " (" << stats.completed
              << " run now, " << already << " already done)\n";
  return 0;
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("run", "Run every job of a job file and write the results to HDF5");
  auto o = std::make_shared<RunOptions>();
  cmd->add_option("job_file", o->job_file, "TOML job file (see docs/job-files.md)")->required();
  cmd->add_option("-o,--output", o->output, "Results file (HDF5)")->required();
  cmd->add_option("-t,--threads", o->threads, "Worker threads (default: all cores)")
      ->check(CLI::Range(1, 1024));
  cmd->add_flag("--resume", o->resume,
                "Complete an interrupted results file (starts the run if there is none yet)");
  cmd->add_flag("--force", o->force, "Overwrite an existing results file");
  const CLI::Option* shard =
      cmd->add_option("--shard", o->shard,
                      "Run only shard I of N (0-based; cost-balanced split, see isac validate "
                      "--shards N) into a shard file for isac merge");
  cmd->add_flag("--strict", o->strict, "With --resume: refuse a file written by another build");
  cmd->add_flag("-q,--quiet", o->quiet, "No progress on stderr");
  cmd->callback([o, shard] {
    o->shard_given = shard->count() > 0;
    const int code = run(*o);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace isac::cli
