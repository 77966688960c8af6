// `isac eval FILE.json`: the explicit-input model evaluation of docs/model.md §8.
#include <iostream>

#include "engine/cli/commands.hpp"
#include "engine/io/eval_json.hpp"

namespace isac::cli {

void add_eval_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "eval", "Metrics of one slot from explicit JSON inputs (docs/model.md §8)");
  auto file = std::make_shared<std::string>();
  auto indent = std::make_shared<int>(-1);
  cmd->add_option("file", *file, "Input JSON file ('-' for standard input)")->required();
  // nlohmann's serializer reads past its buffer for indents of about a
  // thousand; no one needs more than a few.
  cmd->add_option("--indent", *indent, "Pretty-print with this indent, 0 to 16 (default: one line)")
      ->check(CLI::Range(0, 16));
  cmd->callback([file, indent] {
    const std::string text = io::read_eval_input(*file);
    const std::string where = *file == "-" ? "<stdin>" : *file;
    const nlohmann::json input = io::parse_json_text(text, where);
    std::cout << io::evaluate_json(input, where).dump(*indent) << "\n";
  });
}

}  // namespace isac::cli
