// `isac eval FILE.json`: the explicit-input model evaluation of docs/model.md §8.
#include <fstream>
#include <iostream>
#include <sstream>

#include "engine/cli/commands.hpp"
#include "engine/io/eval_json.hpp"

namespace isac::cli {

void add_eval_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "eval", "Metrics of one slot from explicit JSON inputs (docs/model.md §8)");
  auto file = std::make_shared<std::string>();
  auto indent = std::make_shared<int>(-1);
  cmd->add_option("file", *file, "Input JSON file ('-' for standard input)")->required();
  cmd->add_option("--indent", *indent, "Pretty-print with this indent (default: one line)");
  cmd->callback([file, indent] {
    std::stringstream text;
    if (*file == "-") {
      text << std::cin.rdbuf();
    } else {
      std::ifstream in(*file);
      if (!in) throw io::EvalInputError(*file + ": cannot open");
      text << in.rdbuf();
    }
    const std::string where = *file == "-" ? "<stdin>" : *file;
    const nlohmann::json input = io::parse_json_text(text.str(), where);
    std::cout << io::evaluate_json(input, where).dump(*indent) << "\n";
  });
}

}  // namespace isac::cli
