// Scenario -> TOML text that load_scenario_text reads back to the same
// Scenario, every number exactly (shortest round-trip formatting). The
// window's Save writes the live parameters this way.
#pragma once

#include <string>

#include "core/scenario/scenario.hpp"

namespace mm {

std::string scenario_to_toml(const Scenario& s);

}  // namespace mm
