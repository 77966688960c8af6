// `isac export OUT.h5 --csv [-o FILE]`: one CSV row per done job.
#include <fstream>
#include <iostream>

#include "engine/cli/commands.hpp"
#include "engine/io/results_csv.hpp"
#include "engine/io/results_error.hpp"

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
  cmd->add_option("-o,--output", *output, "Write to this file instead of standard output");
  cmd->callback([file, output, csv] {  // csv: CLI11 writes the flag through this pointer
    const io::ResultsReader reader(*file);
    if (output->empty()) {
      io::write_results_csv(reader, std::cout);
      std::cout.flush();
      return;
    }
    std::ofstream out(*output);
    if (!out) throw io::ResultsFileError(*output, "cannot be opened for writing");
    io::write_results_csv(reader, out);
    out.close();
    if (!out) throw io::ResultsFileError(*output, "could not be written completely");
  });
}

}  // namespace isac::cli
