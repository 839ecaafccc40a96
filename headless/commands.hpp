// The subcommands of mmsim-headless. Each takes the arguments after its
// name and returns the process exit code; bad input throws InputError.
#pragma once

#include <string>
#include <vector>

namespace mm::cli {

int run_command(const std::vector<std::string>& args);
int render_command(const std::vector<std::string>& args);
int sweep_command(const std::vector<std::string>& args);
int sweep_merge_command(const std::vector<std::string>& args);

}  // namespace mm::cli
