// `isac summary OUT.h5 [--json] [--status S]`: per (parameter point,
// algorithm), means and 95% intervals over realizations. Works on an
// unfinished or running sweep: only rows marked done count.
#include <iostream>
#include <optional>

#include "engine/cli/commands.hpp"
#include "engine/io/results_provenance.hpp"
#include "engine/io/results_summary.hpp"

namespace isac::cli {
namespace {

constexpr algorithms::JobStatus kStatuses[] = {
    algorithms::JobStatus::ok, algorithms::JobStatus::crb_unmet, algorithms::JobStatus::violated,
    algorithms::JobStatus::failed};

std::optional<algorithms::JobStatus> status_named(const std::string& name) {
  for (const algorithms::JobStatus s : kStatuses)
    if (name == algorithms::to_string(s)) return s;
  return std::nullopt;
}

}  // namespace

void add_summary_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "summary", "Table of means and 95% intervals per (parameter point, algorithm)");
  auto file = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto status = std::make_shared<std::string>();
  cmd->add_option("file", *file, "Results file written by `isac run`")->required();
  cmd->add_flag("--json", *json, "Print JSON instead of a table");
  std::vector<std::string> names;
  for (const algorithms::JobStatus s : kStatuses) names.emplace_back(algorithms::to_string(s));
  cmd->add_option("--status", *status, "Only done jobs of this status enter n and the means")
      ->check(CLI::IsMember(names));
  cmd->footer(
      "n counts the done jobs of each (point, algorithm); the means and intervals are over "
      "them, whatever their status (crb_unmet and violated jobs included) unless --status "
      "restricts them. not_ok counts the done jobs whose status is not ok. The --json layout: "
      "docs/results-format.md.");
  cmd->callback([file, json, status] {
    const io::ResultsReader reader(*file);
    const io::ResultsSummary summary = io::summarize(reader, status_named(*status));
    const io::ResultsManifest& m = reader.manifest();
    const io::Provenance provenance =
        io::read_provenance(reader.hdf5_id(), reader.job_count(), *file);
    if (*json) {
      nlohmann::json j = io::summary_to_json(summary, *file);
      j["provenance"] = io::provenance_json(provenance, m.job_file_hash);
      std::cout << j.dump(2) << "\n";
    } else {
      std::cout << io::provenance_line(provenance, m.job_file_path, m.job_file_hash, m.job_count(),
                                       summary.done)
                << "\n";
      std::cout << io::format_summary_table(summary, *file);
    }
  });
}

}  // namespace isac::cli
