// The window's scenario files: writing the parameters in force as a
// scenario (--dump-params-on-exit). Plain functions, apart from the panel
// and SDL, so that they can be tested without a window.
#pragma once

#include <string>

#include "core/scenario/scenario.hpp"

namespace mm::app {

// scenario as TOML (scenario_writer.hpp) into path, atomically: the file
// appears complete or not at all. Throws IoError naming path.
void write_scenario_file(const Scenario& scenario, const std::string& path);

// --dump-params-on-exit: writes running (the simulation's scenario: what
// is in force, not the panel's drafts) to path, "" meaning not asked. On
// failure prints the option, the path and why on stderr and returns false
// (the caller exits 2).
bool dump_params_on_exit(const std::string& path, const Scenario& running);

}  // namespace mm::app
