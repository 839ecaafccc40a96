// The subcommands of mmsim-headless. Each takes the arguments after its
// name and returns the process exit code; bad input throws InputError.
#pragma once

#include <string>
#include <vector>

#include "cli/cli_args.hpp"

namespace mm::headless {

// The shared command-line reader (src/cli/cli_args.hpp), which every
// command uses.
using cli::Args;
using cli::parse_args;
using cli::parse_size;
using cli::show_warnings;

// `run` exits with this when the run broke one of the paper's guarantees
// (the summary lists which, when and by how much); 0 when it kept them
// all, whether it converged or not.
inline constexpr int kExitGuaranteeBroken = 4;

int run_command(const std::vector<std::string>& args);
int render_command(const std::vector<std::string>& args);
int sweep_command(const std::vector<std::string>& args);
int sweep_compare_command(const std::vector<std::string>& args);
int sweep_merge_command(const std::vector<std::string>& args);
int keys_command(const std::vector<std::string>& args);
int results_command(const std::vector<std::string>& args);
int check_command(const std::vector<std::string>& args);

}  // namespace mm::headless
