// The keys of a scenario file's tables, besides [controller] and [sim]
// (those are rows of the parameter table, core/spec/param_table.hpp): for
// each table, its keys in the order the loader checks them, with what the
// key reference says about each. The section readers take their known keys
// from here for the unknown-key check, so the reference that
// `mmsim-headless keys --markdown` writes (docs/scenario-format.md) lists
// exactly the keys the loader accepts. A new key is one row here and its
// reading in the section's reader.
#pragma once

#include <string_view>
#include <vector>

namespace mm::scenario_io {

struct ScenarioKey {
  std::string_view name;
  std::string_view value;     // what it takes, with its unit: "number [m]"
  std::string_view fallback;  // its default, "required", or "–" (none)
  std::string_view meaning;
};

// One table of the file (or one kind of it: a circle [path]).
struct KeySection {
  std::string_view id;       // the loader's name for it: "platform", "path.circle"
  std::string_view heading;  // as the reference titles it: "[path], type = \"circle\""
  std::string_view intro;    // one or two sentences above its table
  std::vector<ScenarioKey> keys;
};

// Every section, single-robot file first, then the cooperative file's.
const std::vector<KeySection>& scenario_key_sections();

// The key names of section id, in table order; throws std::logic_error for
// an id that is not in the table (a programming error, not bad input).
const std::vector<std::string_view>& section_keys(std::string_view id);

}  // namespace mm::scenario_io
