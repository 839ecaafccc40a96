// Applies --set overrides to a parsed scenario document, before it is read,
// so that overridden values obey exactly the rules of the file.
#pragma once

#include <toml++/toml.h>

#include <vector>

#include "core/io/scenario_loader.hpp"

namespace mm::scenario_io {

// Inserts or replaces each override's value in doc, in order. Missing tables
// on the way are created; array elements are addressed by index. Nodes put in
// doc carry the --set argument as their source, for later messages.
void apply_overrides(toml::table& doc, const std::vector<Override>& overrides);

}  // namespace mm::scenario_io
