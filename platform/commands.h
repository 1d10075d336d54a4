#pragma once
// The stereovp subcommands. Each adds itself to the CLI11 app; bad input throws
// stereovp::InputError, which main() turns into one error line and exit status 2.
#include <CLI/CLI.hpp>

namespace stereovp::cli {

void add_scene_command(CLI::App& app);
void add_match_command(CLI::App& app);
void add_contention_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_sweep_command(CLI::App& app);
void add_faults_command(CLI::App& app);  // cmd_faults.cpp

// Exit status of a subcommand that ran (0 unless it has something to report, e.g. data lost).
int& command_status();

}  // namespace stereovp::cli
