// `isac validate JOB.toml...`: checks job files without running anything.
// Prints one summary line per valid file (with the size its results file
// will take); for an invalid one, every problem on
// its own line (FILE:LINE: key: message), then fails with exit code 2.
#include <iostream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/algorithms/registry.hpp"
#include "engine/cli/commands.hpp"
#include "engine/io/results_size.hpp"
#include "engine/params/param_key.hpp"
#include "engine/sweep/job_file.hpp"
#include "engine/sweep/shard_split.hpp"

namespace isac::cli {

namespace {

std::string counted(std::size_t n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

}  // namespace

void add_validate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("validate", "Check job files and count the jobs they expand to");
  auto files = std::make_shared<std::vector<std::string>>();
  auto keys = std::make_shared<bool>(false);
  auto shards = std::make_shared<int>(0);
  cmd->add_option("files", *files, "Job files (TOML)");
  cmd->add_option("--shards", *shards,
                  "Also print the split into N shards for isac run --shard I/N")
      ->check(CLI::Range(1, std::numeric_limits<int>::max()));
  cmd->add_flag("--keys", *keys, "Print the table of every scenario key (Markdown) and exit");
  cmd->callback([files, keys, shards] {
    if (*keys) {
      std::cout << params::key_table_markdown();
      return;
    }
    if (files->empty()) throw std::invalid_argument("validate: give at least one job file");
    const std::vector<std::string> known = algorithms::algorithm_names();
    std::size_t invalid = 0;
    std::size_t unsplit = 0;  // valid, but with fewer jobs than --shards
    for (const std::string& file : *files) {
      try {
        const params::SweepPlan plan = sweep::load_job_file(file, known);
        std::cout << file << ": valid: " << counted(plan.points.size(), "point") << " x "
                  << counted(static_cast<std::size_t>(plan.realizations), "realization") << " x "
                  << counted(plan.algorithms.size(), "algorithm") << " = "
                  << counted(plan.job_count(), "job") << "; results file about "
                  << io::format_bytes(io::results_file_bytes(plan)) << "\n";
        if (*shards > 0) {
          try {
            std::cout << sweep::describe_split(sweep::split_shards(plan, *shards));
          } catch (const std::invalid_argument& e) {
            ++unsplit;
            std::cerr << e.what() << "\n";
          }
        }
      } catch (const sweep::JobFileError& e) {
        ++invalid;
        for (const std::string& line : e.problems()) std::cerr << line << "\n";
      }
    }
    const std::string of = " of " + std::to_string(files->size());
    if (invalid > 0 && unsplit > 0)
      throw std::invalid_argument(counted(invalid, "job file") + of + " invalid, " +
                                  std::to_string(unsplit) + " cannot be split into " +
                                  std::to_string(*shards) + " shards");
    if (invalid > 0) throw std::invalid_argument(counted(invalid, "job file") + of + " invalid");
    if (unsplit > 0)
      throw std::invalid_argument(counted(unsplit, "job file") + of + " cannot be split into " +
                                  std::to_string(*shards) + " shards");
  });
}

}  // namespace isac::cli
