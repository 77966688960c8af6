// `isac merge OUT SHARD...`: the shard files of one sweep into one results
// file equal to a one-machine run (engine/io/results_merge.hpp).
#include <iostream>

#include "engine/catalog/algorithm_catalog.hpp"
#include "engine/cli/commands.hpp"
#include "engine/cli/stop_signals.hpp"
#include "engine/io/results_merge.hpp"
#include "engine/sweep/job_file.hpp"

namespace isac::cli {

namespace {

struct MergeArgs {
  std::string output;
  std::vector<std::string> shards;
  io::MergeOptions options;
  bool quiet = false;
};

int merge(const MergeArgs& a) {
  const StopOnSignals signals;
  io::MergeOptions options = a.options;
  options.stop = signals.flag();
  const io::MergePlan checked = io::check_shards(a.shards, options);
  const io::ShardHeader& first = checked.shards.front();
  // The job file as the shards stored it, expanded again by this build.
  const params::SweepPlan plan =
      sweep::parse_job_file(first.job_file_text, first.job_file_path, catalog::algorithm_names());
  if (!io::write_merged(a.output, checked, plan, ISAC_VERSION, options)) {
    // Nothing to resume: the merge is simply run again.
    std::cerr << "isac merge: interrupted; " << a.output << " was not written\n";
    return 130;
  }
  if (a.quiet) return 0;
  std::cerr << "isac merge: " << a.shards.size() << " shard files, " << checked.done << "/"
            << checked.job_count << " jobs done, in " << a.output << "\n";
  if (!checked.missing.empty()) {
    std::cerr << "isac merge: missing " << checked.missing << "; complete with: isac run "
              << first.job_file_path << " -o " << a.output << " --resume\n";
  }
  return 0;
}

}  // namespace

void add_merge_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "merge", "Merge the shard files of one sweep (isac run --shard I/N) into one results file");
  auto a = std::make_shared<MergeArgs>();
  cmd->add_option("output", a->output, "Merged results file (HDF5)")->required();
  cmd->add_option("shards", a->shards, "Shard files of the same job file")->required();
  cmd->add_flag("--allow-mixed-builds", a->options.allow_mixed_builds,
                "Merge shards written by different builds of isac");
  cmd->add_flag("--partial", a->options.partial,
                "Merge the jobs that are done; leave the rest for isac run --resume");
  cmd->add_flag("--force", a->options.force, "Overwrite an existing output file");
  cmd->add_flag("-q,--quiet", a->quiet, "No report on stderr");
  cmd->callback([a] {
    const int code = merge(*a);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace isac::cli
