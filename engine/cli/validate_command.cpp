// `isac validate JOB.toml...`: checks job files without running anything.
// Prints one summary line per valid file (with the size its results file
// will take and the time its jobs are expected to take); for an invalid one, every problem on
// its own line (FILE:LINE: key: message), then fails with exit code 2.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "engine/catalog/algorithm_catalog.hpp"
#include "engine/cli/commands.hpp"
#include "engine/io/results_size.hpp"
#include "engine/params/param_key.hpp"
#include "engine/sweep/job_costs.hpp"
#include "engine/sweep/job_file.hpp"
#include "engine/sweep/progress.hpp"
#include "engine/sweep/shard_split.hpp"

namespace isac::cli {

namespace {

std::string counted(std::size_t n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

// 0.01 -> "1 %", 0.005 -> "0.5 %".
std::string format_percent(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%g %%", 100 * fraction);
  return text;
}

// The sweep's expected CPU time and its wall time on this machine's cores,
// from the cost model that also splits shards (docs/performance.md).
std::string expected_time(const params::SweepPlan& plan) {
  const sweep::JobCosts costs(plan);
  double total = 0;
  for (std::size_t i = 0; i < plan.job_count(); ++i) total += costs.of(i);
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  return "about " + sweep::format_duration(total) + " of CPU, " +
         sweep::format_duration(total / cores) + " on " + counted(cores, "thread");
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
    const std::vector<std::string> known = catalog::algorithm_names();
    std::size_t invalid = 0;
    std::size_t unsplit = 0;  // valid, but with fewer jobs than --shards
    for (const std::string& file : *files) {
      try {
        const params::SweepPlan plan = sweep::load_job_file(file, known);
        const params::PrecisionTarget& t = plan.precision;
        const std::string realizations =
            t.active() ? std::to_string(t.min) + " to " + std::to_string(t.max) +
                             " realizations (until every mean sum rate is within " +
                             format_percent(t.ci_rel) + ", 95 %)"
                       : counted(static_cast<std::size_t>(plan.realizations), "realization");
        std::cout << file << ": valid: " << counted(plan.points.size(), "point") << " x "
                  << realizations << " x " << counted(plan.algorithms.size(), "algorithm") << " = "
                  << (t.active() ? "at most " : "") << counted(plan.job_count(), "job")
                  << "; results file about " << io::format_bytes(io::results_file_bytes(plan))
                  << "; " << (t.active() ? "if every point runs to the most, " : "")
                  << expected_time(plan) << "\n";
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
