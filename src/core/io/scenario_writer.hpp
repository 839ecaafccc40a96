// Scenario or run -> TOML text that load_scenario_text reads back to the same
// Scenario, every number exactly (shortest round-trip formatting). The
// window's Save writes the live parameters this way.
#pragma once

#include <string>

#include "core/spec/scenario.hpp"
#include "core/spec/run_spec.hpp"

namespace mm {

std::string scenario_to_toml(const Scenario& s);
// Any run: one robot's scenario as above, or a cooperative file
// ([object], [object_path], [[robots]], [sim]) that load_run_text reads
// back to the same run.
std::string run_to_toml(const RunSpec& spec);

}  // namespace mm
