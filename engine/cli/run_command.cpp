// `isac run JOB.toml -o out.h5`: validate, expand, run every job across
// threads, stream results into HDF5; `--resume` completes an interrupted file.
// The run itself is engine/run, shared with the Python module.
#include <unistd.h>

#include <iostream>
#include <memory>

#include "engine/cli/commands.hpp"
#include "engine/cli/stop_signals.hpp"
#include "engine/run/run_job_file.hpp"

namespace isac::cli {

void add_run_command(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("run", "Run every job of a job file and write the results to HDF5");
  auto o = std::make_shared<run::RunRequest>();
  auto shard = std::make_shared<std::string>();
  cmd->add_option("job_file", o->job_file, "TOML job file (see docs/job-files.md)")->required();
  cmd->add_option("-o,--output", o->output, "Results file (HDF5)")->required();
  cmd->add_option("-t,--threads", o->threads, "Worker threads (default: all cores)")
      ->check(CLI::Range(1, 1024));
  cmd->add_flag("--resume", o->resume,
                "Complete an interrupted results file (starts the run if there is none yet)");
  cmd->add_flag("--force", o->force, "Overwrite an existing results file");
  const CLI::Option* shard_option =
      cmd->add_option("--shard", *shard,
                      "Run only shard I of N (0-based; cost-balanced split, see isac validate "
                      "--shards N) into a shard file for isac merge");
  cmd->add_flag("--strict", o->strict, "With --resume: refuse a file written by another build");
  cmd->add_flag("-q,--quiet", o->quiet, "No progress on stderr");
  cmd->callback([o, shard, shard_option] {
    const StopOnSignals signals;
    if (shard_option->count() > 0) o->shard = *shard;
    const run::RunHooks hooks{&std::cerr, isatty(STDERR_FILENO) != 0, signals.flag()};
    const int code = run::run_job_file(*o, hooks).exit_code();
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace isac::cli
