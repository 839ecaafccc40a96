// Cooperative scenario files -> CoopScenario. A file is cooperative when it
// has a top-level [[robots]] array; each entry holds the robot keys of a
// single scenario ([platform], [[joints]], [constraints], [controller]),
// read by the same readers, plus its grasp point. --set reaches them as
// robots.I.KEY (0-based I). Throws InputError naming file, key, value, rule.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/coop/coop_scenario.hpp"
#include "core/scenario/scenario_loader.hpp"

namespace mm {

CoopScenario load_coop_text(std::string_view text, const std::string& source,
                            const std::vector<Override>& overrides = {});
// The CLI scenario argument (as load_scenario_arg resolves it) when it names
// a cooperative file; nullopt for a single-robot one.
std::optional<CoopScenario> load_coop_arg(const std::string& arg,
                                          const std::vector<Override>& overrides = {});

}  // namespace mm
