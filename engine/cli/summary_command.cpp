// `isac summary OUT.h5... [--json] [--status S] [--all-keys]`: per
// (parameter point, algorithm), means and 95% intervals over realizations;
// several files stack into one table (engine/io/results_stack.hpp). Works on
// an unfinished or running sweep: only rows marked done count.
#include <algorithm>
#include <iostream>
#include <memory>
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
  auto files = std::make_shared<std::vector<std::string>>();
  auto json = std::make_shared<bool>(false);
  auto all_keys = std::make_shared<bool>(false);
  auto status = std::make_shared<std::string>();
  cmd->add_option("files", *files,
                  "Results files written by `isac run` (several: one table, a column for every "
                  "key that differs between them)")
      ->required();
  cmd->add_flag("--json", *json, "Print JSON instead of a table");
  cmd->add_flag("--all-keys", *all_keys,
                "Show every key as a column, not only the swept keys and those that differ");
  std::vector<std::string> names;
  for (const algorithms::JobStatus s : kStatuses) names.emplace_back(algorithms::to_string(s));
  cmd->add_option("--status", *status, "Only done jobs of this status enter n and the means")
      ->check(CLI::IsMember(names));
  cmd->footer(
      "n counts the done jobs of each (point, algorithm); the means and intervals are over "
      "them, whatever their status (crb_unmet and violated jobs included) unless --status "
      "restricts them. not_ok counts the done jobs whose status is not ok. The --json layout: "
      "docs/results-format.md.");
  cmd->callback([files, json, all_keys, status] {
    std::vector<std::unique_ptr<io::ResultsReader>> readers;
    for (const std::string& f : *files) readers.push_back(std::make_unique<io::ResultsReader>(f));
    std::vector<io::ResultsSummary> summaries;
    std::vector<io::Provenance> provenance;
    std::vector<const io::ResultsManifest*> manifests;
    for (const auto& r : readers) {
      summaries.push_back(io::summarize(*r, status_named(*status)));
      provenance.push_back(io::read_provenance(r->hdf5_id(), r->job_count(), r->path()));
      manifests.push_back(&r->manifest());
    }
    const auto line = [&](std::size_t f) {
      const io::ResultsManifest& m = *manifests[f];
      // A precision-driven file is complete once every point is settled,
      // with most of its planned jobs never run.
      const auto& rows = summaries[f].rows;
      const bool settled =
          m.precision.active() && std::none_of(rows.begin(), rows.end(),
                                               [](const auto& r) { return r.target == "running"; });
      return io::provenance_line(provenance[f], m.job_file_path, m.job_file_hash, m.job_count(),
                                 settled ? provenance[f].shard.size() : summaries[f].done);
    };
    if (files->size() == 1 && !*all_keys) {
      if (*json) {
        nlohmann::json j = io::summary_to_json(summaries[0], files->front());
        j["provenance"] = io::provenance_json(provenance[0], manifests[0]->job_file_hash);
        std::cout << j.dump(2) << "\n";
      } else {
        std::cout << line(0) << "\n" << io::format_summary_table(summaries[0], files->front());
      }
      return;
    }
    const io::KeyColumns keys(manifests, *files,
                              *all_keys ? io::StackedKeys::all : io::StackedKeys::differing);
    if (*json) {
      nlohmann::json j = io::stacked_summary_to_json(summaries, *files, keys);
      for (std::size_t f = 0; f < files->size(); ++f)
        j["files"][f]["provenance"] =
            io::provenance_json(provenance[f], manifests[f]->job_file_hash);
      std::cout << j.dump(2) << "\n";
      return;
    }
    std::vector<std::string> lines;
    for (std::size_t f = 0; f < files->size(); ++f) lines.push_back(line(f));
    std::cout << io::format_stacked_table(summaries, *files, lines, keys);
  });
}

}  // namespace isac::cli
