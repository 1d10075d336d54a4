#pragma once
// `stereovp completion bash`: a bash completion script generated from the CLI definition itself
// (subcommands, their options, which options take a value, and the values of those whose type
// name lists them as {a,b,c}), so it cannot drift from the commands. The build writes it to
// build/share/bash-completion/completions/stereovp; the package installs it.
#include <string>

#include <CLI/CLI.hpp>

namespace stereovp::cli {

std::string bash_completion(const CLI::App& app);
void add_completion_command(CLI::App& app);

}  // namespace stereovp::cli
