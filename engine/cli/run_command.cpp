// `isac run JOB.toml -o out.h5`: validate, expand, run every job across
// threads, stream results into HDF5; `--resume` completes an interrupted file.
#include <unistd.h>

#include <iostream>

#include "engine/algorithms/registry.hpp"
#include "engine/cli/commands.hpp"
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
};

int run(const RunOptions& o) {
  const StopOnSignals signals;
  if (o.resume && o.force)
    throw std::invalid_argument("--resume and --force contradict each other: pick one");
  const params::SweepPlan plan = sweep::load_job_file(o.job_file, algorithms::algorithm_names());
  io::ResultsFile file = o.resume ? io::ResultsFile::resume_or_create(o.output, plan, ISAC_VERSION)
                                  : io::ResultsFile::create(o.output, plan, ISAC_VERSION, o.force);
  std::vector<bool> done(file.done().begin(), file.done().end());
  const std::size_t already = file.done_count();

  sweep::ProgressMeter progress("isac run", plan.job_count(), already,
                                o.quiet ? nullptr : &std::cerr, isatty(STDERR_FILENO) != 0);
  FileSink sink(file);
  sweep::SchedulerOptions options;
  options.threads = o.threads;
  options.stop = signals.flag();
  const sweep::SweepStats stats = sweep::run_sweep(plan, done, sink, options, &progress);
  file.close();

  if (stats.interrupted) {
    std::cerr << "isac run: interrupted after " << stats.completed << " new jobs; "
              << already + stats.completed << "/" << plan.job_count() << " are in " << o.output
              << "; continue with: isac run " << o.job_file << " -o " << o.output << " --resume\n";
    return 130;
  }
  if (!o.quiet)
    std::cerr << "isac run: " << plan.job_count() << " jobs in " << o.output << " ("
              << stats.completed << " run now, " << stats.skipped << " already done)\n";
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
  cmd->add_flag("-q,--quiet", o->quiet, "No progress on stderr");
  cmd->callback([o] {
    const int code = run(*o);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace isac::cli
