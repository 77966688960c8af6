#pragma once
// Each subcommand of `isac` registers itself on the app; main.cpp calls these.
// A subcommand's callback throws cli::UsageError for bad input (exit 2).
#include <CLI/CLI.hpp>

namespace isac::cli {

void add_eval_command(CLI::App& app);
void add_validate_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_summary_command(CLI::App& app);
void add_export_command(CLI::App& app);
void add_merge_command(CLI::App& app);
void add_sdp_command(CLI::App& app);
void add_rl_command(CLI::App& app);
void add_bf_command(CLI::App& app);

}  // namespace isac::cli
