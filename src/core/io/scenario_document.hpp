// The single-robot loader on a document already parsed, for the run loader
// (core/io/run_loader.cpp), which parses a file once to tell its kind.
#pragma once

#include <toml++/toml.h>

#include <string>
#include <vector>

#include "core/io/scenario_loader.hpp"

namespace mm::scenario_io {

// doc: the parsed file with the overrides applied.
Scenario load_scenario_document(const toml::table& doc, const std::string& source,
                                const std::vector<Override>& overrides, LoadFor load_for);

}  // namespace mm::scenario_io
