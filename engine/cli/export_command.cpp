// `isac export OUT.h5 --csv [-o FILE]`: one CSV row per done job.
#include <iostream>

#include "engine/cli/commands.hpp"
#include "engine/io/output_file.hpp"
#include "engine/io/results_csv.hpp"

namespace isac::cli {

void add_export_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("export", "Per-job results as CSV");
  auto file = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  auto csv = std::make_shared<bool>(false);
  cmd->add_option("file", *file, "Results file written by `isac run`")->required();
  // CSV is the only format so far; the flag keeps room for others.
  cmd->add_flag("--csv", *csv, "Write CSV (job, algorithm, realization, swept keys, scalars)")
      ->required();
  CLI::Option* output_given =
      cmd->add_option("-o,--output", *output, "Write to this file instead of standard output");
  cmd->callback(
      [file, output, output_given, csv] {  // csv: CLI11 writes the flag through this pointer
        const io::ResultsReader reader(*file);
        if (output_given->count() == 0) {
          io::write_results_csv(reader, std::cout);
          std::cout.flush();
          return;
        }
        io::write_output_file(
            *output, [&](std::ostream& out) { io::write_results_csv(reader, out); }, *file);
      });
}

}  // namespace isac::cli
