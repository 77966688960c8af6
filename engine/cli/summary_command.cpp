// `isac summary OUT.h5 [--json]`: per (parameter point, algorithm), means and
// 95% intervals over realizations. Works on an unfinished or running sweep:
// only rows marked done count.
#include <iostream>

#include "engine/cli/commands.hpp"
#include "engine/io/results_provenance.hpp"
#include "engine/io/results_summary.hpp"

namespace isac::cli {

void add_summary_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "summary", "Table of means and 95% intervals per (parameter point, algorithm)");
  auto file = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  cmd->add_option("file", *file, "Results file written by `isac run`")->required();
  cmd->add_flag("--json", *json, "Print JSON instead of a table");
  cmd->callback([file, json] {
    const io::ResultsReader reader(*file);
    const io::ResultsSummary summary = io::summarize(reader);
    if (*json) {
      std::cout << io::summary_to_json(summary, *file).dump(2) << "\n";
    } else {
      const io::ResultsManifest& m = reader.manifest();
      std::cout << io::provenance_line(
                       io::read_provenance(reader.hdf5_id(), reader.job_count(), *file),
                       m.job_file_path, m.job_file_hash, m.job_count())
                << "\n";
      std::cout << io::format_summary_table(summary, *file);
    }
  });
}

}  // namespace isac::cli
