// Any scenario file -> RunSpec: a single-robot file (scenario_loader.hpp)
// gives the N = 1 run, a cooperative one ([[robots]], coop_loader.hpp) its
// transport. The file is read and parsed once. Throws InputError naming
// file, key, value and rule on bad input.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/io/scenario_loader.hpp"
#include "core/spec/run_spec.hpp"

namespace mm {

// text: a TOML document; source: the name in messages.
RunSpec load_run_text(std::string_view text, const std::string& source, const std::vector<Override>& overrides = {},
                      LoadFor load_for = LoadFor::Run);
// The CLI scenario argument, resolved as load_scenario_arg does.
RunSpec load_run_arg(const std::string& arg, const std::vector<Override>& overrides = {},
                     LoadFor load_for = LoadFor::Run);

}  // namespace mm
