// `isac export OUT.h5... --csv [-o FILE] [--all-keys]`: one CSV row per done
// job; several files stack into one table (engine/io/results_stack.hpp).
#include <iostream>
#include <memory>
#include <optional>

#include "engine/cli/commands.hpp"
#include "engine/io/output_file.hpp"
#include "engine/io/results_csv.hpp"

namespace isac::cli {

void add_export_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("export", "Per-job results as CSV");
  auto files = std::make_shared<std::vector<std::string>>();
  auto output = std::make_shared<std::string>();
  auto csv = std::make_shared<bool>(false);
  auto all_keys = std::make_shared<bool>(false);
  cmd->add_option("files", *files,
                  "Results files written by `isac run` (several: one table with a file column "
                  "and a column for every key that differs between them)")
      ->required();
  // CSV is the only format so far; the flag keeps room for others.
  cmd->add_flag("--csv", *csv, "Write CSV (job, algorithm, realization, swept keys, scalars)")
      ->required();
  cmd->add_flag("--all-keys", *all_keys,
                "Every key as a column, not only the swept keys and those that differ");
  CLI::Option* output_given =
      cmd->add_option("-o,--output", *output, "Write to this file instead of standard output");
  cmd->callback([files, output, output_given, all_keys,
                 csv] {  // csv: CLI11 writes the flag through this pointer
    std::vector<std::unique_ptr<io::ResultsReader>> readers;
    for (const std::string& f : *files) readers.push_back(std::make_unique<io::ResultsReader>(f));
    std::vector<const io::ResultsReader*> stack;
    std::vector<const io::ResultsManifest*> manifests;
    for (const auto& r : readers) {
      stack.push_back(r.get());
      manifests.push_back(&r->manifest());
    }
    std::optional<io::KeyColumns> keys;
    if (files->size() > 1 || *all_keys)
      keys.emplace(manifests, *files,
                   *all_keys ? io::StackedKeys::all : io::StackedKeys::differing);
    const auto write = [&](std::ostream& out) {
      if (keys)
        io::write_stacked_csv(stack, *keys, out);
      else
        io::write_results_csv(*readers[0], out);
    };
    if (output_given->count() == 0) {
      write(std::cout);
      std::cout.flush();
      return;
    }
    io::write_output_file(*output, write, *files);
  });
}

}  // namespace isac::cli
