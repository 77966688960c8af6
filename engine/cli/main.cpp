// `isac`: the command-line front end. Subcommands live in *_command.cpp; the
// app around them, with the exit codes, in cli_app.hpp.
//
// This program is linked statically and without HDF5 (engine/CMakeLists.txt),
// so that the commands that open no results file start in about the time of
// an empty process (docs/performance.md, "Start-up"). Every other command
// line goes to `isac-results`, which holds the whole command set
// (results_program.hpp).
#include <cstring>

#include "engine/cli/cli_app.hpp"
#include "engine/cli/commands.hpp"
#include "engine/cli/results_program.hpp"
#include "engine/cli/stop_signals.hpp"

namespace {

struct OwnCommand {
  const char* name;
  isac::cli::AddCommand add;
};

// In the order of the full --help listing (results_main.cpp).
constexpr OwnCommand kOwnCommands[] = {
    {"eval", isac::cli::add_eval_command},
    {"sdp", isac::cli::add_sdp_command},
    {"bf", isac::cli::add_bf_command},
    {"validate", isac::cli::add_validate_command},
};

}  // namespace

int main(int argc, char** argv) {
  // First of all, for `isac run` and `isac merge` too: the mask is kept when
  // isac-results takes over the process.
  isac::cli::hold_stop_signals();
  // Only a command line that starts with one of these commands is ours: the
  // top level's own flags (--help, --version) and anything unknown get the
  // full program's answer.
  for (const OwnCommand& own : kOwnCommands) {
    if (argc > 1 && std::strcmp(argv[1], own.name) == 0) {
      return isac::cli::run_cli(argc, argv, {own.add});
    }
  }
  return isac::cli::exec_results_program(argv);
}
