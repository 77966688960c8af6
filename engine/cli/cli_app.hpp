#pragma once
// The `isac` application around its subcommands, shared by the two programs
// of the command line (engine/CMakeLists.txt): `isac`, which registers the
// commands that open no results file, and `isac-results`, which registers
// all of them. Both parse and report alike, so a command behaves the same in
// either.
//
// Exit codes: 0 success, 2 bad input (flags, job files, SDPA, JSON), 1 an
// internal failure. Every library reports bad input by throwing an exception
// derived from std::invalid_argument whose what() is one line naming the file,
// key or line; run_cli turns it into "isac: error: ..." and exit code 2.
#include <initializer_list>

#include <CLI/CLI.hpp>

namespace isac::cli {

using AddCommand = void (*)(CLI::App&);

// Builds the app with `commands` (in this order, which is the order of the
// --help listing), parses argv, runs the chosen command and returns the exit
// code. The stop signals must be held already (stop_signals.hpp).
int run_cli(int argc, char** argv, std::initializer_list<AddCommand> commands);

}  // namespace isac::cli
