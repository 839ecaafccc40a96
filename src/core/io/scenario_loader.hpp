// TOML scenario files -> Scenario, with every rule checked. Throws
// InputError naming file, line, key, value and rule on bad input.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/control/conditions.hpp"
#include "core/spec/scenario.hpp"

namespace mm {

// "controller.rho=6" style overrides, applied to the parsed document before
// validation so that they obey exactly the same rules as the file.
struct Override {
  std::string key;    // dotted path; joints from 1 (joints.2.min is q2's), other arrays from 0
  std::string value;  // TOML value text: 6, -1.5, true, "circle", [1, 2]
};

// Parses "KEY=VALUE"; throws InputError on a malformed argument.
Override parse_override(std::string_view arg);

// What a run is loaded for. A sweep draws each sample's start itself
// (study/sample_draw.hpp), so the rules on the file's start that a draw
// replaces (each EE of a transport on its grasp point) are left out. A
// check (mmsim-headless check, a suggested fix) evaluates the load-time
// conditions itself (control/conditions.hpp), so the load refuses none
// of them; every other rule of the file still holds.
enum class LoadFor { Run, Sweep, Check };

// text: TOML document; source: name used in messages (a path or "<built-in paper_3r>").
Scenario load_scenario_text(std::string_view text, const std::string& source,
                            const std::vector<Override>& overrides = {}, LoadFor load_for = LoadFor::Run);
Scenario load_scenario_file(const std::string& path, const std::vector<Override>& overrides = {},
                            LoadFor load_for = LoadFor::Run);

// The key a failed condition is reported against: the override (--set)
// that sets one of the keys the rule reads, if any (the last such), else
// the condition's own key.
std::string reported_key(const Condition& c, const std::vector<Override>& overrides);

// "FILE (with --set A=1 --set B=2)": where a rule that no one key breaks
// was broken; just FILE without overrides.
std::string source_with_sets(const std::string& source, const std::vector<Override>& overrides);

// The compiled-in text of assets/scenarios/paper_3r.toml.
std::string_view default_scenario_text();
// The file a CLI scenario argument names; "" for the built-in default. A
// bare name (no '/', no ".toml") is looked up among the scenarios first
// ($MMSIM_SCENARIO_DIR, then an installed prefix's share/mmsim/scenarios
// next to the executable, then assets/scenarios of the source tree for
// executables in its build tree: docs/library.md), then taken as a file in
// the working directory; anything else is a path.
// Throws InputError for a directory, or a name that matches nothing.
std::string resolve_scenario_path(const std::string& arg);
// A program's own folder of scenarios (the Python package's), searched
// after $MMSIM_SCENARIO_DIR and before the others; "" for none. Set once at
// start, before any lookup; it is this process's alone (not the
// environment), so the programs it starts do not inherit it.
void set_own_scenario_dir(const std::string& dir);
// Every name a bare scenario argument finds (the scenarios' directories
// above, and the built-in paper_3r), sorted: the window's scenario picker.
std::vector<std::string> scenario_names();
// Resolves a CLI scenario argument: an existing path, or a name in
// assets/scenarios/ ("paper_3r"). Empty -> the built-in default.
Scenario load_scenario_arg(const std::string& arg, const std::vector<Override>& overrides = {},
                           LoadFor load_for = LoadFor::Run);

}  // namespace mm
