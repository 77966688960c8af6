#pragma once
// `isac-results`, the program `isac` hands a command line over to when it is
// not one of its own (main.cpp): found beside the running `isac` (its
// /proc/self/exe, so any working directory, symlink or install prefix
// works), executed in place of this process with the same argv. The process
// keeps its pid, its open files and its blocked signals (stop_signals.hpp).
namespace isac::cli {

// Returns only on failure, having printed one line "isac: internal error:
// cannot run PATH: REASON"; the caller exits with the code it returns (1).
int exec_results_program(char** argv);

}  // namespace isac::cli
